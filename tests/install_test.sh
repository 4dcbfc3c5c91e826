#!/usr/bin/env bash
# cmake --install the build into a scratch prefix, then build and run a consumer project that
# uses find_package(osr) and osr::osr.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/tests/install_consumer" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
out=$("$work/build/consumer")
[ "$out" = "351.9 239.5" ] || { echo "consumer printed '$out', expected '351.9 239.5'"; exit 1; }
test -x "$work/prefix/bin/osr"
echo "find_package(osr) consumer OK: $out"
