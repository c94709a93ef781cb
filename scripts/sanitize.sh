#!/usr/bin/env bash
# The whole test suite again on an AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/):
# out-of-bounds reads in the text fast paths, use-after-free, leaks, signed overflow, misaligned
# loads. Any report aborts the process (abort_on_error: a CLI test that expects exit status 1 for
# bad input must not mistake a sanitizer exit for it), so it fails its test. `.ci/run` runs this
# after scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
# float-cast-overflow: a NaN or huge coordinate cast to an integer (frame counts, int16 words).
checks="address,undefined,float-cast-overflow"
flags="-fsanitize=$checks -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
# -O1 -g1 (line tables only): half the compile time of -O2 -g (55 s -> 29 s for the heaviest
# file), which keeps .ci/run within its hour on 2 cores; reports still name file and line. No
# WebAssembly module: emcc does not take the sanitizers, its bytes are the first lane's, and the
# tests that run it (node, chromium) are third-party readers, left out below.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOLOSTEP_BUILD_BENCH=OFF -DHOLOSTEP_BUILD_WASM=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$checks" \
  >/dev/null
cmake --build build-asan -j"$(nproc)"
# Style is a source check, the same on every build. Tests labelled third_party_reader only read
# files the sanitized programs wrote with other programs (the Khronos validator, numpy, Blender,
# chromium); the files are the same bytes as in the first lane, where those checks ran.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --no-tests=error -E '^Style\.' -LE third_party_reader
