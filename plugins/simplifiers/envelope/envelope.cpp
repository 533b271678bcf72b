// SPDX-License-Identifier: MIT
#include "envelope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "dynamic_mesh.h"
#include "scratch_pool.h"
#include "vertex_queue.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/parallel.h"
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

//! Collapses refused, by what refused them: the topology and fold checks of plan_collapse, or
//! one of the three checks of Bounds::check.
struct Rejections
{
    std::size_t by_topology = 0, orientation = 0, to_input = 0, to_output = 0;
    std::size_t by_bound() const { return orientation + to_input + to_output; }
    Rejections& operator+=(const Rejections& o)
    {
        by_topology += o.by_topology;
        orientation += o.orientation;
        to_input += o.to_input;
        to_output += o.to_output;
        return *this;
    }
};

//! What one check needs of its own, so that the collapses of a batch are checked at once.
struct Work
{
    std::vector<Tri> local, candidates;
    std::vector<std::uint32_t> affected;  //!< input faces whose bound (b) is made again
    std::vector<Covers> new_covers;       //!< their new covers (affected order)
    //! What the check read that another collapse of its batch may have written meanwhile:
    //! the input faces whose covers it read, and the current faces outside u's star it read.
    std::vector<std::uint32_t> inputs_read, faces_read;
    std::vector<std::uint32_t> ring_v;  //!< plan_collapse's neighbours of v
    Rejections rejected;                //!< of the planning that made this record
    //! For a new planning: nothing read, nothing rejected yet.
    void clear_record()
    {
        inputs_read.clear();
        faces_read.clear();
        rejected = {};
    }
};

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
          face_stamp_(input.n_faces(), 0),
          input_stamp_(input.n_faces(), 0)
    {
        for (std::size_t f = 0; f < input.n_faces(); ++f) {
            owned_[f] = {static_cast<std::uint32_t>(f)};
            covers_[f] = {static_cast<std::uint32_t>(f), none, none, none};
        }
    }

    //! Both bounds for a planned collapse, into `w` (nothing shared is written, so checks of
    //! collapses far apart run at once); on success commit(plan, w) makes them current.
    bool check(const CollapsePlan& plan, Work& w, ProjectionScratch& scratch) const
    {
        // No new face may face away from the input under it (a fold inside the envelope).
        double centroid = 0;
        if (!bounded::agree_with_input(in_, bvh_, normals_, plan.new_faces, centroid,
                                       [this](std::uint32_t v) { return seed(v); })) {
            ++w.rejected.orientation;
            return false;
        }
        // (a) every new triangle within ε of the input surface.
        for (const Face& t : plan.new_faces) {
            const std::array<std::uint32_t, 3> seeds = {seed(t[0]), seed(t[1]), seed(t[2])};
            if (!to_input(in_.positions[t[0]], in_.positions[t[1]], in_.positions[t[2]], seeds, 0,
                          scratch)) {
                ++w.rejected.to_input;
                return false;
            }
        }
        // (b) every input face that relied on a changed or removed face, within ε of S'.
        w.local.clear();
        for (std::size_t i = 0; i < plan.modified.size(); ++i) {
            const Face& t = plan.new_faces[i];
            w.local.push_back(
                {in_.positions[t[0]], in_.positions[t[1]], in_.positions[t[2]], plan.modified[i]});
        }
        for (std::uint32_t f : mesh_.star(plan.v)) {
            if (std::find(plan.removed.begin(), plan.removed.end(), f) != plan.removed.end())
                continue;
            w.local.push_back(current(f));
        }
        w.affected.clear();
        auto gather = [&](std::uint32_t f) {
            for (std::uint32_t g : owned_[f]) {
                w.inputs_read.push_back(g);
                if (!holds(covers_[g], f) ||
                    std::find(w.affected.begin(), w.affected.end(), g) != w.affected.end())
                    continue;
                w.affected.push_back(g);
            }
        };
        for (std::uint32_t f : plan.removed) gather(f);
        for (std::uint32_t f : plan.modified) gather(f);
        w.new_covers.resize(w.affected.size());
        for (std::size_t k = 0; k < w.affected.size(); ++k) {
            const Face& g = in_.faces[w.affected[k]];
            order_candidates(covers_[w.affected[k]], plan, w);
            Covers cov = {none, none, none, none};
            if (!to_current(in_.positions[g[0]], in_.positions[g[1]], in_.positions[g[2]], 0, cov,
                            w.candidates)) {
                ++w.rejected.to_output;
                return false;
            }
            w.new_covers[k] = cov;
        }
        return true;
    }

    //! Registers the bounds found by check(plan, w); call before apply(plan). What it writes is
    //! stamped with `batch`, for still_valid().
    void commit(const CollapsePlan& plan, const Work& w, std::uint32_t batch)
    {
        for (std::uint32_t f : plan.removed) {
            std::vector<std::uint32_t>().swap(owned_[f]);
            face_stamp_[f] = batch;
        }
        for (std::uint32_t f : plan.modified) {
            owned_[f].clear();
            face_stamp_[f] = batch;
        }
        for (std::size_t k = 0; k < w.affected.size(); ++k) {
            const std::uint32_t g = w.affected[k];
            covers_[g] = w.new_covers[k];
            input_stamp_[g] = batch;
            for (std::uint32_t f : covers_[g]) {
                if (f != none) {
                    add_owned(f, g);
                    face_stamp_[f] = batch;
                }
            }
        }
    }

    //! Whether the check of `plan` into `w` saw what it would see now: nothing it read was
    //! written by a commit of this batch. Collapses of a batch are far enough apart that their
    //! stars are disjoint; what a check reads beyond its stars (the covers of the input faces
    //! on u's star, and the current faces those covers name) is what it recorded.
    bool still_valid(const CollapsePlan& plan, const Work& w, std::uint32_t batch) const
    {
        auto written = [&](std::uint32_t f) { return face_stamp_[f] == batch; };
        return std::none_of(plan.removed.begin(), plan.removed.end(), written) &&
               std::none_of(plan.modified.begin(), plan.modified.end(), written) &&
               std::none_of(w.faces_read.begin(), w.faces_read.end(), written) &&
               std::none_of(w.inputs_read.begin(), w.inputs_read.end(),
                            [&](std::uint32_t g) { return input_stamp_[g] == batch; });
    }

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
                  const std::array<std::uint32_t, 3>& seeds, int depth,
                  ProjectionScratch& scratch) const
    {
        const double up = projection_bound(in_, sides_, a, b, c, seeds, eps_, eps_, scratch);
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
        return to_input(a, ab, ca, {seeds[0], qab.face, qca.face}, depth + 1, scratch) &&
               to_input(ab, b, bc, {qab.face, seeds[1], qbc.face}, depth + 1, scratch) &&
               to_input(ca, bc, c, {qca.face, qbc.face, seeds[2]}, depth + 1, scratch) &&
               to_input(ab, bc, ca, {qab.face, qbc.face, qca.face}, depth + 1, scratch);
    }

    //! w.candidates: the faces an input face relied on first (they were good before), then
    //! the new and unchanged faces around v.
    void order_candidates(const Covers& old, const CollapsePlan& plan, Work& w) const
    {
        w.candidates.clear();
        for (std::uint32_t f : old) {
            if (f == none)
                continue;
            if (std::find(plan.removed.begin(), plan.removed.end(), f) != plan.removed.end())
                continue;
            const auto it = std::find_if(w.local.begin(), w.local.end(),
                                         [&](const Tri& t) { return t.id == f; });
            if (it != w.local.end()) {
                w.candidates.push_back(*it);
            } else {
                w.faces_read.push_back(f);
                w.candidates.push_back(current(f));
            }
        }
        for (const Tri& t : w.local) {
            const bool seen = std::any_of(w.candidates.begin(), w.candidates.end(),
                                          [&](const Tri& c) { return c.id == t.id; });
            if (!seen)
                w.candidates.push_back(t);
        }
    }

    //! Bound (b) on the input triangle (a, b, c) against `candidates`; adds the faces used.
    bool to_current(const Vec3& a, const Vec3& b, const Vec3& c, int depth, Covers& cov,
                    const std::vector<Tri>& candidates) const
    {
        for (const Tri& t : candidates) {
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
        return to_current(a, ab, ca, depth + 1, cov, candidates) &&
               to_current(ab, b, bc, depth + 1, cov, candidates) &&
               to_current(ca, bc, c, depth + 1, cov, candidates) &&
               to_current(ab, bc, ca, depth + 1, cov, candidates);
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
    std::vector<std::vector<std::uint32_t>> owned_;  // per current face: input faces on it
    std::vector<Covers> covers_;                     // per input face
    //! The batch whose commit last wrote a current face (its corners, owned list or removal),
    //! and the covers of an input face.
    std::vector<std::uint32_t> face_stamp_, input_stamp_;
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

    // Lazy updates, as in jade (bounded::VertexQueue); the bound is checked on every collapse
    // made, whatever the order.
    bounded::VertexQueue queue(input.n_vertices(), true);
    // The key of u: its cheapest collapse (a neighbour met twice gives the same cost twice,
    // which leaves the least alone); infinity (no entry) when u is not removable. Reads only.
    auto least_cost = [&](std::uint32_t u) {
        double best = std::numeric_limits<double>::infinity();
        if (!mesh.removable(u))
            return best;
        for (std::uint32_t g : mesh.star(u))
            for (std::uint32_t v : mesh.face(g))
                if (v != u && mesh.removable(v))
                    best = std::min(best, cost(u, v));
        return best;
    };
    auto evaluate = [&](std::uint32_t u) { queue.put(u, least_cost(u)); };
    {
        std::vector<double> keys(input.n_vertices());
        parallel_for(input.n_vertices(), settings.threads, [&](std::size_t b0, std::size_t b1) {
            for (std::size_t u = b0; u < b1; ++u)
                keys[u] = least_cost(static_cast<std::uint32_t>(u));
        });
        for (std::uint32_t u = 0; u < input.n_vertices(); ++u) queue.put(u, keys[u]);
    }

    // Batches: the next vertices of the queue whose closed 1-rings are disjoint, so three edges
    // apart or more (a vertex whose ring meets one already taken waits for the next batch), are
    // planned and checked at once, then committed one by one in queue order. A plan reads the
    // stars, states and quadrics of u's ring and the faces in those stars; a commit writes the
    // stars of u's ring, the faces at u, u's state and v's quadric: so no commit of a batch
    // writes what another's plan read. Through the covers a commit also writes owned lists and
    // covers beyond its star (stamped by Bounds::commit); a check that read any of those
    // (recorded in its Work) is made again at its turn. So each commit is the sequential one of
    // its turn, and the batches, not the threads, fix the result. Why: the checks are almost
    // all of the time, and each reads only what lies around its collapse.
    constexpr std::size_t batch_size = 64;
    struct Item
    {
        std::uint32_t u = 0;
        bool found = false;  // plan is the collapse to make
        CollapsePlan plan;
        Work work;
        std::vector<std::uint32_t> ring;
        std::vector<std::pair<double, std::uint32_t>> options;
    };
    std::vector<Item> items(batch_size);
    bounded::ScratchPool<ProjectionScratch> scratches;  // one per running thread
    ProjectionScratch own_scratch;                      // the commits' re-checks
    std::vector<std::uint32_t> zone(input.n_vertices(), 0);
    std::uint32_t batch = 0;
    // Calls f(x) for u and its neighbours (repeats included).
    auto closed_ring = [&](std::uint32_t u, const auto& f) {
        for (std::uint32_t g : mesh.star(u))
            for (std::uint32_t x : mesh.face(g)) f(x);
    };
    // Plans u's cheapest collapse that passes the checks (against the state of now).
    auto plan_item = [&](Item& it, ProjectionScratch& scratch) {
        it.found = false;
        it.plan.removed.clear();
        it.plan.modified.clear();
        it.work.clear_record();
        mesh.neighbours(it.u, it.ring);
        it.options.clear();
        for (std::uint32_t v : it.ring)
            if (mesh.removable(v))
                it.options.emplace_back(cost(it.u, v), v);
        std::sort(it.options.begin(), it.options.end());
        for (const auto& [c, v] : it.options) {
            if (!mesh.plan_collapse(it.u, v, min_cos, it.plan, &it.ring, &it.work.ring_v)) {
                ++it.work.rejected.by_topology;
                continue;
            }
            if (!bounds.check(it.plan, it.work, scratch))
                continue;  // counted by the check that refused it
            it.found = true;
            return;
        }
    };

    const std::size_t start_faces = mesh.face_count();
    const std::size_t target = settings.target_faces;
    std::size_t collapses = 0, pops = 0;
    Rejections rejected;
    std::size_t rechecked = 0, batches = 0;
    std::vector<std::pair<std::uint32_t, double>> deferred;
    std::vector<std::pair<std::uint32_t, double>> stale_keys(4 * batch_size);
    std::uint32_t u = 0;
    double key = 0;
    bool stale = false;
    while (mesh.face_count() > target) {
        ++batch;
        std::size_t n = 0, n_stale = 0;
        deferred.clear();
        while (n < batch_size && deferred.size() < batch_size && queue.pop(u, key, stale)) {
            if (!mesh.removable(u))
                continue;
            if (stale) {
                // evaluated with the batch's plans, and put back before its commits (which
                // mark it stale again where they change its neighbourhood)
                if (n_stale < stale_keys.size()) {
                    stale_keys[n_stale++].first = u;
                } else {
                    evaluate(u);
                }
                continue;
            }
            if (++pops % 1024 == 0) {
                const double done =
                    static_cast<double>(start_faces - mesh.face_count()) /
                    static_cast<double>(start_faces - std::min(target, start_faces) + 1);
                progress.check(std::min(1.0, done), "envelope");
            }
            bool taken = false;
            closed_ring(u, [&](std::uint32_t x) { taken = taken || zone[x] == batch; });
            if (taken) {
                deferred.emplace_back(u, key);
                continue;
            }
            closed_ring(u, [&](std::uint32_t x) { zone[x] = batch; });
            items[n++].u = u;
        }
        for (const auto& [w, k] : deferred) queue.put(w, k);
        if (n == 0 && n_stale == 0)
            break;
        ++batches;
        parallel_for(
            n + n_stale, settings.threads,
            [&](std::size_t b0, std::size_t b1) {
                std::unique_ptr<ProjectionScratch> scratch = scratches.take();
                for (std::size_t i = b0; i < b1; ++i) {
                    if (i < n)
                        plan_item(items[i], *scratch);
                    else
                        stale_keys[i - n].second = least_cost(stale_keys[i - n].first);
                }
                scratches.give_back(std::move(scratch));
            },
            1);
        for (std::size_t k = 0; k < n_stale; ++k)
            queue.put(stale_keys[k].first, stale_keys[k].second);
        for (std::size_t i = 0; i < n && mesh.face_count() > target; ++i) {
            Item& it = items[i];
            if (!bounds.still_valid(it.plan, it.work, batch)) {
                ++rechecked;
                plan_item(it, own_scratch);  // its first planning's rejections are dropped
            }
            rejected += it.work.rejected;
            if (!it.found)
                continue;  // stuck (no entry) until a collapse next to it evaluates it again
            bounds.commit(it.plan, it.work, batch);
            mesh.apply(it.plan);
            quadric[it.plan.v] += quadric[it.plan.u];
            ++collapses;
            if (queue.changed_near(it.plan.v))
                evaluate(it.plan.v);
            mesh.neighbours(it.plan.v, it.ring);
            for (std::uint32_t w : it.ring)
                if (queue.changed_near(w))
                    evaluate(w);
        }
    }

    progress.check(1.0, "envelope");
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
                      {"rejected_by_bound", static_cast<double>(rejected.by_bound())},
                      {"rejected_orientation", static_cast<double>(rejected.orientation)},
                      {"rejected_to_input", static_cast<double>(rejected.to_input)},
                      {"rejected_to_output", static_cast<double>(rejected.to_output)},
                      {"batches", static_cast<double>(batches)},
                      {"rechecked", static_cast<double>(rechecked)},
                      {"rejected_by_topology", static_cast<double>(rejected.by_topology)},
                      {"heap_pops", static_cast<double>(pops)},
                      {"locked_vertices", static_cast<double>(mesh.locked_vertices())}};
    return result;
}

}  // namespace meshdiff::envelope
