// SPDX-License-Identifier: MIT
// OFF (Object File Format, Geomview) reader and writer.
#pragma once

#include <optional>
#include <string>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"

namespace meshdiff::off {

//! \brief Parses OFF: optional `OFF`/`COFF`/`NOFF`/`CNOFF` keyword, `V F E` counts (the edge
//! count is read and ignored, as the format says), V vertex lines (extra columns for colours
//! and normals accepted: `COFF` colours kept), F polygon lines `n i0 ... i(n-1) [colour]`,
//! `#` comments, any line ends (LF, CRLF, CR).
//! \throw IOError "SOURCE:LINE: ..." on syntax errors and truncation; InvalidInputError on
//!        indices out of range, non-finite coordinates and faces with fewer than 3 corners;
//!        Cancelled when `progress` asks to stop (it hears the share of bytes read every 64k
//!        lines).
TriangleMesh read_off(const ReadInput& input, Progress& progress = Progress::none());

//! \brief The vertex and face counts of an OFF header at the start of `head` (a polygon counts
//! as one triangle); nothing when there is no readable header. Never throws.
std::optional<MeshCounts> count_off(std::string_view head);

//! \brief Writes OFF (ascii, `%.17g`): colours as `COFF` when present.
std::string write_off(const TriangleMesh& mesh);

}  // namespace meshdiff::off
