#!/usr/bin/env bash
# The Python module's benchmarks (bench/python/bench.py): Ctrl-C delay and memory over the CLI.
#   bench/python/run.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$(realpath "${1:-build}")
export MESHDIFF_PLUGIN_PATH= MESHDIFF_USER_PLUGIN_DIR=
PYTHONPATH="$build/python" /usr/bin/python3 bench/python/bench.py "$build/bin/meshdiff"
