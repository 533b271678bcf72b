#!/usr/bin/env bash
# compare --images against the compare alone, both warm, on the bunny and its res4 level
# (never a test; issue 19's target: the whole --images run within 5x the compare).
#   bench/images.sh [BUILD_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
runs="${2:-3}"
data="${MESHDIFF_DATA:-../shared/data}"
base="$data/bun_zipper.ply"
other="$data/bun_zipper_res4.ply"
[ -f "$base" ] && [ -f "$other" ] || { echo "bench/images.sh: needs $base and $other"; exit 0; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
md="$build/bin/meshdiff"
"$md" compare "$base" "$other" --quiet >/dev/null                       # warm
"$md" compare "$base" "$other" --quiet --images "$out/warm" >/dev/null  # warm
for i in $(seq "$runs"); do
  /usr/bin/time -f "compare           %e s  %M KB" "$md" compare "$base" "$other" --quiet
  rm -rf "$out/img"
  /usr/bin/time -f "compare --images  %e s  %M KB" "$md" compare "$base" "$other" --quiet \
    --images "$out/img"
done
echo "files: $(find "$out/img" -type f | wc -l)"
