// template_kind.template_name: the algorithm, as plain functions the test calls directly: a
// line-based text format, `v X Y Z` per vertex and `f I J K` per triangle (0-based indices), `#`
// comments. Replace with your format.
#pragma once

#include <string>
#include <string_view>

#include <meshdiff/mesh.h>
#include <meshdiff/progress.h>

namespace template_name {

//! \throw meshdiff::IOError "SOURCE:LINE: what" on a syntax error,
//!        meshdiff::InvalidInputError on an index out of range or a non-finite coordinate.
meshdiff::TriangleMesh read(std::string_view bytes, const std::string& source,
                            meshdiff::Progress& progress);
//! The file of `mesh`, which read() reads back exactly (17 significant digits).
std::string write(const meshdiff::TriangleMesh& mesh);

}  // namespace template_name
