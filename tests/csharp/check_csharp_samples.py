#!/usr/bin/env python3
"""The C# samples (samples/csharp) against the C side, one mono process per case.

--case plan: holostep-plan-cs.exe on a grid of requests (forced feet, strategies, step counts,
  placements, distances, turns, body heights, seeds, world-frame goals with a start, and two the
  planner refuses) in ONE mono run gives the bytes of ONE `holostep plan --request` run on the
  same files: every plan byte for byte, every refusal reported on stderr with the CLI's reason and
  no plan; single requests give the single CLI answer; malformed requests (not JSON, a bad field, a
  NUL byte, a missing file) exit 1 with the library's message on stderr and print nothing.
--case agents: holostep-agents-cs.exe with a batch of agents (one mono run, posed together on two
  threads) prints the ankle positions the C client (samples/c_api) prints for each request alone,
  equal as float32 numbers; and docs/c-api.md's C# snippets are the sample's code and the Unity
  component (samples/csharp/unity/HoloStepStepper.cs).

  check_csharp_samples.py --case plan --mono MONO --bin BUILD/bin --work DIR
  check_csharp_samples.py --case agents --mono MONO --bin BUILD/bin --source SOURCE_DIR
"""
import argparse
import json
import os
import re
import struct
import subprocess
import sys
import tempfile

FAILED = []


def expect(ok, what):
    if not ok:
        FAILED.append(what)
        print(f"FAILED: {what}", file=sys.stderr)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, timeout=300)


def grid():
    """A few dozen requests: every option of the request JSON, crossed deterministically."""
    points = [(0.3, 0.2), (0.0, 0.4), (-0.25, 0.1), (0.1, -0.3), (0.6, 0.0), (0.0, 0.0)]
    gammas = [0, 45, 90, 135, 180, -60, -120]
    feet = ["auto", "left", "right"]
    steps = ["auto", 2, 3, 4, "auto", 5]
    strategies = ["auto", "line_of_sight", "shortest_path"]
    requests = []
    for i in range(36):
        dx, dy = points[i % len(points)]
        r = {"to": [dx, dy, gammas[i % len(gammas)]], "foot": feet[i % 3],
             "steps": steps[i % len(steps)], "strategy": strategies[(i // 3) % 3],
             "placement": ["auto", "rule"][(i // 2) % 2]}
        if i % 5 == 4:
            r.update({"body_height_m": 1.6, "seed": i, "variability": 0.5})
        if i % 7 == 6:  # a world-frame goal from a start somewhere else
            del r["to"]
            r["from"] = {"pelvis": [1.0, 2.0, 30.0], "left": [0.9, 1.95, 30.0],
                         "right": [1.1, 2.05, 30.0]}
            r["to_world"] = [1.0 + dx, 2.0 + dy, 30.0 + gammas[i % len(gammas)]]
        requests.append(r)
    requests.append({"to": [5.0, 0.0, 0.0]})                               # goal too far
    requests.append({"to": [0.3, 0.2, 90.0], "body_height_m": 0.2})        # implausible
    return requests


def case_plan(args):
    plan_cs = [args.mono, os.path.join(args.bin, "holostep-plan-cs.exe")]
    holostep = os.path.join(args.bin, "holostep")
    os.makedirs(args.work, exist_ok=True)
    work = tempfile.mkdtemp(prefix="plan-cs-", dir=args.work)
    paths = []
    for i, r in enumerate(grid()):
        p = os.path.join(work, f"request{i:02d}.json")
        with open(p, "w") as f:
            json.dump(r, f)
        paths.append(p)

    cli = run([holostep, "plan", "--request"] + paths)
    cs = run(plan_cs + paths)
    lines = cli.stdout.decode().splitlines(keepends=True)
    expect(len(lines) == len(paths), f"the CLI answers every request ({len(lines)} lines)")
    plans, refused = [], {}
    for path, line in zip(paths, lines):
        d = json.loads(line)
        if d.get("schema") == "holostep.plan-error/1":
            refused[path] = d["error"]
        else:
            plans.append(line)
    expect(len(plans) >= 30 and len(refused) == 2,
           f"the grid: {len(plans)} plans, {len(refused)} refusals (30+ and 2 expected)")
    expect(cs.stdout == "".join(plans).encode(),
           f"holostep-plan-cs prints the CLI's {len(plans)} plans byte for byte")
    if cs.stdout != "".join(plans).encode():
        got = cs.stdout.decode().splitlines(keepends=True)
        for k, (a, b) in enumerate(zip(got, plans)):
            if a != b:
                print(f"first difference in plan {k}:\n  C#:  {a[:300]}\n  CLI: {b[:300]}",
                      file=sys.stderr)
                break
    expect(cs.returncode == 1 and cli.returncode == 1, "both exit 1 when a request is refused")
    err = cs.stderr.decode()
    for path, reason in refused.items():
        expect(f"holostep-plan-cs: {path}: " in err and reason in err,
               f"the refusal of {os.path.basename(path)} is reported with the CLI's reason "
               f"'{reason}'")
    kinds = {tuple(sorted(r)) for r in grid()}
    print(f"plan grid: {len(plans)} plans byte-identical to `holostep plan --request` "
          f"({len(cs.stdout)} bytes), {len(refused)} refusals reported, {len(kinds)} key sets")

    # One request, one plan: the spec's own command.
    for p in (paths[0], paths[20]):
        cs_one = run(plan_cs + [p])
        cli_one = run([holostep, "plan", "--request", p])
        expect(cs_one.returncode == 0 and cs_one.stdout == cli_one.stdout and
               cs_one.stderr == b"" and cs_one.stdout.count(b"\n") == 1,
               f"{os.path.basename(p)} alone: the CLI's bytes, nothing on stderr, exit 0")

    # Malformed or impossible requests: exit 1, the library's message, no plan.
    bad = {
        "notjson.json": (b'{"to": [0.3,', "not JSON"),
        "badfield.json": (b'{"to": [0.3, 0.2, 90], "steps": "many"}',
                          'steps: expected "auto" or an integer 0..16'),
        "unknown.json": (b'{"to": [0.3, 0.2, 90], "speed": 2}', "speed"),
        "far.json": (b'{"to": [5, 0, 0]}', "goal_too_far"),
        "nul.json": (b'{"to": [0.3, 0.2, 90]}\x00{', "NUL byte at offset 22"),
    }
    for name, (text, reason) in bad.items():
        p = os.path.join(work, name)
        with open(p, "wb") as f:
            f.write(text)
        r = run(plan_cs + [p])
        e = r.stderr.decode()
        expect(r.returncode == 1 and r.stdout == b"" and f"holostep-plan-cs: {p}: " in e and
               reason in e, f"{name}: exit 1, no plan, '{reason}' on stderr (got {r.returncode}: "
               f"{e.strip()[:200]})")
        if name != "nul.json":  # the CLI would read past the NUL; the C string ends there
            c = run([holostep, "plan", "--request", p])
            reason_cli = c.stderr.decode().strip().split(f"{p}: ", 1)[-1]
            expect(c.returncode == 1 and reason_cli in e,
                   f"{name}: the CLI's reason '{reason_cli[:120]}' is in the C# message")
    missing = os.path.join(work, "missing.json")
    r = run(plan_cs + [missing])
    expect(r.returncode == 1 and r.stdout == b"" and b"cannot read" in r.stderr,
           "a missing file: exit 1, no plan, 'cannot read'")
    r = run(plan_cs)
    expect(r.returncode == 2 and b"usage" in r.stderr, "no argument: usage, exit 2")
    print(f"bad requests: {len(bad) + 1} refused with the library's message and no plan")


def float32(text):
    return struct.unpack("f", struct.pack("f", float(text)))[0]


def pose_rows(text):
    return [[float32(v) for v in line.split()[1:]] for line in text.splitlines()
            if line.startswith("pose ")]


def case_agents(args):
    requests = [["0.3", "0.2", "90", "auto"], ["0.5", "0", "0", "left"],
                ["-0.2", "-0.3", "-45", "right"], ["0", "0.35", "180", "left"],
                ["0.15", "-0.1", "120", "auto"], ["-0.4", "0.1", "-90", "right"]]
    cs = run([args.mono, os.path.join(args.bin, "holostep-agents-cs.exe")] +
             [w for r in requests for w in r])
    expect(cs.returncode == 0, f"holostep-agents-cs runs ({cs.stderr.decode().strip()[:300]})")
    blocks = re.split(r"^agent \d+ .*$", cs.stdout.decode(), flags=re.M)[1:]
    expect(len(blocks) == len(requests), f"one block per agent ({len(blocks)})")
    worst_travel = 1e9
    for i, (req, block) in enumerate(zip(requests, blocks)):
        c = run([os.path.join(args.bin, "holostep_c_sample")] + req)
        expect(c.returncode == 0, f"the C client runs on {req} ({c.stderr.decode().strip()})")
        got, want = pose_rows(block), pose_rows(c.stdout.decode())
        expect(len(got) == 11 and len(want) == 11, f"agent {i}: 11 poses each")
        expect(got == want, f"agent {i} {' '.join(req)}: the C# batch's ankles are the C client's "
               f"(float32-equal at 11 times)")
        if got == want and got:
            travel = max(abs(a - b) for a, b in zip(got[0][1:], got[-1][1:]))
            worst_travel = min(worst_travel, travel)
        end = [l for l in block.splitlines() if l.startswith("end ")]
        expect(len(end) == 1 and len(end[0].split()) == 13, f"agent {i}: an end line in Unity axes")
    expect(worst_travel > 0.01, f"every agent's feet move ({worst_travel:.3f} m at least)")
    print(f"agents: {len(requests)} agents in one batch, ankles equal to the C client's at 11 "
          f"times each (feet travel >= {worst_travel:.3f} m)")

    # docs/c-api.md quotes the sample: the block between its [docs:begin] and [docs:end] lines.
    with open(os.path.join(args.source, "samples/csharp/AgentsCs.cs")) as f:
        sample = f.read()
    m = re.search(r"^( *)// \[docs:begin\][^\n]*\n(.*?)^ *// \[docs:end\]", sample, re.S | re.M)
    expect(m is not None, "AgentsCs.cs has its [docs:begin] / [docs:end] block")
    with open(os.path.join(args.source, "docs/c-api.md")) as f:
        docs = f.read()
    if m:
        indent = len(m.group(1))
        code = "".join(line[indent:] + "\n" for line in m.group(2).rstrip("\n").split("\n"))
        expect("```csharp\n" + code + "```" in docs,
               "docs/c-api.md's C# snippet is samples/csharp/AgentsCs.cs's [docs:begin] block")
    with open(os.path.join(args.source, "samples/csharp/unity/HoloStepStepper.cs")) as f:
        component = f.read()
    expect("```csharp\n" + component + "```" in docs,
           "docs/c-api.md quotes samples/csharp/unity/HoloStepStepper.cs whole")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", choices=["plan", "agents"], required=True)
    ap.add_argument("--mono", required=True)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work")
    ap.add_argument("--source")
    args = ap.parse_args(argv)
    (case_plan if args.case == "plan" else case_agents)(args)
    if FAILED:
        print(f"{len(FAILED)} check(s) failed", file=sys.stderr)
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
