#!/usr/bin/python3
"""The figures of `holostep figures`, checked against the data they draw.

--mode synthetic: a small synthetic corpus (tests/tools/synthetic_corpus.py), a scikit-learn QDA
  model of it (tests/tools/sklearn_qda_model.py), then `holostep figures` on the takes plus bad
  input (a take with a null field, a file that is not a take, a take whose name needs escaping and
  has no criteria file) and bad models (corrupt field, missing file, none given).
--mode epfl: the seed's subject-12 trials from ../shared/data, analysed at run time (nothing of
  them is written outside --work). Exits 77 (skip) when the data is absent, unless
  HOLOSTEP_REQUIRE_SHARED_DATA=1.

Each SVG must parse with xml.etree and rasterise with rsvg-convert to its own size, and its
content must match the take files read here independently: Voronoi cells = distinct targets of
the bin, each pixel of a map in the cell of its nearest target, cell colours and labels = step
counts / strategies, bar counts = left starts per bin / ring / side, markers = starting feet, QDA
contours where scikit-learn's own predict_proba equals 0.2 ... 0.8, footprints = stances,
criterion lines = the criteria CSV, the threshold where it belongs.
"""
import argparse
import glob
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
from sklearn.discriminant_analysis import QuadraticDiscriminantAnalysis

NS = "{http://www.w3.org/2000/svg}"
CENTRES = [0, 45, 90, 135, 180, -135, -90, -45]
RING_EDGES = [0.0, 0.038, 0.121, 0.218, 0.328]  # analysis/figures/figure_data.h
SIDE_CENTRE_BH = 0.025
MAX_REACH_BH = 1.0
LEVELS = [0.2, 0.4, 0.5, 0.6, 0.8]
THRESHOLD = 0.0002  # analysis/stance/stance_settings.h threshold_per480
COUNT_COLOURS = ["#F0F0F0", "#FDE725", "#B5DE2B", "#6ECE58", "#35B779", "#1F9E89", "#26828E",
                 "#31688E", "#3E4989", "#482878", "#440154"]
STRATEGY_COLOURS = {"line_of_sight": "#009E73", "shortest_path": "#E69F00", "other": "#8C8C8C"}

failures = []
stats = {"svg": 0, "png": 0, "cells": 0, "probes": 0, "contour_vertices": 0,
         "max_logit_error": 0.0, "criterion_points": 0, "footprints": 0}


def check(ok, message):
    if not ok:
        failures.append(message)
    return ok


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def gamma_bin(g):
    return int(math.floor((g + 22.5) / 45.0)) % 8


def load_takes(folder):
    takes = {}
    for f in sorted(glob.glob(os.path.join(folder, "*.take.json"))):
        try:
            d = json.load(open(f))
        except ValueError:
            continue
        if d.get("schema") != "holostep.take/1":
            continue
        stem = os.path.basename(f)[:-len(".take.json")]
        takes[stem] = d
    return takes


def xml_text(name):
    """A name as the SVG holds it: characters XML forbids are U+FFFD (svg_writer.h)."""
    return "".join("\ufffd" if ord(c) < 0x20 and c not in "\t\n\r" else c for c in name)


def usable(d):
    t = d["target"]
    if not isinstance(t.get("dx_bh"), (int, float)):
        return False
    ep = d.get("episode")
    return (d["starts_at_rest"] and d["ends_at_rest"] and d["starting_foot"] is not None
            and (ep is None or ep.get("in_range", True))
            and math.hypot(t["dx_bh"], t["dy_bh"]) <= MAX_REACH_BH)


def numbers(text):
    return [float(v) for v in text.split()]


class Area:
    """A panel's pixel box and data extent, from its data-box / data-extent attributes."""

    def __init__(self, el):
        self.x_lo, self.y_lo, self.x_hi, self.y_hi = numbers(el.get("data-extent"))
        self.left, self.top, self.width, self.height = numbers(el.get("data-box"))

    def px(self, x):
        return self.left + (x - self.x_lo) / (self.x_hi - self.x_lo) * self.width

    def py(self, y):
        return self.top + (self.y_hi - y) / (self.y_hi - self.y_lo) * self.height

    def data(self, px, py):
        return (self.x_lo + (px - self.left) / self.width * (self.x_hi - self.x_lo),
                self.y_hi - (py - self.top) / self.height * (self.y_hi - self.y_lo))


def points(el):
    return [tuple(float(v) for v in p.split(",")) for p in el.get("points").split()]


def polygon_area(pts):
    return 0.5 * abs(sum(pts[i][0] * pts[(i + 1) % len(pts)][1] -
                         pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts))))


def inside(pts, x, y):
    hit = False
    n = len(pts)
    for i in range(n):
        (x1, y1), (x2, y2) = pts[i], pts[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            hit = not hit
    return hit


def by_class(root, cls, tag=None):
    return [e for e in root.iter() if e.get("class") == cls and (tag is None or e.tag == NS + tag)]


def parse_svg(path):
    stats["svg"] += 1
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as e:
        check(False, "%s: not well-formed XML: %s" % (path, e))
        return None


def rasterise(svg_path, root, png_dir):
    png = os.path.join(png_dir, os.path.basename(svg_path)[:-4] + ".png")
    r = run(["rsvg-convert", "-o", png, svg_path])
    if not check(r.returncode == 0, "%s: rsvg-convert failed: %s" % (svg_path, r.stderr.strip())):
        return
    with open(png, "rb") as f:
        head = f.read(24)
    if not check(head[:8] == b"\x89PNG\r\n\x1a\n", "%s: rsvg-convert wrote no PNG" % svg_path):
        return
    w, h = struct.unpack(">II", head[16:24])
    want = (round(float(root.get("width"))), round(float(root.get("height"))))
    check((w, h) == want, "%s: PNG is %dx%d, the SVG %dx%d" % (svg_path, w, h, *want))
    stats["png"] += 1


# ---- population figures -------------------------------------------------------------------------

def check_voronoi_panels(path, root, episodes, kind):
    by_bin = {b: [e for e in episodes if e["bin"] == b] for b in range(8)}
    panels = by_class(root, "panel", "g")
    check(len(panels) == 8, "%s: %d panels, not 8" % (path, len(panels)))
    legend = {}
    for sw in by_class(root, "legend-swatch"):
        legend[sw.get("data-steps") or sw.get("data-strategy")] = sw
    rng = random.Random(5)
    for panel in panels:
        b = int(panel.get("data-bin"))
        eps = by_bin[b]
        where = "%s bin %d" % (path, b)
        check(int(panel.get("data-episodes")) == len(eps), where + ": data-episodes")
        cells = by_class(panel, "voronoi-cell", "polygon")
        # Distinct targets (repeated trials of one target share a cell).
        distinct = []
        for e in eps:
            if not any(abs(e["dx"] - d[0]) < 1e-7 and abs(e["dy"] - d[1]) < 1e-7 for d in distinct):
                distinct.append((e["dx"], e["dy"]))
        check(len(cells) == len(distinct),
              "%s: %d Voronoi cells for %d distinct targets" % (where, len(cells), len(distinct)))
        stats["cells"] += len(cells)
        seen = []
        area = Area(panel)
        total = 0.0
        sites = []
        for c in cells:
            names = c.get("data-takes").split(", ")
            seen += names
            mine = [e for e in eps if e["take"] in names]
            check(len(mine) == len(names), where + ": cell names unknown takes %s" % names)
            if not mine:
                continue
            check(all(abs(float(c.get("data-dx")) - e["dx"]) < 1e-4 and
                      abs(float(c.get("data-dy")) - e["dy"]) < 1e-4 for e in mine),
                  where + ": cell site is not its takes' target")
            if kind == "steps":
                counts = sorted(e["steps"] for e in mine)
                check(c.get("data-steps") == ",".join(map(str, counts)),
                      "%s: cell %s says %s steps, the takes %s" % (where, names, c.get("data-steps"), counts))
                colour = COUNT_COLOURS[min(counts[0], 10)]
                check(c.get("fill").upper() == colour,
                      "%s: cell of %d steps is %s, not %s" % (where, counts[0], c.get("fill"), colour))
                check(legend.get(str(counts[0])) is not None and
                      legend[str(counts[0])].get("fill").upper() == colour,
                      "%s: no legend swatch in the colour of %d steps" % (where, counts[0]))
            else:
                labels = [e["strategy"] for e in mine]
                check(c.get("data-strategy") == ",".join(labels), where + ": strategy labels")
                check(c.get("fill").upper() == STRATEGY_COLOURS[labels[0]], where + ": strategy colour")
            pts = points(c)
            total += polygon_area(pts)
            sites.append((float(c.get("data-dx")), float(c.get("data-dy")), pts))
        check(sorted(seen) == sorted(e["take"] for e in eps), where + ": cells do not hold each take once")
        if cells:
            box = area.width * area.height
            check(abs(total - box) < 2e-3 * box,
                  "%s: cells cover %.1f px^2 of the %.1f px^2 panel" % (where, total, box))
            # Every probed pixel lies in the cell of its nearest target (brute force here).
            for _ in range(300):
                x = area.left + rng.random() * area.width
                y = area.top + rng.random() * area.height
                dx, dy = area.data(x, y)
                d = sorted((math.hypot(dx - s[0], dy - s[1]), i) for i, s in enumerate(sites))
                # Skip pixels on a boundary (the next site within a pixel's worth).
                if len(d) > 1 and d[1][0] - d[0][0] < 2.0 * (area.x_hi - area.x_lo) / area.width:
                    continue
                stats["probes"] += 1
                check(inside(sites[d[0][1]][2], x, y),
                      "%s: pixel (%.1f, %.1f) is not in the cell of its nearest target" % (where, x, y))
        labels = sorted(t.text for t in by_class(panel, "cell-label", "text"))
        if kind == "steps":
            want = sorted("/".join(c.get("data-steps").split(",")) for c in cells)
            check(labels == want, where + ": cell labels %s, counts %s" % (labels[:5], want[:5]))
    if kind == "strategy":
        for s in ("line_of_sight", "shortest_path", "other"):
            n = sum(e["strategy"] == s for e in episodes)
            check(legend.get(s) is not None and int(legend[s].get("data-count")) == n,
                  "%s: legend count of %s" % (path, s))


def ring_of(dx, dy):
    r = math.hypot(dx, dy)
    k = 0
    while k + 1 < len(RING_EDGES) and r >= RING_EDGES[k + 1]:
        k += 1
    return k


def side_of(dx):
    return 0 if dx < -SIDE_CENTRE_BH else 2 if dx > SIDE_CENTRE_BH else 1


def check_left_foot(path, root, episodes):
    bars = by_class(root, "bar", "rect")
    by_bin = {}
    by_ring_side = {}
    for e in episodes:
        for key, table in (((e["bin"],), by_bin), ((ring_of(e["dx"], e["dy"]), side_of(e["dx"])), by_ring_side)):
            k, n = table.get(key, (0, 0))
            table[key] = (k + (e["foot"] == "left"), n + 1)
    drawn_bin = {}
    drawn_ring = {}
    for bar in bars:
        kn = (int(bar.get("data-left")), int(bar.get("data-n")))
        check(abs(float(bar.get("data-percent")) - 100.0 * kn[0] / kn[1]) < 1e-3, path + ": bar percent")
        if bar.get("data-bin") is not None:
            drawn_bin[(int(bar.get("data-bin")),)] = kn
        else:
            drawn_ring[(int(bar.get("data-ring")), int(bar.get("data-side")))] = kn
    check(drawn_bin == by_bin, "%s: per-bin bars %s, data %s" % (path, drawn_bin, by_bin))
    check(drawn_ring == by_ring_side, "%s: ring/side bars %s, data %s" % (path, drawn_ring, by_ring_side))


def logit_left(qda, x, y):
    p = qda.predict_proba(np.column_stack([x, y]))
    left = list(qda.classes_).index("left")
    pl = np.clip(p[:, left], 1e-300, 1.0)
    pr = np.clip(1.0 - p[:, left], 1e-300, 1.0)
    return np.log(pl) - np.log(pr)


def check_qda(path, root, episodes, model):
    bins = model["population"]["starting_foot"]["qda"]["bins"]
    reg = model["population"]["starting_foot"]["qda"]["reg_param"]
    for panel in by_class(root, "panel", "g"):
        b = int(panel.get("data-bin"))
        where = "%s bin %d" % (path, b)
        eps = [e for e in episodes if e["bin"] == b]
        marks = by_class(panel, "episode")
        check(len(marks) == len(eps), "%s: %d markers for %d episodes" % (where, len(marks), len(eps)))
        foot = {e["take"]: e["foot"] for e in eps}
        check(all(foot.get(m.get("data-take")) == m.get("data-foot") for m in marks),
              where + ": a marker's foot differs from its take's starting foot")
        fitted = bins[b]["fitted"]
        check(panel.get("data-qda") == ("fitted" if fitted else "not fitted"), where + ": data-qda")
        contours = by_class(panel, "qda-contour")
        if not fitted:
            check(not contours, where + ": contours drawn for a bin without QDA")
            continue
        # scikit-learn's own QDA of the same episodes (the model file holds its parameters).
        X = np.array([[e["dx"], e["dy"]] for e in eps])
        y = np.array([e["foot"] for e in eps])
        qda = QuadraticDiscriminantAnalysis(reg_param=reg).fit(X, y)
        area = Area(panel)
        gx, gy = np.meshgrid(np.linspace(area.x_lo, area.x_hi, 161), np.linspace(area.y_lo, area.y_hi, 161))
        field = logit_left(qda, gx.ravel(), gy.ravel())
        for p in LEVELS:
            target = math.log(p / (1 - p))
            lines = [c for c in contours if abs(float(c.get("data-p")) - p) < 1e-9]
            spans = field.min() < target < field.max()
            check(bool(lines) == spans,
                  "%s: level %.1f: %d lines, the QDA %s it" % (where, p, len(lines), "spans" if spans else "misses"))
            check(all(abs(float(c.get("data-logit")) - target) < 1e-5 for c in lines), where + ": data-logit")
            if not lines:
                continue
            pts = np.array([area.data(px, py) for c in lines for (px, py) in points(c)])
            err = np.abs(logit_left(qda, pts[:, 0], pts[:, 1]) - target)
            stats["contour_vertices"] += len(pts)
            stats["max_logit_error"] = max(stats["max_logit_error"], float(err.max()))
            check(err.max() < 0.05, "%s: level %.1f: a vertex where sklearn's logit is off by %.3f"
                  % (where, p, err.max()))
            check(any(abs(float(t.get("data-p")) - p) < 1e-9 for t in by_class(panel, "contour-label")),
                  "%s: level %.1f has no label" % (where, p))


# ---- per-take figures ---------------------------------------------------------------------------

def read_criteria(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            cells = dict(zip(header, line.strip().split(",")))
            rows.append((float(cells["time_s"]), float(cells["c_left"]), float(cells["c_right"])))
    return rows


def check_take(svg_path, root, take, criteria_path):
    where = svg_path
    stances = sorted(take["stances"], key=lambda s: s["start_s"])
    prints = by_class(root, "footprint", "polygon")
    stats["footprints"] += len(prints)
    check(len(prints) == len(stances), "%s: %d footprints for %d stances" % (where, len(prints), len(stances)))
    prints.sort(key=lambda p: int(p.get("data-index")))
    check([int(p.get("data-index")) for p in prints] == list(range(1, len(stances) + 1)), where + ": numbering")
    for p, s in zip(prints, stances):
        check(p.get("data-foot") == s["foot"], where + ": footprint %s foot" % p.get("data-index"))
        check(abs(float(p.get("data-x-m")) - s["x_m"]) < 1e-4 and abs(float(p.get("data-y-m")) - s["y_m"]) < 1e-4,
              where + ": footprint %s position" % p.get("data-index"))
    numbers_drawn = sorted(int(t.text) for t in by_class(root, "footprint-number", "text"))
    check(numbers_drawn == list(range(1, len(stances) + 1)), where + ": footprint numbers")
    check(len(by_class(root, "stance-bar", "rect")) == len(stances), where + ": stance bars")
    roles = sorted(g.get("data-role") for g in by_class(root, "pelvis", "g"))
    check(roles == ["goal", "start"], where + ": pelvis start and goal")
    crit = by_class(root, "criteria", "g")
    if not check(len(crit) == 1, where + ": no criteria panel"):
        return
    crit = crit[0]
    area = Area(crit)
    th = [l for l in by_class(crit, "threshold", "line")]
    check(len(th) == 1 and abs(float(th[0].get("data-value")) - THRESHOLD) < 1e-12 and
          abs(float(th[0].get("y1")) - area.py(THRESHOLD)) < 0.011, where + ": threshold line")
    if criteria_path is None:
        check(crit.get("data-available") == "no", where + ": criteria claimed without a file")
        notes = by_class(crit, "criteria-missing", "text")
        check(len(notes) == 1 and "absent" in notes[0].text and "--dump-criteria" in notes[0].text,
              where + ": the figure does not say the criteria file is absent")
        return
    check(crit.get("data-available") == "yes", where + ": criteria file not used")
    rows = read_criteria(criteria_path)
    offset = float(crit.get("data-time-offset-s"))
    check(abs(offset - take["analysed_frames"]["first"] / take["rate_hz"]) < 1e-6, where + ": time offset")
    for k, foot in ((1, "left"), (2, "right")):
        lines = [l for l in by_class(crit, "criterion") if l.get("data-foot") == foot]
        if not check(lines, "%s: no %s criterion line" % (where, foot)):
            continue
        if any(l.get("data-decimated") == "yes" for l in lines):
            continue
        drawn = [area.data(px, py) for l in lines for (px, py) in points(l)]
        want = [(r[0] + offset, r[k]) for r in rows if not math.isnan(r[k])]
        if not check(len(drawn) == len(want), "%s: %s line has %d points, the CSV %d"
                     % (where, foot, len(drawn), len(want))):
            continue
        tol_t = 0.011 * (area.x_hi - area.x_lo) / area.width
        tol_c = 0.011 * (area.y_hi - area.y_lo) / area.height
        bad = sum(abs(a[0] - b[0]) > tol_t or abs(a[1] - b[1]) > tol_c for a, b in zip(drawn, want))
        stats["criterion_points"] += len(drawn)
        check(bad == 0, "%s: %d of the %s criterion's points are not the CSV's" % (where, bad, foot))


# ---- driver ---------------------------------------------------------------------------------------

def check_outputs(out, take_dir, takes, model, png_dir, rasterise_takes=None):
    episodes = []
    for stem, d in takes.items():
        if usable(d):
            episodes.append({"take": xml_text(d["take"]), "dx": d["target"]["dx_bh"], "dy": d["target"]["dy_bh"],
                             "bin": gamma_bin(d["gamma_deg"]), "steps": d["step_count"],
                             "foot": d["starting_foot"], "strategy": d["strategy"]})
    os.makedirs(png_dir, exist_ok=True)
    checks = {"left_foot_percentage.svg": lambda p, r: check_left_foot(p, r, episodes),
              "step_count_voronoi.svg": lambda p, r: check_voronoi_panels(p, r, episodes, "steps"),
              "strategy_map.svg": lambda p, r: check_voronoi_panels(p, r, episodes, "strategy"),
              "starting_foot_qda.svg": lambda p, r: check_qda(p, r, episodes, model)}
    for name, fn in checks.items():
        path = os.path.join(out, name)
        if not check(os.path.exists(path), path + " was not written"):
            continue
        root = parse_svg(path)
        if root is not None:
            fn(path, root)
            rasterise(path, root, png_dir)
    for k, (stem, d) in enumerate(sorted(takes.items())):
        path = os.path.join(out, "takes", stem + ".svg")
        if not check(os.path.exists(path), path + " was not written"):
            continue
        root = parse_svg(path)
        if root is None:
            continue
        csv = os.path.join(take_dir, stem + ".criteria.csv")
        check_take(path, root, d, csv if os.path.exists(csv) else None)
        if rasterise_takes is None or k % rasterise_takes == 0:
            rasterise(path, root, png_dir)
    return episodes


def check_fit_model(args, work, takes_dir, takes):
    """`holostep fit` on the same takes (every target it may use): its plain QDA drawn, checked
    against scikit-learn refitted with the fit's own reg_param."""
    fit_path = os.path.join(work, "fit_model.json")
    r = run([args.holostep, "fit", takes_dir, "--out", fit_path, "--max-reach", str(MAX_REACH_BH),
             "--quiet"])
    if not check(r.returncode == 0, "holostep fit: exit %d: %s" % (r.returncode, r.stderr[-1000:])):
        return
    out = os.path.join(work, "figures_fit")
    r = run([args.holostep, "figures", takes_dir, "--model", fit_path, "--out", out, "--quiet",
             "--no-take-figures"])
    check(r.returncode == 0, "figures with the fitted model: exit %d: %s" % (r.returncode, r.stderr))
    episodes = [{"take": xml_text(d["take"]), "dx": d["target"]["dx_bh"], "dy": d["target"]["dy_bh"],
                 "bin": gamma_bin(d["gamma_deg"]), "foot": d["starting_foot"]}
                for d in takes.values() if usable(d)]
    path = os.path.join(out, "starting_foot_qda.svg")
    root = parse_svg(path)
    if root is not None:
        check_qda(path, root, episodes, json.load(open(fit_path)))


def synthetic(args):
    work = os.path.join(args.work, "synthetic")
    shutil.rmtree(work, ignore_errors=True)
    corpus = os.path.join(work, "corpus")
    tools = os.path.join(args.source, "tests", "tools")
    r = run([sys.executable, os.path.join(tools, "synthetic_corpus.py"), "--holostep", args.holostep,
             "--out", corpus, "--size", "small"])
    if not check(r.returncode == 0, "synthetic_corpus.py failed: " + r.stdout + r.stderr):
        return
    check_fit_model(args, work, os.path.join(corpus, "takes"), load_takes(os.path.join(corpus, "takes")))
    takes_dir = os.path.join(work, "takes")
    shutil.copytree(os.path.join(corpus, "takes"), takes_dir)
    stems = sorted(load_takes(takes_dir))
    # Bad input beside the good takes: a null field, not a take at all, a name that needs
    # escaping (and no criteria file beside it).
    broken = json.load(open(os.path.join(takes_dir, stems[0] + ".take.json")))
    broken["target"]["dx_bh"] = None
    json.dump(broken, open(os.path.join(takes_dir, "broken.take.json"), "w"))
    open(os.path.join(takes_dir, "notatake.take.json"), "w").write("{\"schema\": \"other/1\"}")
    weird_name = "a<b>&\"c'\x01 \u03b3"
    weird = json.load(open(os.path.join(takes_dir, stems[1] + ".take.json")))
    weird["take"] = weird_name
    json.dump(weird, open(os.path.join(takes_dir, "weird.take.json"), "w"))
    model_path = os.path.join(work, "model.json")
    r = run([sys.executable, os.path.join(tools, "sklearn_qda_model.py"), "--base",
             os.path.join(args.source, "runtime", "model", "default_model.json"), "--out", model_path,
             takes_dir])
    if not check(r.returncode == 0, "sklearn_qda_model.py failed: " + r.stderr):
        return
    model = json.load(open(model_path))
    out = os.path.join(work, "figures")
    r = run([args.holostep, "figures", takes_dir, "--model", model_path, "--out", out, "--quiet",
             "--label", "synthetic check"])
    check(r.returncode == 1, "figures with a bad take: exit %d, expected 1" % r.returncode)
    check("broken.take.json" in r.stderr and "target.dx_bh" in r.stderr,
          "the bad take is not reported with its path and field: " + r.stderr)
    check("notatake.take.json" in r.stderr and "schema" in r.stderr,
          "the non-take is not reported: " + r.stderr)
    takes = load_takes(takes_dir)
    takes.pop("broken", None)
    takes.pop("notatake", None)
    png_dir = os.path.join(work, "png")
    episodes = check_outputs(out, takes_dir, takes, model, png_dir, rasterise_takes=5)
    check(not os.path.exists(os.path.join(out, "takes", "broken.svg")), "a figure of the broken take")
    # The escaped name reads back as written, its control character replaced.
    weird_svg = os.path.join(out, "takes", "weird.svg")
    root = ET.parse(weird_svg).getroot()
    rasterise(weird_svg, root, png_dir)
    title = root.find(NS + "title").text
    check(title == "Take " + weird_name.replace("\x01", "\ufffd") + ": footprints and stance criteria",
          "escaped title reads back as %r" % title)
    drawn = len(os.listdir(os.path.join(out, "takes")))
    check(drawn == len(takes), "take figures: %d for %d takes" % (drawn, len(takes)))
    check(not [f for f in os.listdir(out) if ".tmp" in f or f.startswith(".")], "temporary files left")

    # Models: corrupt (a field), missing, none; and no usable take.
    bad_model = json.load(open(model_path))
    fitted = [i for i, b in enumerate(bad_model["population"]["starting_foot"]["qda"]["bins"]) if b["fitted"]]
    bad_model["population"]["starting_foot"]["qda"]["bins"][fitted[0]]["classes"][0]["scalings"][0] = -1.0
    bad_path = os.path.join(work, "bad_model.json")
    json.dump(bad_model, open(bad_path, "w"))
    field = "population.starting_foot.qda.bins[%d].classes[0].scalings" % fitted[0]
    for cmd, what, needle in (
            (["--model", bad_path], "corrupt model", field),
            (["--model", os.path.join(work, "nope.json")], "missing model", "nope.json"),
            ([], "no model", "--model")):
        r = run([args.holostep, "figures", takes_dir, "--out", os.path.join(work, "x"), *cmd])
        check(r.returncode == 2 and needle in r.stderr,
              "%s: exit %d, stderr %r (expected 2 naming %s)" % (what, r.returncode, r.stderr, needle))
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    r = run([args.holostep, "figures", empty, "--model", model_path, "--out", os.path.join(work, "y")])
    check(r.returncode == 2, "no take files: exit %d, expected 2" % r.returncode)
    return episodes


def epfl(args):
    data = os.path.join(args.data, "epfl-stepping-subject12")
    trials = sorted(glob.glob(os.path.join(data, "[0-9]*.c3d")))
    if not trials:
        if os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1":
            print("check_figures: missing shared data %s (HOLOSTEP_REQUIRE_SHARED_DATA=1)" % data)
            return None
        print("check_figures: shared data not present: %s (skipped)" % data)
        sys.exit(77)
    work = os.path.join(args.work, "epfl")
    shutil.rmtree(work, ignore_errors=True)
    takes_dir = os.path.join(work, "takes")
    r = run([args.holostep, "analyze", *trials, "--out", takes_dir, "--dump-criteria", "--quiet"])
    check(r.returncode == 0, "analyze failed: " + r.stderr[-2000:])
    model_path = os.path.join(work, "model.json")
    r = run([sys.executable, os.path.join(args.source, "tests", "tools", "sklearn_qda_model.py"),
             "--base", os.path.join(args.source, "runtime", "model", "default_model.json"),
             "--out", model_path, takes_dir])
    if not check(r.returncode == 0, "sklearn_qda_model.py failed: " + r.stderr):
        return None
    out = os.path.join(work, "figures")
    r = run([args.holostep, "figures", takes_dir, "--model", model_path, "--out", out, "--quiet",
             "--label", "EPFL subject 12"])
    check(r.returncode == 0, "figures on the EPFL takes: exit %d: %s" % (r.returncode, r.stderr[-2000:]))
    takes = load_takes(takes_dir)
    check(len(takes) == len(trials), "%d take files for %d trials" % (len(takes), len(trials)))
    check_fit_model(args, work, takes_dir, takes)
    # Every take figure is checked; one in ten is rasterised (the population figures always).
    return check_outputs(out, takes_dir, takes, json.load(open(model_path)), os.path.join(work, "png"),
                         rasterise_takes=10)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--mode", choices=["synthetic", "epfl"], required=True)
    ap.add_argument("--data", default="")
    args = ap.parse_args()
    if shutil.which("rsvg-convert") is None:
        print("check_figures: rsvg-convert is missing (Debian librsvg2-bin, scripts/install-deps.sh)")
        return 1
    episodes = synthetic(args) if args.mode == "synthetic" else epfl(args)
    if episodes is None and not failures:
        failures.append("no data checked")
    print("check_figures %s: %d episodes; %d SVG parsed, %d rasterised; %d Voronoi cells, %d pixels "
          "probed for their nearest target; %d QDA contour vertices, max |logit - level| %.4f; %d "
          "footprints; %d criterion points matched" % (
              args.mode, len(episodes or []), stats["svg"], stats["png"], stats["cells"], stats["probes"],
              stats["contour_vertices"], stats["max_logit_error"], stats["footprints"],
              stats["criterion_points"]))
    for f in failures[:40]:
        print("FAIL: " + f)
    if len(failures) > 40:
        print("... and %d more failures" % (len(failures) - 40))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
