// SPDX-License-Identifier: MIT
// Open Inventor ascii reader (V1.0, V2.0, V2.1; also the Inventor-derived VRML 1.0).
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"
#include "inventor_scene.h"

namespace meshdiff::inventor {

//! \brief Parses an Open Inventor ascii file (`#Inventor V1.0 ascii`, `V2.0`, `V2.1`; a
//! `#VRML V1.0 ascii` header is accepted too) into one triangle mesh.
//!
//! The scene graph is traversed as Inventor renders it. State: the transform, the current
//! coordinates (Coordinate3 or a VertexProperty node) and ShapeHints vertexOrdering.
//! Separator (also WWWAnchor, Selection, Annotation, LOD, LevelOfDetail) saves and restores
//! all of it, TransformSeparator only the transform; Group, Switch and unknown nodes do not.
//! Transform, Translation, Rotation, RotationXYZ, Scale, MatrixTransform and ResetTransform
//! change the transform in order of appearance. Switch traverses `whichChild` (-3 = all,
//! default none); LOD its first child. Each IndexedFaceSet takes its coordinates from its
//! `vertexProperty` VertexProperty node, else from the state. The vertices of a coordinate node
//! are emitted once per distinct (node, transform) pair in order of first use, so face sets
//! sharing one Coordinate3 share its vertices (see scene::MeshBuilder); unused coordinate nodes
//! emit nothing. Polygons (coordIndex, -1 separated, last -1 optional) become fans;
//! `vertexOrdering CLOCKWISE` and mirroring transforms flip their winding. Other shapes
//! (FaceSet, triangle strips, Cube, ...) and external files are ignored.
//!
//! \throw IOError "SOURCE:LINE: what" on a missing header, binary Inventor ("binary Inventor
//!        is not supported"), and syntax errors (see scene::parse_scene, non-numbers in point
//!        or index lists); InvalidInputError "SOURCE:LINE: what" for an index out of range, a
//!        polygon of 1 or 2 corners (an error, not skipped), a non-finite coordinate, an
//!        IndexedFaceSet without coordinates, and a file without faces.
TriangleMesh read_inventor(const ReadInput& input, const InventorSettings& settings = {},
                           Progress& progress = Progress::none());

}  // namespace meshdiff::inventor
