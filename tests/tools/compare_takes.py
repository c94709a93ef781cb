#!/usr/bin/python3
"""Runs `holostep analyze` with two binaries on the same captures and compares the take JSON
byte for byte: a reader change must leave every take the old binary produced unchanged.

    /usr/bin/python3 tests/tools/compare_takes.py --old OLD/holostep --new build/bin/holostep \
        [--data ../shared/data] [--folders epfl-stepping-subject12 btkdata-c3d ...]

By default it analyses every capture of the developer set that existed before the reader corpora
(every folder of --data except c3d-vendor-corpus and opensim-trc-corpus). It prints, per binary,
how many takes were written and failed, then every take that differs or that only one binary
wrote, and exits 1 when a take of the old binary is missing or different in the new one. Takes
that only the new binary writes (files the old one could not analyse) are listed, not failures.
"""

import argparse
import os
import subprocess
import sys
import tempfile

CAPTURE_EXT = (".c3d", ".trc", ".bvh")
NEW_CORPORA = ("c3d-vendor-corpus", "opensim-trc-corpus")


def captures(data, folders):
    out = []
    for folder in folders:
        root = os.path.join(data, folder)
        for name in sorted(os.listdir(root)):
            if name.lower().endswith(CAPTURE_EXT):
                out.append(os.path.join(root, name))
    return out


def analyze(binary, files, out_dir):
    run = subprocess.run([binary, "analyze", "--quiet", "--jobs", "2", "--out", out_dir] + files,
                         capture_output=True, text=True, errors="replace")
    takes = {n: open(os.path.join(out_dir, n), "rb").read() for n in sorted(os.listdir(out_dir))}
    failed = [l for l in run.stderr.splitlines() if l.startswith("holostep analyze: ")]
    return takes, failed


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--data", default=os.path.normpath(os.path.join(here, "../../../shared/data")))
    ap.add_argument("--folders", nargs="*")
    args = ap.parse_args()
    folders = args.folders or sorted(
        d for d in os.listdir(args.data)
        if os.path.isdir(os.path.join(args.data, d)) and d not in NEW_CORPORA)
    files = captures(args.data, folders)
    with tempfile.TemporaryDirectory() as tmp:
        old, old_failed = analyze(args.old, files, os.path.join(tmp, "old"))
        new, new_failed = analyze(args.new, files, os.path.join(tmp, "new"))
    print(f"{len(files)} captures in {len(folders)} folders: {', '.join(folders)}")
    print(f"old binary: {len(old)} takes written, {len(old_failed)} stderr lines")
    print(f"new binary: {len(new)} takes written, {len(new_failed)} stderr lines")
    different = [n for n in old if n in new and old[n] != new[n]]
    missing = [n for n in old if n not in new]
    added = [n for n in new if n not in old]
    same = len(old) - len(different) - len(missing)
    print(f"byte-identical: {same} of the {len(old)} takes of the old binary")
    for n in different:
        print(f"DIFFERENT {n}")
    for n in missing:
        print(f"MISSING in new {n}")
    for n in added:
        print(f"new take (the old binary failed on it): {n}")
    return 1 if different or missing else 0


if __name__ == "__main__":
    sys.exit(main())
