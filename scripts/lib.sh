# Shared set-up for scripts/run and scripts/test: install missing Debian packages, configure, build.
# Sourced, not run.

FSI_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
FSI_BUILD=${FSI_BUILD:-$FSI_ROOT/build}

# Every package the build, the tests and the plots need, from Debian 12's archive.
FSI_PACKAGES=(
  build-essential cmake pkg-config git
  openmpi-bin libopenmpi-dev          # MPI: the MPMD launch, intercommunicators, ports
  libeigen3-dev                       # dense/sparse linear algebra in element kernels
  libmetis-dev                        # partition of the fluid mesh
  libhdf5-openmpi-dev hdf5-tools      # collective XDMF/HDF5 output (parallel build)
  libyaml-cpp-dev                     # scene configs
  libgtest-dev googletest             # tests
  libgmsh-dev gmsh                    # .geo geometry -> mesh at run time
  libhypre-dev                        # BoomerAMG-preconditioned CG for the pressure Laplacian
  libsuitesparse-dev                  # CHOLMOD/UMFPACK sparse direct factorisation
  gnuplot-nox                         # PNG plots of tip displacement and speed-accuracy curves
)

fsi_install_packages() {
  local missing=()
  for p in "${FSI_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "[setup] installing missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "[setup] error: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

fsi_build() {
  local type=${FSI_BUILD_TYPE:-Release}
  # Configure every time: cheap when nothing changed, and it repairs a tree whose last configure
  # failed (a CMakeCache.txt without a Makefile).
  cmake -S "$FSI_ROOT" -B "$FSI_BUILD" -DCMAKE_BUILD_TYPE="$type" ${FSI_CMAKE_ARGS:-} >/dev/null
  cmake --build "$FSI_BUILD" -j "${FSI_JOBS:-2}"
}

# Open MPI: allow root (CI runs as root) and keep all traffic on loopback. Set for our runs only.
fsi_mpi_env() {
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
  export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_hwloc_base_binding_policy=none
}
