#!/usr/bin/env bash
# README command 1: install what is missing, build only what the demo runs (the `holostep`
# command, which stages the web preview beside it; no test, no benchmark), then run
# `holostep demo` on the built-in model and mannequin into build/demo/ (docs/demo.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-node-deps.sh samples/viewer # three.js for the preview page
# The same build folder as scripts/test.sh, so command 2 reuses what this one compiled.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target holostep
out=build/demo
# Earlier versions of this script wrote a lone synthetic take here (no demo.json), which
# `holostep demo` would refuse to replace; build/ is the build's own folder.
if [ -d "$out" ] && [ ! -f "$out/demo.json" ]; then rm -rf "$out"; fi
build/bin/holostep demo --out "$out"
