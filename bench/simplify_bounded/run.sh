#!/usr/bin/env bash
# Speed, peak memory and measured error of simplifier.envelope and simplifier.jade on a smooth
# ~1M-triangle gen:isosurface reduced to TARGET faces (the issue asks for under 60 s each).
#   bench/simplify_bounded/run.sh [RESOLUTION] [TARGET_FACES] [EPSILON_REL]
# Builds build-bench/ (Release, -DMESHDIFF_BENCH=ON) and times each method as a whole process
# with /usr/bin/time (wall, user CPU, max RSS); the program prints the simplification time
# alone, the faces reached and the symmetric Hausdorff upper bound measured by metric.hausdorff.
set -euo pipefail
cd "$(dirname "$0")/../.."
res="${1:-400}"
target="${2:-100000}"
eps="${3:-0.005}"
cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DMESHDIFF_BENCH=ON -DMESHDIFF_TESTS=OFF >/dev/null
cmake --build build-bench -j "${MESHDIFF_JOBS:-2}" --target simplify_bounded_bench >/dev/null
for method in envelope jade; do
  /usr/bin/time -f "$method process: %e s wall, %U s user, %M KB peak" \
    ./build-bench/bin/simplify_bounded_bench "$method" "gen:isosurface?resolution=$res" "$target" "$eps"
done
