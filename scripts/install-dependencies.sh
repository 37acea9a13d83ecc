#!/usr/bin/env bash
# Installs the Debian 12 packages post needs to build, test, benchmark and plot, skipping those
# already installed. Run as root (or with sudo). Safe to run again. With --peers it also installs
# the benchmarks' peers: SUNDIALS (libsundials-dev, large: it brings MPI and PETSc), the CVODE
# peer of the integrator suite, NLopt (libnlopt-cxx-dev), the SLSQP peer of the optimizer, and
# Open MPI, with which the studies' runs across processes are built and tested, and clang 14 with
# its libFuzzer runtime, for the namelist reader's fuzzer (the fuzz preset).
set -euo pipefail

packages=(
  g++ cmake make          # compiler and build
  libeigen3-dev           # Eigen 3.4: fixed-size linear algebra
  libboost-dev            # Boost headers: Hana
  doctest-dev             # tests
  libcli11-dev            # the post program's command line
  libbenchmark-dev        # Google Benchmark
  gnuplot-nox             # the examples' plots
)
if [[ "${1:-}" == "--peers" ]]; then
  packages+=(libsundials-dev)   # CVODE, a peer in benchmarks/integrators
  packages+=(libnlopt-cxx-dev)  # SLSQP, a peer in benchmarks/optimizer_ratios
  packages+=(libopenmpi-dev openmpi-bin)  # MPI: post/study/mpi_study.hpp, ascent_dispersions under mpiexec
  packages+=(clang-14 libclang-rt-14-dev)  # libFuzzer: tests/fuzz
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
  echo "post: all build dependencies are installed"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "post: run as root to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "post: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
