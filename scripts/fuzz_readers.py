#!/usr/bin/env python3
"""Mutation fuzzing of the capture readers through the CLI (run it on a sanitizer build).

Writes mutated copies of real captures (truncations, byte flips, odd numbers, lost and doubled
lines, huge counts) and runs `holostep inspect` and `holostep analyze` on them in batches. A run
fails when a process dies on a signal, exits with a status other than 0/1, or prints a sanitizer
report; bad input must end as a named error (exit status 1), never as a crash.

  scripts/fuzz_readers.py --bin BUILD/bin/holostep [--seeds FILE...] [--data DIR] [--synthetic]
                          [--cases 2000] [--seed 1] [--keep DIR]

--synthetic makes its own seeds (a `holostep synth` C3D, its TRC from `holostep convert`, and a small
BVH written here), so it needs no data; --data adds real takes from ../shared/data (absent: exit 77,
or 1 when HOLOSTEP_REQUIRE_SHARED_DATA=1). CTest runs both (Robustness.MutatedCapturesNeverCrash).
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ODD_NUMBERS = [b"nan", b"NaN", b"inf", b"-inf", b"1e309", b"-1e309", b"1e-400", b"1e", b"-",
               b".", b"+", b"1.2.3", b"--1", b"0x10", b"+5", b"99999999999999999999999999",
               b"0.00000000000000000000000000001", b"1" * 400, b"-0", b"1e+", b"e5", b""]
ODD_COUNTS = [b"0", b"-1", b"99999999", b"4294967297", b"18446744073709551617", b"1e3", b"2.5"]
NUMBER = re.compile(rb"[-+]?\d+(\.\d*)?([eE][-+]?\d+)?")


def mutate_text(data, rng):
    kind = rng.randrange(8)
    if kind == 0 or len(data) < 16:  # truncate
        return data[:rng.randrange(len(data) + 1)], "truncate"
    if kind == 1:  # flip bytes
        b = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] = rng.choice(b"0123456789-+.eE \t\r\nnaXZ{}:\x00\xff")
        return bytes(b), "flip"
    numbers = [m.span() for m in NUMBER.finditer(data, 0, min(len(data), 1 << 20))]
    if kind in (2, 3) and numbers:  # odd number / odd count in place of a number
        s, e = rng.choice(numbers[:400] if kind == 3 else numbers)
        repl = rng.choice(ODD_COUNTS if kind == 3 else ODD_NUMBERS)
        return data[:s] + repl + data[e:], "number"
    lines = data.split(b"\n")
    if kind == 4 and len(lines) > 2:  # lose a line
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i] + lines[i + 1:]), "drop-line"
    if kind == 5 and len(lines) > 2:  # double a line, or split one
        i = rng.randrange(len(lines))
        if rng.random() < 0.5:
            return b"\n".join(lines[:i + 1] + lines[i:]), "dup-line"
        cut = rng.randrange(len(lines[i]) + 1)
        return b"\n".join(lines[:i] + [lines[i][:cut], lines[i][cut:]] + lines[i + 1:]), "split"
    if kind == 6:  # line endings
        return data.replace(b"\n", rng.choice([b"\r\n", b"\r", b"\n\n"])), "eol"
    # a token deleted from a header line
    i = rng.randrange(min(len(lines), 200))
    words = lines[i].split()
    if words:
        del words[rng.randrange(len(words))]
    lines[i] = b" ".join(words)
    return b"\n".join(lines), "drop-token"


def mutate_binary(data, rng):
    kind = rng.randrange(5)
    b = bytearray(data)
    if kind == 0:
        return bytes(b[:rng.randrange(len(b) + 1)]), "truncate"
    if kind == 1:  # header and parameter section (first blocks) are the fragile part
        for _ in range(rng.randint(1, 6)):
            b[rng.randrange(min(len(b), 512 * rng.choice([1, 4, 16])))] = rng.randrange(256)
        return bytes(b), "flip-head"
    if kind == 2:
        for _ in range(rng.randint(1, 16)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), "flip"
    if kind == 3:  # extreme 16-bit words
        for _ in range(rng.randint(1, 4)):
            at = rng.randrange(len(b) - 1) & ~1
            b[at:at + 2] = rng.choice([b"\xff\x7f", b"\x00\x80", b"\x00\x00", b"\xff\xff"])
        return bytes(b), "word"
    for _ in range(rng.randint(1, 8)):  # NaN / inf / huge floats
        at = rng.randrange(len(b) - 3) & ~3
        b[at:at + 4] = rng.choice([b"\x00\x00\xc0\x7f", b"\x00\x00\x80\x7f", b"\xff\xff\x7f\x7f",
                                   b"\x00\x00\x80\xff"])
    return bytes(b), "float"


# Small real-format takes of each reader: the C3D writers' integer and float storage, plates and
# analog channels, TRC, a CMU-style and a Bandai-style BVH, a GRF table.
DATA_SEEDS = ["c3d-org-samples/Sample02_dec_real.c3d", "c3d-org-samples/Sample02_pc_int.c3d",
              "btkdata-c3d/sub_labels.c3d", "opensim-core-gait/subject01_walk1.trc",
              "opensim-core-gait/subject01_walk1_grf.mot",
              "bandai-namco-motion-nc/dataset-1_walk-back_normal_001.bvh",
              "100style-transitions/Neutral_TR1.bvh"]


def small_bvh(frames=90, rate=60.0):
    """A two-leg skeleton walking in place: every BVH construct the analysis reads."""
    def joint(name, offset, depth, children):
        pad = "  " * depth
        text = (f"{pad}JOINT {name}\n{pad}{{\n{pad}  OFFSET {offset}\n"
                f"{pad}  CHANNELS 3 Zrotation Xrotation Yrotation\n")
        return text + children + f"{pad}}}\n"

    def leg(side, x):
        end = "      " + "  " * 3 + "End Site\n" + "  " * 5 + "{\n" + "  " * 6 + \
            "OFFSET 0 0 5\n" + "  " * 5 + "}\n"
        toe = joint(f"{side}ToeBase", "0 -4 12", 4, end)
        foot = joint(f"{side}Foot", "0 -42 0", 3, toe)
        knee = joint(f"{side}Leg", "0 -40 0", 2, foot)
        return joint(f"{side}UpLeg", f"{x} -5 0", 1, knee)

    head = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 90 0\n"
            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n")
    text = head + leg("Left", 9) + leg("Right", -9) + "}\n"
    text += f"MOTION\nFrames: {frames}\nFrame Time: {1.0 / rate:.7f}\n"
    rng = random.Random(3)
    for f in range(frames):
        row = [0.0, 90.0, 0.2 * f] + [0.0] * 3
        for _ in range(8):
            row += [round(rng.uniform(-20, 20), 4) for _ in range(3)]
        text += " ".join(f"{v:.4f}" for v in row) + "\n"
    return text.encode()


def synthetic_seeds(holostep, work):
    c3d = os.path.join(work, "seed-synth.c3d")
    trc = os.path.join(work, "seed-synth.trc")
    bvh = os.path.join(work, "seed-synth.bvh")
    for cmd in ([holostep, "synth", "--out", c3d, "--rate", "120", "--noise-mm", "0.5"],
                [holostep, "convert", c3d, trc]):
        subprocess.run(cmd, check=True, capture_output=True)
    with open(bvh, "wb") as f:
        f.write(small_bvh())
    return [c3d, trc, bvh]


# Plan requests every option of holostep_plan_json appears in (docs/c-api.md).
PLAN_REQUEST_SEEDS = [
    b'{"to": [0.3, 0.2, 90]}',
    b'{"to": [-0.25, 0.1, -135], "foot": "right", "strategy": "line_of_sight", '
    b'"body_height_m": 1.62}',
    b'{"to": [0, 0.4, 180], "steps": 5, "seed": 42, "variability": 0.8, "placement": "rule"}',
    b'{"to_world": [1.2, 3.1, 30], "from": {"pelvis": [1, 3, 0], "left": [0.88, 3, 0], '
    b'"right": [1.12, 3, 0]}, "subject": "population", "foot": "auto", "steps": "auto"}',
    b'{"to": [0.1, -0.3, 45], "strategy": "shortest_path", "seed": 18446744073709551615}',
]


def fuzz_plan_requests(driver, cases, rng, batch_size, keep):
    """Mutated requests through holostep_plan_json: a status or a plan, never a crash."""
    work = tempfile.mkdtemp(prefix="holostep-fuzz-plan-")
    failures, done = 0, 0
    outcomes = {}
    while done < cases:
        batch = []
        for i in range(min(batch_size, cases - done)):
            data = rng.choice(PLAN_REQUEST_SEEDS)
            for _ in range(rng.randint(1, 3)):
                data, _kind = mutate_text(data, rng)
            path = os.path.join(work, f"request{done + i:06d}.json")
            with open(path, "wb") as f:
                f.write(data)
            batch.append(path)
        done += len(batch)
        bad, rc, err, out = run([driver] + batch, with_stdout=True)
        for line in out.splitlines():  # "FILE: ok, N bytes" or "FILE: <status name>"
            status = line.rsplit(": ", 1)[-1].split(",")[0]
            outcomes[status] = outcomes.get(status, 0) + 1
        if bad:
            found = 0
            for f in batch:
                b1, rc1, err1 = run([driver, f])[:3]
                if b1:
                    found += 1
                    print(f"FAIL rc={rc1} {f}\n{err1[-2000:]}", flush=True)
                    if keep:
                        os.makedirs(keep, exist_ok=True)
                        shutil.copy(f, keep)
            failures += max(found, 1)
        for f in batch:
            os.remove(f)
    shutil.rmtree(work, ignore_errors=True)
    print(f"{done} mutated plan requests "
          f"({', '.join(f'{k} {v}' for k, v in sorted(outcomes.items()))}): {failures} failures")
    return 1 if failures else 0


def run(cmd, with_stdout=False):
    p = subprocess.run(cmd, capture_output=True, timeout=600)
    err = p.stderr.decode(errors="replace")
    bad = p.returncode not in (0, 1) or "Sanitizer" in err or "runtime error" in err
    if with_stdout:
        return bad, p.returncode, err, p.stdout.decode(errors="replace")
    return bad, p.returncode, err


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", help="the holostep CLI (capture readers)")
    ap.add_argument("--plan-json", help="plan request mode: the holostep_plan_json driver")
    ap.add_argument("--seeds", nargs="+", default=[])
    ap.add_argument("--data", default=None, help="shared data directory: adds its small takes")
    ap.add_argument("--synthetic", action="store_true", help="add seeds made here")
    ap.add_argument("--cases", type=int, default=2000)
    ap.add_argument("--batch", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", default=None, help="directory for the files that failed")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    if args.plan_json:
        return fuzz_plan_requests(args.plan_json, args.cases, rng, args.batch, args.keep)
    if not args.bin:
        ap.error("--bin is required (or --plan-json)")
    work = tempfile.mkdtemp(prefix="holostep-fuzz-")
    paths = list(args.seeds)
    if args.data is not None:
        wanted = [os.path.join(args.data, rel) for rel in DATA_SEEDS]
        missing = [p for p in wanted if not os.path.isfile(p)]
        if missing:
            required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
            print(f"shared data missing: {', '.join(missing)}" +
                  ("" if required else " (skipped; HOLOSTEP_REQUIRE_SHARED_DATA=1 makes it fail)"),
                  file=sys.stderr)
            if required or not args.synthetic:
                shutil.rmtree(work, ignore_errors=True)
                return 1 if required else 77
        else:
            paths += wanted
    if args.synthetic:
        paths += synthetic_seeds(args.bin, work)
    if not paths:
        ap.error("no seeds: give --seeds, --data or --synthetic")
    seeds = [(p, open(p, "rb").read()) for p in paths]
    for p, data in seeds:  # every seed itself must read cleanly
        bad, rc, err = run([args.bin, "inspect", p])
        if bad or rc != 0:
            print(f"seed {p} does not read (rc {rc}):\n{err[-2000:]}")
            shutil.rmtree(work, ignore_errors=True)
            return 1
    failures = 0
    kinds = {}
    done = 0
    while done < args.cases:
        batch = []
        for i in range(min(args.batch, args.cases - done)):
            path, data = rng.choice(seeds)
            ext = os.path.splitext(path)[1].lower()
            mutated, kind = (mutate_binary if ext == ".c3d" else mutate_text)(data, rng)
            kinds[kind] = kinds.get(kind, 0) + 1
            out = os.path.join(work, f"case{done + i:06d}{ext}")
            with open(out, "wb") as f:
                f.write(mutated)
            batch.append(out)
        done += len(batch)
        for cmd in ([args.bin, "inspect"] + batch,
                    [args.bin, "analyze", "--quiet", "--out", os.path.join(work, "out")] + batch):
            bad, rc, err = run(cmd)
            if not bad:
                continue
            # Find the culprit one file at a time. A batch that fails while no file alone does
            # still counts: the failure is real even if it needs the batch to show.
            found = 0
            for f in batch:
                one = cmd[:-len(batch)] + [f]
                b1, rc1, err1 = run(one)
                if b1:
                    found += 1
                    print(f"FAIL rc={rc1} {' '.join(one[:2])} {f}\n{err1[-2000:]}", flush=True)
                    if args.keep:
                        os.makedirs(args.keep, exist_ok=True)
                        shutil.copy(f, args.keep)
            failures += max(found, 1)
            if found == 0:
                print(f"FAIL rc={rc} {' '.join(cmd[:2])} on a batch of {len(batch)}, no file alone:"
                      f"\n{err[-2000:]}", flush=True)
        for f in batch:
            os.remove(f)
        print(f"{done}/{args.cases} cases, {failures} failures", file=sys.stderr, flush=True)
    shutil.rmtree(work, ignore_errors=True)
    print(f"{done} cases ({', '.join(f'{k} {v}' for k, v in sorted(kinds.items()))}): "
          f"{failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
