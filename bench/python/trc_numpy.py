#!/usr/bin/python3
"""A small numpy reader for OpenSim TRC marker files (PathFileType 4, tab separated), written for
the Python peer; independent of analysis/io/trc_reader.cpp.

Layout: line 2 names the header fields, line 3 holds their values (DataRate, NumFrames, Units, ...),
line 4 the marker labels (every third column from the third), line 5 the X/Y/Z sub-headers, data
from line 6 (Frame#, Time, then x y z per marker). An empty or unparsable coordinate is missing
(NaN, all three of the marker's coordinates). Units mm, cm or m scale to metres. OpenSim puts Y up
and the file does not say so: up = "y", as the C++ reader assumes.
"""

import numpy as np

_SCALE = {"mm": 0.001, "cm": 0.01, "m": 1.0}


class TrcError(ValueError):
    """The file is not a TRC this reader understands (the message names file and line)."""


def read(path):
    """-> (labels, xyz_m frames x markers x 3 with NaN = missing, rate_hz, up)."""
    with open(path, "r", encoding="latin-1") as fh:
        lines = fh.read().splitlines()
    if len(lines) < 6:
        raise TrcError(f"{path}: {len(lines)} lines, a TRC needs a 5-line header and data")
    fields = [s.strip() for s in lines[1].split("\t")]
    values = [s.strip() for s in lines[2].split("\t")]
    head = dict(zip(fields, values))
    try:
        rate = float(head["DataRate"])
    except (KeyError, ValueError):
        raise TrcError(f"{path}: line 3: no DataRate value")
    units = head.get("Units", "mm")
    if units not in _SCALE:
        raise TrcError(f"{path}: line 3: units {units!r}, expected mm, cm or m")
    names = lines[3].split("\t")
    labels = [names[c].strip() for c in range(2, len(names), 3) if names[c].strip()]
    rows = [ln.split("\t") for ln in lines[5:] if ln.strip()]
    k = len(labels)
    xyz = np.full((len(rows), k, 3), np.nan)
    for r, row in enumerate(rows):
        cells = row[2:2 + 3 * k]
        for j in range(min(len(cells) // 3, k)):
            try:
                p = [float(cells[3 * j + i]) for i in range(3)]
            except ValueError:
                continue  # an empty field: the marker is missing in this frame
            xyz[r, j] = p
    return labels, xyz * _SCALE[units], rate, "y"
