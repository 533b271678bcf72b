// template_kind.template_name: the algorithm, as plain functions the test calls directly.
#pragma once

#include <vector>

#include <meshdiff/comparison.h>
#include <meshdiff/progress.h>

namespace template_name {

//! Per BASE vertex: the distance to its comparison point on OTHER (the point the engine paired
//! it with), in mesh units. Replace with your metric. \throw meshdiff::Cancelled
std::vector<double> compute(const meshdiff::Comparison& cmp, meshdiff::Progress& progress);

}  // namespace template_name
