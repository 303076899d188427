#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test, benchmark and render
# (Chromium, its driver and Selenium: the browser tests of the HTML viewer, tests/browser/).
# Run as root (or with sudo). Safe to run again.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config git ca-certificates \
  libbox2d-dev libeigen3-dev libosmesa6-dev libyaml-cpp-dev coinor-libipopt-dev libceres-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev \
  libpng-dev libfmt-dev python3 python3-matplotlib ccache clang libclang-rt-14-dev slurm-wlm munge \
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest python3-pandas \
  python3-hypothesis python3-scipy chromium chromium-driver python3-selenium >/dev/null
echo "install-deps: all packages present"
