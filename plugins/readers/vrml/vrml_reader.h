// SPDX-License-Identifier: MIT
// VRML 2.0 / VRML97 reader (and VRML 1.0 through the Inventor semantics it inherits).
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"

namespace meshdiff::vrml {

struct VrmlSettings
{
    //! Multiply coordinates by the enclosing Transform nodes; false keeps them as written.
    bool apply_transforms = true;
};

//! \brief Parses a VRML file into one triangle mesh.
//!
//! `#VRML V2.0 utf8` (VRML97): the node graph is parsed generically (DEF/USE, unknown nodes and
//! fields skipped, PROTO/EXTERNPROTO declarations and ROUTEs skipped: PROTO instances are not
//! expanded). Traversal: Transform (VRML97 order T*C*R*SR*S*-SR*-C, composed through nesting),
//! Group, Anchor, Billboard (as a group), Collision (children, not proxy), Switch (whichChoice
//! of `choice`), LOD (first `level`), Shape.geometry; other nodes' `children` are walked too;
//! Inline and Script are not followed. Every IndexedFaceSet adds its `coord` Coordinate points
//! (once per distinct (Coordinate node, transform) pair: face sets sharing a DEF'd Coordinate
//! under the same transform share vertices, see scene::MeshBuilder) and its coordIndex polygons
//! (-1 terminated, last -1 optional) as fans; `ccw FALSE` and mirroring transforms flip the
//! winding.
//!
//! `#VRML V1.0 ascii`: read with the Inventor semantics (Separator, Coordinate3, ...), see
//! inventor::read_inventor().
//!
//! \throw IOError "SOURCE:LINE: what" on a missing or unknown header and on syntax errors
//!        (unbalanced braces or brackets, unexpected end of file, non-numbers in point or index
//!        lists, nesting deeper than 256); InvalidInputError "SOURCE:LINE: what" for an index
//!        out of range, a polygon of 1 or 2 corners (an error, not skipped), a non-finite
//!        coordinate, a coordIndex without coord, and a file without faces.
TriangleMesh read_vrml(const ReadInput& input, const VrmlSettings& settings = {},
                       Progress& progress = Progress::none());

}  // namespace meshdiff::vrml
