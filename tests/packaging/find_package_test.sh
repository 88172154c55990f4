#!/usr/bin/env bash
# Installs eom into a temporary prefix and builds three consumer projects with
# find_package(eom), as users' would: one with eom::eom (the biped's model
# file; D(0,0) = total mass = 20), one in C++17 with eom::dynamics alone (a
# URDF with a floating base), and one in C++17 with eom::simulation alone (the
# walking biped's gait from `eom compile`); the last two must not link GiNaC
# or CLN.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
for consumer in consumer numeric_consumer simulation_consumer; do
  cmake -S "$source_dir/tests/packaging/$consumer" -B "$work/$consumer" \
    -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/$consumer" -j 2 >/dev/null
done
out=$("$work/consumer/consumer" "$source_dir/examples/three_link.yaml")
echo "consumer printed $out"
[[ "$out" == "20.0000" ]]

cat > "$work/arm.urdf" <<'URDF'
<robot name="arm">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool"><inertial><mass value="0.5"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="weld" type="fixed"><parent link="l1"/><child link="tool"/><origin xyz="0.1 0 0"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/></joint>
</robot>
URDF
out=$("$work/numeric_consumer/numeric_consumer" "$work/arm.urdf")
echo "numeric consumer printed $out"
# total mass 4.5; q: 7 base coordinates, j1 at 7, j2 at 8; v: 6 base velocities, j2 at 7; no warnings
[[ "$out" == "4.5000 8 1 7 1 0" ]]
for consumer in numeric_consumer simulation_consumer; do
  if ldd "$work/$consumer/$consumer" | grep -E "libginac|libcln|libyaml-cpp"; then
    echo "the $consumer links computer algebra or YAML"
    exit 1
  fi
done

# the walking biped compiled by the installed eom, its gait found without GiNaC
# (examples/three_link_walking.yaml: period 0.431592 s, as `eom gait` prints)
"$work/prefix/bin/eom" compile "$source_dir/examples/three_link_walking.yaml" -o "$work/walk.eomc" >/dev/null
out=$("$work/simulation_consumer/simulation_consumer" "$work/walk.eomc")
echo "simulation consumer printed $out"
[[ "$out" == 0.431592* ]]

# the Python module, installed where Debian's python3 looks under this prefix
# (lib/python3.X/dist-packages; /usr/local/lib/python3.X/dist-packages by default)
shopt -s nullglob
modules=("$work"/prefix/lib/python3*/dist-packages/eom)
if ((${#modules[@]} > 0)); then
  site=$(dirname "${modules[0]}")
  out=$(cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c "import eom, sys; m = eom.load_model(sys.argv[1]); print(eom.__file__.startswith(sys.argv[2]), m.total_mass())" "$source_dir/examples/three_link.yaml" "$site")
  echo "installed Python module printed $out"
  [[ "$out" == "True 20.0" ]]
fi
