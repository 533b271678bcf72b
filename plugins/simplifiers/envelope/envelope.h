// SPDX-License-Identifier: MIT
// simplifier.envelope: edge-collapse decimation that keeps a proven two-sided bound ε between
// the output and the input surface, in the spirit of Cohen, Varshney, Manocha, Turk et al.,
// "Simplification Envelopes" (SIGGRAPH 1996): a collapse is accepted only when it stays inside
// the ε-envelope of the original surface and the original surface stays within ε of it.
#pragma once

#include <cstddef>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::envelope {

struct Settings
{
    double epsilon = 0;            //!< the bound ε in mesh units. \pre > 0 and finite
    std::size_t target_faces = 0;  //!< stop at or below this many faces (0: as far as ε allows)
    int max_subdivision = 4;       //!< subdivision levels of a triangle the bounds may use
    double max_normal_change_deg = 60;  //!< largest turn of a face's normal in one collapse
    int threads = 0;  //!< threads of the batches' checks (0 = all cores); no effect on the result
};

//! \brief Simplifies `input` by half-edge collapses u -> v (output vertices are input vertices,
//! positions unchanged) in the order of the Garland–Heckbert quadric error of the collapse.
//!
//! A collapse is accepted only if both one-sided Hausdorff distances stay <= ε, proven, not
//! estimated (S = input surface, S' = current surface):
//! \code
//!   (a) every new triangle T:  max_{x in T} d(x, S) <= ε
//!       - projection bound of metric.hausdorff (S projected along T's normal covers T), else
//!       - convexity bound (Tang et al. 2009): max_i d(v_i, F) for a face F of S, since
//!         d(., F) is convex, else T is split at its edge midpoints (up to max_subdivision
//!         levels; a midpoint farther than ε rejects at once) and each part is bounded.
//!   (b) every input face G whose bound relied on a face the collapse changes or removes:
//!       max_{x in G} d(x, S') <= ε by the convexity bound against the new faces, the
//!       unchanged faces around v and the faces G already relied on (G split as above).
//!       G is then registered with the (at most 4) current faces its new bound uses.
//! \endcode
//! Initially S' = S and every input face relies on itself. Since every input face always has
//! a proof against current faces that is re-made whenever one of those faces changes, and every
//! current face was proven when it was made, the output satisfies h(S', S) <= ε and
//! h(S, S') <= ε (unreferenced input vertices are not part of S).
//!
//! Topology: plan_collapse's link condition and orientation checks (closed manifold inputs
//! keep genus, closedness and orientation); locked (non-manifold) vertices never move. No
//! new face may turn by more than max_normal_change_deg, nor face away from the input face
//! closest to its centroid (a fold that stays inside the envelope is still refused).
//! Order: batches of up to 64 queued vertices, cheapest first (ties by vertex index), whose
//! closed 1-rings are disjoint (three edges apart or more) are planned and checked at once,
//! then committed in queue order; a check that read something an earlier commit of its batch
//! wrote is made again at its turn. So every collapse is proven against the mesh it is applied
//! to, and the result is the same at any thread count.
//! \return the mesh, reported_error = ε (the guaranteed bound), vertex_origin, warnings when the
//! face target is not reached, scalars guaranteed_bound, collapses, rejected_by_bound (and by
//! which check: rejected_orientation, rejected_to_input, rejected_to_output),
//! rejected_by_topology (plan_collapse's link, boundary and fold checks), batches,
//! rechecked (checks made again at their turn), heap_pops, locked_vertices.
//! \throw InvalidInputError (ε not positive), Cancelled.
SimplifyResult simplify(const TriangleMesh& input, const Settings& settings,
                        Progress& progress = Progress::none());

}  // namespace meshdiff::envelope
