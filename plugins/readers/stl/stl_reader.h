// SPDX-License-Identifier: MIT
// STL (stereolithography) reader: ascii and binary, with optional vertex welding.
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"

namespace meshdiff::stl {

//! \brief Parses ascii or binary STL into a TriangleMesh.
//!
//! Which of the two a file is, is decided from its bytes, never from its first word alone
//! (many binary exporters start the 80-byte header with "solid"):
//! 1. at least 84 bytes and `84 + 50 * count == size` (count = uint32 at byte 80): binary;
//! 2. else, when the first word is `solid`: ascii. If that text does not parse, not one facet
//!    was read and the file holds control bytes (NUL, ...), it is read as binary after all, so
//!    a damaged binary file whose header begins with "solid" gets the binary diagnosis;
//! 3. else binary. Bytes after the announced triangles are ignored.
//!
//! Ascii: `solid [name]`, then facets `facet normal nx ny nz` / `outer loop` / `vertex x y z`
//! (3 times) / `endloop` / `endfacet`, then `endsolid [name]`; several solids per file;
//! keywords in any case. A facet with more than 3 vertices becomes a fan (and sets
//! `source_polygons`). Binary: 80-byte header, uint32 count, 50 bytes per triangle (normal and
//! 3 corners as little-endian float32, uint16 attribute). Facet normals are read and ignored
//! (they may even be NaN); corner order gives the orientation.
//!
//! \param weld true: corners with identical positions become one vertex, numbered by first
//!        appearance (DESIGN §2). Identical means bit-identical coordinates, except that +0 and
//!        -0 count as the same number. false: 3 vertices per triangle, in file order.
//!        Degenerate triangles (a corner repeated after welding) are kept as faces.
//! \param progress checked every 65536 triangles. \throw Cancelled when it asks to stop.
//! \throw IOError "SOURCE:LINE: ..." (ascii) or "SOURCE: byte N: ..." (binary) on syntax
//!        errors and truncation: "truncated: header says N triangles, file holds M". Nothing is
//!        allocated from the claimed count before it is checked against the file size.
//! \throw InvalidInputError on a non-finite coordinate ("SOURCE:LINE: facet N: ..." or
//!        "SOURCE: triangle N: ...", both 0-based), a facet with fewer than 3 vertices, and a
//!        file without triangles (an empty file, a binary count of 0, solids without facets).
//! \return a mesh that passes check_mesh(); normals and colours are left empty.
//! \brief Binary STL: the triangle count of the header, exact when the file size is 84 + 50 per
//! triangle. Ascii: about 250 bytes per facet. Vertices: half the triangles when welded, three
//! per triangle otherwise. Never throws.
std::optional<MeshCounts> count_stl(std::string_view head, std::uint64_t total_bytes, bool weld);

TriangleMesh read_stl(const ReadInput& input, bool weld, Progress& progress = Progress::none());

//! \brief Reader::check_head for STL: a binary file by its size (`total_bytes`) passes; one
//! starting with `solid` is checked by parsing (check_head_by_parsing); any other whose header
//! says 0 triangles gives read_stl's error. \throw IOError, InvalidInputError
void check_stl_head(const Reader& reader, const ReadInput& head, std::uint64_t total_bytes,
                    const ParamSet& params);

}  // namespace meshdiff::stl
