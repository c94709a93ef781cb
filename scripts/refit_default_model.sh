#!/usr/bin/env bash
# Refits the built-in default model (runtime/model/default_model.json) from ../shared/data:
#   scripts/refit_default_model.sh [--bin build/bin/holostep] [--data ../shared/data] [--out FILE]
# The seed study's trials (no licence) enter aggregate-only; CMU and 100STYLE may give exemplars
# (runtime/model/default_model_subjects.csv); Bandai Namco (non-commercial) is not used.
# tests/model/default_model_test.cpp runs this into a temporary file and compares the bytes.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/bin/holostep"
data="$root/../shared/data"
out="$root/runtime/model/default_model.json"
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--bin HOLOSTEP] [--data SHARED_DATA] [--out MODEL.json]" >&2; exit 2 ;;
  esac
done
takes="$(mktemp -d)"
trap 'rm -rf "$takes"' EXIT
# The seed's measured targets reach 0.57 body heights (pelvis to pelvis; its design rings end at
# 0.39), so the default model's reach is 0.6.
"$bin" analyze "$data"/epfl-stepping-subject12/[0-9]*.c3d "$data"/cmu-stepping/*.bvh \
  "$data"/100style-transitions/*.bvh --episodes --max-reach 0.6 --out "$takes" --quiet --jobs 2 \
  > "$takes/analyze.log"
"$bin" fit "$takes" --max-reach 0.6 --subjects "$root/runtime/model/default_model_subjects.csv" \
  --out "$out" --quiet \
  --note "HoloStep's default model. Only one subject of the seed study is public (subject 12 of 20): the population model is that one person's stepping, fitted aggregate-only. CMU 131 and 100STYLE Neutral_TR1 hold no episode within reach (a 1.0 bh walk, a 2.0 bh hop, no rest), so the model holds no exemplar; the documented priors answer outside the data."
