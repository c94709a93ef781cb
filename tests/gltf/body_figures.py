"""The body figures of issue 17 computed from sampled positions (numpy and SciPy only, no HoloStep
code): the same functions measure HoloStep's written animations (check_motion.py, through
glb_numpy.py) and the captured trials (tests/motion/captured_body_figures.py, through
tests/tools/c3d_numpy.py), so people and HoloStep get exactly the same figure.

  * pelvis_peak_acceleration: positions sampled at 240 Hz -> 2nd-order Butterworth low-pass at
    6 Hz run forwards and backwards (zero phase, SciPy filtfilt) -> every 4th sample (60 Hz) ->
    second differences; the peak of |a| and when.
  * arm_angle_from_hanging_deg: the angle of shoulder -> elbow from straight down.
  * angular_speed_degps: rotation between consecutive world matrices / dt.
  * yaw_lead: how far a segment's yaw (head, trunk) runs ahead of the pelvis's in a turn: the time
    advance tau that best fits head(t) = pelvis(t + tau) (least squares over tau in 10 ms steps),
    and the largest angle by which it leads in the turn's direction.
"""
import math

import numpy as np
from scipy.signal import butter, filtfilt

SAMPLE_HZ = 240.0
CUTOFF_HZ = 6.0
DIFFERENCE_HZ = 60.0


def pelvis_peak_acceleration(positions_240hz):
    """positions_240hz: (n, 3) metres at 240 Hz. Returns (peak m/s^2, time s of the peak)."""
    p = np.asarray(positions_240hz, float)
    b, a = butter(2, CUTOFF_HZ / (0.5 * SAMPLE_HZ))
    # filtfilt pads by odd reflection (3 * 3 samples); the ends of every measured motion are at
    # rest, so the padding adds nothing.
    smooth = filtfilt(b, a, p, axis=0)
    step = int(round(SAMPLE_HZ / DIFFERENCE_HZ))
    q = smooth[::step]
    if len(q) < 3:
        return 0.0, 0.0
    acc = (q[2:] - 2.0 * q[1:-1] + q[:-2]) * DIFFERENCE_HZ ** 2
    mag = np.linalg.norm(acc, axis=1)
    k = int(np.argmax(mag))
    return float(mag[k]), (k + 1) * step / SAMPLE_HZ


def filtered_speed(positions_240hz):
    """Speed (m/s) of the same filtered path at 60 Hz, for reporting around a peak."""
    p = np.asarray(positions_240hz, float)
    b, a = butter(2, CUTOFF_HZ / (0.5 * SAMPLE_HZ))
    q = filtfilt(b, a, p, axis=0)[::int(round(SAMPLE_HZ / DIFFERENCE_HZ))]
    return np.linalg.norm(np.diff(q, axis=0), axis=1) * DIFFERENCE_HZ


def arm_angle_from_hanging_deg(shoulder, elbow, up=(0.0, 1.0, 0.0)):
    d = np.asarray(elbow, float) - np.asarray(shoulder, float)
    n = np.linalg.norm(d)
    if n == 0.0:
        return 0.0
    c = float(np.dot(d / n, -np.asarray(up, float)))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def rotation_angle_deg(a, b):
    """Angle between the rotation parts of two 4x4 (or 3x3) matrices, scale removed."""
    ra = a[:3, :3] / np.linalg.norm(a[:3, :3], axis=0)
    rb = b[:3, :3] / np.linalg.norm(b[:3, :3], axis=0)
    r = ra.T @ rb
    # atan2 of the axis part and the trace part: accurate for small angles (acos is not).
    s = 0.5 * math.sqrt((r[2, 1] - r[1, 2]) ** 2 + (r[0, 2] - r[2, 0]) ** 2 +
                        (r[1, 0] - r[0, 1]) ** 2)
    c = 0.5 * (np.trace(r) - 1.0)
    return math.degrees(math.atan2(s, c))


def yaw_lead(times, pelvis_yaw, segment_yaw, taus=np.arange(-0.2, 1.5, 0.01)):
    """Both yaws unwrapped, radians, relative to their start. Returns (tau s, rms residual deg,
    largest lead deg in the turn's direction)."""
    t = np.asarray(times, float)
    pel = np.asarray(pelvis_yaw, float)
    seg = np.asarray(segment_yaw, float)
    errs = [np.sqrt(np.mean((np.interp(t + tau, t, pel) - seg) ** 2)) for tau in taus]
    k = int(np.argmin(errs))
    sign = 1.0 if pel[-1] >= 0.0 else -1.0
    return float(taus[k]), math.degrees(errs[k]), math.degrees(float(np.max(sign * (seg - pel))))
