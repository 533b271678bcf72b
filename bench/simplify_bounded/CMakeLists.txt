# SPDX-License-Identifier: MIT
# Speed and measured error of simplifier.envelope and simplifier.jade (never part of the
# tests). Built when the top level adds this folder (-DMESHDIFF_BENCH=ON); run.sh drives it.
add_executable(simplify_bounded_bench simplify_bounded_bench.cpp)
target_link_libraries(simplify_bounded_bench PRIVATE simplifier_envelope_algo
  simplifier_jade_algo metric_hausdorff_algo)
target_compile_features(simplify_bounded_bench PRIVATE cxx_std_20)
add_dependencies(simplify_bounded_bench ${MESHDIFF_ALL_PLUGINS})
