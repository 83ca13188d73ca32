#!/usr/bin/env bash
# One shard of a wfsim bench sweep per Slurm array task. From the repository root:
#
#   sbatch --array=1-N [-c CPUS] tools/slurm/sweep.sbatch RESULTS_DIR [bench flags...]
#
# Task K runs `wfsim bench FLAGS --shard K/N --jobs CPUS -o RESULTS_DIR/shard-K-of-N.csv`.
# Submitting the same command again after a failure redoes only the runs not yet in the shard
# files (bench resumes); so does resubmitting some tasks only (--array=2,5): N is the one recorded
# in RESULTS_DIR/sweep.args by the first submission, which later ones must match.
# Then: tools/slurm/merge RESULTS_DIR -o sweep.csv
#
# WFSIM names the binary (default: build/wfsim in the folder sbatch ran in).
#SBATCH --job-name=wfsim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

fail() {
  echo "sweep.sbatch: $*" >&2
  exit 2
}

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || fail "not an array task; submit with sbatch --array=1-N"
[ $# -ge 1 ] || fail "usage: sbatch --array=1-N tools/slurm/sweep.sbatch RESULTS_DIR [bench flags...]"
results=$1
shift
for arg in "$@"; do
  case "$arg" in
    --shard | --shard=* | --jobs | --jobs=* | -o | --output | --output=* | --list)
      fail "'$arg' is set by this script per task; give only the sweep's flags"
      ;;
  esac
done
wfsim=${WFSIM:-${SLURM_SUBMIT_DIR:-.}/build/wfsim}
[ -x "$wfsim" ] || fail "no wfsim binary at '$wfsim' (build it, or set WFSIM)"
mkdir -p "$results"

# The first task to get here records the sweep (hard links are atomic: one wins), so that every
# task of this and later submissions runs the same sweep in the same number of shards.
record=$results/sweep.args
mine=$(mktemp "$results/.sweep.args.XXXXXX")
trap 'rm -f "$mine"' EXIT
{
  echo "${SLURM_ARRAY_TASK_COUNT}"
  printf '%s\n' "$@"
} >"$mine"
if ! ln "$mine" "$record" 2>/dev/null; then
  [ "$(tail -n +2 "$record")" = "$(tail -n +2 "$mine")" ] ||
    fail "$results holds another sweep (its flags, in $record, differ from these); use a new folder"
fi
shards=$(head -n 1 "$record")
if [ "$SLURM_ARRAY_TASK_ID" -lt 1 ] || [ "$SLURM_ARRAY_TASK_ID" -gt "$shards" ]; then
  fail "task $SLURM_ARRAY_TASK_ID is outside the $shards shards recorded in $record"
fi

"$wfsim" bench "$@" --shard "$SLURM_ARRAY_TASK_ID/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  -o "$results/shard-$SLURM_ARRAY_TASK_ID-of-$shards.csv"
