#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job on built-in defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
out=build/demo
mkdir -p "$out"
echo "== holostep synth: a built-in synthetic stepping take (480 Hz, seed marker layout)"
build/bin/holostep synth --out "$out/synthetic_step.c3d"
echo "== holostep inspect"
build/bin/holostep inspect "$out/synthetic_step.c3d"
