// SPDX-License-Identifier: MIT
#include "envelope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "dynamic_mesh.h"
#include "vertex_queue.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/params.h"
#include "meshdiff/projection_bound.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"
#include "orientation_check.h"
#include "plane_quadric.h"
#include "point_triangle.h"

namespace meshdiff::envelope {
namespace {

using bounded::CollapsePlan;
using bounded::DynamicMesh;
using bounded::point_triangle_sq;
using simplifier_common::Quadric;

constexpr std::uint32_t none = ~0u;
//! The current faces an input face's bound relies on (none = unused slot).
using Covers = std::array<std::uint32_t, 4>;

bool holds(const Covers& c, std::uint32_t f)
{
    return c[0] == f || c[1] == f || c[2] == f || c[3] == f;
}

struct Tri
{
    Vec3 a, b, c;
    std::uint32_t id;
};

Vec3 mid(const Vec3& a, const Vec3& b)
{
    return (a + b) * 0.5;
}

//! The two bounds of envelope.h, and which input faces rely on which current faces.
class Bounds
{
public:
    Bounds(const TriangleMesh& input, const DynamicMesh& mesh, const Settings& s)
        : in_(input),
          mesh_(mesh),
          eps_(s.epsilon),
          eps2_(s.epsilon * s.epsilon),
          depth_(s.max_subdivision),
          adjacency_(input),  // all cores: the same result at any thread count
          sides_(adjacency_),
          bvh_(input),
          normals_(face_normals(input)),
          owned_(input.n_faces()),
          covers_(input.n_faces()),
          mark_(input.n_faces(), 0)
    {
        for (std::size_t f = 0; f < input.n_faces(); ++f) {
            owned_[f] = {static_cast<std::uint32_t>(f)};
            covers_[f] = {static_cast<std::uint32_t>(f), none, none, none};
        }
    }

    //! Both bounds for a planned collapse; on success commit() makes them current.
    bool check(const CollapsePlan& plan)
    {
        // No new face may face away from the input under it (a fold inside the envelope).
        double centroid = 0;
        if (!bounded::agree_with_input(in_, bvh_, normals_, plan.new_faces, centroid,
                                       [this](std::uint32_t v) { return seed(v); })) {
            ++rejected_orientation;
            return false;
        }
        // (a) every new triangle within ε of the input surface.
        for (const Face& t : plan.new_faces) {
            const std::array<std::uint32_t, 3> seeds = {seed(t[0]), seed(t[1]), seed(t[2])};
            if (!to_input(in_.positions[t[0]], in_.positions[t[1]], in_.positions[t[2]], seeds,
                          0)) {
                ++rejected_to_input;
                return false;
            }
        }
        // (b) every input face that relied on a changed or removed face, within ε of S'.
        local_.clear();
        for (std::size_t i = 0; i < plan.modified.size(); ++i) {
            const Face& t = plan.new_faces[i];
            local_.push_back(
                {in_.positions[t[0]], in_.positions[t[1]], in_.positions[t[2]], plan.modified[i]});
        }
        for (std::uint32_t f : mesh_.star(plan.v)) {
            if (std::find(plan.removed.begin(), plan.removed.end(), f) != plan.removed.end())
                continue;
            local_.push_back(current(f));
        }
        ++epoch_;
        affected_.clear();
        auto gather = [&](std::uint32_t f) {
            for (std::uint32_t g : owned_[f]) {
                if (mark_[g] == epoch_ || !holds(covers_[g], f))
                    continue;
                mark_[g] = epoch_;
                affected_.push_back(g);
            }
        };
        for (std::uint32_t f : plan.removed) gather(f);
        for (std::uint32_t f : plan.modified) gather(f);
        new_covers_.resize(affected_.size());
        for (std::size_t k = 0; k < affected_.size(); ++k) {
            const Face& g = in_.faces[affected_[k]];
            order_candidates(covers_[affected_[k]], plan);
            Covers cov = {none, none, none, none};
            if (!to_current(in_.positions[g[0]], in_.positions[g[1]], in_.positions[g[2]], 0,
                            cov)) {
                ++rejected_to_output;
                return false;
            }
            new_covers_[k] = cov;
        }
        return true;
    }

    //! Registers the bounds found by the last successful check(plan); call before apply(plan).
    void commit(const CollapsePlan& plan)
    {
        for (std::uint32_t f : plan.removed) std::vector<std::uint32_t>().swap(owned_[f]);
        for (std::uint32_t f : plan.modified) owned_[f].clear();
        for (std::size_t k = 0; k < affected_.size(); ++k) {
            const std::uint32_t g = affected_[k];
            covers_[g] = new_covers_[k];
            for (std::uint32_t f : covers_[g])
                if (f != none)
                    add_owned(f, g);
        }
    }

    std::size_t rejected_orientation = 0;  //!< a new face facing away from the input
    std::size_t rejected_to_input = 0;     //!< bound (a) not proven
    std::size_t rejected_to_output = 0;    //!< bound (b) not proven

private:
    std::uint32_t seed(std::uint32_t v) const { return adjacency_.faces_of(v)[0]; }

    Tri current(std::uint32_t f) const
    {
        const Face& t = mesh_.face(f);
        return {in_.positions[t[0]], in_.positions[t[1]], in_.positions[t[2]], f};
    }

    double corner_bound_sq(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p,
                           const Vec3& q, const Vec3& r) const
    {
        double m = point_triangle_sq(a, p, q, r);
        if (m > eps2_)
            return m;
        m = std::max(m, point_triangle_sq(b, p, q, r));
        if (m > eps2_)
            return m;
        return std::max(m, point_triangle_sq(c, p, q, r));
    }

    //! Bound (a) on the triangle (a, b, c) with faces of S near its corners as seeds.
    bool to_input(const Vec3& a, const Vec3& b, const Vec3& c,
                  const std::array<std::uint32_t, 3>& seeds, int depth)
    {
        const double up = projection_bound(in_, sides_, a, b, c, seeds, eps_, eps_, scratch_);
        if (up <= eps_)
            return true;
        for (int i = 0; i < 3; ++i) {
            if (seeds[i] == no_face || (i > 0 && seeds[i] == seeds[0]) ||
                (i > 1 && seeds[i] == seeds[1]))
                continue;
            const Face& f = in_.faces[seeds[i]];
            if (corner_bound_sq(a, b, c, in_.positions[f[0]], in_.positions[f[1]],
                                in_.positions[f[2]]) <= eps2_)
                return true;
        }
        if (depth >= depth_)
            return false;
        const Vec3 ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        // A midpoint farther than ε from S is a point of the triangle outside the envelope.
        const ClosestPoint qab = bvh_.closest(ab, eps_);
        if (qab.face == no_face)
            return false;
        const ClosestPoint qbc = bvh_.closest(bc, eps_);
        if (qbc.face == no_face)
            return false;
        const ClosestPoint qca = bvh_.closest(ca, eps_);
        if (qca.face == no_face)
            return false;
        return to_input(a, ab, ca, {seeds[0], qab.face, qca.face}, depth + 1) &&
               to_input(ab, b, bc, {qab.face, seeds[1], qbc.face}, depth + 1) &&
               to_input(ca, bc, c, {qca.face, qbc.face, seeds[2]}, depth + 1) &&
               to_input(ab, bc, ca, {qab.face, qbc.face, qca.face}, depth + 1);
    }

    //! candidates_: the faces an input face relied on first (they were good before), then the
    //! new and unchanged faces around v.
    void order_candidates(const Covers& old, const CollapsePlan& plan)
    {
        candidates_.clear();
        for (std::uint32_t f : old) {
            if (f == none)
                continue;
            if (std::find(plan.removed.begin(), plan.removed.end(), f) != plan.removed.end())
                continue;
            const auto it =
                std::find_if(local_.begin(), local_.end(), [&](const Tri& t) { return t.id == f; });
            candidates_.push_back(it != local_.end() ? *it : current(f));
        }
        for (const Tri& t : local_) {
            const bool seen = std::any_of(candidates_.begin(), candidates_.end(),
                                          [&](const Tri& c) { return c.id == t.id; });
            if (!seen)
                candidates_.push_back(t);
        }
    }

    //! Bound (b) on the input triangle (a, b, c) against candidates_; adds the faces used.
    bool to_current(const Vec3& a, const Vec3& b, const Vec3& c, int depth, Covers& cov)
    {
        for (const Tri& t : candidates_) {
            if (corner_bound_sq(a, b, c, t.a, t.b, t.c) > eps2_)
                continue;
            if (holds(cov, t.id))
                return true;
            for (std::uint32_t& slot : cov) {
                if (slot == none) {
                    slot = t.id;
                    return true;
                }
            }
            return false;
        }
        if (depth >= depth_)
            return false;
        const Vec3 ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        return to_current(a, ab, ca, depth + 1, cov) && to_current(ab, b, bc, depth + 1, cov) &&
               to_current(ca, bc, c, depth + 1, cov) && to_current(ab, bc, ca, depth + 1, cov);
    }

    //! Stale entries (faces g no longer relies on f) are dropped whenever a list doubles.
    void add_owned(std::uint32_t f, std::uint32_t g)
    {
        std::vector<std::uint32_t>& list = owned_[f];
        list.push_back(g);
        const std::size_t n = list.size();
        if (n >= 32 && (n & (n - 1)) == 0) {
            std::erase_if(list, [&](std::uint32_t h) { return !holds(covers_[h], f); });
            std::sort(list.begin(), list.end());
            list.erase(std::unique(list.begin(), list.end()), list.end());
        }
    }

    const TriangleMesh& in_;
    const DynamicMesh& mesh_;
    double eps_, eps2_;
    int depth_;
    MeshAdjacency adjacency_;
    FaceSides sides_;
    TriangleBvh bvh_;
    std::vector<Vec3> normals_;
    ProjectionScratch scratch_;
    std::vector<std::vector<std::uint32_t>> owned_;  // per current face: input faces on it
    std::vector<Covers> covers_;                     // per input face
    std::vector<std::uint32_t> mark_;
    std::uint32_t epoch_ = 0;
    std::vector<Tri> local_, candidates_;
    std::vector<std::uint32_t> affected_;
    std::vector<Covers> new_covers_;
};

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const Settings& settings, Progress& progress)
{
    if (!(settings.epsilon > 0) || !std::isfinite(settings.epsilon))
        throw InvalidInputError("envelope: epsilon must be positive and finite, got " +
                                format_param(settings.epsilon));
    if (input.faces.empty())
        throw InvalidInputError("envelope: the input has no faces");
    DynamicMesh mesh(input);
    Bounds bounds(input, mesh, settings);
    const double min_cos = std::cos(settings.max_normal_change_deg * std::numbers::pi / 180.0);

    std::vector<Quadric> quadric(input.n_vertices());
    for (const Face& f : input.faces) {
        const Vec3& p = input.positions[f[0]];
        const Vec3 n = bounded::triangle_normal(p, input.positions[f[1]], input.positions[f[2]]);
        const double twice_area = norm(n);
        if (!(twice_area > 0))
            continue;
        const Quadric q = Quadric::plane(n / twice_area, p, twice_area * 0.5);
        for (std::uint32_t v : f) quadric[v] += q;
    }
    auto cost = [&](std::uint32_t u, std::uint32_t v) {
        Quadric q = quadric[u];
        q += quadric[v];
        return std::max(0.0, q.expanded(input.positions[v]));
    };

    std::vector<std::uint32_t> ring;
    // Lazy updates, as in jade (bounded::VertexQueue); the bound is checked on every collapse
    // made, whatever the order.
    bounded::VertexQueue queue(input.n_vertices(), true);
    auto evaluate = [&](std::uint32_t u) {
        if (!mesh.removable(u)) {
            queue.drop(u);
            return;
        }
        mesh.neighbours(u, ring);
        double best = std::numeric_limits<double>::infinity();
        for (std::uint32_t v : ring)
            if (mesh.removable(v))
                best = std::min(best, cost(u, v));
        queue.put(u, best);
    };
    for (std::uint32_t u = 0; u < input.n_vertices(); ++u) evaluate(u);

    const std::size_t start_faces = mesh.face_count();
    const std::size_t target = settings.target_faces;
    std::size_t collapses = 0, rejected_by_bound = 0, rejected_by_topology = 0, pops = 0;
    CollapsePlan plan;
    std::vector<std::pair<double, std::uint32_t>> options;
    std::uint32_t u = 0;
    double key = 0;
    bool stale = false;
    while (mesh.face_count() > target && queue.pop(u, key, stale)) {
        if (!mesh.removable(u))
            continue;
        if (stale) {
            evaluate(u);
            continue;
        }
        if (++pops % 1024 == 0) {
            const double done =
                static_cast<double>(start_faces - mesh.face_count()) /
                static_cast<double>(start_faces - std::min(target, start_faces) + 1);
            progress.check(std::min(1.0, done), "envelope");
        }
        mesh.neighbours(u, ring);
        options.clear();
        for (std::uint32_t v : ring)
            if (mesh.removable(v))
                options.emplace_back(cost(u, v), v);
        std::sort(options.begin(), options.end());
        bool done = false;
        for (const auto& [c, v] : options) {
            if (!mesh.plan_collapse(u, v, min_cos, plan, &ring))
                continue;
            if (!bounds.check(plan)) {
                ++rejected_by_bound;
                continue;
            }
            bounds.commit(plan);
            mesh.apply(plan);
            quadric[v] += quadric[u];
            ++collapses;
            done = true;
            break;
        }
        if (!done)
            continue;  // stuck (no entry) until a collapse next to it evaluates it again
        if (queue.changed_near(plan.v))
            evaluate(plan.v);
        mesh.neighbours(plan.v, ring);
        const std::vector<std::uint32_t> around = ring;
        for (std::uint32_t w : around)
            if (queue.changed_near(w))
                evaluate(w);
    }

    SimplifyResult result;
    result.mesh = mesh.extract(result.vertex_origin);
    result.reported_error = settings.epsilon;
    if (target > 0 && mesh.face_count() > target) {
        result.warnings.push_back("target " + std::to_string(target) +
                                  " faces not reached: " + std::to_string(mesh.face_count()) +
                                  " faces (no further collapse keeps the bound epsilon = " +
                                  format_param(settings.epsilon) + ")");
    }
    result.scalars = {{"guaranteed_bound", settings.epsilon},
                      {"collapses", static_cast<double>(collapses)},
                      {"rejected_by_bound", static_cast<double>(rejected_by_bound)},
                      {"rejected_orientation", static_cast<double>(bounds.rejected_orientation)},
                      {"rejected_to_input", static_cast<double>(bounds.rejected_to_input)},
                      {"rejected_to_output", static_cast<double>(bounds.rejected_to_output)},
                      {"rejected_by_topology", static_cast<double>(rejected_by_topology)},
                      {"heap_pops", static_cast<double>(pops)},
                      {"locked_vertices", static_cast<double>(mesh.locked_vertices())}};
    return result;
}

}  // namespace meshdiff::envelope
