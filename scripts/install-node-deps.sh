#!/usr/bin/env bash
# Installs the npm packages of each folder below that has a package-lock.json, exactly as locked
# (npm ci; node_modules is never committed). npm reaches only the npm registry; nothing here
# downloads a browser (the tests use Debian's /usr/bin/chromium). Add a folder to the list when
# it gets a package-lock.json. With folder arguments, only those (scripts/demo.sh needs only
# samples/viewer's three.js).
set -euo pipefail
cd "$(dirname "$0")/.."
folders=(
  samples/viewer  # three.js for the web preview (copied into build/share/holostep/viewer)
  tests/viewer    # playwright-core, which drives /usr/bin/chromium in the viewer tests
  tests/gltf/node # the Khronos glTF validator, run on every animated file in the tests
)
if (($# > 0)); then folders=("$@"); fi
if ! command -v npm >/dev/null; then
  echo "install-node-deps: npm not found (nodejs comes with the machine image)" >&2
  exit 1
fi
for dir in "${folders[@]}"; do
  [ -f "$dir/package-lock.json" ] || continue
  # Skip when node_modules already matches the lock file (npm writes its own copy of it).
  if [ -f "$dir/node_modules/.package-lock.json" ] &&
    [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    echo "install-node-deps: $dir up to date"
    continue
  fi
  echo "install-node-deps: npm ci in $dir"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
done
