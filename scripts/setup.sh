#!/usr/bin/env bash
# Installs every Debian 12 package tabvbench needs. Idempotent: re-running it
# installs nothing new. Nothing in the project may rely on a package that is
# not listed here.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git ca-certificates
  libeigen3-dev          # linear algebra
  libbullet-dev          # physics and ray casts
  liboctomap-dev         # the robot's map semantics, OcTreeKey, map.bt export
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev   # procedural building meshes
  libosmesa6-dev libgl-dev   # offscreen rendering (pictures, GL depth sensor)
  libpng-dev             # PNG output
  libtomlplusplus-dev    # scene / experiment specs
  libcli11-dev           # command line
  libspdlog-dev libfmt-dev   # logging
  libtbb-dev             # persistent worker pools
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  nlohmann-json3-dev     # scene.json / manifest.json
  gnuplot-nox            # report plots
  slurm-wlm munge        # the Slurm job-array test (a real single-node Slurm, no systemd)
  procps                 # pgrep/ps in the test scripts
)

# `setup.sh --fuzz`: also clang and its sanitizer/libFuzzer runtime, for scripts/fuzz.sh only
# (the build, the tests and CI need none of them).
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang libclang-rt-14-dev)
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get -o DPkg::Lock::Timeout=300 update -qq
$SUDO apt-get -o DPkg::Lock::Timeout=300 install -y -qq --no-install-recommends "${missing[@]}"
