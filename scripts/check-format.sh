#!/usr/bin/env bash
# Fails when a C++ source is not formatted per .clang-format (run by ctest as Style.ClangFormat).
set -euo pipefail
cd "$(dirname "$0")/.."
find analysis runtime plugin samples tests bench \( -name '*.cpp' -o -name '*.h' \) -print0 |
  xargs -0 clang-format --dry-run --Werror
