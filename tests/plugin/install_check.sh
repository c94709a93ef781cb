#!/usr/bin/env bash
# The installed HoloStep package and its consumers (CTest: Plugin.InstallPackage,
# Plugin.ConsumerCMake, Plugin.ConsumerPkgConfig).
#   install_check.sh install  BUILD_DIR WORK_DIR LIBDIR
#       cmake --install BUILD_DIR --prefix WORK_DIR/prefix --component holostep, then checks the
#       layout: header, versioned library and its SONAME link, CMake package, holostep.pc.
#   install_check.sh cmake     SOURCE_DIR WORK_DIR REFERENCE [FLAGS]
#       builds samples/c_api against the prefix with find_package(HoloStep) and compares its
#       ankle positions with the runtime's (tests/plugin/compare_feet.py).
#   install_check.sh pkgconfig SOURCE_DIR WORK_DIR REFERENCE [FLAGS]
#       the same with `cc $(pkg-config --cflags --libs holostep)`.
# FLAGS: extra compile and link flags (the sanitizer build passes its -fsanitize=...).
set -euo pipefail
mode=$1

# The program runs on the installed library, not the build tree's. (ldd's output is captured
# first: `ldd | grep -q` under pipefail fails when grep stops reading before ldd ends.)
runs_on_installed_library() {
  local deps
  deps=$(ldd "$1")
  if ! grep -q "$work/prefix/.*libholostep.so.1" <<<"$deps"; then
    echo "$1 does not load the installed libholostep.so.1:"
    echo "$deps"
    exit 1
  fi
}
case "$mode" in
  install)
    build=$2 work=$3 libdir=$4
    prefix=$work/prefix
    rm -rf "$work"
    mkdir -p "$work"
    cmake --install "$build" --prefix "$prefix" --component holostep
    for f in include/holostep/holostep.h include/holostep/holostep_version.h \
      "$libdir/libholostep.so" "$libdir/libholostep.so.1" \
      "$libdir/cmake/HoloStep/HoloStepConfig.cmake" \
      "$libdir/cmake/HoloStep/HoloStepConfigVersion.cmake" \
      "$libdir/cmake/HoloStep/HoloStepTargets.cmake" "$libdir/pkgconfig/holostep.pc"; do
      [ -e "$prefix/$f" ] || { echo "missing from the install: $f"; exit 1; }
    done
    soname=$(readelf -d "$prefix/$libdir/libholostep.so" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
    [ "$soname" = "libholostep.so.1" ] || { echo "SONAME is '$soname'"; exit 1; }
    # No path of the build tree leaks into the package's text (headers, CMake files, holostep.pc;
    # a library's debug info may name its build folder).
    if grep -rl --include='*.h' --include='*.cmake' --include='*.pc' "$build" "$prefix"; then
      echo "the install refers to the build tree (above)"
      exit 1
    fi
    echo "installed to $prefix"
    find "$prefix" -type f -o -type l | sort
    ;;
  cmake)
    src=$2 work=$3 reference=$4 flags=${5:-}
    rm -rf "$work/cmake-consumer"
    cmake -S "$src/samples/c_api" -B "$work/cmake-consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      >"$work/cmake-consumer.log"
    cmake --build "$work/cmake-consumer" >>"$work/cmake-consumer.log" || {
      cat "$work/cmake-consumer.log"
      exit 1
    }
    exe=$work/cmake-consumer/holostep_c_sample
    runs_on_installed_library "$exe"
    /usr/bin/python3 "$src/tests/plugin/compare_feet.py" --reference "$reference" \
      --request 0.3 0.2 90 left -- "$exe"
    ;;
  pkgconfig)
    src=$2 work=$3 reference=$4 flags=${5:-}
    pc_dir=$(dirname "$(find "$work/prefix" -name holostep.pc | head -1)")
    export PKG_CONFIG_PATH=$pc_dir
    libdir=$(pkg-config --variable=libdir holostep)
    exe=$work/pkgconfig-consumer
    # shellcheck disable=SC2046,SC2086
    cc -std=c99 -Wall -Wextra -Werror -pedantic $flags "$src/samples/c_api/main.c" \
      $(pkg-config --cflags --libs holostep) -lm -Wl,-rpath,"$libdir" -o "$exe"
    runs_on_installed_library "$exe"
    /usr/bin/python3 "$src/tests/plugin/compare_feet.py" --reference "$reference" \
      --request -0.2 0.25 -135 right -- "$exe"
    ;;
  *)
    echo "usage: install_check.sh install|cmake|pkgconfig ..." >&2
    exit 2
    ;;
esac
