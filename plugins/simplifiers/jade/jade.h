// SPDX-License-Identifier: MIT
// simplifier.jade: vertex decimation with global error management, after Ciampalini,
// Cignoni, Montani, Scopigno, "Multiresolution decimation based on global error" (The Visual
// Computer 13, 1997): Schroeder-style vertex removal whose next vertex is the one that raises
// the tracked distance to the original mesh the least.
#pragma once

#include <cstddef>
#include <limits>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::jade {

struct Settings
{
    std::size_t target_faces = 0;  //!< stop at or below this many faces (0: no face target)
    //! Stop before a removal whose error would exceed this (mesh units; infinity: none).
    double max_error = std::numeric_limits<double>::infinity();
    double max_normal_change_deg = 60;  //!< largest turn of a face's normal in one removal
    //! After a removal, its neighbours' errors are made again at once (true: the strict order,
    //! always the least error next) or when each reaches the top of the queue (false: about
    //! 1.5x faster; a vertex whose error fell meanwhile waits behind its old one).
    bool eager_updates = false;
    int threads = 0;  //!< threads of the evaluations (0 = all cores); no effect on the result
};

//! \brief Removes vertices one at a time, smallest global error first.
//!
//! Removing vertex u leaves a hole bounded by u's link; it is retriangulated as a fan from one
//! link vertex v (equivalently the half-edge collapse u -> v, so output vertices are input
//! vertices). Every valid fan is tried (not locked, link condition, no duplicated face, no
//! face turned by more than max_normal_change_deg, no new face whose normal disagrees with the
//! input face closest to its centroid) and the one of least error is kept, as Jade chooses the
//! retriangulation of least error (the orientation test is made on the fans in order of
//! their vertex error, and the first that passes is kept). The error is tracked as in Jade: every
//! current face F keeps the removed input vertices it covers, and \code
//!   err(F)       = max(max over covered p of d(p, F), d(centroid(F), input))
//!   removal(u,v) = the vertices covered by u's faces, and u, each given to the nearest new
//!                  face; error = max over them of that distance and over the new faces'
//!                  centroid distances to the input (exact closest points)
//!   priority(u)  = min over valid fans v of error(u, v)          (lazy heap, local updates)
//!   reported_error = max over current faces of err(F)
//!                 >= max over input vertices p of d(p, output surface)
//! \endcode
//! So reported_error bounds the distance from every input vertex to the output (kept
//! vertices are at distance 0): the vertex-sampled one-sided Hausdorff distance input ->
//! output. It does not bound points inside input faces, nor output -> input.
//! Deterministic (sequential, ties to the lower vertex index).
//! \return mesh, reported_error, vertex_origin, a warning when the face target is not reached,
//! scalars tracked_vertex_error, removals, locked_vertices.
//! \throw InvalidInputError (no faces, max_error negative or NaN), Cancelled.
SimplifyResult simplify(const TriangleMesh& input, const Settings& settings,
                        Progress& progress = Progress::none());

}  // namespace meshdiff::jade
