#!/usr/bin/env bash
# Installs the Debian packages eom needs to build and test. Idempotent: when
# everything is present it only runs dpkg-query and exits in well under a second.
set -euo pipefail

packages=(
  g++ make cmake pkg-config
  libeigen3-dev          # linear algebra
  libsleef-dev           # vector sin and cos (the kinematics' joint angles)
  libginac-dev libcln-dev  # computer algebra (expressions, symbolic derivation)
  libyaml-cpp-dev        # model files
  liburdfdom-dev libtinyxml-dev  # URDF robot descriptions (and the XML reader behind them)
  libcli11-dev           # command line
  libfmt-dev             # formatting
  libsundials-dev        # CVODE: hybrid simulation (integration with event location)
  chromium               # tests open the animation pages headless (draws, advances frames)
  python3-scipy          # benchmark peer: solve_ivp with events, against eom simulate
  nlohmann-json3-dev     # JSON output
  libgtest-dev           # tests
  libbenchmark-dev       # benchmarks
  python3-numpy python3-sympy  # tests run the generated Python and parse the JSON with SymPy
  pybind11-dev python3-dev python3-pytest  # the Python module (import eom) and its tests
  python3-matplotlib     # the Python examples' plots
  python3-distributed    # Dask: the gait sweep scales out (examples/python/gait_sweep.py)
  texlive-latex-base     # tests compile every LaTeX document eom writes (pdflatex)
  # peers: agreement tests (DART) and side-by-side benchmarks (DART, KDL, MuJoCo)
  libdart-dev libdart-utils-urdf-dev liborocos-kdl-dev libmujoco-dev
  python3-dartpy python3-pykdl  # the Python bindings' per-call overhead, side by side
)

# extra packages for `make fuzz`: clang with libFuzzer
if [[ "${1:-}" == "--fuzz" ]]; then packages+=(clang libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
