#!/usr/bin/env bash
# Runs a crowdwalk sweep on a Slurm cluster as a job array (doc/eval.md §9): task i of N runs
#   crowdwalk sweep SWEEP --out OUT/shard-i --shard i/N
# (the runs whose index % N == i), and a merge job, started when every task has succeeded
# (--dependency=afterok), joins the shards into OUT/merged:
#   crowdwalk merge OUT/shard-* --out OUT/merged
#
# usage: scripts/slurm/sweep-array.sh SWEEP OUT N [sbatch options for the array tasks...]
#   e.g. scripts/slurm/sweep-array.sh scenarios/paper-fig4.yaml runs/fig4 8 --cpus-per-task=2 --time=30
# Environment: CROWDWALK=path of the crowdwalk program [default: crowdwalk on PATH].
# Prints the two job ids. A task stopped by its time limit (SIGTERM) keeps its finished runs;
# resubmitting the same command resumes every shard where it stopped, then merges.
# Logs: OUT/logs/shard-<i>.out and OUT/logs/merge.out.
set -euo pipefail
if (($# < 3)); then
  echo "usage: $0 SWEEP OUT N [sbatch options...]" >&2
  exit 2
fi
sweep=$(realpath "$1")
out=$(realpath -m "$2")
n=$3
shift 3
if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N: expected an integer >= 1, got '$n'" >&2
  exit 2
fi
crowdwalk=${CROWDWALK:-$(command -v crowdwalk || true)}
if [[ -z "$crowdwalk" || ! -x "$crowdwalk" ]]; then
  echo "$0: the crowdwalk program was not found: set CROWDWALK=/path/to/crowdwalk" >&2
  exit 2
fi
crowdwalk=$(realpath "$crowdwalk")
mkdir -p "$out/logs"

# The array: each task one shard, with as many threads as CPUs it was given.
array_id=$(sbatch --parsable --job-name=crowdwalk-sweep --array="0-$((n - 1))" \
  --output="$out/logs/shard-%a.out" "$@" <<JOB
#!/bin/bash
set -euo pipefail
exec "$crowdwalk" sweep "$sweep" --out "$out/shard-\$SLURM_ARRAY_TASK_ID" \\
  --shard "\$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" --jobs "\${SLURM_CPUS_PER_TASK:-1}"
JOB
)
array_id=${array_id%%;*}

# The merge, once every task has succeeded.
merge_id=$(sbatch --parsable --job-name=crowdwalk-merge --dependency="afterok:$array_id" \
  --output="$out/logs/merge.out" <<JOB
#!/bin/bash
set -euo pipefail
rm -rf "$out/merged"
shards=()
for ((i = 0; i < $n; ++i)); do shards+=("$out/shard-\$i"); done
exec "$crowdwalk" merge "\${shards[@]}" --out "$out/merged"
JOB
)
merge_id=${merge_id%%;*}
echo "array job $array_id ($n shards), merge job $merge_id: results in $out/merged"
