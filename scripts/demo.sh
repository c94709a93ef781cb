#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job on built-in defaults:
# a synthetic stepping take (made by HoloStep itself) is written as C3D, inspected and analysed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-node-deps.sh
bash scripts/build.sh
out=build/demo
mkdir -p "$out"
echo "== holostep synth: built-in synthetic stepping take (480 Hz, seed marker layout)"
build/bin/holostep synth --out "$out/synthetic_step.c3d" --truth "$out/synthetic_step.truth.json"
echo "== holostep inspect"
build/bin/holostep inspect "$out/synthetic_step.c3d"
echo "== holostep analyze (stances, starting foot, steps, target, strategy)"
build/bin/holostep analyze "$out/synthetic_step.c3d" --out "$out" --quiet
echo "== wrote $out/synthetic_step.take.json"
