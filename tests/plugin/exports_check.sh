#!/usr/bin/env bash
# libholostep.so exports exactly the functions holostep.h declares: every defined dynamic symbol
# (nm -D --defined-only) is a holostep_* function of the header, and every function of the
# header is exported. No C++ symbol leaks.
#   exports_check.sh LIBHOLOSTEP.so HOLOSTEP.h
set -euo pipefail
lib=$1
header=$2
exported=$(nm -D --defined-only "$lib" | awk '{print $NF}' | sort)
declared=$(tr '\n' ' ' <"$header" | grep -oE 'HOLOSTEP_API [^;(]*\bholostep_[a-z0-9_]+ *\(' |
  grep -oE 'holostep_[a-z0-9_]+ *\($' | tr -d ' (' | sort)
status=0
others=$(grep -v '^holostep_' <<<"$exported" || true)
if [ -n "$others" ]; then
  echo "exported beyond the C ABI:"
  echo "$others"
  status=1
fi
if ! diff <(echo "$declared") <(echo "$exported") >/dev/null; then
  echo "declared (<) and exported (>) differ:"
  diff <(echo "$declared") <(echo "$exported") || true
  status=1
fi
echo "$(wc -l <<<"$exported") symbols exported, $(wc -l <<<"$declared") declared"
exit $status
