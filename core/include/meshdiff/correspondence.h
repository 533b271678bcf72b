// SPDX-License-Identifier: MIT
// Comparison point pairs and attribute transfer (paper §3.4, DESIGN §3).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/pseudo_normal.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"
#include "meshdiff/stats.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff {

//! How comparison pairs treat normals. `Count` takes the closest point and counts pairs that face
//! opposite ways; `Reject` takes the closest point whose face normal agrees with the base vertex
//! normal (n·n' >= 0), for thin sheets where the nearest surface is the other side.
enum class NormalCheck { Count, Reject };

//! \brief For every vertex p of `base`, its comparison pair on the mesh of `other_index`: the
//! closest surface point q (face, barycentric coordinates, point, distance |p − q|).
//! With Reject, a vertex whose every candidate faces away falls back to the plain closest point.
//! \param base_normals vertex normals of base (vertex_normals), used by Reject only.
//! \param other_face_normals face normals of the other mesh, used by Reject only.
//! \param out one per base vertex, every element assigned (may be uninitialised storage).
//! \throw Cancelled; InvalidInputError when the sizes disagree.
MESHDIFF_CORE_API void comparison_pairs(const TriangleMesh& base, const TriangleBvh& other_index,
                                        const std::vector<Vec3>& base_normals,
                                        const std::vector<Vec3>& other_face_normals,
                                        NormalCheck check, std::span<ClosestPoint> out, int threads,
                                        Progress& progress = Progress::none());

//! Number of pairs with n(p) · n'(q) < 0: the base vertex normal against the pseudo-normal of
//! the other mesh at q (PairNormals: the face normal inside a face, the angle-weighted
//! pseudo-normal on an edge or at a vertex, DESIGN §3), counted on up to `threads` threads
//! (0 = all cores). \throw InvalidInputError when the sizes disagree.
MESHDIFF_CORE_API std::size_t count_normals_opposite(const PairNormals& normals,
                                                     const std::vector<Vec3>& base_normals,
                                                     int threads = 0);

//! \brief count_normals_opposite with base vertex normals that are never stored: n(p) is the
//! normalised area-weighted sum of the normals of p's faces (vertex_normals), so the sign of
//! n(p) · n'(q) is that of Σ_g ((b − a) × (c − a)) · n'(q) over the faces g = (a, b, c) around p,
//! which one serial scatter over base's faces sums into one double per vertex (a third of the
//! memory of the normals: 12 MB less on a 515k-vertex base). Equal to the count from
//! vertex_normals up to rounding where the product is within rounding of 0.
//! \param normals n'(q) of the pairs, one per base vertex.
//! \param scratch resized to base.n_vertices() and overwritten (the caller's field storage).
//! \param threads 0 = all cores; the sums, and so the count, are the same at any count.
//! \throw InvalidInputError when the sizes disagree.
MESHDIFF_CORE_API std::size_t count_normals_opposite(const TriangleMesh& base,
                                                     const PairNormals& normals,
                                                     std::vector<double>& scratch, int threads = 1);

//! How a per-vertex field of the other mesh is read at q.
enum class Transfer { Influence, Barycentric };

//! \brief Reads the per-vertex `values` of `other` at each pair's point q (DESIGN §3):
//! Barycentric mixes the corner values of q's face; Influence (the paper's rule) gives weight 0
//! to corners farther than `influence_radius` from q, renormalises the rest, and uses the nearest
//! corner's value when no corner is inside, among the corners of nonzero barycentric weight (for
//! q on an edge or at a vertex, the corners of that edge or vertex: the same value whichever
//! face sharing q the query returned). A corner of weight > 0 whose value is overflowed (above
//! `overflow_threshold`) makes the result overflowed (just above the threshold, with its sign)
//! however small its weight, and a non-finite one makes it non-finite.
//! \pre values.size() == other.n_vertices(); every pair has a face.
MESHDIFF_CORE_API std::vector<double> transfer(
    const std::vector<double>& values, const TriangleMesh& other,
    std::span<const ClosestPoint> pairs, Transfer mode, double influence_radius,
    double overflow_threshold = default_overflow_threshold);

//! \brief The parameters every metric that compares per-vertex values through comparison pairs
//! declares (so they are declared once): `normal_check` (count|reject), `transfer`
//! (influence|barycentric), `influence_radius` (fraction of the BASE diagonal, default 0.001) and
//! `difference` (absolute|signed).
MESHDIFF_CORE_API std::vector<ParamSpec> pair_param_specs();

//! A per-vertex quantity of both meshes, seen at every BASE vertex.
struct PairedValues
{
    std::vector<double> base;        //!< f(p), as given
    std::vector<double> other;       //!< f'(q): the other mesh's values transferred to the pairs
    std::vector<double> difference;  //!< f(p) − f'(q), or its absolute value
};

class Comparison;

//! \brief Transfers `other_values` to the comparison pairs of `cmp` and forms the difference
//! field, as the pair_param_specs() in `params` say (DESIGN §3, paper §3.4). A difference with
//! a non-finite operand is NaN (undefined); one with an overflowed operand (magnitude above
//! cmp.overflow_threshold()) is overflowed: the difference itself when it is larger, else just
//! above the threshold with its sign. The Stats count both, and never average them.
//! \pre base_values.size() == cmp.base().n_vertices(), other_values.size() ==
//! cmp.other().n_vertices() \throw InvalidInputError, ParamError, Cancelled
MESHDIFF_CORE_API PairedValues pair_values(const Comparison& cmp,
                                           const std::vector<double>& base_values,
                                           const std::vector<double>& other_values,
                                           const ParamSet& params,
                                           Progress& progress = Progress::none());

//! NormalCheck named by a `normal_check` parameter value ("count" or "reject").
MESHDIFF_CORE_API NormalCheck normal_check_from(const ParamSet& params);

}  // namespace meshdiff
