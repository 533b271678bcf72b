// SPDX-License-Identifier: MIT
// Fast paths of the common binary vertex and triangle records (internal to reader.ply).
#pragma once

#include <cstdint>

#include "meshdiff/progress.h"
#include "ply_header.h"
#include "ply_layout.h"
#include "ply_records.h"
#include "ply_sources.h"

namespace meshdiff::ply::detail {

//! \brief The common binary vertex record, read without the per-property dispatch: scalars
//! only, x, y and z float or double, nothing else kept (no normals, colours or fields), so
//! every record has the same size and the coordinates fixed offsets. A 1M-face file loads
//! ~10x faster. \return false (nothing read) when the layout does not fit or the bytes are
//! too few; the general loop then reads the element and reports where it ends.
//! Instantiated for BinarySource<true> and BinarySource<false> in ply_fixed_layout.cpp.
template <class Source>
bool read_vertices_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                         Progress& progress);

//! \brief Triangles of the common binary face element (one index list with an 8-bit count and
//! 32-bit indices, nothing else), read without the per-property dispatch for as long as the
//! records are triangles. \return the records read; the general loop goes on from there.
//! Instantiated as read_vertices_fixed.
template <class Source>
std::uint64_t read_triangles_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                                   Progress& progress);

extern template bool read_vertices_fixed(BinarySource<true>&, const Element&, const Layout&,
                                         Builder&, Progress&);
extern template bool read_vertices_fixed(BinarySource<false>&, const Element&, const Layout&,
                                         Builder&, Progress&);
extern template std::uint64_t read_triangles_fixed(BinarySource<true>&, const Element&,
                                                   const Layout&, Builder&, Progress&);
extern template std::uint64_t read_triangles_fixed(BinarySource<false>&, const Element&,
                                                   const Layout&, Builder&, Progress&);

}  // namespace meshdiff::ply::detail
