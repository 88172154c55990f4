#!/usr/bin/env bash
# Installs eom into a temporary prefix, builds a consumer project with
# find_package(eom), and runs it on the biped (D(0,0) = total mass = 20).
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/tests/packaging/consumer" -B "$work/build" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
out=$("$work/build/consumer" "$source_dir/examples/three_link.yaml")
echo "consumer printed $out"
[[ "$out" == "20.0000" ]]
