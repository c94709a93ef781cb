#!/usr/bin/env bash
# Fails when clang-tidy (.clang-tidy's checks) reports anything in a C++ source of analysis/,
# runtime/, plugin/ or samples/. Usage: scripts/check-tidy.sh [build-dir] (default build/), a build
# dir configured with CMAKE_EXPORT_COMPILE_COMMANDS=ON (the default here). Headers are checked
# through the sources that include them (.clang-tidy's HeaderFilterRegex). Not run by ctest: a
# full pass takes minutes per core.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
if [[ ! -f "$build/compile_commands.json" ]]; then
  echo "check-tidy: $build/compile_commands.json is missing (configure with cmake -S . -B $build)" >&2
  exit 2
fi
# xargs exits non-zero when any clang-tidy run does. --quiet drops the "Suppressed" notes, the grep
# the "N warnings generated." count (system headers' warnings, all filtered out) printed per file.
find analysis runtime plugin samples -name '*.cpp' -print0 | sort -z |
  xargs -0 -n1 -P"$(nproc)" clang-tidy -p "$build" --quiet --warnings-as-errors='*' \
    2> >(grep -v '^[0-9]* warnings\? generated\.$' >&2)
