#!/usr/bin/python3
"""Independent pure-numpy C3D reader, used only to cross-check HoloStep's C++ reader.

Written from the C3D format description (c3d.org "The C3D File Format User Guide"), not from any
C3D library. It is deliberately simple and slow-but-obvious: the whole file is read into memory and
every section is decoded with plain numpy, so a disagreement with the C++ reader points at one of
the two implementations rather than at a shared helper.

Conventions (the same ones HoloStep's Capture promises, so the two can be compared):
  * marker coordinates in metres (POINT:UNITS applied); computed points (POINT:ANGLES, FORCES, ...)
    are kept as stored, not unit-scaled;
  * a sample whose residual word is negative is missing (NaN); for float files the 4th word is a
    float that is first converted to int16 (truncation) and then split like the integer word;
  * analog value = (raw - OFFSET) * SCALE * GEN_SCALE, with unsigned raw values and OFFSET when
    ANALOG:FORMAT is "UNSIGNED";
  * event times in seconds from the file's first frame (frame index 0 = 0 s).

Usage: /usr/bin/python3 c3d_numpy.py FILE.c3d ...          (prints a short summary of each)
       /usr/bin/python3 c3d_numpy.py --compare REF.c3d FILE.c3d ...
                        (largest marker / analog / event-time differences of each FILE from REF,
                         e.g. to check files written by write_c3d in every processor variant)
"""

import sys

import numpy as np

BLOCK = 512
PROCESSORS = {84: "intel", 85: "dec", 86: "mips"}
COMPUTED_GROUPS = ("ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "REACTIONS")
UNIT_TO_METRES = {"mm": 1e-3, "cm": 1e-2, "dm": 1e-1, "m": 1.0}
UNIT_NAMES = {"millimeters": 1e-3, "millimetres": 1e-3, "centimeters": 1e-2, "centimetres": 1e-2,
              "decimeters": 1e-1, "decimetres": 1e-1, "meters": 1.0, "metres": 1.0}


def metres_per_unit(units):
    """Metres per POINT:UNITS unit. A unit name cut to fit its parameter (Peak's 'mete') is the
    unit whose name it begins (three letters at least); anything else unknown is read as mm."""
    u = units.strip().lower()
    if u in UNIT_TO_METRES:
        return UNIT_TO_METRES[u]
    for name, factor in UNIT_NAMES.items():
        if len(u) >= 3 and name.startswith(u):
            return factor
    return 1e-3
CORTEX_OCCLUDED = 9999999.0


class C3dError(Exception):
    """A file this reader refuses, with the byte offset where the problem was found."""

    def __init__(self, path, byte, reason):
        super().__init__(f"{path}: byte {byte}: {reason}")


def _vax_to_float(raw_u8):
    """VAX F-float (DEC) bytes -> float64, decoded field by field rather than by a byte trick.

    In the file the 32-bit value is stored as two little-endian 16-bit words, most significant word
    first. Fields: sign (1), exponent (8, excess 128), fraction (23) with a hidden leading 0.1 bit,
    so value = (-1)^s * 0.1f * 2^(e - 128) = (-1)^s * (0.5 + f / 2^24) * 2^(e - 128). e = 0 is zero.
    """
    b = raw_u8.reshape(-1, 4).astype(np.uint32)
    word_hi = b[:, 0] | (b[:, 1] << 8)
    word_lo = b[:, 2] | (b[:, 3] << 8)
    bits = (word_hi << 16) | word_lo
    sign = np.where(bits >> 31, -1.0, 1.0)
    exponent = ((bits >> 23) & 0xFF).astype(np.int64)
    fraction = (bits & 0x7FFFFF).astype(np.float64)
    value = sign * np.ldexp(0.5 + fraction / float(1 << 24), exponent - 128)
    return np.where(exponent == 0, 0.0, value)


class _Decoder:
    """Number decoding for one processor type."""

    def __init__(self, processor):
        self.processor = processor
        self.end = ">" if processor == "mips" else "<"

    def int16(self, raw):
        return np.frombuffer(raw.tobytes(), dtype=self.end + "i2").astype(np.int64)

    def uint16(self, raw):
        return np.frombuffer(raw.tobytes(), dtype=self.end + "u2").astype(np.int64)

    def float32(self, raw):
        if self.processor == "dec":
            return _vax_to_float(raw)
        return np.frombuffer(raw.tobytes(), dtype=self.end + "f4").astype(np.float64)


class Parameter:
    def __init__(self, name, elem_type, dims, raw, decoder):
        self.name = name
        self.elem_type = elem_type
        self.dims = dims
        self.raw = raw  # bytes as stored, so callers may re-read a value as unsigned
        self._decoder = decoder

    def count(self):
        return int(np.prod(self.dims)) if self.dims else 1

    def _fortran(self, flat):
        # C3D arrays are column-major: the first dimension varies fastest.
        return flat.reshape(tuple(reversed(self.dims))) if self.dims else flat.reshape(())

    def numbers(self, unsigned=False):
        if self.elem_type == 2:
            flat = self._decoder.uint16(self.raw) if unsigned else self._decoder.int16(self.raw)
        elif self.elem_type == 4:
            flat = self._decoder.float32(self.raw)
        elif self.elem_type == 1:
            flat = self.raw.astype(np.int64) if unsigned else self.raw.view(np.int8).astype(np.int64)
        else:
            raise ValueError(f"parameter {self.name} holds characters, not numbers")
        return self._fortran(flat)

    def scalar(self, unsigned=False):
        return self.numbers(unsigned).reshape(-1)[0].item()

    def strings(self):
        if self.elem_type != -1:
            raise ValueError(f"parameter {self.name} holds numbers, not characters")
        text = self.raw.tobytes().decode("latin-1")
        if len(self.dims) <= 1:
            return [text.rstrip(" \x00")]
        width = self.dims[0]
        return [text[i : i + width].rstrip(" \x00") for i in range(0, len(text), width)]


class C3d:
    """Everything decoded from one file; see read()."""


def _record_problem(data, pos, name_len, group_id, decoder, strict):
    """Why the record at pos is not a well-formed record, or None. strict: names must be printable
    ASCII (beyond the declared section, where non-parameter bytes may sit)."""
    name_end = pos + 2 + name_len
    if name_end + 2 > len(data):
        return "record runs past the end of the file"
    if strict and not all(0x20 <= int(b) < 0x7F for b in data[pos + 2 : name_end]):
        return "name is not printable ASCII"
    if group_id == 0:
        return "group id 0"
    offset = int(decoder.int16(data[name_end : name_end + 2])[0])
    if offset < 0 or name_end + offset > len(data):
        return f"next-record offset {offset} leaves the file"
    if group_id > 0:
        body = name_end + 2
        if body + 2 > len(data):
            return "no type byte"
        elem_type = int(np.int8(data[body]))
        ndims = int(data[body + 1])
        if elem_type not in (-1, 1, 2, 4):
            return f"element type {elem_type}"
        if ndims > 7 or body + 2 + ndims > len(data):
            return f"{ndims} dimensions"
        dims = [int(d) for d in data[body + 2 : body + 2 + ndims]]
        if body + 2 + ndims + abs(elem_type) * int(np.prod(dims)) > len(data):
            return "data runs past the end of the file"
    return None


def _parse_parameters(path, data, start, decoder, data_start):
    """Groups and parameters, read record by record from the section at `start`.

    The spec only promises well-formed records inside the blocks the section header declares
    (byte 3). Writers differ beyond them: valid records after the declared blocks (sample15_FP1,
    parameterOverflow) are kept; the first malformed record there ends the section; a record that
    would start in the data section (header word 9, when it lies after the declared blocks) is not
    read. `notes` says where and why the section ended early.
    """
    groups = {}  # id -> name
    params = {}  # (group id, name) -> Parameter
    notes = []
    declared_end = start + BLOCK * int(data[start + 2])
    data_at = data_start if data_start > start else None
    promised_end = min(declared_end, data_at) if data_at is not None else declared_end
    pos = start + 4
    while True:
        if data_at is not None and data_at >= declared_end and pos >= data_at:
            notes.append(f"record at byte {pos} would be in the data section")
            break
        if pos + 2 > len(data):
            if pos >= promised_end:
                notes.append(f"record at byte {pos} is past the end of the file")
                break
            raise C3dError(path, pos, "parameter section runs past the end of the file")
        name_len = abs(int(np.int8(data[pos])))
        group_id = int(np.int8(data[pos + 1]))
        if name_len == 0:
            break
        problem = _record_problem(data, pos, name_len, group_id, decoder, pos >= promised_end)
        if problem is not None:
            if pos >= promised_end:
                notes.append(f"record at byte {pos}: {problem}")
                break
            raise C3dError(path, pos, f"parameter record: {problem}")
        name_end = pos + 2 + name_len
        name = data[pos + 2 : name_end].tobytes().decode("latin-1").upper().rstrip(" \x00")
        offset = int(decoder.int16(data[name_end : name_end + 2])[0])
        body = name_end + 2
        if group_id < 0:
            groups[-group_id] = name
        else:
            elem_type = int(np.int8(data[body]))
            ndims = int(data[body + 1])
            dims = [int(d) for d in data[body + 2 : body + 2 + ndims]]
            first = body + 2 + ndims
            nbytes = abs(elem_type) * (int(np.prod(dims)) if dims else 1)
            raw = data[first : first + nbytes].copy()
            params[(group_id, name)] = Parameter(name, elem_type, dims, raw, decoder)
        if offset == 0:
            break
        pos = name_end + offset
    by_group = {}
    for (gid, name), p in params.items():
        by_group.setdefault(groups.get(gid, f"#{gid}"), {})[name] = p
    return by_group, notes


def read(path):
    data = np.fromfile(path, dtype=np.uint8)
    if len(data) < BLOCK:
        raise C3dError(path, 0, f"file has {len(data)} bytes, a header needs {BLOCK}")
    if data[1] != 0x50:
        raise C3dError(path, 1, f"header byte 2 is 0x{data[1]:02x}, expected 0x50")
    param_start = (int(data[0]) - 1) * BLOCK
    if param_start < BLOCK or param_start + 4 > len(data):
        raise C3dError(path, 0, "parameter section pointer outside the file")
    proc_byte = int(data[param_start + 3])
    if proc_byte not in PROCESSORS:
        raise C3dError(path, param_start + 3, f"unknown processor type {proc_byte}")
    c = C3d()
    c.path = path
    c.processor = PROCESSORS[proc_byte]
    dec = _Decoder(c.processor)

    def hword(n, unsigned=True):  # header word n, 1-based as the format description counts
        raw = data[2 * (n - 1) : 2 * n]
        return int((dec.uint16 if unsigned else dec.int16)(raw)[0])

    def hfloat(n):
        return float(dec.float32(data[2 * (n - 1) : 2 * (n + 1)])[0])

    c.header = {
        "points": hword(2),
        "analog_per_frame": hword(3),
        "first_frame": hword(4),
        "last_frame": hword(5),
        "scale": hfloat(7),
        "data_start": hword(9),
        "analog_per_channel": hword(10),
        "rate": hfloat(11),
    }
    c.params, c.parameter_notes = _parse_parameters(path, data, param_start, dec,
                                                    (c.header["data_start"] - 1) * BLOCK)
    P = c.params

    def get(group, name):
        return P.get(group, {}).get(name)

    def num(group, name, default, unsigned=False):
        p = get(group, name)
        return p.scalar(unsigned) if p is not None else default

    n_points = num("POINT", "USED", c.header["points"], unsigned=True)
    scale = num("POINT", "SCALE", c.header["scale"])
    c.rate_hz = num("POINT", "RATE", c.header["rate"])
    if not c.rate_hz > 0:
        c.rate_hz = c.header["rate"]
    c.first_frame = c.header["first_frame"]
    header_frames = max(0, c.header["last_frame"] - c.header["first_frame"] + 1)
    frames_param = get("POINT", "FRAMES")
    if frames_param is not None and frames_param.elem_type == 4:
        c.frames = int(frames_param.scalar())
    elif frames_param is not None:
        c.frames = frames_param.scalar(unsigned=True)
    else:
        c.frames = header_frames
    data_start = num("POINT", "DATA_START", 0, unsigned=True) or c.header["data_start"]
    c.point_storage = "float" if scale < 0 else "integer"
    c.point_scale = scale

    labels = []
    for key in ["LABELS"] + [f"LABELS{i}" for i in range(2, 100)]:
        p = get("POINT", key)
        if p is None:
            break
        labels += p.strings()
    # A point without a label is named *<1-based index>, the convention BTK and HoloStep share.
    labels = labels[:n_points] + [f"*{i + 1}" for i in range(len(labels), n_points)]
    c.point_labels = labels
    computed_kind = {}
    for kind_group in COMPUTED_GROUPS:
        p = get("POINT", kind_group)
        if p is not None and p.elem_type == -1:
            for lab in p.strings():
                if lab:
                    computed_kind.setdefault(lab, kind_group.lower()[:-1] if kind_group != "SCALARS"
                                             else "scalar")
    c.point_kinds = [computed_kind.get(lab, "marker") for lab in labels]
    units = get("POINT", "UNITS")
    c.units = units.strings()[0].strip() if units is not None else "mm"
    c.metres_per_unit = metres_per_unit(c.units)
    metres = c.metres_per_unit

    # Analog layout: per frame, ANALOG:RATE / POINT:RATE samples of every channel after the points.
    # Without ANALOG:USED or ANALOG:RATE the header says it: word 3 is the analog words per frame,
    # word 10 the samples per channel per frame.
    n_analog = num("ANALOG", "USED", None, unsigned=True)
    if n_analog is None:
        n_analog = (c.header["analog_per_frame"] // c.header["analog_per_channel"]
                    if c.header["analog_per_channel"] else 0)
    stated_rate = num("ANALOG", "RATE", 0.0)
    if n_analog and stated_rate > 0 and c.rate_hz > 0:
        per_frame = int(round(stated_rate / c.rate_hz))
    else:
        per_frame = c.header["analog_per_channel"] if n_analog else 0
    c.analog_rate_hz = c.rate_hz * per_frame if n_analog else 0.0
    analog_words = n_analog * per_frame
    if analog_words != c.header["analog_per_frame"]:
        c.analog_note = f"header says {c.header['analog_per_frame']} analog words per frame"
    word_bytes = 4 if c.point_storage == "float" else 2
    frame_words = 4 * n_points + analog_words
    begin = (data_start - 1) * BLOCK
    frame_bytes = frame_words * word_bytes
    whole_frames = (len(data) - begin) // frame_bytes if frame_bytes else 0
    if frame_bytes and c.frames > whole_frames and 0 < header_frames <= whole_frames:
        # POINT:FRAMES claims frames the file does not hold, the header's range fits (sample13).
        c.frames_note = f"POINT:FRAMES {c.frames}, header range {header_frames}"
        c.frames = header_frames
    need = c.frames * frame_bytes
    if begin + need > len(data):
        raise C3dError(path, len(data), f"data section needs {need} bytes from byte {begin}")
    block = data[begin : begin + need]
    unsigned_analog = False
    fmt = get("ANALOG", "FORMAT")
    if fmt is not None and fmt.elem_type == -1:
        unsigned_analog = fmt.strings()[0].strip().upper() == "UNSIGNED"
    c.analog_unsigned = unsigned_analog

    if c.point_storage == "float":
        words = dec.float32(block).reshape(c.frames, frame_words)
        pts = words[:, : 4 * n_points].reshape(c.frames, n_points, 4)
        # The residual word of a float file is an integer value stored as a float.
        fourth = np.trunc(pts[:, :, 3]).clip(-32768, 32767).astype(np.int64)
        xyz = pts[:, :, :3].copy()
        analog_raw = words[:, 4 * n_points :]
    else:
        as_signed = dec.int16(block).reshape(c.frames, frame_words)
        pts = as_signed[:, : 4 * n_points].reshape(c.frames, n_points, 4)
        fourth = pts[:, :, 3]
        xyz = pts[:, :, :3].astype(np.float64) * scale
        if unsigned_analog:
            analog_raw = dec.uint16(block).reshape(c.frames, frame_words)[:, 4 * n_points :]
        else:
            analog_raw = as_signed[:, 4 * n_points :]
    invalid = fourth < 0
    invalid |= np.any(np.abs(xyz) == CORTEX_OCCLUDED, axis=2)
    xyz[invalid] = np.nan
    c.point_residual = np.where(invalid, -1.0, (fourth & 0xFF) * abs(scale))
    c.point_cameras = np.where(invalid, 0, (fourth >> 8) & 0x7F)
    is_marker = np.array([k == "marker" for k in c.point_kinds], dtype=bool)
    c.points = xyz  # frames x points x 3, as stored (units of the file)
    c.points_m = xyz.copy()
    c.points_m[:, is_marker, :] *= metres

    # Analog channels.
    c.analog_labels = []
    c.analog_units = []
    c.analogs = np.zeros((n_analog, c.frames * per_frame))
    if n_analog:
        raw = analog_raw.reshape(c.frames * per_frame, n_analog).T.astype(np.float64)
        # Lists shorter than the channels (sample06_MACsample): the missing offsets are 0, the
        # missing scales 1.
        offset = np.zeros(n_analog)
        offs = get("ANALOG", "OFFSET")
        if offs is not None and offs.elem_type != -1:
            v = offs.numbers(unsigned=unsigned_analog).reshape(-1)[:n_analog].astype(np.float64)
            offset[: len(v)] = v
        ch_scale = np.ones(n_analog)
        scl = get("ANALOG", "SCALE")
        if scl is not None and scl.elem_type != -1:
            v = scl.numbers().reshape(-1)[:n_analog].astype(np.float64)
            ch_scale[: len(v)] = v
        gen = num("ANALOG", "GEN_SCALE", 1.0)
        c.analogs = (raw - offset[:, None]) * ch_scale[:, None] * gen
        lab = get("ANALOG", "LABELS")
        c.analog_labels = (lab.strings() if lab is not None else [])[:n_analog]
        un = get("ANALOG", "UNITS")
        c.analog_units = (un.strings() if un is not None else [])[:n_analog]

    # Force plates.
    c.plates = []
    n_plates = num("FORCE_PLATFORM", "USED", 0)
    if n_plates:
        types = get("FORCE_PLATFORM", "TYPE").numbers().reshape(-1)
        chans = get("FORCE_PLATFORM", "CHANNEL").numbers()
        corners = get("FORCE_PLATFORM", "CORNERS")
        corners = corners.numbers() if corners is not None else None
        for i in range(n_plates):
            ch = [int(v) - 1 for v in chans[i]]
            # Types 1, 2, 4 store Fz third; type 3 stores fx12 fx34 fy14 fy23 fz1..fz4, whose
            # vertical force is the sum of the last four.
            plate = {"type": int(types[i]), "channels": ch,
                     "vertical_channel": ch[2] if int(types[i]) in (1, 2, 4) else -1,
                     "vertical_sum_channels": ch[4:8] if int(types[i]) == 3 else []}
            if corners is not None:
                plate["corners_m"] = (corners[i] * metres).tolist()
            c.plates.append(plate)

    # EVENT group; TIMES holds (minutes, seconds) pairs counted from capture frame 1.
    c.events = []
    n_events = num("EVENT", "USED", 0)
    if n_events > 0 and get("EVENT", "TIMES") is None:
        n_events = 0  # sample18: EVENT:USED 6 but no TIMES
    if n_events > 0:
        times = get("EVENT", "TIMES").numbers().reshape(-1, 2)
        ev_labels = get("EVENT", "LABELS").strings()
        ctx = get("EVENT", "CONTEXTS")
        contexts = ctx.strings() if ctx is not None else [""] * n_events
        t0 = (c.first_frame - 1) / c.rate_hz
        for i in range(n_events):
            t = 60.0 * times[i, 0] + times[i, 1]
            c.events.append({"label": ev_labels[i], "context": contexts[i], "time_s": t - t0})
        c.events.sort(key=lambda e: e["time_s"])

    # Header events (block 1, words 150..): times in seconds, kept apart from the EVENT group.
    c.header_events = []
    n_hev = hword(151)
    if hword(150) == 12345 and 0 < n_hev <= 18:
        times = dec.float32(data[2 * 152 : 2 * 152 + 4 * n_hev])
        names = data[2 * 198 : 2 * 198 + 4 * n_hev].tobytes().decode("latin-1")
        for i in range(n_hev):
            c.header_events.append({"label": names[4 * i : 4 * i + 4].strip(" \x00"),
                                    "time_s": float(times[i])})
        c.header_events.sort(key=lambda e: e["time_s"])  # on the time line, like EVENT events
    return c


def compare(ref_path, paths):
    ref = read(ref_path)
    ref_markers = ref.points_m[:, [k == "marker" for k in ref.point_kinds]]
    for path in paths:
        c = read(path)
        markers = c.points_m[:, [k == "marker" for k in c.point_kinds]]
        if markers.shape != ref_markers.shape or c.analogs.shape != ref.analogs.shape:
            print(f"{path}: shape differs ({markers.shape} vs {ref_markers.shape})")
            continue
        same_gaps = np.array_equal(np.isnan(markers), np.isnan(ref_markers))
        dxyz = np.nanmax(np.abs(markers - ref_markers)) if markers.size else 0.0
        danalog = np.max(np.abs(c.analogs - ref.analogs)) if c.analogs.size else 0.0
        dt = max((abs(a["time_s"] - b["time_s"]) for a, b in zip(c.events, ref.events)),
                 default=0.0)
        print(f"{path}: {c.processor} {c.point_storage}, same gaps {same_gaps}, "
              f"max |dxyz| {dxyz:.3g} m, max |danalog| {danalog:.3g}, "
              f"events {len(c.events)}/{len(ref.events)} max |dt| {dt:.3g} s")


def main(argv):
    if len(argv) > 2 and argv[1] == "--compare":
        compare(argv[2], argv[3:])
        return 0
    for path in argv[1:]:
        c = read(path)
        n_m = sum(k == "marker" for k in c.point_kinds)
        print(f"{path}: {c.processor} {c.point_storage}, {c.rate_hz} Hz, {c.frames} frames from "
              f"{c.first_frame}, {len(c.point_labels)} points ({n_m} markers), units {c.units}, "
              f"{len(c.analog_labels)} analog @ {c.analog_rate_hz} Hz, {len(c.plates)} plates, "
              f"{len(c.events)} events, {len(c.header_events)} header events")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
