#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The plugin SDK as a researcher meets it (issue 15's "done when"): install the build into a
# fresh prefix, then, with nothing but that prefix and Debian's packages,
#   1. build examples/plugins/normal_angle and vertex_clustering out of tree and run their
#      tests (their own checks and the contract kit through <meshdiff/testing.h>);
#   2. pass `meshdiff check-plugin` on both;
#   3. see them in `meshdiff plugins`, in a compare, a simplify and a study's tables.md;
#   4. find a plugin in the user's folder;
#   5. build and test what `meshdiff new-plugin` writes for each of the four kinds.
#   tests/sdk/sdk_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap '[ -n "${MESHDIFF_KEEP_SDK_TEST:-}" ] || rm -rf "$work"' EXIT
export MESHDIFF_USER_PLUGIN_DIR= MESHDIFF_PLUGIN_PATH=
fail() { echo "sdk_test: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "install"; }
md=$prefix/bin/meshdiff
[ -f "$prefix/lib/cmake/meshdiff/meshdiffConfig.cmake" ] || fail "no meshdiffConfig.cmake"
gen=()
command -v ninja > /dev/null && gen=(-G Ninja)

# configure, build and ctest one out-of-tree project against the prefix only
build_project() {
  local from=$1 to=$2
  cmake -S "$from" -B "$to" "${gen[@]}" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$to.log" 2>&1 || { cat "$to.log"; fail "configure $from"; }
  cmake --build "$to" -j2 >> "$to.log" 2>&1 || { cat "$to.log"; fail "build $from"; }
  ctest --test-dir "$to" --output-on-failure > "$to.test.log" 2>&1 || { cat "$to.test.log"; fail "tests of $from"; }
  grep -q "100% tests passed" "$to.test.log" || { cat "$to.test.log"; fail "no tests ran in $from"; }
}

# 1, 2: the two worked examples
for ex in normal_angle vertex_clustering; do
  cp -r "$src/examples/plugins/$ex" "$work/$ex-src"  # out of the source tree too
  build_project "$work/$ex-src" "$work/$ex"
done
metric=$work/normal_angle/plugins/metric.normal_angle.so
simplifier=$work/vertex_clustering/plugins/simplifier.vertex_clustering.so
for so in "$metric" "$simplifier"; do
  "$md" check-plugin "$so" > "$work/check.log" || { cat "$work/check.log"; fail "check-plugin $so"; }
done
echo "sdk_test: examples built and checked"

# 3: plugins, compare, simplify, study
dirs=(--plugin-dir "$work/normal_angle/plugins" --plugin-dir "$work/vertex_clustering/plugins")
"$md" plugins "${dirs[@]}" > "$work/plugins.txt"
grep -q "metric.normal_angle" "$work/plugins.txt" || fail "plugins does not list metric.normal_angle"
grep -q "simplifier.vertex_clustering" "$work/plugins.txt" || fail "plugins does not list the simplifier"
grep -q "metric.normal_angle.so (--plugin-dir)" "$work/plugins.txt" || fail "plugins does not say where it came from"
grep -q "$prefix/lib/meshdiff/plugins (installed)" "$work/plugins.txt" || fail "installed folder not found from libmeshdiff_core"
# The Python module from the prefix: it finds the installed plugins from libmeshdiff_core.so
# (the host is /usr/bin/python3), and load_plugins adds an out-of-tree one.
pkg=$(find "$prefix/lib" -path "*-packages/meshdiff/__init__.py" | head -1)
if [ -n "$pkg" ]; then
  PYTHONPATH=$(dirname "$(dirname "$pkg")") /usr/bin/python3 - "$prefix" "$work/normal_angle/plugins" \
    > "$work/python.txt" 2>&1 <<'PY' || { cat "$work/python.txt"; fail "python module from the prefix"; }
import sys, meshdiff
prefix, extra = sys.argv[1], sys.argv[2]
assert meshdiff.__file__.startswith(prefix), meshdiff.__file__
files = {p["id"]: p["file"] for p in meshdiff.plugins()}
assert files["metric.distance"].startswith(prefix + "/lib/meshdiff/plugins"), files["metric.distance"]
assert meshdiff.load_plugins(extra) == ["metric.normal_angle"]
r = meshdiff.compare("gen:sphere?subdivisions=4", "gen:torus", metrics=["normal_angle"])
assert r.stats, r
print("python ok")
PY
fi
"$md" compare 'gen:sphere?subdivisions=4' 'gen:torus' --metrics normal_angle,distance "${dirs[@]}" \
  > "$work/compare.txt"
grep -q "^normal_angle.field: mean" "$work/compare.txt" || { cat "$work/compare.txt"; fail "compare"; }
"$md" simplify 'gen:sphere?subdivisions=5' "$work/s.ply" --method vertex_clustering --faces 400 \
  "${dirs[@]}" > "$work/simplify.txt"
[ -s "$work/s.ply" ] || fail "simplify wrote nothing"
cat > "$work/study.json" <<JSON
{"name": "sdk", "seed": 1,
 "datasets": [{"name": "sphere", "mesh": "gen:sphere?subdivisions=5"}],
 "methods": ["vertex_clustering", "quadric"],
 "metrics": ["normal_angle", "distance"],
 "levels": [{"faces": 400}],
 "images": {"size": [160, 120], "view": [30, 20]}}
JSON
"$md" study "$work/study.json" --out "$work/study" "${dirs[@]}" > "$work/study.txt" \
  || { cat "$work/study.txt"; fail "study"; }
grep -q "normal angle" "$work/study/tables.md" || { cat "$work/study/tables.md"; fail "tables.md has no normal angle column"; }
grep -q "vertex_clustering" "$work/study/tables.md" || fail "tables.md has no vertex_clustering row"
echo "sdk_test: plugins, compare, simplify and study use them"

# 4: the user's folder
mkdir -p "$work/user"
cp "$metric" "$work/user/"
MESHDIFF_USER_PLUGIN_DIR=$work/user "$md" plugins > "$work/user.txt"
grep -q "metric.normal_angle.so (user)" "$work/user.txt" || fail "the user folder is not searched"

# 5: new-plugin, one of each kind, built together
mkdir -p "$work/new"
cat > "$work/new/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.20)
project(new_plugins LANGUAGES CXX)
enable_testing()
foreach(d sdk_reader sdk_metric sdk_mapping sdk_simplifier)
  add_subdirectory(${d})
endforeach()
CM
for kind in reader metric mapping simplifier; do
  "$md" new-plugin "$kind" "sdk_$kind" --dir "$work/new/sdk_$kind" > /dev/null
done
build_project "$work/new" "$work/new-build"
new_plugins=("$work"/new-build/plugins/*.so)
[ ${#new_plugins[@]} -eq 4 ] || fail "new-plugin: ${#new_plugins[@]} plugins built, not 4"
for so in "${new_plugins[@]}"; do
  "$md" check-plugin "$so" > "$work/check.log" || { cat "$work/check.log"; fail "check-plugin $so"; }
done
echo "sdk_test: new-plugin's four kinds build, test and pass check-plugin"
