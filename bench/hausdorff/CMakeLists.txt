# SPDX-License-Identifier: MIT
# Benchmarks of metric.hausdorff (never part of the tests). Built when the top level adds this
# folder; the CGAL reference only where CGAL is installed (Debian: libcgal-dev).
add_executable(hausdorff_bench hausdorff_bench.cpp)
target_link_libraries(hausdorff_bench PRIVATE metric_hausdorff_algo reader_gen_algo)
target_compile_features(hausdorff_bench PRIVATE cxx_std_20)

find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(hausdorff_cgal_bench cgal_bench.cpp)
  target_link_libraries(hausdorff_cgal_bench PRIVATE reader_gen_algo CGAL::CGAL)
  target_compile_features(hausdorff_cgal_bench PRIVATE cxx_std_20)
endif()
