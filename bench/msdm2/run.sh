#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# MSDM2 speed and memory on igea.ply (269k faces) against a degraded copy of it, both
# directions, at 1 and 2 threads: issue 22's target is <= 0.1x the reference implementation's
# 28.9 s (MEPP2, one core, measured by the issue's author: MEPP2 is no Debian package and is not
# built here, so the peer's time is that figure, not a same-run measurement).
#   bench/msdm2/run.sh [BUILD]        (default build/; MESHDIFF_DATA or ../shared/data)
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
data="${MESHDIFF_DATA:-../shared/data}"
md=./$build/bin/meshdiff
[ -f "$data/igea.ply" ] || { echo "bench/msdm2: no $data/igea.ply" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The degraded copy: Draco's quantization at 9 bits moves every vertex by up to half a step,
# same connectivity and vertex order, like the reference's noise pairs.
"$md" simplify "$data/igea.ply" "$out/igea_q9.ply" --method draco --faces 1 \
  --set draco.quantization_bits=9 --quiet > /dev/null
faces=$(( $("$md" info "$data/igea.ply" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["faces"])') * 2 ))
for threads in 1 2; do
  "$md" compare "$data/igea.ply" "$out/igea_q9.ply" --metrics msdm2 --threads $threads --quiet \
    > /dev/null  # warm
  /usr/bin/time -f "%e %M" -o "$out/time" "$md" compare "$data/igea.ply" "$out/igea_q9.ply" \
    --metrics msdm2 --threads $threads --report "$out/r.json" --quiet > /dev/null
  read -r wall rss < "$out/time"
  metric=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(r["timings_s"]["msdm2"])' "$out/r.json" 2>/dev/null || echo "?")
  python3 - "$threads" "$wall" "$rss" "$metric" "$faces" <<'PY'
import sys
t, wall, rss, metric, faces = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], int(sys.argv[5])
print(f"msdm2 igea vs 9-bit copy, {t} thread(s): process {wall:.2f} s (metric {metric} s), "
      f"{rss/1024:.0f} MB = {rss*1024/faces:.0f} B/triangle of both; "
      f"ratio to the reference's 28.9 s: {wall/28.9:.3f}")
PY
done
