// template_kind.template_name: the algorithm, as plain functions the test calls directly: shortest
// edge first, each edge collapsed to its midpoint, until the face target is met. No quality or
// topology checks: a template to replace with your method.
#pragma once

#include <cstddef>

#include <meshdiff/progress.h>
#include <meshdiff/simplifier.h>

namespace template_name {

//! \pre check_mesh(input). \throw meshdiff::Cancelled
meshdiff::SimplifyResult simplify(const meshdiff::TriangleMesh& input, std::size_t target_faces,
                                  meshdiff::Progress& progress);

}  // namespace template_name
