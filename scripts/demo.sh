#!/usr/bin/env bash
# The main job: what `./quickstart.sh demo` runs after building. Uses only files in the repository.
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")/.." && pwd)
exe="$build/apps/crowdwalk/crowdwalk"
echo "== crowdwalk solve examples/walking_mpc_example.dat"
"$exe" solve "$here/examples/walking_mpc_example.dat"
