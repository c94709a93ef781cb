#!/usr/bin/env bash
# Installs the Debian 12 packages HoloStep needs, only those missing (idempotent). Run as root.
set -euo pipefail
packages=(cmake g++ make pkg-config libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libcli11-dev
  python3 python3-numpy python3-scipy python3-sklearn python3-matplotlib clang-format
  libboost-dev librsvg2-bin  # Boost.Polygon Voronoi and SVG rasterising (holostep figures)
  chromium                   # the web preview's browser tests
  mono-mcs mono-runtime      # the C# binding's samples and tests (plugin/bindings/csharp)
  blender)  # blender: the headless import check of the animated glTF files (tests/gltf)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
