#!/usr/bin/env python3
"""Runs a client of the C ABI and the runtime's own reference with the same request and compares
the ankle positions they print ("pose T LX LY LZ RX RY RZ" lines): same times, positions within
--tolerance-m. The client must also exit 0 (its own checks passed).

  compare_feet.py --reference holostep_plugin_reference [--tolerance-m 1e-6] -- CLIENT [ARGS...]

The request (DX_M DY_M GAMMA_DEG FOOT) is the client's trailing arguments, passed to the
reference as they are.
"""
import argparse
import subprocess
import sys


def poses(text):
    rows = [line.split()[1:] for line in text.splitlines() if line.startswith("pose ")]
    return [[float(v) for v in row] for row in rows]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reference", required=True)
    ap.add_argument("--tolerance-m", type=float, default=1e-6)
    ap.add_argument("--request", nargs=4, default=["0.3", "0.2", "90", "auto"],
                    metavar=("DX_M", "DY_M", "GAMMA_DEG", "FOOT"))
    ap.add_argument("client", nargs="+")
    args = ap.parse_args(argv)
    client = subprocess.run(args.client + args.request, capture_output=True, text=True,
                            timeout=120)
    sys.stdout.write(client.stdout)
    if client.returncode != 0:
        print(f"client exited {client.returncode}:\n{client.stderr}", file=sys.stderr)
        return 1
    ref = subprocess.run([args.reference] + args.request, capture_output=True, text=True,
                         timeout=120)
    if ref.returncode != 0:
        print(f"reference exited {ref.returncode}:\n{ref.stderr}", file=sys.stderr)
        return 1
    got, want = poses(client.stdout), poses(ref.stdout)
    if len(got) != 11 or len(want) != 11:
        print(f"expected 11 pose lines, got {len(got)} (client) and {len(want)} (reference)",
              file=sys.stderr)
        return 1
    worst = 0.0
    for g, w in zip(got, want):
        if g[0] != w[0]:
            print(f"times differ: {g[0]} vs {w[0]}", file=sys.stderr)
            return 1
        worst = max(worst, max(abs(a - b) for a, b in zip(g[1:], w[1:])))
    # The feet must also move: a client that printed a constant pose would compare badly anyway,
    # but say it plainly.
    travel = max(abs(a - b) for a, b in zip(got[0][1:], got[-1][1:]))
    print(f"ankles: largest difference from the runtime {worst:.3g} m over 11 times "
          f"(feet travel {travel:.3f} m)")
    if travel < 0.01:
        print("the ankles did not move", file=sys.stderr)
        return 1
    return 0 if worst <= args.tolerance_m else 1


if __name__ == "__main__":
    sys.exit(main())
