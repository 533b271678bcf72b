#!/usr/bin/env bash
# Simplification speed and quality, same machine, same run: simplifier.quadric against
# meshoptimizer (meshopt_simplify), OpenMesh Decimater + ModQuadric and CGAL 5.5 Garland-Heckbert
# policies on a smooth gen:isosurface (~1M faces at resolution 400) reduced to TARGET faces.
#   bench/simplify/run.sh [RESOLUTION] [TARGET_FACES]
# Env: MESHDIFF_BENCH_BUILD (build folder, default build-bench), MESHDIFF_JOBS (default 2).
# Prints one row per method (simplifier.quadric with its defaults: passes on all cores; then on
# one thread; then its heap schedule): simplification wall and CPU time (in-process, without
# I/O; CPU time, of all threads together, is the fairer number on a shared machine), peak
# whole-process RSS (/usr/bin/time, includes reading the input), faces reached, and the symmetric
# Hausdorff distance to the input (metric.hausdorff's bounded algorithm, upper bound).
set -euo pipefail
cd "$(dirname "$0")/../.."
res="${1:-400}"
target="${2:-100000}"
build="${MESHDIFF_BENCH_BUILD:-build-bench}"
apt_needed=()
for p in libcgal-dev libeigen3-dev libmeshoptimizer-dev libopenmesh-dev libgmp-dev libmpfr-dev time; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || apt_needed+=("$p")
done
if [ ${#apt_needed[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${apt_needed[@]}"
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMESHDIFF_BENCH=ON "${launcher[@]}" >/dev/null
cmake --build "$build" -j "${MESHDIFF_JOBS:-2}" --target bench_simplify bench_simplify_openmesh \
  bench_simplify_cgal >/dev/null
bin="$build/bin"
dir="$build/data"
mkdir -p "$dir"
fine="$dir/simplify_fine_$res.off"
[ -f "$fine" ] || "$bin/bench_simplify" gen "$res" "$fine"
echo "input: gen:isosurface?resolution=$res ($(head -2 "$fine" | tail -1 | awk '{print $2}') faces) -> $target faces"
printf "%-26s %9s %9s %9s %9s %11s\n" method wall_s cpu_s rss_MB faces H_sym
row() { # label, output, extra arguments after the target (unquoted, may be empty), command...
  local label=$1 out=$2 extra=$3; shift 3
  # warm, as bench/run.sh: the same command once untimed right before (the first row of a run
  # otherwise pays the VM's page faults on memory the guest handed back: 0.94 s against 0.75 s)
  # shellcheck disable=SC2086
  "$@" "$out" "$target" $extra >/dev/null
  # shellcheck disable=SC2086
  /usr/bin/time -f "%M" -o /tmp/meshdiff_simplify_rss "$@" "$out" "$target" $extra \
    >/tmp/meshdiff_simplify_out
  local secs cpu faces rss h
  secs=$(awk '{print $2}' /tmp/meshdiff_simplify_out)
  cpu=$(awk '{print $4}' /tmp/meshdiff_simplify_out)
  faces=$(awk '{print $6}' /tmp/meshdiff_simplify_out)
  rss=$(( $(tail -1 /tmp/meshdiff_simplify_rss) / 1024 ))
  h=$("$bin/bench_simplify" hsym "$fine" "$out" | awk '{print $2}')
  printf "%-26s %9s %9s %9s %9s %11s\n" "$label" "$secs" "$cpu" "$rss" "$faces" "$h"
}
row "simplifier.quadric" "$dir/simplify_quadric.off" "" "$bin/bench_simplify" quadric "$fine"
row "quadric, 1 thread" "$dir/simplify_quadric_1.off" "1" "$bin/bench_simplify" quadric "$fine"
row "quadric schedule=heap" "$dir/simplify_quadric_heap.off" "1 heap" "$bin/bench_simplify" quadric \
  "$fine"
row "meshoptimizer 0.18" "$dir/simplify_meshopt.off" "" "$bin/bench_simplify" meshopt "$fine"
row "OpenMesh ModQuadric" "$dir/simplify_openmesh.off" "" "$bin/bench_simplify_openmesh" "$fine"
row "CGAL 5.5 GH plane" "$dir/simplify_cgal.off" "" "$bin/bench_simplify_cgal" "$fine"
