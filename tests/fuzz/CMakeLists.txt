# SPDX-License-Identifier: MIT
# One libFuzzer executable per reader (configure with clang and -DMESHDIFF_FUZZ=ON; see
# scripts/fuzz). Not part of the test suite.
foreach(fmt off obj ply stl vrml inventor)
  if(TARGET reader_${fmt}_algo)
    add_executable(fuzz_${fmt} fuzz_reader.cpp ${CMAKE_SOURCE_DIR}/plugins/readers/${fmt}/plugin.cpp)
    target_link_libraries(fuzz_${fmt} PRIVATE reader_${fmt}_algo)
    target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
