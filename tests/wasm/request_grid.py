"""The plan requests the module is checked on (docs/formats.md "Plan request JSON"): goals from
0.05 to 0.75 m in eight bearings and seven turns, every forced foot, strategy and several step
counts in turn, a turned start away from the origin, other body heights, the rule-only
placement, drawn variability, and a few requests the planner must refuse (too far, a bad key)."""
import math

DISTANCES_M = (0.05, 0.2, 0.35, 0.5, 0.75)
BEARINGS_DEG = tuple(range(0, 360, 45))
GAMMAS_DEG = (-150, -90, -30, 0, 45, 120, 180)
FEET = ("auto", "left", "right")
STRATEGIES = ("auto", "line_of_sight", "shortest_path")
STEPS = ("auto", "auto", 2, "auto", 4, "auto", 3)


def grid_requests():
    requests = []
    k = 0
    for d in DISTANCES_M:
        for bearing in BEARINGS_DEG:
            for gamma in GAMMAS_DEG:
                b = math.radians(bearing)
                r = {"to": [round(d * math.sin(b), 4), round(d * math.cos(b), 4), gamma]}
                if k % 3:
                    r["foot"] = FEET[k % 3]
                if k % 5 in (1, 3):
                    r["strategy"] = STRATEGIES[1 + (k // 5) % 2]
                if STEPS[k % 7] != "auto":
                    r["steps"] = STEPS[k % 7]
                if k % 11 == 4:
                    r["from"] = {"pelvis": [1.5, -2.0, 34.4], "left": [1.33, -1.77, 41.8],
                                 "right": [1.55, -1.62, 27.0]}
                if k % 13 == 6:
                    r["body_height_m"] = 1.58 if k % 2 else 1.93
                if k % 17 == 8:
                    r["placement"] = "rule"
                if k % 9 == 2:
                    r["variability"] = 0.5
                    r["seed"] = k
                requests.append(r)
                k += 1
    requests += [
        {"to": [3.0, 2.0, 0]},                 # beyond any repositioning: refused
        {"to": [0.2, 0.1, 30], "walk": True},  # an unknown key: refused
        {"to_world": [0.4, -0.3, -60], "steps": 0},
    ]
    return requests
