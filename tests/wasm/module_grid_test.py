"""The WebAssembly module against the native library on a grid of plan requests.

The grid (request_grid.py) is planned once by `holostep plan --request FILE...` (one process, one
JSON line per request) and once by the module under node (plan_grid.mjs, one process, the very
files the web preview loads). Every request must give the same plan: the same choices, feet,
counts and overrides, positions within 0.1 mm, headings within 0.01 degree, times within 0.1 ms
(plan_compare.py); a request the planner refuses must be refused alike. Prints how many plans are
byte-identical and the largest difference of each kind.

usage: module_grid_test.py --holostep BIN --module DIR --work DIR
Skips (77) without node or the module, fails instead under HOLOSTEP_REQUIRE_SHARED_DATA=1.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "viewer"))
import viewer_harness as vh  # noqa: E402
from plan_compare import compare_lines  # noqa: E402
from request_grid import grid_requests  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--module", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    if shutil.which("node") is None:
        vh.missing("node", "nodejs comes with the machine image")
    if not os.path.isfile(os.path.join(args.module, "holostep_wasm.wasm")):
        vh.missing(f"the WebAssembly module in {args.module}",
                   "install emscripten (bash scripts/install-deps.sh) and build the holostep_wasm target")

    def body():
        work = args.work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        requests = grid_requests()
        files = []
        for i, r in enumerate(requests):
            path = os.path.join(work, f"r{i:04d}.json")
            with open(path, "w") as f:
                json.dump(r, f)
            files.append(path)
        with open(os.path.join(work, "requests.jsonl"), "w") as f:
            f.write("".join(json.dumps(r) + "\n" for r in requests))
        native_out = os.path.join(work, "native.jsonl")
        # Refused requests make the batch exit 1 once done; their lines are still written.
        vh.run([args.holostep, "plan", "--request", *files, "--out", native_out], expect=None)
        wasm_out = os.path.join(work, "wasm.jsonl")
        proc = subprocess.run(["node", os.path.join(HERE, "plan_grid.mjs"), args.module,
                               os.path.join(work, "requests.jsonl"), wasm_out],
                              capture_output=True, text=True, timeout=300)
        if proc.returncode != 0:
            raise vh.Failure(f"plan_grid.mjs exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}")
        timing = json.loads(proc.stdout.strip().splitlines()[-1])
        native = open(native_out).read().splitlines()
        wasm = open(wasm_out).read().splitlines()
        assert len(native) == len(wasm) == len(requests), \
            f"{len(requests)} requests, {len(native)} native lines, {len(wasm)} wasm lines"
        identical = refused = 0
        worst = {}
        failures = []
        for i, (a, b) in enumerate(zip(native, wasm)):
            diffs, same_bytes, w = compare_lines(a, b)
            identical += same_bytes
            refused += json.loads(a).get("schema") == "holostep.plan-error/1"
            for k, v in w.items():
                worst[k] = max(worst.get(k, 0.0), v)
            if diffs:
                failures.append(f"request {json.dumps(requests[i])}: " + "; ".join(diffs[:4]))
        print(f"{len(requests)} requests ({refused} refused alike): {identical} byte-identical; "
              f"largest differences: " + ", ".join(f"{k} {v:.3g}" for k, v in sorted(worst.items())))
        print(f"module under node: {timing['mean_ms']:.3f} ms per plan call on average, median "
              f"{timing['median_ms']:.3f} ms, max {timing['max_ms']:.3f} ms")
        assert not failures, f"{len(failures)} plans differ:\n" + "\n".join(failures[:10])
        assert refused < len(requests) // 4, f"{refused} of the grid refused: not a planning grid"

    vh.main(body)


if __name__ == "__main__":
    main()
