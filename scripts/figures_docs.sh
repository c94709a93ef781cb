#!/usr/bin/env bash
# Regenerates the PNGs of docs/figures.md from redistributable data only: HoloStep's own synthetic
# corpus (tests/tools/synthetic_corpus.py, seeded) with the model `holostep fit` makes of it, and
# the CMU take 131_02 (CMU terms: free to include with
# the acknowledgement in docs/figures.md). Never run it on the EPFL trials: they have no licence.
# Needs build/bin/holostep; writes build/figures-docs/ and docs/figures/*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/holostep
work=build/figures-docs
rm -rf "$work"
mkdir -p "$work" docs/figures
/usr/bin/python3 tests/tools/synthetic_corpus.py --holostep "$bin" --out "$work/corpus"
"$bin" fit "$work/corpus/takes" --out "$work/model.json" --max-reach 1.0 --quiet \
  --note "HoloStep synthetic corpus (tests/tools/synthetic_corpus.py, seed 12)"
"$bin" figures "$work/corpus/takes" --model "$work/model.json" --out "$work/figures" --quiet \
  --label "HoloStep synthetic corpus (seed 12)"
for f in left_foot_percentage step_count_voronoi starting_foot_qda strategy_map; do
  rsvg-convert -o "docs/figures/$f.png" "$work/figures/$f.svg"
done
rsvg-convert -o docs/figures/take_syn100.png "$work/figures/takes/syn100.svg"
cmu=../shared/data/cmu-stepping/131_02.bvh
if [ -f "$cmu" ]; then
  "$bin" analyze "$cmu" --out "$work/cmu" --dump-criteria --quiet > /dev/null
  "$bin" figures "$work/cmu" --model "$work/model.json" --out "$work/cmu-figures" --quiet
  rsvg-convert -o docs/figures/take_131_02.png "$work/cmu-figures/takes/131_02.svg"
else
  echo "figures_docs: $cmu absent; docs/figures/take_131_02.png not regenerated" >&2
fi
ls -l docs/figures
