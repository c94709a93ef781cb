#!/usr/bin/python3
"""HoloStep against the SciPy peer, per take, read -> all results: the table of docs/performance.md.

Usage: /usr/bin/python3 bench/python/speed_table.py [--bench build/bin/analyze_bench]
           [--data ../shared/data] [--repeat 10] [--repetitions 5]

HoloStep side: `analyze_bench` (Google Benchmark, in-process, what `holostep analyze` reads and its
batch heap policy), median CPU time of --repetitions repetitions. Peer side: `run_peer.py`, best CPU
time of --repeat runs, once with glibc's default heap and once with the same heap policy as
HoloStep's (GLIBC_TUNABLES, fair to numpy, which allocates the same way); the ratio uses the
faster of the two. Both sides run one after the other on the same files, so they see the same
machine state as far as that can be had on a shared VM (wall times here swing by up to 30 %).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SAME_HEAP = "glibc.malloc.trim_threshold=268435456:glibc.malloc.mmap_threshold=33554432"
TAKES = [
    ("FunctionalWalk", "btkdata-c3d/FunctionalWalk.c3d"),
    ("PiG_Motion-FlatFoot-Full", "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d"),
    ("walking2", "opensim-core-gait/walking2.c3d"),
    ("101", "epfl-stepping-subject12/101.c3d"),
    ("171", "epfl-stepping-subject12/171.c3d"),
    ("313", "epfl-stepping-subject12/313.c3d"),
]
SIXTY = ("synthetic_60s_480hz", os.path.join(tempfile.gettempdir(), "holostep_bench_60s_480hz.c3d"))


def holostep_ms(bench, repetitions):
    out = subprocess.run(
        [bench, "--benchmark_filter=^analyze/", "--benchmark_min_time=0.3",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    ms = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            name = b["run_name"].split("/", 1)[1]
            scale = {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
            ms[name] = b["cpu_time"] * scale
    return ms


def peer_ms(files, repeat, same_heap):
    env = dict(os.environ)
    if same_heap:
        env["GLIBC_TUNABLES"] = SAME_HEAP
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, os.path.join(HERE, "run_peer.py"), *files, "--out", out,
                        "--repeat", str(repeat), "--quiet"], check=True, env=env)
        ms = {}
        for f in files:
            take = os.path.splitext(os.path.basename(f))[0]
            with open(os.path.join(out, take + ".peer.json")) as fh:
                ms[take] = 1e3 * json.load(fh)["cpu_time_s"]
        return ms


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "bin", "analyze_bench"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--repetitions", type=int, default=5)
    args = ap.parse_args()
    hs = holostep_ms(args.bench, args.repetitions)  # also writes the 60 s take when it is missing
    takes = [(name, os.path.join(args.data, rel)) for name, rel in TAKES]
    takes = [(n, p) for n, p in takes if os.path.exists(p)]
    if os.path.exists(SIXTY[1]):
        takes.append(SIXTY)
    files = [p for _, p in takes]
    default = peer_ms(files, args.repeat, False)
    tuned = peer_ms(files, args.repeat, True)
    print("| take | HoloStep ms | peer ms (default / same heap) | ratio |")
    print("|---|---|---|---|")
    worst = None
    for name, path in takes:
        take = os.path.splitext(os.path.basename(path))[0]
        h = hs.get(name)
        p = min(default[take], tuned[take])
        ratio = p / h if h else float("nan")
        worst = ratio if worst is None else min(worst, ratio)
        print(f"| {name} | {h:.3f} | {default[take]:.1f} / {tuned[take]:.1f} | **{ratio:.1f}x** |")
    print(f"\nlowest ratio {worst:.1f}x (target 50x)")


if __name__ == "__main__":
    main()
