// SPDX-License-Identifier: MIT
// Wavefront OBJ reader and writer (polygonal subset of the format).
#pragma once

#include <string>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"

namespace meshdiff::obj {

//! \brief Parses the polygonal part of Wavefront OBJ into a TriangleMesh.
//!
//! Statements read:
//! - `v x y z [w] [r g b]`: a vertex; `w` is ignored (it weights rational curves only). The
//!   colour is kept in `mesh.colors` only when *every* vertex has one; channels above 1 anywhere
//!   in the file mean the whole file uses 0..255. Colours are clamped to [0, 1].
//! - `vt u [v [w]]` and `vn x y z`: counted so that face references to them can be checked.
//! - `f c1 c2 c3 ...` with corners `i`, `i/t`, `i/t/n` or `i//n`; indices are 1-based, negative
//!   ones count back from the last element defined before the face. Indices may point forward
//!   to vertices defined later in the file; they are checked once the whole file is read.
//!   Polygons become fans around their first corner; when any face has more than 3 corners,
//!   `source_polygons` is the number of `f` statements.
//! - `#` comments (also after a statement), blank lines, LF/CRLF/CR line ends, a UTF-8 BOM, and
//!   a trailing backslash joining a line with the next one.
//! - `o g s usemtl mtllib l p vp` and the free-form statements (`curv`, `surf`, ...) are
//!   accepted and ignored: `l` and `p` produce no triangles.
//!
//! Vertices keep file order; unreferenced vertices are kept. `mesh.normals` is filled only when
//! every vertex is referenced with one and the same finite `vn` by every face corner that uses
//! it; otherwise it is left empty (normals are never invented).
//!
//! \param input the file bytes and its name, which starts every message.
//! \param progress checked every few ten thousand lines. \throw Cancelled when it asks to stop.
//! \throw IOError "SOURCE:LINE: ..." on syntax errors: an unknown statement, a malformed
//!        number or corner, a wrong number of values, an empty file.
//! \throw InvalidInputError "SOURCE:LINE: ..." on an index 0 or out of range (also a forward
//!        reference never satisfied), a non-finite coordinate, a face with fewer than 3
//!        corners, and a file without faces.
//! \return a mesh that passes check_mesh().
TriangleMesh read_obj(const ReadInput& input, Progress& progress = Progress::none());

//! \brief An estimate of the counts from the mean length of the `v` and `f` lines in `head`
//! (a face line taken as 0.8 of a vertex line when the head has none) over `total_bytes`, with
//! half as many vertices as triangles; nothing when the head has no `v` line. Never throws.
std::optional<MeshCounts> count_obj(std::string_view head, std::uint64_t total_bytes);

//! \brief Writes OBJ text: one `v x y z` line per vertex with 17 significant digits (so doubles
//! round-trip exactly), followed by ` r g b` (9 digits, alpha dropped) when the mesh has vertex
//! colours; `vn` lines and `f a//a b//b c//c` when it has normals, else `f a b c` (1-based).
//! Named fields are not written (OBJ cannot hold them).
//! \pre check_mesh(mesh) passes.
std::string write_obj(const TriangleMesh& mesh);

}  // namespace meshdiff::obj
