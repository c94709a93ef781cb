#!/usr/bin/python3
"""HoloStep against the SciPy peer, per take, read -> all results: the table of docs/performance.md.

Usage: /usr/bin/python3 bench/python/speed_table.py [--bench build/bin/analyze_bench]
           [--data ../shared/data] [--repeat 10] [--repetitions 7]

HoloStep side: `analyze_bench` (Google Benchmark, in-process, what `holostep analyze` reads and its
batch heap policy), median CPU time of --repetitions repetitions on one thread, and the median wall
time with a helper thread (analyze_2threads/: what `holostep analyze` does for a lone take when a
second core is free; takes under 8,000 frames x foot markers stay on one thread). Peer side: `run_peer.py`, best CPU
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
    ("sub_labels", "btkdata-c3d/sub_labels.c3d"),
    ("walking2", "opensim-core-gait/walking2.c3d"),
    ("subject01_walk1", "opensim-core-gait/subject01_walk1.trc"),
    ("101", "epfl-stepping-subject12/101.c3d"),
    ("171", "epfl-stepping-subject12/171.c3d"),
    ("313", "epfl-stepping-subject12/313.c3d"),
    ("131_02", "cmu-stepping/131_02.bvh"),  # skeletons: bvh_numpy.py + skeleton_peer.py
    ("Neutral_TR1", "100style-transitions/Neutral_TR1.bvh"),
    ("dataset-1_walk_normal_001", "bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh"),
]
SIXTY = ("synthetic_60s_480hz", os.path.join(tempfile.gettempdir(), "holostep_bench_60s_480hz.c3d"))


def holostep_ms(bench, repetitions):
    out = subprocess.run(
        # Warm-up and interleaved repetitions: on this shared VM the first benchmark of a run and
    # slow stretches of the machine otherwise land on one take.
    [bench, "--benchmark_filter=^analyze(_2threads)?/", "--benchmark_min_time=0.3",
     "--benchmark_min_warmup_time=0.2", "--benchmark_enable_random_interleaving=true",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    one, two = {}, {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        group, name = b["run_name"].split("/")[:2]
        scale = {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
        if group == "analyze":
            one[name] = b["cpu_time"] * scale
        elif group == "analyze_2threads":
            two[name] = b["real_time"] * scale
    return one, two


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
    ap.add_argument("--repetitions", type=int, default=7)
    args = ap.parse_args()
    hs, hs2 = holostep_ms(args.bench, args.repetitions)  # also writes the 60 s take if missing
    takes = [(name, os.path.join(args.data, rel)) for name, rel in TAKES]
    takes = [(n, p) for n, p in takes if os.path.exists(p)]
    if os.path.exists(SIXTY[1]):
        takes.append(SIXTY)
    files = [p for _, p in takes]
    default = peer_ms(files, args.repeat, False)
    tuned = peer_ms(files, args.repeat, True)
    print("| take | HoloStep ms, 1 thread (CPU) | 2 threads (wall) | peer ms (default / same heap)"
          " | ratio, 1 thread | ratio, 2 threads |")
    print("|---|---|---|---|---|---|")
    worst1 = worst2 = float("inf")
    for name, path in takes:
        take = os.path.splitext(os.path.basename(path))[0]
        h1, h2 = hs.get(name, float("nan")), hs2.get(name, float("nan"))
        p = min(default[take], tuned[take])
        r1, r2 = p / h1, p / h2
        worst1, worst2 = min(worst1, r1), min(worst2, r2)
        print(f"| {name} | {h1:.3f} | {h2:.3f} | {default[take]:.1f} / {tuned[take]:.1f} "
              f"| **{r1:.1f}x** | **{r2:.1f}x** |")
    print(f"\nlowest ratio {worst1:.1f}x on one thread, {worst2:.1f}x on two (target 50x)")


if __name__ == "__main__":
    main()
