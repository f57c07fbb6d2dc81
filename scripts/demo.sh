#!/usr/bin/env bash
# The main job: what `./quickstart.sh demo` runs after building. Uses only files in the repository;
# outputs go under the build folder. A step whose sub-command or input is not in this checkout
# yet is skipped with a message (the project is still growing), not failed.
#   scripts/demo.sh BUILD_DIR
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")/.." && pwd)
exe="$build/apps/crowdwalk/crowdwalk"
[ -x "$exe" ] || { echo "demo: $exe not found (build first: ./quickstart.sh build)" >&2; exit 1; }

has_command() { "$exe" --help 2>/dev/null | grep -qE "^ +$1( |$)"; }
ran=0
pictures=()

scenario="$here/scenarios/walk-alone.yaml"
if has_command run && [ -f "$scenario" ]; then
  out="$build/demo/walk-alone"
  echo "== crowdwalk run scenarios/walk-alone.yaml --out $out"
  "$exe" run "$scenario" --out "$out"
  ran=$((ran + 1))
else
  echo "== skipped: crowdwalk run scenarios/walk-alone.yaml (the 'run' sub-command or the scenario is not in this checkout yet)"
fi

crowd_scenario="$here/scenarios/crowd-demo.yaml"
if has_command compare && [ -f "$crowd_scenario" ]; then
  out="$build/demo/crowd-demo"
  echo "== crowdwalk compare scenarios/crowd-demo.yaml --seed 1 --out $out   (the four strategies, one stored crowd)"
  "$exe" compare "$crowd_scenario" --seed 1 --out "$out"
  ran=$((ran + 1))
  # A picture of each run: the replay page (one offline HTML file) and the still figure (PNG, SVG).
  for run in "$out"/*/; do
    run=${run%/}
    name=$(basename "$run")
    "$exe" view "$run" --out "$out/$name.html" --figure "$out/$name" >/dev/null
    pictures+=("$out/$name.html" "$out/$name.png")
  done
else
  echo "== skipped: crowdwalk compare scenarios/crowd-demo.yaml (not in this checkout yet)"
fi

example="$here/examples/walking_mpc_example.dat"
if [ -f "$example" ]; then
  echo "== crowdwalk solve examples/walking_mpc_example.dat"
  "$exe" solve "$example"
  ran=$((ran + 1))
else
  echo "== skipped: crowdwalk solve examples/walking_mpc_example.dat (the example hierarchy is not in this checkout yet)"
fi

if ((ran == 0)); then
  echo "== nothing to demonstrate yet beyond the build; the program's sub-commands:"
  "$exe" --help
fi

if ((${#pictures[@]})); then
  echo
  echo "== open these to see the robot in the crowd (replay pages, then still figures):"
  for p in "${pictures[@]}"; do [[ $p == *.html ]] && echo "   $p"; done
  for p in "${pictures[@]}"; do [[ $p == *.png ]] && echo "   $p"; done
fi
