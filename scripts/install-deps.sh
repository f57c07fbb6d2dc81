#!/usr/bin/env bash
# Installs the Debian 12 packages crowdwalk needs that are missing (as root; a no-op when all
# are present). The list is the single source of what the project needs beyond a base system:
# checked on a minimal debootstrap of bookworm (doc/fresh-machine.md), where it is enough to
# build, test and run the demo.
set -euo pipefail
packages=(
  build-essential cmake                         # g++ 12, make, CMake 3.25 (with ctest)
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev                 # tests and benchmarks (both built by default)
  chromium                                      # headless browser for the viewer's page test (tests/viewer)
  python3 python3-matplotlib                    # /usr/bin/python3: the viewer's browser/figure tests and the still figure
                                                # (and crowdwalk report's plots, scripts/report/plots.py)
  pybind11-dev python3-pybind11 python3-dev       # the Python module crowdwalk (python/, doc/python.md), for /usr/bin/python3
  python3-numpy python3-pytest                  # its arrays and its tests (ctest python_*)
  slurm-wlm munge                               # the eval module's loopback Slurm test (scripts/slurm/test-slurm-loopback.sh)
  clang libfuzzer-14-dev                        # the sanitizer build and the fuzz harnesses (scripts/sanitize.sh, scripts/fuzz.sh)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "crowdwalk: installing missing Debian packages: ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "crowdwalk: run as root (or install them yourself): apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "crowdwalk: (apt-get update and install; a few minutes on a fresh machine)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq || { echo "crowdwalk: apt-get update failed: check /etc/apt/sources.list and the network" >&2; exit 1; }
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "crowdwalk: Debian packages installed" >&2
fi
