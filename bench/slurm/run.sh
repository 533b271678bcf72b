#!/usr/bin/env bash
# The Slurm executor's overhead against a local run, on a one-node cluster started here
# (tests/slurm/cluster.sh; needs root and Slurm): the issue's small study (the built-in
# isosurface, three methods, two levels, every metric), each run on a fresh DIR.
#   bench/slurm/run.sh [BUILD_DIR] [RESOLUTION]
# Prints the local time, the Slurm time (submission to the gather job's end), the submission
# alone, and the overhead per task: (Slurm - local) / tasks, with the tasks' own time from their
# markers for the cache read and write.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$root/build}")
res=${2:-80}
exe="$build/bin/meshdiff"
work=$(mktemp -d /tmp/mdbench.XXXXXX)
trap '"$root/tests/slurm/cluster.sh" stop "$work/c" >/dev/null 2>&1 || true; sleep 1; rm -rf "$work"' EXIT
export SLURM_CONF=$("$root/tests/slurm/cluster.sh" start "$work/c")
cat > "$work/spec.json" <<SPEC
{"name": "slurm bench", "seed": 1,
 "datasets": [{"name": "iso", "mesh": "gen:isosurface?resolution=$res"}],
 "methods": ["quadric", "meshoptimizer", "openmesh"],
 "levels": [{"ratio": 0.5}, {"ratio": 0.2}],
 "images": {"size": [320, 260]}}
SPEC
now() { date +%s.%N; }
# A warm controller, as on a real cluster: one job through it before the timed runs.
warm=$(sbatch --parsable --mem=10M --output=/dev/null --wrap true)
while squeue -h -j "$warm" -o %i 2>/dev/null | grep -q .; do sleep 0.1; done
t0=$(now); "$exe" study "$work/spec.json" --out "$work/local" -q >/dev/null; t1=$(now)
local_s=$(echo "$t1 - $t0" | bc)
t0=$(now)
out=$("$exe" study "$work/spec.json" --out "$work/slurm" --executor slurm 2>/dev/null)
t1=$(now)
gather=$(echo "$out" | sed -n 's/.*gather job \([0-9]*\).*/\1/p')
while squeue -h -j "$gather" -o %i 2>/dev/null | grep -q .; do sleep 0.1; done
t2=$(now)
submit_s=$(echo "$t1 - $t0" | bc)
slurm_s=$(echo "$t2 - $t0" | bc)
tasks=$(ls "$work/slurm/slurm/tasks" | wc -l)
task_s=$(cat "$work/slurm/slurm/tasks/"*.json | sed -n 's/.*"seconds": \([0-9.e+-]*\).*/\1/p' | paste -sd+ | bc)
# A rerun with everything cached: submission, start and cache reads only.
t0=$(now)
out=$("$exe" study "$work/spec.json" --out "$work/slurm" --executor slurm 2>/dev/null)
gather=$(echo "$out" | sed -n 's/.*gather job \([0-9]*\).*/\1/p')
while squeue -h -j "$gather" -o %i 2>/dev/null | grep -q .; do sleep 0.1; done
t1=$(now)
cached_s=$(echo "$t1 - $t0" | bc)
printf 'study: gen:isosurface?resolution=%s, 3 methods x 2 levels, every metric, %s tasks, %s cores\n' "$res" "$tasks" "$(nproc)"
printf 'local run:                 %6.2f s\n' "$local_s"
printf 'slurm run (submit..gather):%6.2f s  (%.2fx the local run)\n' "$slurm_s" "$(echo "$slurm_s / $local_s" | bc -l)"
printf '  of which submission:     %6.2f s\n' "$submit_s"
printf '  tasks own time (sum):    %6.2f s\n' "$task_s"
printf 'overhead per task:         %6.2f s  ((slurm - local) / tasks)\n' "$(echo "($slurm_s - $local_s) / $tasks" | bc -l)"
printf 'rerun, all cached:         %6.2f s  (gather only)\n' "$cached_s"
