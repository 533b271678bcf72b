#!/usr/bin/env bash
# Frame times of meshdiff-gui on a 1M-triangle pair under Mesa llvmpipe in Xvfb (never a test).
#   bench/gui_frame.sh [BUILD_DIR]
# The GUI prints, with --screenshot, the mean time of its idle frames, the time of the last
# redraw of the three views and of the last mapping (a recolour uploads colours only); with
# --orbit 24, the mean and largest drawing time per frame while the camera turns (the proxies)
# and the full-resolution drawing once it rests.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
base='gen:sphere?slices=1000&stacks=500'      # 998,000 triangles
other='gen:icosphere?subdivisions=7'          # 327,680 triangles
for mapping in rainbow glyph; do
  echo "mapping.$mapping:"
  /usr/bin/time -f "  whole run %e s, peak %M KB" xvfb-run -a -s '-screen 0 1280x800x24' \
    "$build/bin/meshdiff-gui" "$base" "$other" --metrics distance --mapping "$mapping" \
    --screenshot /tmp/meshdiff_gui_bench.png --frames 20 --orbit 24 | sed 's/^/  /'
done
