#!/usr/bin/env bash
# The body figures of issue 17 (pelvis peak acceleration, arms from hanging, hands in thighs,
# joint turn rate, head lead) on every humanoid of ../shared/data's corpus, for four of the demo's
# goals (samples/cli/demo_goals.cpp, in body heights at each character's own height), each
# planned and animated by `holostep step` and measured from the written files by check_motion.py:
#
#   bash tests/motion/corpus_body_figures.sh [build/bin/holostep] [../shared/data] [OUT_DIR]
#
# A character that fails (a goal that cannot be written, or a figure out of bounds) does not
# stop the others: every character's figures are printed, the failed ones are listed at the end
# and the exit status is 1 if any failed.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
holostep="${1:-$here/../../build/bin/holostep}"
data="${2:-$here/../../../shared/data}"
out="${3:-$(mktemp -d)}"
mkdir -p "$out"
characters=(
  "xbot|$data/gltf-rig-corpus/Xbot.glb|"
  "soldier|$data/gltf-rig-corpus/Soldier.glb|"
  "readyplayerme|$data/gltf-rig-corpus/readyplayer.me.glb|"
  "robot_expressive|$data/gltf-rig-corpus/RobotExpressive.glb|"
  "cesium_man|$data/gltf-rig-corpus/CesiumMan.gltf|"
  "vrm1|$data/gltf-rig-corpus/Example_vrm1.vrm|"
  "rigged_figure|$data/gltf-rigged-figure/RiggedFigure.glb|"
  "raylib_robot|$data/gltf-quaternius-robot/robot.glb|0.4"
)
goals=(  # name|dx_bh|dy_bh|gamma_deg|foot|strategy, as in demo_goals.cpp
  "01-left-turn135|-0.3|0|135|auto|auto"
  "02-forward|0|0.3|0|auto|auto"
  "07-turn180-left-foot|0|0|180|left|auto"
  "12-far-behind-turn180-shortest-path|0|-0.46|180|auto|shortest_path"
)
failed=()
for c in "${characters[@]}"; do
  IFS='|' read -r name file mpu <<<"$c"
  echo "== $name ($file)"
  unit=()
  [ -n "$mpu" ] && unit=(--metres-per-unit "$mpu")
  if ! height=$("$holostep" character "$file" "${unit[@]}" --json |
    /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["rest_height_m"])'); then
    echo "$name: cannot read the character" >&2
    failed+=("$name")
    continue
  fi
  pairs=()
  for g in "${goals[@]}"; do
    IFS='|' read -r goal dx dy gamma foot strategy <<<"$g"
    to=$(/usr/bin/python3 -c "print(f'{$dx * $height},{$dy * $height},$gamma')")
    if "$holostep" step --character "$file" "${unit[@]}" --to "$to" --foot "$foot" \
      --strategy "$strategy" --out "$out/${name}__$goal.glb" \
      --plan-out "$out/${name}__$goal.plan.json" >/dev/null; then
      pairs+=(--animation "$out/${name}__$goal.glb" "$out/${name}__$goal.plan.json")
    else
      echo "$name: $goal: holostep step failed" >&2
      failed+=("$name/$goal")
    fi
  done
  if [ ${#pairs[@]} -gt 0 ] && ! /usr/bin/python3 "$here/../gltf/check_motion.py" "${pairs[@]}" \
    --holostep "$holostep" --character "$file" "${unit[@]}" --json "$out/$name.body.json"; then
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}"
  exit 1
fi
echo "all ${#characters[@]} characters within the bounds"
