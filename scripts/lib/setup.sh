# Shared by scripts/test and scripts/demo: install what is missing, configure and build.
# Debian 12 as root (or with sudo). Source it; it defines ensure_packages and build_project.

JAM_PACKAGES=(build-essential cmake pkg-config libeigen3-dev libcli11-dev nlohmann-json3-dev
              libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libgtest-dev gnuplot-nox
              slurm-wlm munge)
# jamstore's (python/): numpy, h5py, pandas for the system Python.
JAM_PYTHON_PACKAGES=(python3-h5py python3-pandas)
# The readers the tests open the exports with (MDAnalysis, LAMMPS, ParaView), the schema
# checker and Xvfb (scripts/force-chains draws without a display); about 1.7 GB installed,
# 210 MB downloaded. Only scripts/test needs them.
JAM_TEST_PACKAGES=("${JAM_PYTHON_PACKAGES[@]}" python3-mdanalysis lammps python3-paraview python3-jsonschema xvfb)

# ensure_packages [EXTRA ...]: installs what is missing of JAM_PACKAGES and the extra packages.
ensure_packages() {
  local missing=()
  for p in "${JAM_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  fi
}

# build_project SOURCE_DIR: Release build in SOURCE_DIR/build with all cores.
build_project() {
  local source=$1
  cmake -S "$source" -B "$source/build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$source/build" -j"$(nproc)"
}
