#!/usr/bin/env bash
# Large scans on this machine: the full default compare of a 50M-triangle mesh against a 500k
# one (both directions) next to the same command on the 1M / 10k pair of the same shapes, the
# quadric (passes) and meshoptimizer 50M -> 500k next to their 1M -> 10k runs, envelope and jade
# 1M -> 100k and 10M -> 1M, and `meshdiff info` of the 50M binary PLY next to the 1M one.
#   bench/large/run.sh [BUILD_DIR] [CACHE_DIR] [SCALE]
# The inputs are gen:bumpy spheres (frequency 1581: 49.99M triangles; 224: 1.0M; 158: 499k;
# 22: 9.7k; 707: 10.0M), written once to binary PLY in CACHE_DIR (default build/large-inputs)
# through the Python module. Each compare pair is one surface (seed 1) at two resolutions, as a
# scan and its coarse level: their distance shrinks with the coarse mesh's edges. (Two seeds
# gave two surfaces a mean 0.016 apart, measured at 1M/10k, with the same bumps at every size:
# about twice the 500k mesh's edge but a third of the 10k one's (edges estimated from the face
# counts), so a 50M query tested more faces than a 1M one: 2.8x the time per query.)
# SCALE (default 1) divides the large sizes by SCALE² for a trial run. Whole processes, wall
# time and peak RSS by /usr/bin/time; warm (each command run once untimed right before its timed
# runs; the fastest of three for commands under 30 s). Needs ~25 GB free disk at scale 1 and
# ~12 GB of memory.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$root/build}")
cache=$(realpath -m "${2:-$build/large-inputs}")
scale=${3:-1}
exe="$build/bin/meshdiff"
mkdir -p "$cache"
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}"
f_big=$((1581 / scale)); f_big_other=$((158 / scale)); f_10m=$((707 / scale))
make() {  # make NAME FREQUENCY SEED
  local out="$cache/$1.ply"
  [ -s "$out" ] || /usr/bin/python3 -c "import meshdiff; meshdiff.save(meshdiff.load('gen:bumpy?frequency=$2&seed=$3'), '$out')"
  echo "$out"
}
big=$(make big $f_big 1); big_other=$(make big_other_s1 $f_big_other 1)
one=$(make one 224 1); one_other=$(make one_other_s1 22 1)
ten=$(make ten $f_10m 1)
faces() { "$exe" info "$1" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['faces'])"; }
run() {  # run LABEL INPUT_FACES CMD... -> "LABEL seconds peak_MB bytes_per_triangle"
  local label=$1 tri=$2; shift 2
  # Warm, as bench/run.sh: the same command once untimed right before. The VM hands memory the
  # guest freed back to the host, and a process touching it again pays ~1-2 ms per MB in host
  # page faults (seconds for a 50M run; it made `info` of the 50M file take 2.9-6.4 s cold).
  # A command under 30 s is timed three times and its fastest run kept (the VM's neighbours
  # moved single runs by up to half within minutes); a longer one once. So a ratio of a large
  # run to a small one errs high, never low.
  "$@" >/dev/null 2>&1 || true
  local s="" kb="" runs=1 i=0
  while [ $i -lt $runs ]; do
    /usr/bin/time -f "%e %M" -o "$cache/time.txt" "$@" >/dev/null 2>&1 || true
    local t; t=$(tail -1 "$cache/time.txt")
    if [ -z "$s" ] || [ "$(echo "${t% *} < $s" | bc -l)" = 1 ]; then s=${t% *}; kb=${t#* }; fi
    [ $i -eq 0 ] && [ "$(echo "$s < 30" | bc -l)" = 1 ] && runs=3
    i=$((i + 1))
  done
  printf '%-44s %8.2f s %8.0f MB %6.0f B/tri\n' "$label" "$s" "$((kb / 1024))" "$(echo "$kb * 1024 / $tri" | bc -l)"
  echo "$label $s $kb" >> "$cache/results.txt"
}
: > "$cache/results.txt"
nb=$(faces "$big"); nbo=$(faces "$big_other"); n1=$(faces "$one"); n1o=$(faces "$one_other"); n10=$(faces "$ten")
echo "inputs: $nb / $nbo, $n1 / $n1o, $n10 triangles; $(nproc) cores"
run "compare 1M/10k, both directions" $((n1 + n1o)) "$exe" compare "$one" "$one_other" --both -q
run "compare 50M/500k, both directions" $((nb + nbo)) "$exe" compare "$big" "$big_other" --both -q
run "quadric 1M -> 10k" "$n1" "$exe" simplify "$one" "$cache/out.ply" --method quadric --faces 10000 -q
run "quadric 50M -> 500k" "$nb" "$exe" simplify "$big" "$cache/out.ply" --method quadric --faces $((nb / 100)) -q
run "meshoptimizer 1M -> 10k" "$n1" "$exe" simplify "$one" "$cache/out.ply" --method meshoptimizer --faces 10000 -q
run "meshoptimizer 50M -> 500k" "$nb" "$exe" simplify "$big" "$cache/out.ply" --method meshoptimizer --faces $((nb / 100)) -q
run "envelope 1M -> 100k" "$n1" "$exe" simplify "$one" "$cache/out.ply" --method envelope --faces 100000 -q
run "jade 1M -> 100k" "$n1" "$exe" simplify "$one" "$cache/out.ply" --method jade --faces 100000 -q
run "envelope 10M -> 1M" "$n10" "$exe" simplify "$ten" "$cache/out.ply" --method envelope --faces $((n10 / 10)) -q
run "jade 10M -> 1M" "$n10" "$exe" simplify "$ten" "$cache/out.ply" --method jade --faces $((n10 / 10)) -q
run "info 1M PLY" "$n1" "$exe" info "$one"
run "info 50M PLY" "$nb" "$exe" info "$big"
rm -f "$cache/out.ply" "$cache/time.txt"
/usr/bin/python3 - "$cache/results.txt" <<'PY'
import sys
r = {l.rsplit(' ', 2)[0]: (float(l.split()[-2]), int(l.split()[-1])) for l in open(sys.argv[1])}
def ratio(a, b): return r[a][0] / r[b][0]
print("ratios (time):")
print("  compare 50M/500k : 1M/10k       %.1fx (target <= 55x)" % ratio("compare 50M/500k, both directions", "compare 1M/10k, both directions"))
print("  quadric 50M : 1M                %.1fx (target <= 60x)" % ratio("quadric 50M -> 500k", "quadric 1M -> 10k"))
print("  meshoptimizer 50M : 1M          %.1fx" % ratio("meshoptimizer 50M -> 500k", "meshoptimizer 1M -> 10k"))
print("  info 50M : 1M                   %.1fx (target <= 50x)" % ratio("info 50M PLY", "info 1M PLY"))
PY
