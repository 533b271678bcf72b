// SPDX-License-Identifier: MIT
// The two collapse orders of simplifier.quadric (internal), one file each: both build the
// editable mesh (editable_mesh.h), collapse until `face_target` live faces remain or no collapse
// of error <= max_error is left, and return the result (see quadric.h for what it holds).
#pragma once

#include <cstddef>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"
#include "quadric.h"

namespace meshdiff::quadric {

//! Schedule::Heap: always the globally cheapest collapse next (heap_schedule.cpp).
SimplifyResult run_heap_schedule(const TriangleMesh& input, const Settings& settings,
                                 std::size_t face_target, double max_error, Progress& progress);

//! Schedule::Passes: batched passes over the edges sorted by cost (pass_schedule.cpp).
SimplifyResult run_pass_schedule(const TriangleMesh& input, const Settings& settings,
                                 std::size_t face_target, double max_error, Progress& progress);

}  // namespace meshdiff::quadric
