#!/usr/bin/env bash
# A suite as a Slurm job array, one episode per array task (README "Suites"):
#   build/peacock-bench suite plan bench/suites/paper.yaml --out /shared/results/paper > plan.txt
#   sbatch --array=1-$(wc -l < plan.txt)%32 scripts/slurm_suite.sbatch plan.txt
#   build/peacock-bench suite report /shared/results/paper --plots      # after the array ends
# Each line of plan.txt is self-contained; the results folder must be on a filesystem every
# node sees. A task that dies leaves no half folder; resubmitting the array reruns only what
# is missing (each line skips an episode that is already complete with the same spec).
#SBATCH --job-name=peacock-suite
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
plan=${1:?usage: sbatch --array=1-N scripts/slurm_suite.sbatch PLAN_FILE}
task=${SLURM_ARRAY_TASK_ID:?not inside a Slurm array}
[[ -f $plan && -r $plan ]] || { echo "slurm_suite: plan file '$plan' is not a readable file" >&2; exit 2; }
lines=$(wc -l <"$plan")
# Array task ids count lines from 1 (sed took "0p" as a raw error).
if ! [[ $task =~ ^[0-9]+$ ]] || ((task < 1 || task > lines)); then
  echo "slurm_suite: array task id '$task' is not a line of $plan (1-$lines): submit with --array=1-$lines" >&2
  exit 2
fi
line=$(sed -n "${task}p" "$plan")
[[ -n $line ]] || { echo "slurm_suite: line $task of $plan is empty" >&2; exit 2; }
exec bash -c "$line"
