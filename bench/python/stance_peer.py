#!/usr/bin/python3
"""Independent numpy/SciPy reference implementation of HoloStep's stance analysis (docs/pipeline.md).

It is a side-by-side correctness peer of the C++ `holostep analyze` (both must give the same stances)
and the speed baseline. Written from docs/pipeline.md. The C++ code was read only afterwards, to
explain the differences the comparison showed; R5 was changed then, for the reason given there.
Brought in line with the revised pipeline.md (tracked range, range-test calibration, origin samples
missing, end-of-take stance rule) on 2026-12-12, with analysis/stance/*.cpp read where the text
leaves room (R3, R13, R17).
Debian's python3-numpy and python3-scipy, run with /usr/bin/python3. C3D files are read with the
independent numpy reader tests/tools/c3d_numpy.py.

Stages: match_marker_set -> fill_gaps -> tracked range -> treadmill (treadmill_peer.py: belt
estimate and compensation) -> find_still_window (calibration) -> register_foot, register_pelvis
(pelvis_peer.py) -> lowpass -> criterion + moving_average -> automaton -> micro_step_filter ->
pinned part (pinned_peer.py) -> contacts and events (contact_peer.py) -> take results
(results_peer.py: pelvis poses, target, gamma, strategy) -> treadmill check; analyze() chains
them, analyze_file() adds the read (C3D with tests/tools/c3d_numpy.py, TRC with trc_numpy.py,
BVH with bvh_numpy.py; skeleton_peer.py replaces marker set, body height and registration).
The stages after the micro-step filter and the treadmill (added 2026-12-13) follow pipeline.md
sections 8b, 9 and 10, with analysis/stance/{pinned_interval,contacts,treadmill,
belt_compensation,strategy,take_frame,analyze_take}.cpp read where the text leaves room
(readings P, K, T, S and R7b below).

Readings chosen where docs/pipeline.md leaves room (the simplest one each time):
  R1  Frame counts from durations: n = floor(seconds * rate + 0.5) (round half up, like C++
      std::round), at least 1. So at 120 Hz the stance confirmation 50/480 s is 13 frames, the swing
      confirmation 6; at 100 Hz 10 and 5; at 60 Hz 6 and 3; at 480 Hz 50 and 25. The still window
      0.25 s is 120 frames at 480 Hz, 25 at 100 Hz.
  R2  Gap length = number of missing frames n; a gap is filled when n / rate <= max_gap_s (with a
      1e-9 tolerance), i.e. n <= 120 frames at 480 Hz. The spline is one not-a-knot CubicSpline per
      marker through ALL its valid samples (x = frame index), evaluated only in the fillable interior
      gaps; leading / trailing gaps within the limit hold the first / last valid sample.
  R3  Still window (pipeline.md section 3 and the C++ calibration_pose.cpp): W = R1(still_window_s)
      frames; a start f qualifies when every foot marker usable throughout f..f+W-1 spans at most
      0.01 m (max - min) in each coordinate, each such pelvis marker at most 0.03 m, each foot has
      >= 2 and the pelvis (if it has markers) >= 1 marker usable throughout; markers not usable
      throughout are skipped. f must be <= min(n - W, R1(0.5 s)); the first such f wins
      (still = true). Fallback: the first frame where every marker of both feet is usable (after
      gap filling), a one-frame window, still = false. `--calibration A:B` = frames A..B inclusive
      of the analysed range.
  R4  Back marker: Phasespace M003 (left) / M009 (right); ISB xCAL, else xLMAL, xMMAL; Plug-in Gait
      xHEE, or xANK (then xMAL) when xHEE was
      dropped (valid in no frame, as in sub_labels.c3d). Back->front reference vector = back marker
      -> mean of the other markers of the reference cloud. 2 usable markers: heading = direction
      from the back marker to the other one; when the back marker is not one of the two, the one
      lying further back along the reference back->front vector is taken as the back.
      The "principal axis" case (a foot with no back marker) cannot occur with these two presets
      and is not implemented.
  R5  Kabsch as Eigen::umeyama without scaling: H = sum (ref_i - ref_mean)(cur_i - cur_mean)^T,
      H = U S V^T, R = V diag(1, 1, d) U^T with d = -1 when det(U) det(V) < 0. The foot centre is
      the centroid of the WHOLE reference cloud mapped by the fit; heading = yaw of R * v_ref,
      where v_ref is the reference back->front vector PROJECTED ON THE GROUND (its up component
      zeroed) before it is mapped. This is the second reading I took: the first (map the 3D
      vector, then take its yaw; still available as heading_vector="mapped-3d") lets foot roll and
      the fit's noise about the long axis leak into the yaw, because the Phasespace back marker sits
      ~2 cm below the front ones (a ~6 deg pitch): on EPFL it changes C by ~3 % (median) and moves
      stance boundaries by up to ~40 frames. The C++ side projects first; with the same
      calibration the two then agree to ~1e-7 in C.
  R6  Heading 0 = circular mean of the fitted lab yaws of both feet over the calibration frames
      (atan2 of the summed sines, summed cosines). Every heading is wrap(yaw - heading0), then
      numpy.unwrap over time.
  R7  Pelvis: centre = mean of the usable pelvis markers; left->right vector = mean of the usable
      left markers (M012 / LASI, LPSI) -> mean of the usable right ones (M013 / RASI, RPSI); SACR
      counts in the centre only. front = up x (left->right), flipped for the whole take if at
      calibration it points away from the feet's front. A frame without a usable left or right
      marker uses the mean of the two foot headings. Pelvis frames with no usable marker hold the
      nearest valid centre (warning). The pelvis does not enter the stances.
  R8  Body height: --body-height; else 1.86 m for the Phasespace layout (the seed's normalisation
      height); else the highest usable head marker (Phasespace M016..M018, Plug-in Gait LFHD, RFHD,
      LBHD, RBHD) at the calibration frame; else pelvis centre height at calibration / 0.53
      (= 1.86 x leg / (0.53 x 1.86)). The source is reported.
  R9  Moving average: centred, width = nearest odd integer to smoothing_s * rate, at least 1
      (5 at 480 Hz; 1 at 60, 100 and 120 Hz), truncated at the ends (mean over the samples inside).
  R10 Automaton: maximal runs of the candidate (C < 0.0002 = stance, else swing); a run at least as
      long as its confirmation switches the state from its first frame; shorter runs extend the
      previous state; frames before the first confirmed run are "unknown" (neither stance nor
      swing). End rule: when the last state is not stance and the trailing run of C < threshold
      reaching the last frame lasts >= R1(swing_confirm_s) frames, that run is a stance. A stance =
      maximal run of stance state; end_frame is inclusive (the last stance frame). Frames and times
      are reported from the file's first frame: start_s = (start_frame_in_range + r0) / rate.
  R11 Stance pose = mean over its frames of the low-passed foot centre (lab ground plane a, b, in
      metres: x_m = a, y_m = b) and of the low-passed unwrapped heading (relative to heading 0).
  R12 Micro-step filter, per foot in time order: compare each stance with the last kept one; if the
      distance of their mean positions < 0.07 body heights and |heading difference| < 10 deg, the
      kept one is extended to the new one's end (the swing in between becomes stance) and its mean
      pose is recomputed over the whole extended frame range.
  R13 starts_at_rest = both feet's first stance (after the filter) starts at frame 0 of the analysed
      range (no still-window condition, as in the C++; --rest-needs-still adds pipeline.md section
      10's "a still calibration window"). Starting foot only then: left if its first stance ends no
      later than the right one's (a tie gives left, as the C++ does), else right.
      step_count = number of stances - 2 (as written; negative below 2 stances).
  R14 Tracked range: the first longest run of frames where both feet have >= 2 usable markers after
      gap filling; the analysis covers only it (warning); shorter than 1 s, or none, is a
      PeerError naming the frames.
  R15 Up axis from POINT:Y_SCREEN ("+Z"/"-Z" -> z, "+Y" -> y, "+X" -> x); absent -> z.
  R16 A sample at exactly (0, 0, 0) is missing (pipeline.md section 2; Phasespace writes a lost
      marker that way with a valid residual), as is one the C3D reader flags. --zero-kept restores
      the earlier reading (kept as valid), for attribution. Markers are dropped as "valid in no
      frame" by the reader's own flags, origin samples counted, as the C++ does.
  R17 Foot reference cloud: the mean over the calibration window when every marker of the foot is
      usable throughout it; else the cloud at the first frame at or after the window start where
      all of them are, else at the last such frame before it. Pelvis reference = mean over the
      window. Body height outside Phasespace: per head marker the mean height over the window,
      the highest of these; else mean pelvis height over the window / 0.53.
  R7b Pelvis for the take results (default; R7 stays as pelvis_heading="left-right"): as the C++
      (registration.cpp), a rigid fit of the pelvis calibration cloud (each marker's mean over the
      window) onto the usable pelvis markers of each frame (>= 3 Kabsch, 2 yaw-only, 1 position
      only for a one-marker pelvis, else the feet's midpoint and circular-mean heading); the
      fitted direction is heading 0, so the initial pelvis heading is ~0 and dx, dy are in the
      frame the feet face at calibration. pipeline.md section 4 says "centre = mean of the usable
      pelvis markers; heading from the left->right vector"; with that reading the initial pelvis
      heading is the pelvis's own yaw offset from the feet, which rotates dx, dy.
  P1  Pinned part (section 8b): the foot's own V (criterion() without the moving average and the
      other-foot term) on the REGISTERED foot centre and unwrapped heading before the 5 Hz
      low-pass, low-passed with Butterworth order 3 at 12 Hz (filtfilt); not low-passed when
      12 Hz is not below Nyquist (the C++ check).
  P2  The longest run of V < 0.0002 inside the merged stance (the first of equal ones); none
      (pinned_start_s = pinned_end_s = null) when it is shorter than R1(25/480 s) frames.
  P3  Pinned and contact times are range frame / rate + range start / rate (the C++'s sum).
  K1  Contacts (section 9) on the gap-filled markers of the analysed range (belt-compensated on a
      treadmill); a marker usable in every frame of the range is low-passed (order 3, 12 Hz,
      filtfilt, all three coordinates); any other stays raw (NaN where unusable).
  K2  Lowest height of a point = the k-th smallest of its known heights, k = int(0.02 (n - 1))
      (the C++'s nth_element index), not an interpolated percentile.
  K3  Velocity = numpy.gradient x rate (central, one-sided at the ends), speeds compared squared;
      a frame is considered only when height above lowest < max(3, 2) cm; strike = h < 3 cm and
      ((|v_up| < 0.1 and |v| < 1.5) or |v| < 0.25); off = h < 2 cm and |v| < 1.2; OR over points.
  K4  Virtual heel only for a foot with no heel label (…HEE, …HEEL, …CAL after any prefix),
      fitted on the foot's longest merged stance (the first of equal lengths) from each marker's
      mean of its usable raw (unsmoothed) samples there: front = the marker farthest from the back
      one on the ground (the first of equals); height = the lowest of those means, back marker
      included; carried per frame by the SMOOTHED back and front markers (u along them, w the
      upward normal in the vertical plane).
  K5  Search window = round(0.4 s x rate) frames either side, bounded by the previous stance's
      end + 1 and the next stance's start - 1 of the same foot; the contact grows while the flag
      of the next frame outward holds.
  K6  foot_strike at the contact start unless it is the range's first frame; foot_off at its end
      unless it is the range's last frame; events sorted by time.
  K7  The stances entering contacts, pins and results are the merged ones (after R12).
  T1  Treadmill (section 10): a foot is low in frame f when its lowest usable marker height is
      below the (n // 50)-th smallest of its known per-frame lowest heights + 1.5 cm; frames 1 ..
      n - 2 only.
  T2  Medians are the (n // 2)-th smallest (upper median for even n, as nth_element at n / 2).
  T3  Belt estimate samples: per low frame, mean over the markers usable at f - 1 and f + 1 of
      their central differences; left foot's samples then right's; belt = component-wise median;
      rule: median speed > 0.4 m/s and |sum v| / sum |v| > 0.7.
  T4  Compensation right after the tracked range is cut: every used marker (feet, pelvis, head)
      minus v_belt (t0 + f / rate) on the ground axes, t0 = range start / rate. The check after
      registration uses the 5 Hz low-passed foot centres' central differences (the C++ passes the
      tracks after filter_tracks filtered them in place) and only warns.
  S1  Take frame: origin = mean over the calibration window of the UNFILTERED pelvis centre (the
      C++ sets it before the low-pass), +y = heading 0; x = right, y = front; headings wrapped to
      (-pi, pi] with fmod as take_frame.cpp.
  S2  Initial pelvis = mean of the low-passed pelvis over the calibration window; final = mean
      from max(last left start, last right start) to the last frame when the take ends at rest
      (both feet's last stance reaching the range's last frame), else the last frame alone.
  S3  dx, dy = (final - initial) in the take frame rotated by minus the initial pelvis heading;
      dx_bh = dx_m / body height; gamma = wrap_(-180, 180] of the difference of the unwrapped mean
      yaws (not of the wrapped headings).
  S4  Strategy movement: frames min(calibration end if the take starts at rest else 0, final
      first) .. final first; pelvis path = take-frame positions of the low-passed pelvis, heading
      = low-passed unwrapped yaw - heading 0.
  S5  Strategy rule as strategy.cpp: progress = projection on the unit displacement from the
      movement's first frame; the first frame reaching 1/2 (and 1/5) of it, else the last;
      bearing = atan2(-dx, dy); distance to the 0..gamma arc on unwrapped angles.
  S6  starts_at_rest for the results is R13's rule; ends_at_rest is reported.
  Skeletons (BVH, added 2026-12-13; docs/pipeline.md section 4 "Skeletons" and "Body height",
  8b, 9, with analysis/io/bvh_*.cpp, marker_presets.cpp, marker_set.cpp and analysis/stance/
  skeleton_{registration,body_height}.cpp, analyze_take.cpp read where the text leaves room).
  The reader is bench/python/bvh_numpy.py (readings B1-B7 in its docstring: tokens, End Site
  names "<parent>_End", Frames / Frame Time lines, FK R = R_c1 R_c2 R_c3 with position channels
  replacing OFFSET components, unit guess from the first ankle/foot joint's leg, float32 positions,
  Y up); the joint set, body height and registration are bench/python/skeleton_peer.py:
  J1  Joint set bvh-skeleton, used for every BVH (the marker presets are not tried): per foot the
      ankle slot (LeftFoot, LeftAnkle, Foot_L, foot.L) then the toe slot (LeftToeBase, LeftToe,
      Toes_L, Toe_L, toe.L); pelvis Hips/pelvis and the two hip joints (LeftUpLeg, LeftHip,
      UpperLeg_L, thigh.L); head Head. The first variant present and valid fills a slot; labels
      compared case-insensitively after a prefix (up to the last ':'), each distinct prefix tried,
      the one matching most joints kept. The back joint is the ankle.
  J2  End sites directly below a matched foot or head joint join the segment after the joints
      (toe -> toe end site; an ankle's own end site for a rig without toes).
  J3  Body height: --body-height, else the mean over both legs of |ankle OFFSET| + |knee OFFSET|
      (float32 metres, the knee = the ankle's parent) / 0.491, accepted in (0.5, 2.5) m, else an
      error; head joints are not used.
  J4  No reference cloud and no fit. Foot centre = ground projection of the mean of the ankle and
      its front joints; front joints = the other joints that are not end sites, or the end sites
      when there are none. Every one of them must be usable in every frame of the range (else a
      PeerError).
  J5  Foot heading = yaw of ankle -> mean of the front joints on the ground; where that vector is
      <= 1e-6 m long the last heading is held (0 before the first); numpy.unwrap of the lab yaw.
  J6  Heading 0 = circular mean of both feet's unwrapped lab yaws over the calibration frames (the
      same still-window search R3 as markers, on the joints); the pipeline's foot heading is the
      unwrapped lab yaw minus heading 0 (no wrap before the unwrap: a 2 pi k shift at most).
  J7  Pelvis (in frames where every pelvis joint is usable): centre = mean of its joints' ground
      projections; yaw = heading 0 + atan2(sum cross, sum dot) of the centred ground layout
      against the centred calibration layout (each joint's mean over the window), unwrapped; 0
      added for a single joint. Take origin = its mean over the calibration window (S1).
  J8  Other frames (or a rig without pelvis joints): the feet stand in, their midpoint and the
      circular mean of the two lab foot yaws (as the C++ since 2026-12-13; before, it switched the
      whole take to the feet on one bad frame and took the plain mean of the unwrapped yaws, which
      faces backwards for feet near lab +-180 deg), with a warning counting the frames.
  J9  Pinned part (P1) on the raw registered joint pose: no 12 Hz low-pass for a skeleton.
      Contacts (K1-K7) take the foot's joints (end sites included) as points, a virtual heel
      behind the ankle (no joint name ends in HEE/HEEL/CAL); treadmill and take results as for
      markers.
  Two usable markers (R4): a yaw-only fit of the reference cloud, as pipeline.md section 4 now
  states (--two-marker mean keeps the earlier reading, their mean and heel->toe direction, which
  loses a stance on walking2.c3d where a foot shows only its two forefoot markers).
"""

import math
import os
import sys
import time

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import butter, filtfilt

_HERE = os.path.dirname(os.path.abspath(__file__))
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)
import contact_peer  # noqa: E402  (the stages after the micro-step filter, one file each)
import pelvis_peer  # noqa: E402
import pinned_peer  # noqa: E402
import results_peer  # noqa: E402
import skeleton_peer  # noqa: E402  (BVH: joint set, body height, registration)
import treadmill_peer  # noqa: E402

_HERE = os.path.dirname(os.path.abspath(__file__))
_TOOLS = os.path.normpath(os.path.join(_HERE, "..", "..", "tests", "tools"))
if _TOOLS not in sys.path:
    sys.path.insert(0, _TOOLS)

# Every tunable once, with its unit in its name (mirrors analysis/stance/stance_settings.h).
MAX_GAP_S = 0.25
MIN_TRACKED_S = 1.0
STILL_RANGE_M = 0.01
PELVIS_STILL_RANGE_M = 0.03
STILL_WINDOW_S = 0.25
STILL_SEARCH_S = 0.5
LOWPASS_ORDER = 3
LOWPASS_CUTOFF_HZ = 5.0
ROTATION_WEIGHT_PER_RAD = 0.11
CRITERION_REFERENCE_RATE_HZ = 480.0
SMOOTHING_S = 5.0 / 480.0
THRESHOLD_PER480 = 0.0002
STANCE_CONFIRM_S = 50.0 / 480.0
SWING_CONFIRM_S = 25.0 / 480.0
MICRO_STEP_DIST_BH = 0.07
MICRO_STEP_ANGLE_DEG = 10.0
PHASESPACE_BODY_HEIGHT_M = 1.86
LEG_FRACTION_OF_BODY = 0.53
MIN_FOOT_MARKERS = 2
FEET = ("left", "right")


class PeerError(Exception):
    """The take cannot be analysed (the message says why)."""


def frames_for(seconds, rate_hz):
    """R1: a duration in frames, round half up, at least 1."""
    return max(1, int(math.floor(seconds * rate_hz + 0.5)))


def ranges_text(frames):
    """[3, 4, 5, 9] -> '3-5, 9'."""
    frames = np.asarray(frames)
    if frames.size == 0:
        return ""
    breaks = np.where(np.diff(frames) != 1)[0]
    starts = np.r_[frames[0], frames[breaks + 1]]
    ends = np.r_[frames[breaks], frames[-1]]
    return ", ".join(f"{s}" if s == e else f"{s}-{e}" for s, e in zip(starts, ends))


# ----------------------------------------------------------------------------------------------
# Capture
class Capture:
    """What the pipeline needs from a capture: marker labels, positions in metres, rate, up axis."""

    def __init__(self, labels, xyz_m, rate_hz, up="z", path=""):
        self.labels = list(labels)
        self.xyz = np.asarray(xyz_m, dtype=np.float64)  # frames x markers x 3, NaN = missing
        self.rate_hz = float(rate_hz)
        self.up = up
        self.path = path

    @property
    def frames(self):
        return self.xyz.shape[0]


def load_c3d(path, zero_as_missing=True):
    """C3D -> Capture with tests/tools/c3d_numpy.py. zero_as_missing (default, R16): a sample at
    exactly (0, 0, 0) is missing. The reader's own valid counts (origin samples included) are kept
    for the marker-set stage, which drops markers the reader never saw."""
    import c3d_numpy

    c = c3d_numpy.read(path)
    keep = [i for i, k in enumerate(c.point_kinds) if k == "marker"]
    pts = c.points_m[:, keep, :]
    reader_valid = (~np.isnan(pts[:, :, 0])).sum(axis=0)
    if zero_as_missing:
        pts[np.all(pts == 0.0, axis=2)] = np.nan
    up = "z"
    ys = c.params.get("POINT", {}).get("Y_SCREEN")
    if ys is not None and ys.elem_type == -1:
        s = ys.strings()[0].strip().upper()
        if s[-1:] in ("X", "Y", "Z"):
            up = s[-1].lower()
    cap = Capture([c.point_labels[i] for i in keep], pts, c.rate_hz, up, path)
    cap.reader_valid_counts = reader_valid
    return cap


def load_trc(path, zero_as_missing=True):
    """TRC -> Capture with bench/python/trc_numpy.py (Y up, as OpenSim writes them)."""
    import trc_numpy

    labels, pts, rate, up = trc_numpy.read(path)
    reader_valid = (~np.isnan(pts[:, :, 0])).sum(axis=0)
    if zero_as_missing:
        pts[np.all(pts == 0.0, axis=2)] = np.nan
    cap = Capture(labels, pts, rate, up, path)
    cap.reader_valid_counts = reader_valid
    return cap


def load_bvh(path, zero_as_missing=True):
    """BVH -> Capture with bench/python/bvh_numpy.py: every joint (end sites included) a
    trajectory in metres, Y up; cap.skeleton holds the rig (names, parents, offsets, end sites)."""
    import bvh_numpy

    labels, pts, rate, up, skeleton, warnings = bvh_numpy.read(path)
    reader_valid = (~np.isnan(pts[:, :, 0])).sum(axis=0)
    if zero_as_missing:
        pts[np.all(pts == 0.0, axis=2)] = np.nan
    cap = Capture(labels, pts, rate, up, path)
    cap.reader_valid_counts = reader_valid
    cap.skeleton = skeleton
    cap.reader_warnings = warnings
    return cap


def load_capture(path, zero_as_missing=True):
    """By extension: .trc with trc_numpy, .bvh with bvh_numpy, anything else as C3D."""
    if path.lower().endswith(".trc"):
        return load_trc(path, zero_as_missing)
    if path.lower().endswith(".bvh"):
        return load_bvh(path, zero_as_missing)
    return load_c3d(path, zero_as_missing)


# ----------------------------------------------------------------------------------------------
# 1. Marker set
class MarkerSet:
    def __init__(self):
        self.preset = ""
        self.feet = {}  # foot -> {"idx": [capture marker indices], "back": position in idx or None}
        self.pelvis = []  # capture marker indices
        self.pelvis_left = []
        self.pelvis_right = []
        self.head = []
        self.warnings = []


PHASESPACE = {
    "left": (["M000", "M001", "M002", "M003"], ["M003"]),
    "right": (["M006", "M007", "M008", "M009"], ["M009"]),
    "pelvis": ["M012", "M013"], "pelvis_left": ["M012"], "pelvis_right": ["M013"],
    "head": ["M016", "M017", "M018"],
}
PLUG_IN_GAIT = {
    "left": (["LHEE", "LTOE", "LANK", "LMAL", "LMT5", "LMT1"], ["LHEE", "LANK", "LMAL"]),
    "right": (["RHEE", "RTOE", "RANK", "RMAL", "RMT5", "RMT1"], ["RHEE", "RANK", "RMAL"]),
    "pelvis": ["LASI", "RASI", "LPSI", "RPSI", "SACR"],
    "pelvis_left": ["LASI", "LPSI"], "pelvis_right": ["RASI", "RPSI"],
    "head": ["LFHD", "RFHD", "LBHD", "RBHD"],
}
# ISB-style labels (calcaneus, metatarsal heads, malleoli), as in OpenSim's walking2.c3d.
ISB = {
    "left": (["LCAL", "LMT1", "LMT5", "LMT2", "LMMAL", "LLMAL"], ["LCAL", "LLMAL", "LMMAL"]),
    "right": (["RCAL", "RMT1", "RMT5", "RMT2", "RMMAL", "RLMAL"], ["RCAL", "RLMAL", "RMMAL"]),
    "pelvis": ["LASI", "RASI", "LPSI", "RPSI", "SACR", "LASIS", "RASIS", "LPSIS", "RPSIS", "SACRUM"],
    "pelvis_left": ["LASI", "LPSI", "LASIS", "LPSIS"],
    "pelvis_right": ["RASI", "RPSI", "RASIS", "RPSIS"],
    "head": ["LFHD", "RFHD", "LBHD", "RBHD"],
}
# OpenSim's Gait2354 example labels (subject01_walk1.trc), as the C++ preset opensim-gait2354.
OPENSIM_GAIT2354 = {
    "left": (["L.HEEL", "L.TOE.TIP", "L.TOE.LAT", "L.TOE.MED", "L.MIDFOOT.SUP", "L.MIDFOOT.LAT"],
             ["L.HEEL"]),
    "right": (["R.HEEL", "R.TOE.TIP", "R.TOE.LAT", "R.TOE.MED", "R.MIDFOOT.SUP", "R.MIDFOOT.LAT"],
              ["R.HEEL"]),
    "pelvis": ["R.ASIS", "L.ASIS", "V.SACRAL"], "pelvis_left": ["L.ASIS"],
    "pelvis_right": ["R.ASIS"],
    "head": ["TOP.HEAD", "R.TEMPLE", "L.TEMPLE"],
}
PRESETS = (("phasespace", PHASESPACE), ("plug-in-gait", PLUG_IN_GAIT),
           ("opensim-gait2354", OPENSIM_GAIT2354), ("isb", ISB))


def match_marker_set(labels, valid_counts):
    """Of the presets whose feet have >= 2 live markers (one of them a back marker) and whose pelvis
    has >= 1, the one matching the most live markers (the first on a tie). 'Subject:' prefixes are
    stripped and labels compared case-insensitively; markers valid in no frame are dropped with a
    warning."""
    plain = [lab.split(":")[-1].strip().upper() for lab in labels]
    where = {}
    for i, lab in enumerate(plain):
        where.setdefault(lab, i)
    best, best_n, reasons = None, -1, []
    for name, preset in PRESETS:
        if not all(any(m in where for m in preset[f][0]) for f in FEET):
            continue
        ms = MarkerSet()
        ms.preset = name
        dropped = []

        def alive(names):
            out = []
            for m in names:
                if m in where:
                    if valid_counts[where[m]] > 0:
                        out.append(where[m])
                    else:
                        dropped.append(labels[where[m]])
            return out

        for f in FEET:
            names, back_pref = preset[f]
            idx = alive(names)
            back = None
            for b in back_pref:
                if b in where and where[b] in idx:
                    back = idx.index(where[b])
                    break
            ms.feet[f] = {"idx": idx, "back": back}
        ms.pelvis = alive(preset["pelvis"])
        ms.pelvis_left = [i for i in ms.pelvis if plain[i] in preset["pelvis_left"]]
        ms.pelvis_right = [i for i in ms.pelvis if plain[i] in preset["pelvis_right"]]
        ms.head = alive(preset["head"])
        if dropped:
            ms.warnings.append("markers valid in no frame, dropped: " + ", ".join(sorted(set(dropped))))
        why = None
        for f in FEET:
            if len(ms.feet[f]["idx"]) < MIN_FOOT_MARKERS:
                why = f"{name}: {f} foot has {len(ms.feet[f]['idx'])} live markers, needs 2"
            elif ms.feet[f]["back"] is None:
                why = f"{name}: {f} foot has no back marker (principal-axis case not implemented)"
        if why is None and not ms.pelvis:
            why = f"{name}: no live pelvis marker"
        if why is not None:
            reasons.append(why)
            continue
        matched = len(ms.feet["left"]["idx"]) + len(ms.feet["right"]["idx"]) + len(ms.pelvis) \
            + len(ms.head)
        if matched > best_n:
            best, best_n = ms, matched
    if best is not None:
        return best
    raise PeerError("; ".join(reasons) if reasons else "no marker-set preset matches the labels")


# ----------------------------------------------------------------------------------------------
# 2. Gap filling
def fill_gaps(xyz, rate_hz, names=None, max_gap_s=MAX_GAP_S):
    """xyz: frames x K x 3 (NaN = missing). Returns (filled copy, usable mask frames x K, warnings)."""
    filled = xyz.copy()
    valid = ~np.isnan(xyz[:, :, 0])
    usable = valid.copy()
    n_frames = xyz.shape[0]
    limit = max_gap_s * rate_hz + 1e-9
    warnings = []
    for k in range(xyz.shape[1]):
        v = valid[:, k]
        if v.all() or not v.any():
            continue
        d = np.diff(np.r_[1, v.astype(np.int8), 1])
        gap_starts = np.where(d == -1)[0]
        gap_ends = np.where(d == 1)[0]  # exclusive
        vi = np.flatnonzero(v)
        spline = None
        fills = []
        for s, e in zip(gap_starts, gap_ends):
            n = e - s
            if n > limit:
                continue
            if s == 0:
                filled[s:e, k] = xyz[e, k]
            elif e == n_frames:
                filled[s:e, k] = xyz[s - 1, k]
            else:
                if spline is None:
                    spline = CubicSpline(vi.astype(np.float64), xyz[vi, k, :], axis=0,
                                         bc_type="not-a-knot")
                filled[s:e, k] = spline(np.arange(s, e, dtype=np.float64))
            usable[s:e, k] = True
            fills.append(f"{s}-{e - 1}")
        if fills:
            name = names[k] if names else f"#{k}"
            warnings.append(f"{name}: gap filled in frames {', '.join(fills)}")
    return filled, usable, warnings


# ----------------------------------------------------------------------------------------------
# 3. Calibration
def segment_still(points, usable, w, last_start, range_m, min_markers):
    """points: frames x K x 3, usable: frames x K. For each start f in 0..last_start: True when every
    marker usable throughout [f, f + w) keeps each coordinate within range_m (max - min) and at
    least min_markers markers are usable throughout (R3)."""
    pts = points[:last_start + w]
    us = usable[:last_start + w]
    thru = np.lib.stride_tricks.sliding_window_view(us, w, axis=0).all(axis=2)  # (S, K)
    win = np.lib.stride_tricks.sliding_window_view(pts, w, axis=0)  # (S, K, 3, w)
    with np.errstate(invalid="ignore"):
        span_ok = np.all(win.max(axis=3) - win.min(axis=3) <= range_m, axis=2)  # (S, K)
    return np.all(~thru | span_ok, axis=1) & (thru.sum(axis=1) >= min_markers)


def find_still_window(feet, pelvis, rate_hz, still_range_m=STILL_RANGE_M,
                      pelvis_range_m=PELVIS_STILL_RANGE_M):
    """feet: [(points, usable)] per foot, pelvis: (points, usable) (K may be 0). First start f of a
    still window of W = R1(still_window_s) frames, f <= round(still_search_s * rate) (R3), or None."""
    w = frames_for(STILL_WINDOW_S, rate_hz)
    n = feet[0][0].shape[0]
    if n < w:
        return None, w
    last_start = min(n - w, int(math.floor(STILL_SEARCH_S * rate_hz + 0.5)))
    ok = np.ones(last_start + 1, dtype=bool)
    for pts, us in feet:
        ok &= segment_still(pts, us, w, last_start, still_range_m, MIN_FOOT_MARKERS)
    pp, pu = pelvis
    if pp.shape[1]:
        ok &= segment_still(pp, pu, w, last_start, pelvis_range_m, 1)
    hits = np.flatnonzero(ok)
    return (int(hits[0]) if hits.size else None), w


# ----------------------------------------------------------------------------------------------
# 4. Registration
def ground_axes(up):
    """(a, b, up) right-handed: Z up -> (x, y); Y up -> (z, x); X up -> (y, z)."""
    return {"z": (0, 1, 2), "y": (2, 0, 1), "x": (1, 2, 0)}[up]


def wrap(angle):
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


def kabsch_batch(ref, cur):
    """ref: K x 3, cur: F x K x 3 -> rotations F x 3 x 3, ref mean, cur means (F x 3)."""
    ref_mean = ref.mean(axis=0)
    cur_mean = cur.mean(axis=1)
    p = ref - ref_mean
    q = cur - cur_mean[:, None, :]
    h = np.einsum("ki,fkj->fij", p, q)
    u, _, vt = np.linalg.svd(h)
    d = np.where(np.linalg.det(u) * np.linalg.det(vt) < 0, -1.0, 1.0)
    v = np.swapaxes(vt, 1, 2)
    v[:, :, 2] *= d[:, None]
    rot = v @ np.swapaxes(u, 1, 2)
    return rot, ref_mean, cur_mean


def register_foot(points, usable, ref, back, axes, heading_vector="ground", two_marker="fit"):
    """One foot. points: F x K x 3 (gap filled), usable: F x K, ref: K x 3 reference cloud.
    heading_vector: "ground" maps the reference back->front vector projected on the ground,
    "mapped-3d" maps the 3D vector (R5). two_marker: "spec" (R4) or "fit" (attribution only).
    Reference markers that are NaN (never seen, R17) are left out of every fit.
    Returns centre (F x 2, metres, ground a, b), lab yaw (F,)."""
    ia, ib, iu = axes
    n_frames, k = usable.shape
    seen = ~np.isnan(ref[:, 0])
    usable = usable & seen[None, :]
    others = [j for j in range(k) if j != back and seen[j]]
    v_ref = ref[others].mean(axis=0) - ref[back]
    if heading_vector == "ground":
        v_ref[iu] = 0.0
    elif heading_vector != "mapped-3d":
        raise ValueError(f"heading_vector {heading_vector!r}: expected ground or mapped-3d")
    c_ref = ref[seen].mean(axis=0)
    proj = (ref - ref[back]) @ v_ref  # position along the back->front axis
    centre = np.full((n_frames, 3), np.nan)
    vec = np.full((n_frames, 3), np.nan)
    if usable.all():
        patterns, inverse = usable[:1], np.zeros(n_frames, dtype=np.int64)
    else:
        patterns, inverse = np.unique(usable, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
    for p_i, pattern in enumerate(patterns):
        rows = np.flatnonzero(inverse == p_i)
        sel = np.flatnonzero(pattern)
        if sel.size >= 3:
            rot, ref_mean, cur_mean = kabsch_batch(ref[sel], points[np.ix_(rows, sel)])
            centre[rows] = np.einsum("fij,j->fi", rot, c_ref - ref_mean) + cur_mean
            vec[rows] = np.einsum("fij,j->fi", rot, v_ref)
        elif sel.size == 2 and two_marker == "fit":
            # Not the spec (attribution only): the C++ reading, a yaw-only fit of the two
            # markers' ground projections that maps the whole reference centroid and vector.
            pts = points[np.ix_(rows, sel)]
            pr = ref[sel[1]] - ref[sel[0]]
            q = pts[:, 1] - pts[:, 0]
            delta = np.arctan2(q[:, ib], q[:, ia]) - math.atan2(pr[ib], pr[ia])
            cd, sd = np.cos(delta), np.sin(delta)
            d = c_ref - ref[sel].mean(axis=0)
            qm = pts.mean(axis=1)
            cen = qm.copy()
            cen[:, ia] += cd * d[ia] - sd * d[ib]
            cen[:, ib] += sd * d[ia] + cd * d[ib]
            cen[:, iu] += d[iu]
            centre[rows] = cen
            vec[rows, ia] = cd * v_ref[ia] - sd * v_ref[ib]
            vec[rows, ib] = sd * v_ref[ia] + cd * v_ref[ib]
            vec[rows, iu] = 0.0
        elif sel.size == 2:
            pts = points[np.ix_(rows, sel)]
            centre[rows] = pts.mean(axis=1)
            if back in sel:
                b_pos = list(sel).index(back)
            else:
                b_pos = int(np.argmin(proj[sel]))
            vec[rows] = pts[:, 1 - b_pos] - pts[:, b_pos]
        # fewer than 2: rejected before registration (R14)
    yaw = np.arctan2(vec[:, ib], vec[:, ia])
    return centre[:, [ia, ib]], yaw


def reference_yaw(ref, back, axes):
    ia, ib, _ = axes
    others = [j for j in range(ref.shape[0]) if j != back]
    v = ref[others].mean(axis=0) - ref[back]
    return float(np.arctan2(v[ib], v[ia]))


def mean_of_usable(points, usable):
    """points F x K x 3, usable F x K -> F x 3 mean over usable markers (NaN where none)."""
    w = usable.astype(np.float64)
    cnt = w.sum(axis=1)
    s = np.einsum("fk,fkj->fj", w, np.where(usable[:, :, None], points, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        return s / cnt[:, None]


# ----------------------------------------------------------------------------------------------
# 5-8. Signals
_BUTTER = {}


def lowpass(x, rate_hz):
    if rate_hz not in _BUTTER:
        _BUTTER[rate_hz] = butter(LOWPASS_ORDER, LOWPASS_CUTOFF_HZ / (rate_hz / 2.0))
    b, a = _BUTTER[rate_hz]
    return filtfilt(b, a, x, axis=0)  # padtype odd, padlen 3 * max(len(a), len(b)) = 12


def moving_average(x, width):
    """Centred, truncated at the ends (R9)."""
    if width <= 1:
        return x.copy()
    half = width // 2
    n = x.shape[0]
    c = np.r_[0.0, np.cumsum(x)]
    lo = np.clip(np.arange(n) - half, 0, n)
    hi = np.clip(np.arange(n) + half + 1, 0, n)
    return (c[hi] - c[lo]) / (hi - lo)


def smoothing_width(rate_hz):
    """Nearest odd integer to smoothing_s * rate, at least 1 (R9)."""
    return max(1, 2 * int(math.floor((SMOOTHING_S * rate_hz - 1.0) / 2.0 + 0.5)) + 1)


def criterion(centre_f, heading_f, rate_hz, body_height_m):
    """Per foot filtered centre (F x 2, metres) and heading (F,) -> V (F,) before smoothing."""
    v = np.gradient(centre_f, axis=0) * rate_hz / body_height_m
    omega = np.gradient(heading_f) * rate_hz
    return (np.abs(v[:, 0]) + np.abs(v[:, 1]) + ROTATION_WEIGHT_PER_RAD * np.abs(omega)) \
        / CRITERION_REFERENCE_RATE_HZ


UNKNOWN, STANCE, SWING = 0, 1, 2


def automaton(c, rate_hz, threshold=THRESHOLD_PER480):
    """c: criterion per frame -> state per frame (0 unknown, 1 stance, 2 swing) (R10)."""
    n = c.shape[0]
    cand = np.where(c < threshold, STANCE, SWING)
    confirm = {STANCE: frames_for(STANCE_CONFIRM_S, rate_hz),
               SWING: frames_for(SWING_CONFIRM_S, rate_hz)}
    change = np.flatnonzero(np.diff(cand)) + 1
    starts = np.r_[0, change]
    ends = np.r_[change, n]
    state = np.empty(n, dtype=np.int8)
    current = UNKNOWN
    for s, e in zip(starts, ends):
        kind = int(cand[s])
        if e - s >= confirm[kind]:
            current = kind
        state[s:e] = current
    # End rule: a stance candidate that runs to the last frame was cut by the end of the
    # recording; it is a stance once it lasts the swing confirmation.
    if n and state[-1] != STANCE:
        k = n - int(starts[-1]) if cand[-1] == STANCE else 0
        if k >= confirm[SWING]:
            state[n - k:] = STANCE
    return state


def stance_runs(state):
    is_st = (state == STANCE).astype(np.int8)
    d = np.diff(np.r_[0, is_st, 0])
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))  # inclusive ends


def stance_pose(centre_f, heading_f, s, e):
    return centre_f[s:e + 1].mean(axis=0), float(heading_f[s:e + 1].mean())


def micro_step_filter(runs, centre_f, heading_f, body_height_m):
    """R12. runs: [(start, end_inclusive)] of one foot in time order."""
    kept = []
    for s, e in runs:
        pos, head = stance_pose(centre_f, heading_f, s, e)
        if kept:
            ks, ke, kpos, khead = kept[-1]
            if (np.hypot(*(pos - kpos)) < MICRO_STEP_DIST_BH * body_height_m
                    and abs(head - khead) < math.radians(MICRO_STEP_ANGLE_DEG)):
                npos, nhead = stance_pose(centre_f, heading_f, ks, e)
                kept[-1] = (ks, e, npos, nhead)
                continue
        kept.append((s, e, pos, head))
    return kept


# ----------------------------------------------------------------------------------------------
# The whole take
def reference_cloud(points, usable, c0, c1):
    """R17: one foot's reference cloud (K x 3). The mean over the calibration window [c0, c1] when
    every marker is usable throughout it; else the cloud at the first frame >= c0 where all markers
    are usable, else at the last such frame before c0; else per-marker means over the window
    (NaN for a marker never usable there). Returns (cloud, description)."""
    all_u = usable.all(axis=1)
    if all_u[c0:c1 + 1].all():
        return points[c0:c1 + 1].mean(axis=0), f"window {c0}-{c1}"
    after = np.flatnonzero(all_u[c0:])
    if after.size:
        f = c0 + int(after[0])
        return points[f].copy(), f"frame {f}"
    before = np.flatnonzero(all_u[:c0])
    if before.size:
        f = int(before[-1])
        return points[f].copy(), f"frame {f}"
    w = usable[c0:c1 + 1].astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        ref = np.einsum("fk,fkj->kj", w, np.where(usable[c0:c1 + 1, :, None], points[c0:c1 + 1],
                                                  0.0)) / w.sum(axis=0)[:, None]
    return ref, f"window {c0}-{c1}, partial"


def longest_run(ok):
    """First longest run of True in ok -> (first, last) inclusive, or None."""
    d = np.diff(np.r_[0, ok.astype(np.int8), 0])
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1)
    if not starts.size:
        return None
    i = int(np.argmax(ends - starts))  # argmax: the first of equal lengths
    return int(starts[i]), int(ends[i]) - 1


def analyze(cap, body_height_m=None, calibration=None, heading_vector="ground",
            still_range_m=STILL_RANGE_M, rest_needs_still=False, two_marker="fit",
            pelvis_heading="fit"):
    """Capture -> result dict (stances, starting_foot, step_count, body height, ...). Frame numbers
    and times in the result count from the file's first frame; internally from the tracked range's.
    rest_needs_still (not the default): a take starts at rest only with a still calibration window,
    as pipeline.md section 10 words it. two_marker="fit": the C++'s two-marker registration
    (attribution only)."""
    t0 = time.perf_counter()
    rate = cap.rate_hz
    n_file = cap.frames
    warnings = []
    valid_counts = getattr(cap, "reader_valid_counts", None)
    if valid_counts is None:
        valid_counts = (~np.isnan(cap.xyz[:, :, 0])).sum(axis=0)
    skeleton = getattr(cap, "skeleton", None)  # a BVH rig: readings J1-J8
    if skeleton is not None:
        warnings += getattr(cap, "reader_warnings", [])
        try:
            ms = skeleton_peer.match_skeleton(cap.labels, valid_counts, skeleton)
        except ValueError as e:
            raise PeerError(str(e))
    else:
        ms = match_marker_set(cap.labels, valid_counts)
    warnings += ms.warnings
    axes = ground_axes(cap.up)
    ia, ib, iu = axes

    # 2. gap fill the used markers
    used = sorted(set(ms.feet["left"]["idx"] + ms.feet["right"]["idx"] + ms.pelvis + ms.head))
    col = {m: j for j, m in enumerate(used)}
    raw = cap.xyz[:, used, :]
    filled, usable, gap_warn = fill_gaps(raw, rate, [cap.labels[m] for m in used])
    warnings += gap_warn

    def cols(idx):
        return [col[m] for m in idx]

    # Tracked range (R14): the longest run where both feet have >= 2 usable markers.
    tracked = np.ones(n_file, dtype=bool)
    for f in FEET:
        tracked &= usable[:, cols(ms.feet[f]["idx"])].sum(axis=1) >= MIN_FOOT_MARKERS
    run = longest_run(tracked)
    if run is None:
        raise PeerError("no frame has both feet tracked (each needs 2 usable markers)")
    r0, r1 = run
    if (r1 - r0 + 1) / rate < MIN_TRACKED_S - 1e-12:
        raise PeerError(f"both feet are tracked together for at most {(r1 - r0 + 1) / rate:.3f} s "
                        f"(frames {r0}-{r1}); at least {MIN_TRACKED_S} s are needed")
    if r0 > 0 or r1 < n_file - 1:
        warnings.append(f"a foot is untracked outside frames {r0}-{r1}: the analysis covers only "
                        "that range")
        filled = filled[r0:r1 + 1]
        usable = usable[r0:r1 + 1]
    n = r1 - r0 + 1
    foot_cols = {f: cols(ms.feet[f]["idx"]) for f in FEET}
    # Treadmill (T1-T4): estimate the belt on the low feet; when detected, every used marker is
    # expressed in the belt's frame before calibration.
    belt = treadmill_peer.estimate_belt([filled[:, foot_cols[f]] for f in FEET], rate, axes)
    if belt["detected"]:
        if r0 > 0 or r1 < n_file - 1:
            filled = filled.copy()  # a cropped view: do not shift the caller's full-range arrays
        treadmill_peer.compensate_belt(belt, filled, rate, r0 / rate, axes)
        warnings.append(treadmill_peer.belt_warning(belt))
    if n <= 3 * (LOWPASS_ORDER + 1):
        raise PeerError(f"{n} frames: too short for the low-pass filter")

    # 3. calibration (R3), frames of the tracked range
    if calibration is not None:
        c0, c1 = calibration
        if not (0 <= c0 <= c1 < n):
            raise PeerError(f"calibration range {c0}:{c1} outside 0:{n - 1}")
        still = False
        cal_source = "user"
    else:
        f0, w = find_still_window(
            [(filled[:, cols(ms.feet[f]["idx"])], usable[:, cols(ms.feet[f]["idx"])]) for f in FEET],
            (filled[:, cols(ms.pelvis)], usable[:, cols(ms.pelvis)]), rate, still_range_m)
        if f0 is not None:
            c0, c1, still, cal_source = f0, f0 + w - 1, True, "still window"
        else:
            all_feet = usable[:, cols(ms.feet["left"]["idx"] + ms.feet["right"]["idx"])].all(axis=1)
            ok = np.flatnonzero(all_feet)
            if not ok.size:
                raise PeerError("no frame has every foot marker visible, so no calibration pose exists")
            c0 = c1 = int(ok[0])
            still, cal_source = False, "first frame with every foot marker usable"
            warnings.append(f"no still window of {STILL_WINDOW_S} s (take starts in motion?): "
                            f"calibration falls back to frame {c0 + r0}, the first with every foot "
                            "marker visible")
    refs, ref_src = {}, {}
    for f in FEET if skeleton is None else ():  # a skeleton fits no reference cloud (J4)
        c = cols(ms.feet[f]["idx"])
        refs[f], ref_src[f] = reference_cloud(filled[:, c], usable[:, c], c0, c1)
        if np.isnan(refs[f][ms.feet[f]["back"], 0]):
            raise PeerError(f"{f} foot has no usable back marker at calibration")
    calib = {"source": cal_source, "still": still, "frames": [c0 + r0, c1 + r0],
             "reference_cloud": ref_src}

    # body height (R8)
    if skeleton is not None:
        try:
            bh, bh_src = skeleton_peer.body_height(ms, cap.labels, skeleton, body_height_m)
        except ValueError as e:
            raise PeerError(str(e))
    elif body_height_m is not None:
        bh, bh_src = float(body_height_m), "--body-height"
    elif ms.preset == "phasespace":
        bh, bh_src = PHASESPACE_BODY_HEIGHT_M, "phasespace layout default (seed normalisation height)"
    else:
        bh = None
        win_u = usable[c0:c1 + 1]
        win_p = filled[c0:c1 + 1]
        hc = [j for j in cols(ms.head) if win_u[:, j].any()]
        if hc:
            bh = max(float(win_p[win_u[:, j], j, iu].mean()) for j in hc)
            bh_src = "highest head marker at calibration (mean over the window)"
        else:
            pc = cols(ms.pelvis)
            sel = win_u[:, pc]
            if not sel.any():
                raise PeerError("body height: no head marker and no pelvis marker at calibration")
            leg = float(win_p[:, pc, iu][sel].mean())
            bh = PHASESPACE_BODY_HEIGHT_M * (leg / (LEG_FRACTION_OF_BODY * PHASESPACE_BODY_HEIGHT_M))
            bh_src = "pelvis height at calibration / 0.53"
    if not bh > 0:
        raise PeerError(f"body height {bh} m is not positive")

    # 4. registration
    centre, lab_yaw = {}, {}
    if skeleton is not None:  # joint vectors, no fit (J4-J8); the pelvis is done here too
        ends = set(skeleton.end_sites)
        try:
            centre, lab_yaw, heading0, p_centre, p_lab_heading, p_warn = \
                skeleton_peer.register_skeleton(
                    {f: (filled[:, foot_cols[f]], usable[:, foot_cols[f]], ms.feet[f]["back"],
                         [cap.labels[used[j]] in ends for j in foot_cols[f]]) for f in FEET},
                    (filled[:, cols(ms.pelvis)], usable[:, cols(ms.pelvis)]), c0, c1, axes)
        except ValueError as e:
            raise PeerError(str(e))
        if p_warn:
            warnings.append(p_warn)
        heading = {f: lab_yaw[f] - heading0 for f in FEET}
    for f in FEET if skeleton is None else ():
        c = cols(ms.feet[f]["idx"])
        centre[f], lab_yaw[f] = register_foot(filled[:, c], usable[:, c], refs[f],
                                              ms.feet[f]["back"], axes, heading_vector, two_marker)
    if skeleton is None:
        # Heading 0 (R6): circular mean of both fitted foot headings over the calibration frames.
        win_yaw = np.r_[lab_yaw["left"][c0:c1 + 1], lab_yaw["right"][c0:c1 + 1]]
        heading0 = math.atan2(float(np.sin(win_yaw).sum()), float(np.cos(win_yaw).sum()))
        heading = {f: np.unwrap(wrap(lab_yaw[f] - heading0)) for f in FEET}
    pc = cols(ms.pelvis)
    if skeleton is not None:
        pass  # registered above
    elif pelvis_heading == "fit":
        # R7b: the C++'s rigid fit of the pelvis calibration cloud (pelvis_peer.py).
        p_centre, p_lab_heading, unseen = pelvis_peer.register_pelvis(
            filled[:, pc], usable[:, pc], c0, c1, heading0, axes,
            (centre["left"], centre["right"]), (heading["left"] + heading0, heading["right"] + heading0),
            kabsch_batch)
        if unseen:
            warnings.append(f"pelvis unseen in {unseen} frames: the feet's midpoint stands in for it "
                            "there")
    elif pelvis_heading == "left-right":
        p_centre = mean_of_usable(filled[:, pc], usable[:, pc])[:, [ia, ib]]
        missing = np.isnan(p_centre[:, 0])
        if missing.any():
            warnings.append(f"pelvis: no usable marker in frames "
                            f"{ranges_text(np.flatnonzero(missing) + r0)}, the feet's midpoint stands in")
            p_centre[missing] = 0.5 * (centre["left"][missing] + centre["right"][missing])
        foot_mean_heading = 0.5 * (heading["left"] + heading["right"])
        lc, rc = cols(ms.pelvis_left), cols(ms.pelvis_right)
        p_heading = foot_mean_heading.copy()
        if lc and rc:
            left = mean_of_usable(filled[:, lc], usable[:, lc])
            right = mean_of_usable(filled[:, rc], usable[:, rc])
            lr = right - left
            fa, fb = -lr[:, ib], lr[:, ia]  # up x (left->right) in the (a, b) plane
            ok = ~np.isnan(fa)
            if ok.any():
                yaw_p = wrap(np.arctan2(fb, fa) - heading0)
                ref_f = c0 if ok[c0] else int(np.flatnonzero(ok)[0])
                if math.cos(yaw_p[ref_f] - foot_mean_heading[ref_f]) < 0:
                    yaw_p = wrap(yaw_p + np.pi)
                yaw_p = np.where(ok, yaw_p, wrap(foot_mean_heading))
                p_heading = np.unwrap(yaw_p)
        p_lab_heading = p_heading + heading0
    else:
        raise ValueError(f"pelvis_heading {pelvis_heading!r}: expected fit or left-right")
    origin = p_centre[c0:c1 + 1].mean(axis=0)

    # 5. low-pass
    cen_f = {f: lowpass(centre[f], rate) for f in FEET}
    head_f = {f: lowpass(heading[f], rate) for f in FEET}
    p_centre_f = lowpass(p_centre, rate)
    p_heading_f = lowpass(p_lab_heading, rate)

    # 6. criterion
    width = smoothing_width(rate)
    v = {f: moving_average(criterion(cen_f[f], head_f[f], rate, bh), width) for f in FEET}
    crit = {"right": v["right"] - v["left"] / 2.0, "left": v["left"] - v["right"] / 2.0}

    # 7-8. automaton (with the end rule, R10), micro-step filter
    kept = {}
    raw_counts = {}
    for f in FEET:
        runs = stance_runs(automaton(crit[f], rate))
        raw_counts[f] = len(runs)
        kept[f] = micro_step_filter(runs, cen_f[f], head_f[f], bh)

    # 8b. pinned part (P1-P3): the foot's own V on the pose low-passed at 12 Hz
    pinned = {}
    for f in FEET:
        if skeleton is not None:  # J9: the raw joint pose, no 12 Hz low-pass
            pin_c, pin_h = centre[f], heading[f]
        else:
            pin_c, pin_h = pinned_peer.smooth_pose(centre[f], heading[f], rate)
        pinned[f] = pinned_peer.pinned_intervals(criterion(pin_c, pin_h, rate, bh),
                                                 [(s, e) for s, e, _, _ in kept[f]],
                                                 frames_for(SWING_CONFIRM_S, rate), THRESHOLD_PER480)
    # 9. contacts (K1-K7) on the gap-filled (belt-compensated) foot markers
    contacts, contact_events = contact_peer.detect_contacts(
        {f: (filled[:, foot_cols[f]], [cap.labels[used[j]] for j in foot_cols[f]],
             ms.feet[f]["back"]) for f in FEET},
        rate, axes, {f: [(s, e) for s, e, _, _ in kept[f]] for f in FEET})

    # 10. results (file frame numbering; times as the C++: range seconds + the range's offset)
    offset_s = r0 / rate
    frame = results_peer.TakeFrame(heading0, float(origin[0]), float(origin[1]))
    stances = []
    for f in FEET:
        for (s, e, pos, head), pin, (cs, ce) in zip(kept[f], pinned[f], contacts[f]):
            tp = frame.pose(pos[0], pos[1], head + heading0)
            stances.append({"foot": f, "start_s": (s + r0) / rate, "end_s": (e + r0) / rate,
                            "start_frame": int(s + r0), "end_frame": int(e + r0),
                            "x_m": float(pos[0]), "y_m": float(pos[1]), "heading_rad": head,
                            "take_frame_pose": tp,
                            "contact_start_s": cs / rate + offset_s,
                            "contact_end_s": ce / rate + offset_s,
                            "pinned_start_s": None if pin is None else pin[0] / rate + offset_s,
                            "pinned_end_s": None if pin is None else pin[1] / rate + offset_s})
    stances.sort(key=lambda st: (st["start_frame"], st["foot"]))
    events = [{"kind": k, "foot": f, "time_s": fr / rate + offset_s} for k, f, fr in contact_events]
    results = results_peer.take_results(frame, p_centre_f, p_heading_f, (c0, c1), kept, n, bh)
    results.pop("starts_at_rest")  # R13 below (the same rule, plus --rest-needs-still)
    suspected = treadmill_peer.check_treadmill([filled[:, foot_cols[f]] for f in FEET],
                                               [cen_f[f] for f in FEET], rate, axes)
    if suspected:
        warnings.append(suspected)
    # R13: starts at rest = both feet's first stance starts at frame 0 of the analysed range.
    starts_at_rest = all(kept[f] and kept[f][0][0] == 0 for f in FEET)
    if rest_needs_still:
        starts_at_rest = starts_at_rest and still
    starting = None
    if starts_at_rest:
        starting = "left" if kept["left"][0][1] <= kept["right"][0][1] else "right"
    else:
        warnings.append("take does not start at rest with both feet in stance: no starting foot")
    elapsed = time.perf_counter() - t0
    return {
        "rate_hz": rate, "frames": n_file, "analysed_frames": [r0, r1], "up": cap.up,
        "preset": ms.preset, "body_height_m": bh, "body_height_source": bh_src,
        "heading_vector": heading_vector, "two_marker": two_marker,
        "calibration": calib, "heading0_lab_rad": heading0,
        "stances": stances, "starts_at_rest": bool(starts_at_rest), "starting_foot": starting,
        "step_count": len(stances) - 2,
        "stances_before_micro_step_filter": raw_counts,
        "events": events, "pelvis_heading": pelvis_heading,
        "treadmill": {k: belt[k] for k in ("detected", "a_mps", "b_mps", "median_speed_mps",
                                           "steadiness", "samples")},
        **results,
        "warnings": warnings, "analysis_s": elapsed,
        "_signals": {"centre": cen_f, "heading": head_f, "criterion": crit},
    }


def analyze_file(path, body_height_m=None, calibration=None, zero_as_missing=True,
                 heading_vector="ground", still_range_m=STILL_RANGE_M, rest_needs_still=False,
                 two_marker="fit", pelvis_heading="fit"):
    """Read + analyze, timing the whole (read -> stances, contacts, take results)."""
    t0 = time.perf_counter()
    cap = load_capture(path, zero_as_missing)
    t_read = time.perf_counter() - t0
    res = analyze(cap, body_height_m, calibration, heading_vector, still_range_m, rest_needs_still,
                  two_marker, pelvis_heading)
    res["read_s"] = t_read
    res["wall_time_s"] = time.perf_counter() - t0
    return res


# ----------------------------------------------------------------------------------------------
# Self-test on synthetic numpy signals: /usr/bin/python3 stance_peer.py --selftest
def _min_jerk(t, t0, t1):
    s = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return s ** 3 * (10 - 15 * s + 6 * s * s)


def synthetic_take(rate_hz=480.0, seconds=4.0, moves=None, turn_rad=0.0, lift_m=0.0,
                   belt_mps=0.0):
    """A Phasespace-labelled take: rigid 4-marker feet on the floor, Z up, both feet at rest at
    the start and end. moves: {foot: (t0, t1, dx_m, dy_m) or a list of them} min-jerk
    displacements; turn_rad: yaw each foot gains over each move (about its own centre); lift_m:
    the foot rises by lift_m sin(pi s)^2 during each move (s its progress); belt_mps: every marker
    is carried along +Y at this speed (a treadmill: the moves are then relative to the belt)."""
    moves = moves or {"left": (1.0, 1.5, 0.0, 0.30), "right": (1.7, 2.2, 0.0, 0.30)}
    n = int(round(seconds * rate_hz))
    t = np.arange(n) / rate_hz
    labels = [f"M{i:03d}" for i in range(19)]
    xyz = np.zeros((n, 19, 3))
    local = np.array([[0.14, 0.03, 0.06], [0.16, 0.0, 0.05], [0.14, -0.03, 0.07], [-0.06, 0.0, 0.04]])
    for foot, base, first in (("left", (-0.10, 0.0), 0), ("right", (0.10, 0.0), 6)):
        mv = moves[foot] if isinstance(moves[foot], list) else [moves[foot]]
        px, py, yaw = np.full(n, base[0]), np.full(n, base[1]), np.full(n, np.pi / 2)  # +Y
        lift = np.zeros(n)
        for t0, t1, dx, dy in mv:
            s = _min_jerk(t, t0, t1)
            px, py, yaw = px + dx * s, py + dy * s, yaw + turn_rad * s
            lift = lift + lift_m * np.sin(np.pi * s) ** 2
        c, sn = np.cos(yaw), np.sin(yaw)
        for j in range(4):
            lx, ly, lz = local[j]
            xyz[:, first + j, 0] = px + c * lx - sn * ly
            xyz[:, first + j, 1] = py + sn * lx + c * ly
            xyz[:, first + j, 2] = lz + lift
    for k, (x, z) in {4: (-0.1, 0.45), 5: (-0.1, 0.8), 10: (0.1, 0.45), 11: (0.1, 0.8),
                      12: (-0.15, 0.95), 13: (0.15, 0.95), 14: (-0.15, 1.4), 15: (0.15, 1.4),
                      16: (-0.08, 1.80), 17: (0.08, 1.80), 18: (0.0, 1.84)}.items():
        xyz[:, k, 0] = x
        xyz[:, k, 1] = 0.5 * (xyz[:, 0, 1] + xyz[:, 6, 1])
        xyz[:, k, 2] = z
    xyz[:, :, 1] += belt_mps * t[:, None]
    return Capture(labels, xyz, rate_hz, "z", "synthetic")


def selftest():
    ok = True

    def check(cond, what):
        nonlocal ok
        print(("ok   " if cond else "FAIL ") + what)
        ok = ok and bool(cond)

    # Kabsch recovers a known rotation.
    rng = np.random.default_rng(1)
    ref = rng.normal(size=(4, 3))
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.linalg.det(q))
    rot, rm, cm = kabsch_batch(ref, (ref @ q.T + [1, 2, 3])[None])
    check(np.allclose(rot[0], q), "kabsch recovers a random rotation")
    # Automaton: short runs extend the previous state, long ones switch retroactively.
    rate = 480.0
    c = np.full(400, 1.0)
    c[0:60] = 0.0      # stance (60 >= 50)
    c[100:140] = 0.0   # 40 < 50: stays swing
    c[200:300] = 0.0   # stance from 200
    c[250:270] = 1.0   # 20 < 25: stays stance
    st = automaton(c, rate)
    check(stance_runs(st) == [(0, 59), (200, 299)], f"automaton runs {stance_runs(st)}")
    c2 = np.full(100, 0.0)
    c2[:10] = 1.0      # 10 frames of swing, unconfirmed -> unknown
    check(automaton(c2, rate)[0] == UNKNOWN and stance_runs(automaton(c2, rate)) == [(10, 99)],
          "unconfirmed leading run stays unknown")
    check((frames_for(STANCE_CONFIRM_S, 120.0), frames_for(SWING_CONFIRM_S, 120.0),
           frames_for(STANCE_CONFIRM_S, 100.0), smoothing_width(480.0), smoothing_width(100.0))
          == (13, 6, 10, 5, 1), "frame counts at 120, 100 and 480 Hz")
    # A two-step synthetic take.
    res = analyze(synthetic_take())
    got = [(s["foot"], s["start_frame"], s["end_frame"]) for s in res["stances"]]
    print("     stances", got)
    check(len(got) == 4 and res["starting_foot"] == "left" and res["step_count"] == 2,
          "two steps, starting foot left")
    ls = [s for s in res["stances"] if s["foot"] == "left"]
    check(abs(ls[0]["end_frame"] / rate - 1.0) < 0.06 and abs(ls[1]["start_frame"] / rate - 1.5) < 0.06,
          "left swing found near 1.0-1.5 s")
    check(abs(ls[1]["y_m"] - ls[0]["y_m"] - 0.30) < 0.005, "left step length 0.30 m")
    # A gap within 0.25 s is filled and changes nothing; a 0.3 s gap in one of four markers too.
    cap = synthetic_take()
    cap.xyz[1000:1100, 1] = np.nan
    cap.xyz[600:744, 7] = np.nan
    res2 = analyze(cap)
    got2 = [(s["foot"], s["start_frame"], s["end_frame"]) for s in res2["stances"]]
    check(got2 == got, f"gaps filled / skipped, same stances {got2}")
    check(res["calibration"]["source"] == "still window" and res["calibration"]["frames"][0] == 0,
          "still window at frame 0")
    # A micro-step (4 cm shuffle in 0.15 s) is merged into the previous stance.
    res3 = analyze(synthetic_take(moves={"left": (1.0, 1.15, 0.0, 0.04), "right": (1.7, 2.2, 0.0, 0.3)}))
    nl = [s for s in res3["stances"] if s["foot"] == "left"]
    check(len(nl) == 1 and nl[0]["start_frame"] == 0 and nl[0]["end_frame"] == 1919
          and res3["stances_before_micro_step_filter"]["left"] == 2,
          f"micro-step merged: left {[(s['start_frame'], s['end_frame']) for s in nl]}, raw "
          f"{res3['stances_before_micro_step_filter']}")
    # A turn in place is a step through the rotation term; heading follows.
    res4 = analyze(synthetic_take(moves={"left": (1.0, 1.5, 0.0, 0.0), "right": (1.7, 2.2, 0.0, 0.0)},
                                  turn_rad=math.radians(45)))
    check(len(res4["stances"]) == 4 and abs(res4["stances"][-1]["heading_rad"] - math.radians(45)) < 0.01,
          f"turn in place: {len(res4['stances'])} stances, final heading "
          f"{math.degrees(res4['stances'][-1]['heading_rad']):.1f} deg")
    # The same take with Y up ((a, b, up) = (z, x, y)) gives the same stances and poses.
    cap_y = synthetic_take()
    z_up = cap_y.xyz.copy()
    cap_y.xyz = np.stack([z_up[:, :, 1], z_up[:, :, 2], z_up[:, :, 0]], axis=2)
    cap_y.up = "y"
    res_y = analyze(cap_y)
    same = [(s["foot"], s["start_frame"], s["end_frame"]) for s in res_y["stances"]] == got
    check(same and abs(res_y["stances"][2]["y_m"] - res["stances"][2]["y_m"]) < 1e-9,
          "Y-up capture: same stances and positions")
    # 60 Hz capture of the same motion gives the same stances in seconds (within a few frames).
    res5 = analyze(synthetic_take(rate_hz=60.0))
    d = [abs(a["start_s"] - b["start_s"]) + abs(a["end_s"] - b["end_s"])
         for a, b in zip(res5["stances"], res["stances"])]
    check(len(res5["stances"]) == 4 and max(d) < 0.1, f"60 Hz vs 480 Hz: max |d| {max(d):.3f} s")
    _selftest_later_stages(check)
    import bvh_numpy

    bvh_numpy.selftest(check)
    skeleton_peer.selftest(check)
    print("selftest", "passed" if ok else "FAILED")
    return 0 if ok else 1


OFF_BAND_TEST_M = 0.02  # contact_peer.OFF_HEIGHT_M, restated so the test cannot follow a change
STRIKE_BAND_TEST_M = 0.03


def _selftest_later_stages(check):
    """Checks of the stages after the micro-step filter (pinned part, contacts, treadmill, take
    results) on synthetic takes and signals."""
    rate = 480.0
    # Pinned part: the longest still run inside each stance, none when shorter than 25 frames.
    v = np.full(300, 1.0)
    v[10:40] = 0.0      # 30 frames
    v[50:120] = 0.0     # 70 frames: the longest of stance 0
    v[200:220] = 0.0    # 20 < 25 frames: no pin in stance 1
    pins = pinned_peer.pinned_intervals(v, [(0, 150), (180, 299)], 25, THRESHOLD_PER480)
    check(pins == [(50, 119), None], f"pinned runs {pins}")
    # A two-step take whose swing foot lifts 8 cm: every stance is pinned inside itself, each
    # contact contains its stance and ends/starts in the swing; the events are the swings' ends.
    res = analyze(synthetic_take(lift_m=0.08))
    by = {f: [s for s in res["stances"] if s["foot"] == f] for f in FEET}
    check(len(res["stances"]) == 4 and all(
        s["pinned_start_s"] is not None and s["start_s"] <= s["pinned_start_s"] <= s["pinned_end_s"]
        <= s["end_s"] for s in res["stances"]), "lifted steps: every stance pinned inside itself")
    check(all(s["contact_start_s"] <= s["start_s"] and s["contact_end_s"] >= s["end_s"]
              for s in res["stances"]), "each contact contains its stance")
    lo, ls = by["left"][0], by["left"][1]
    ev = [(e["kind"], e["foot"], round(e["time_s"], 3)) for e in res["events"]]
    print("     events", ev)
    t = np.arange(1920) / rate
    lift = 0.08 * np.sin(np.pi * _min_jerk(t, 1.0, 1.5)) ** 2
    t_up2 = t[np.flatnonzero(lift >= OFF_BAND_TEST_M)[0]]  # the off band (2 cm) is left here
    t_down3 = t[np.flatnonzero(lift >= STRIKE_BAND_TEST_M)[-1]]  # the strike band (3 cm) entered
    check([k for k, f, _ in ev if f == "left"] == ["foot_off", "foot_strike"]
          and abs(lo["contact_end_s"] - (t_up2 - 1 / rate)) <= 2 / rate
          and t_down3 < ls["contact_start_s"] <= ls["start_s"],
          f"left contact ends {lo['contact_end_s']:.4f} s (foot 2 cm up at {t_up2:.4f} s), "
          f"restarts {ls['contact_start_s']:.4f} s (below 3 cm from {t_down3:.4f} s)")
    # Virtual heel: 5 cm behind the back marker, at the lowest marker's height, carried rigidly.
    pts = np.zeros((10, 2, 3))
    pts[:, 0] = [0.0, 0.0, 0.05]    # back (ankle)
    pts[:, 1] = [0.15, 0.0, 0.03]   # front (toe)
    heel = contact_peer.fit_virtual_heel(pts, ["LANK", "LTOE"], 0, 0, 9, (0, 1, 2))
    track = contact_peer.virtual_heel_track(pts, heel, 2)
    check(np.allclose(track[0], [-0.05, 0.0, 0.03]), f"virtual heel at {track[0]}")
    check(contact_peer.fit_virtual_heel(pts, ["LHEE", "LTOE"], 0, 0, 9, (0, 1, 2)) is None,
          "no virtual heel when the foot has a heel marker")
    # Take results: 0.3 m forward, no turn: dy = 0.3 m, dx = 0, gamma = 0; a straight walk is
    # shortest_path (bearing 0 lies on the empty arc, the early heading does not face away).
    r = res
    check(abs(r["dy_m"] - 0.30) < 0.005 and abs(r["dx_m"]) < 0.005 and abs(r["gamma_deg"]) < 0.1
          and abs(r["dy_bh"] - r["dy_m"] / r["body_height_m"]) < 1e-12
          and r["strategy"] == "shortest_path",
          f"target ({r['dx_m']:.3f}, {r['dy_m']:.3f}) m, gamma {r['gamma_deg']:.2f} deg, "
          f"{r['strategy']}")
    # Strategy rule on pelvis paths: 1 m to the front-left (bearing 45 deg), final heading 0.
    n = 1000
    s = np.linspace(0.0, 1.0, n)
    x, y = -np.sqrt(0.5) * s, np.sqrt(0.5) * s
    face = np.where(s < 0.1, math.radians(45) * s / 0.1,
                    np.where(s > 0.9, math.radians(45) * (1.0 - s) / 0.1, math.radians(45)))
    got = results_peer.classify_strategy(x, y, face, 0, n - 1, 1.8)[0]
    check(got == "line_of_sight", f"turn to the target, walk, turn back: {got}")
    got = results_peer.classify_strategy(x, y, math.radians(-90) * s, 0, n - 1, 1.8)[0]
    check(got == "shortest_path", f"turn steadily to -90 deg while translating: {got}")
    got = results_peer.classify_strategy(0.01 * s, 0.01 * s, s, 0, n - 1, 1.8)[0]
    check(got == "other", f"a turn in place: {got}")
    check(results_peer.wrap_deg_open_180(-180.0) == 180.0 and results_peer.wrap_deg_open_180(540.0)
          == 180.0, "gamma wraps to (-180, 180]")
    # Treadmill: the same steps on a 1 m/s belt are found in the belt's frame; the belt is
    # estimated from the low feet; without compensation the check would flag the take.
    belt_take = synthetic_take(lift_m=0.08, belt_mps=1.0)
    rb = analyze(belt_take)
    got_b = [(s["foot"], s["start_frame"], s["end_frame"]) for s in rb["stances"]]
    want = [(s["foot"], s["start_frame"], s["end_frame"]) for s in res["stances"]]
    check(rb["treadmill"]["detected"] and abs(rb["treadmill"]["b_mps"] - 1.0) < 0.01
          and len(got_b) == len(want)
          and all(a[0] == b[0] and abs(a[1] - b[1]) <= 2 and abs(a[2] - b[2]) <= 2
                  for a, b in zip(got_b, want))
          and not any(w.startswith("treadmill suspected") for w in rb["warnings"]),
          f"belt {rb['treadmill']['b_mps']:.3f} m/s, stances {got_b}")
    feet = [belt_take.xyz[:, 0:4], belt_take.xyz[:, 6:10]]
    cent = [f.mean(axis=1)[:, :2] for f in feet]
    check(treadmill_peer.check_treadmill(feet, cent, rate, (0, 1, 2)) is not None
          and treadmill_peer.check_treadmill([synthetic_take(lift_m=0.08).xyz[:, 0:4]],
                                             [synthetic_take(lift_m=0.08).xyz[:, 0:4].mean(axis=1)[:, :2]],
                                             rate, (0, 1, 2)) is None,
          "uncompensated belt is suspected, a floor take is not")


def bench_synthetic(seconds=60.0, rate_hz=480.0, repeat=10):
    """Analysis only (no file read) of an in-memory walking take: a 0.2 m step every 0.6 s."""
    k = int((seconds - 3.0) / 1.2)
    moves = {"left": [(1.0 + 1.2 * i, 1.5 + 1.2 * i, 0.0, 0.2) for i in range(k)],
             "right": [(1.6 + 1.2 * i, 2.1 + 1.2 * i, 0.0, 0.2) for i in range(k)]}
    cap = synthetic_take(rate_hz, seconds, moves)
    times, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        res = analyze(cap)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    print(f"synthetic {seconds:g} s at {rate_hz:g} Hz ({cap.frames} frames): {len(res['stances'])} "
          f"stances, {res['step_count']} steps; analysis best {1000 * min(times):.1f} ms wall, "
          f"median {1000 * sorted(times)[len(times) // 2]:.1f} ms, best CPU "
          f"{1000 * min(cpu):.1f} ms over {repeat} runs")
    return 0


if __name__ == "__main__":
    if "--selftest" in sys.argv[1:]:
        sys.exit(selftest())
    if "--bench-synthetic" in sys.argv[1:]:
        args = sys.argv[1:]
        n_rep = int(args[args.index("--repeat") + 1]) if "--repeat" in args else 10
        sys.exit(bench_synthetic(repeat=n_rep))
    print(__doc__)
