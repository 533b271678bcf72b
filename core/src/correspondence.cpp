// SPDX-License-Identifier: MIT
#include "meshdiff/correspondence.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "corner_scatter.h"
#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/pseudo_normal.h"

namespace meshdiff {

void comparison_pairs(const TriangleMesh& base, const TriangleBvh& other_index,
                      const std::vector<Vec3>& base_normals,
                      const std::vector<Vec3>& other_face_normals, NormalCheck check,
                      std::span<ClosestPoint> out, int threads, Progress& progress)
{
    if (check == NormalCheck::Count) {
        other_index.closest_all(base.positions, out, threads, progress);
        return;
    }
    if (out.size() != base.n_vertices() || base_normals.size() != base.n_vertices() ||
        other_face_normals.size() != other_index.mesh().n_faces()) {
        throw InvalidInputError("comparison pairs: normals do not match the meshes");
    }
    // Chunks of 4096 vertices, reported from the workers as each ends (as closest_all does).
    parallel_chunks(base.n_vertices(), 4096, threads, progress, "comparison pairs",
                    [&](std::size_t begin, std::size_t end) {
                        for (std::size_t v = begin; v < end; ++v) {
                            const Vec3& n = base_normals[v];
                            out[v] =
                                other_index.closest_if(base.positions[v], [&](std::uint32_t f) {
                                    return dot(n, other_face_normals[f]) >= 0;
                                });
                            // Every face faces away (or the vertex has no normal): the plain
                            // closest point.
                            if (out[v].face == no_face) {
                                out[v] = other_index.closest(base.positions[v]);
                            }
                        }
                    });
    progress.check(1.0, "comparison pairs");
}

std::size_t count_normals_opposite(const PairNormals& normals,
                                   const std::vector<Vec3>& base_normals, int threads)
{
    if (base_normals.size() != normals.size()) {
        throw InvalidInputError("normal check: " + std::to_string(base_normals.size()) +
                                " vertex normals for " + std::to_string(normals.size()) + " pairs");
    }
    std::atomic<std::size_t> total{0};
    parallel_for(normals.size(), threads, [&](std::size_t b, std::size_t e) {
        std::size_t n = 0;
        for (std::size_t v = b; v < e; ++v) {
            if (dot(base_normals[v], normals[v]) < 0) {
                ++n;
            }
        }
        total += n;
    });
    return total;
}

std::size_t count_normals_opposite(const TriangleMesh& base, const PairNormals& normals,
                                   std::vector<double>& scratch, int threads)
{
    if (normals.size() != base.n_vertices()) {
        throw InvalidInputError("normal check: " + std::to_string(normals.size()) + " pairs for " +
                                std::to_string(base.n_vertices()) + " vertices");
    }
    scratch.assign(base.n_vertices(), 0.0);
    // Faces in order, as vertex_normals sums them: the same sums at any thread count.
    detail::for_corners_by_vertex_range(
        base, threads, [](const Vec3& c) { return c; },
        [&](const Vec3& c, std::uint32_t v) { scratch[v] += dot(c, normals[v]); });
    return static_cast<std::size_t>(
        std::count_if(scratch.begin(), scratch.end(), [](double s) { return s < 0; }));
}

std::vector<double> transfer(const std::vector<double>& values, const TriangleMesh& other,
                             std::span<const ClosestPoint> pairs, Transfer mode,
                             double influence_radius, double overflow_threshold)
{
    const double overflowed = std::nextafter(overflow_threshold, HUGE_VAL);
    if (values.size() != other.n_vertices()) {
        throw InvalidInputError("transfer: the field does not have one value per vertex");
    }
    std::vector<double> out(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const ClosestPoint& q = pairs[i];
        if (q.face == no_face) {
            throw InvalidInputError("transfer: pair " + std::to_string(i) + " has no face");
        }
        const Face& f = other.faces[q.face];
        const Vec3 point = q.point(other);
        double w[3] = {q.bary[0], q.bary[1], q.bary[2]};
        if (mode == Transfer::Influence) {
            // The paper's sphere of influence: corners outside it do not contribute.
            double sum = 0;
            int nearest = 0;
            double nearest_d = HUGE_VAL;
            for (int k = 0; k < 3; ++k) {
                const double d = norm(other.positions[f[k]] - point);
                // Only a corner of q's edge or vertex (weight > 0) may stand in: the far corner
                // of whichever face the query returned is no neighbour of q (DESIGN §3), and
                // then the value does not depend on that face.
                if (q.bary[k] > 0 && d < nearest_d) {
                    nearest_d = d;
                    nearest = k;
                }
                if (d > influence_radius) {
                    w[k] = 0;
                }
                sum += w[k];
            }
            if (sum > 0) {
                for (double& x : w) {
                    x /= sum;
                }
            } else {
                w[0] = w[1] = w[2] = 0;
                w[nearest] = 1;
            }
        }
        // note: a corner of weight 0 is skipped, so an infinite value at a far corner does not
        // turn 0 * inf into NaN.
        double v = 0;
        double over = 0;  // the value of an overflowed corner, 0 if none
        for (int k = 0; k < 3; ++k) {
            if (w[k] != 0) {
                const double x = values[f[k]];
                v += w[k] * x;
                if (std::isfinite(x) && std::abs(x) > overflow_threshold && over == 0) {
                    over = x;
                }
            }
        }
        // An overflowed corner stays overflowed in the mix (a small weight must not bring it
        // under MAX), unless the mix is undefined anyway.
        if (over != 0 && std::isfinite(v) && !(std::abs(v) > overflow_threshold)) {
            v = std::copysign(overflowed, over);
        }
        out[i] = v;
    }
    return out;
}

std::vector<ParamSpec> pair_param_specs()
{
    return {
        {.key = "normal_check",
         .label = "Normal check",
         .help = "count: take the closest point and count pairs whose normals face opposite "
                 "ways; reject: take the closest point whose face normal agrees with the vertex "
                 "normal (thin sheets).",
         .type = ParamType::Choice,
         .default_value = std::string("count"),
         .choices = {"count", "reject"}},
        {.key = "transfer",
         .label = "Attribute transfer",
         .help = "How OTHER's per-vertex values are read at the comparison point: influence (the "
                 "paper's rule: corners outside the influence radius are ignored) or barycentric.",
         .type = ParamType::Choice,
         .default_value = std::string("influence"),
         .choices = {"influence", "barycentric"}},
        {.key = "influence_radius",
         .label = "Influence radius",
         .help = "Radius of the sphere of influence around the comparison point, as a fraction "
                 "of BASE's bounding-box diagonal.",
         .type = ParamType::Double,
         .default_value = 0.001,
         .min = 0.0,
         .max = 10.0,
         .unit = Unit::RelativeToDiagonal},
        {.key = "difference",
         .label = "Difference",
         .help = "absolute: |f(p) - f'(q)|; signed: f(p) - f'(q).",
         .type = ParamType::Choice,
         .default_value = std::string("absolute"),
         .choices = {"absolute", "signed"}},
    };
}

NormalCheck normal_check_from(const ParamSet& params)
{
    return params.get<std::string>("normal_check") == "reject" ? NormalCheck::Reject
                                                               : NormalCheck::Count;
}

PairedValues pair_values(const Comparison& cmp, const std::vector<double>& base_values,
                         const std::vector<double>& other_values, const ParamSet& params,
                         Progress& progress)
{
    if (base_values.size() != cmp.base().n_vertices()) {
        throw InvalidInputError("pair_values: base field has the wrong size");
    }
    const auto& pairs = cmp.pairs(normal_check_from(params), progress);
    const Transfer mode = params.get<std::string>("transfer") == "barycentric"
                              ? Transfer::Barycentric
                              : Transfer::Influence;
    const double radius = params.get<double>("influence_radius") * cmp.diagonal();
    PairedValues out;
    out.base = base_values;
    out.other = transfer(other_values, cmp.other(), pairs, mode, radius, cmp.overflow_threshold());
    const bool absolute = params.get<std::string>("difference") == "absolute";
    out.difference.resize(out.base.size());
    const double max = cmp.overflow_threshold();
    // Just above MAX: a difference the statistics count as overflowed.
    const double overflowed = std::nextafter(max, HUGE_VAL);
    for (std::size_t i = 0; i < out.base.size(); ++i) {
        const double a = out.base[i], b = out.other[i];
        double d = a - b;
        if (!std::isfinite(a) || !std::isfinite(b)) {
            // An undefined operand makes the difference undefined (DESIGN §3), even where
            // inf - inf would not be NaN or inf - x would look like an overflow.
            d = std::nan("");
        } else if (std::abs(a) > max || std::abs(b) > max) {
            // An overflowed operand: the difference is overflowed too, never a finite number
            // from two overflowed ones (1e12 - 1.0001e12).
            d = std::abs(d) > max ? d : std::copysign(overflowed, d == 0 ? 1.0 : d);
        }
        out.difference[i] = absolute ? std::abs(d) : d;
    }
    return out;
}

}  // namespace meshdiff
