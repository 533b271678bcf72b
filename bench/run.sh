#!/usr/bin/env bash
# Speed of the hot paths against CGAL 5.5 on the same machine, same run, same files.
#   bench/run.sh [RESOLUTION] [TARGET_FACES] [compare]
# Builds build-bench/ (Release, -DMESHDIFF_BENCH=ON), makes a fine gen:isosurface pair and its
# meshoptimizer simplification, then times whole processes with /usr/bin/time (wall, max RSS).
# `compare` skips the simplification benches. Env: MESHDIFF_BENCH_BUILD (a Release build folder
# to reuse, e.g. build: the bench targets are added to it, its tests kept), MESHDIFF_JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."
res="${1:-400}"
target="${2:-100000}"
parts="${3:-all}"
build="${MESHDIFF_BENCH_BUILD:-build-bench}"
apt_needed=()
for p in libcgal-dev libmeshoptimizer-dev libgmp-dev libmpfr-dev libembree-dev time; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || apt_needed+=("$p")
done
if [ ${#apt_needed[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${apt_needed[@]}"
fi
if [ "$build" = build-bench ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMESHDIFF_BENCH=ON -DMESHDIFF_TESTS=OFF >/dev/null
else
  cmake -S . -B "$build" -DMESHDIFF_BENCH=ON >/dev/null
fi
cmake --build "$build" -j "${MESHDIFF_JOBS:-2}" --target meshdiff bench_make_pair bench_cgal bench_embree >/dev/null
dir=$build/data
mkdir -p "$dir"
fine="$dir/fine_$res.ply"
coarse="$dir/coarse_${res}_$target.ply"
[ -f "$coarse" ] || ./$build/bin/bench_make_pair "$res" "$target" "$fine" "$coarse"
md=./$build/bin/meshdiff
# Each command runs once untimed right before its timed run (WARM=0 turns this off): on this
# project's VM, memory freed more than ~3 s earlier has been handed back to the host, and a
# process that touches it again pays ~2 ms per MB in host page faults (0.15-0.2 s of system
# time for a 1M-face compare, whichever program runs). Both peers get the same treatment.
timed() { # label, command...: prints "label wall_s rss_mb"
  local label=$1; shift
  if [ "${WARM:-1}" = 1 ]; then "$@" >/dev/null 2>&1 || true; fi
  /usr/bin/time -f "%e %M" -o /tmp/meshdiff_bench_time "$@" >/dev/null
  read -r wall rss </tmp/meshdiff_bench_time
  printf "%-44s %8.2f s %8.0f MB\n" "$label" "$wall" "$((rss / 1024))"
  echo "$wall" >/tmp/meshdiff_bench_last
}
ratio() { python3 -c "print(f'  ratio meshdiff/CGAL: {$1/$2:.3f}')"; }
diag=$($md info "$fine" --json --quiet | python3 -c "import json,sys; print(json.load(sys.stdin)['bbox_diagonal'])")
tol=$(python3 -c "print(1e-4 * $diag)")
echo "pair: $fine / $coarse, diag $diag"
for dirn in "fine coarse" "coarse fine"; do
  set -- $dirn
  a="$dir/${1}_$res.ply"; [ "$1" = coarse ] && a="$coarse"
  b="$dir/${2}_$res.ply"; [ "$2" = coarse ] && b="$coarse"
  timed "CGAL exact distance $1->$2" ./$build/bin/bench_cgal distance "$a" "$b"; c=$(cat /tmp/meshdiff_bench_last)
  timed "meshdiff exact distance $1->$2 (2 threads)" $md compare "$a" "$b" --metrics distance --threads 2 --quiet; m=$(cat /tmp/meshdiff_bench_last)
  ratio "$m" "$c"
  timed "meshdiff exact distance $1->$2 (1 thread)" $md compare "$a" "$b" --metrics distance --threads 1 --quiet; m=$(cat /tmp/meshdiff_bench_last)
  ratio "$m" "$c"
done
WARM=0 timed "CGAL bounded symmetric Hausdorff 1e-4 diag" ./$build/bin/bench_cgal hausdorff "$fine" "$coarse" "$tol"; c=$(cat /tmp/meshdiff_bench_last)
timed "meshdiff bounded symmetric Hausdorff 1e-4" $md compare "$fine" "$coarse" --metrics hausdorff --threads 2 --quiet; m=$(cat /tmp/meshdiff_bench_last)
ratio "$m" "$c"
timed "meshdiff bounded symmetric Hausdorff 1e-6" $md compare "$fine" "$coarse" --metrics hausdorff --set hausdorff.tolerance=1e-6 --threads 2 --quiet
timed "meshdiff full default compare" $md compare "$fine" "$coarse" --threads 2 --quiet
echo "closest-point index, same queries (fine vertices onto the coarse mesh):"
./$build/bin/bench_embree "$coarse" "$fine"
[ "$parts" = compare ] && exit 0
export MESHDIFF_BENCH_BUILD="$build"
echo "simplification (bench/simplify/run.sh):"
bench/simplify/run.sh "$res" "$target"
echo "error-bounded simplification (bench/simplify_bounded/run.sh):"
bench/simplify_bounded/run.sh "$res" "$target"
