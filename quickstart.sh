#!/usr/bin/env bash
# crowdwalk quick start, on Debian 12 as root:
#   ./quickstart.sh demo   install what is missing, build, run the main job on its default scenario
#   ./quickstart.sh test   install what is missing, build, run every test
# The build goes to ./build (override with CROWDWALK_BUILD_DIR); the program is build/apps/crowdwalk/crowdwalk.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${CROWDWALK_BUILD_DIR:-$here/build}
what=${1:-demo}
case "$what" in demo|test|build) ;; *) echo "usage: $0 demo|test|build" >&2; exit 2;; esac

"$here/scripts/install-deps.sh"

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
# The demo needs only the program; the test command builds everything (library, tests, benchmarks).
case "$what" in
  demo) cmake --build "$build" -j"$jobs" --target crowdwalk ;;
  *) cmake --build "$build" -j"$jobs" ;;
esac

case "$what" in
  demo) "$here/scripts/demo.sh" "$build" ;;
  test) cd "$build" && ctest --output-on-failure -j"$jobs" ;;
  build) ;;
esac
