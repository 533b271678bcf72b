// SPDX-License-Identifier: MIT
// PLY (Stanford polygon file format) reader and writer.
#pragma once

#include <string>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"

namespace meshdiff::ply {

//! \brief Parses PLY in any of its three encodings: `ascii`, `binary_little_endian` and
//! `binary_big_endian`.
//!
//! Header: `comment` and `obj_info` lines are ignored, every scalar type name of the format is
//! accepted (char/uchar/short/ushort/int/uint/float/double and int8 ... float64), lists with any
//! integer count type, LF, CRLF or CR line ends. Elements:
//! - `vertex`: `x y z` (required) become positions; `nx ny nz` normals; `red green blue [alpha]`
//!   (also `diffuse_*`) colours, float channels taken as 0..1, 16-bit integers as 0..65535 and
//!   the other integer types as 0..255, all clamped to [0, 1] (`alpha` without red, green or
//!   blue is a field); every other scalar property becomes a vertex field of its name
//!   (bun_zipper.ply: `confidence`, `intensity`). List properties of vertices are skipped.
//! - `face`: the `vertex_indices` (or `vertex_index`) list; polygons become fans, and
//!   `source_polygons` is set when any polygon has more than three corners. Other scalar
//!   properties become face fields, one value per triangle (a polygon's value on each of its
//!   triangles).
//! - `tristrips`: the `vertex_indices` list, -1 restarting a strip; strips are decoded with
//!   alternating winding and the degenerate joint triangles (a repeated index) are dropped.
//!   Face fields, if the file also has a `face` element, are NaN on strip triangles.
//! - any other element is skipped (in binary its bytes, lists included, are stepped over).
//! Elements may come in any order; indices are checked against the header's vertex count.
//! Ascii values are rounded to their declared type (a `float` property gives the float nearest
//! to its text), so the ascii and binary copies of a file give the same mesh. Ascii records are
//! one per line, as the format says; data after the last element is ignored.
//!
//! Nothing is reserved beyond what the remaining bytes can hold, whatever the header claims.
//! \param progress checked every 65536 records; a cancellation throws Cancelled.
//! \throw IOError "SOURCE:LINE: what" for header errors and ascii syntax errors, and
//!        "SOURCE: face 7 (byte 1234): what" for binary bodies (truncation, negative or
//!        over-long list counts);
//!        InvalidInputError with the same positions for an index out of range, a non-finite
//!        coordinate, a face with fewer than 3 corners and a file without triangles.
TriangleMesh read_ply(const ReadInput& input, Progress& progress = Progress::none());

//! \brief The counts of the `vertex` and `face` elements of a header at the start of `head`
//! (a polygon counts as one triangle; `tristrips` give nothing). Nothing when the header is
//! incomplete or malformed. Never throws.
std::optional<MeshCounts> count_ply(std::string_view head);

//! \brief Serialises a mesh as PLY 1.0, binary little endian or ascii.
//!
//! Vertex `x y z` as `double` (exact), normals as `float`, colours as `uchar red green blue
//! alpha` (rounded from 0..1), then every vertex field as a `float` property (DESIGN §2: "every
//! per-vertex field as a PLY float property"; values lose precision beyond 7 digits, which is
//! what viewers read anyway). Faces as `list uchar int vertex_indices`, then every face field as
//! `float`. Ascii numbers are the shortest text that reads back to the same double / float.
//! Field names are made valid PLY words (whitespace and control bytes become '_'); a name that
//! the reader would give a meaning (`x`, `nx`, `red`, `vertex_indices`, ...) or that repeats one
//! already written gets a suffix `_2`, `_3`, ... so it reads back as a field.
//! \pre check_mesh(mesh) passes.
//! \throw InvalidInputError when the mesh has more vertices than a PLY `int` index can address.
std::string write_ply(const TriangleMesh& mesh, bool binary);
//! The same bytes, passed to `out` in pieces of about 1 MiB (the file is never whole in memory).
void write_ply(const TriangleMesh& mesh, bool binary, ByteSink& out);

}  // namespace meshdiff::ply
