// SPDX-License-Identifier: MIT
#include "jade.h"

#include <algorithm>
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
#include "meshdiff/triangle_bvh.h"
#include "orientation_check.h"
#include "meshdiff/params.h"
#include "point_triangle.h"

namespace meshdiff::jade {
namespace {

using bounded::CollapsePlan;
using bounded::DynamicMesh;
using bounded::point_triangle_sq;

constexpr double infinity = std::numeric_limits<double>::infinity();

//! What one evaluation needs of its own, so that several run at once.
struct EvalScratch
{
    struct Fan
    {
        double error;  //!< infinity where its evaluation stopped early
        std::uint32_t apex;
        std::size_t first, count;  // its faces in fan_faces
        bool rejected;             //!< tried: invalid, or disagrees with the input
    };
    std::vector<Fan> fans;
    std::vector<Face> fan_faces, raw;
    std::vector<std::uint32_t> points, ring, ring_v;
    CollapsePlan plan;
};

//! Jade's bookkeeping: the removed input vertices each current face covers.
class GlobalError
{
public:
    GlobalError(const TriangleMesh& input, const DynamicMesh& mesh, double min_cos)
        : in_(input),
          mesh_(mesh),
          min_cos_(min_cos),
          index_(input),
          normals_(face_normals(input)),
          covered_(input.n_faces()),
          error_(input.n_faces(), 0.0)
    {
    }

    //! The least error of removing u over its valid fans; `best` gets the fan's apex. Reads
    //! only (everything it writes is in `w`), so evaluations run at once.
    double evaluate(std::uint32_t u, std::uint32_t& best, EvalScratch& w) const
    {
        gather(u, w.points);
        mesh_.neighbours(u, w.ring);
        w.fans.clear();
        w.fan_faces.clear();
        // Each fan's error is computed only as far as it can still be the least: a fan whose
        // error exceeds the least so far stops there (infinity). The least, and every fan that
        // ties it, are exact, so the winner is the one full evaluations give.
        double least = infinity;
        for (std::uint32_t v : w.ring) {
            // The fan's faces as plan_collapse makes them: u -> v in every face of u's star
            // without v, in star order. Whether the removal is valid is asked only of the fans
            // that can win (see below).
            w.raw.clear();
            bool has_v = false;
            for (std::uint32_t f : mesh_.star(u)) {
                Face t = mesh_.face(f);
                if (t[0] == v || t[1] == v || t[2] == v) {
                    has_v = true;
                    continue;
                }
                for (std::uint32_t& x : t)
                    if (x == u)
                        x = v;
                w.raw.push_back(t);
            }
            if (!has_v || w.raw.empty())
                continue;
            const double e = fan_error(w.raw, w.points, least);
            least = std::min(least, e);
            w.fans.push_back({e, v, w.fan_faces.size(), w.raw.size(), false});
            w.fan_faces.insert(w.fan_faces.end(), w.raw.begin(), w.raw.end());
        }
        for (bool exact = false;; exact = true) {
            std::sort(w.fans.begin(), w.fans.end(),
                      [](const EvalScratch::Fan& a, const EvalScratch::Fan& b) {
                          return a.error != b.error ? a.error < b.error : a.apex < b.apex;
                      });
            // The valid fan of least error whose faces all agree with the input under them; only
            // the fans tried pay for the validity check and the closest-point queries.
            for (EvalScratch::Fan& fan : w.fans) {
                if (fan.rejected)
                    continue;
                if (!exact && fan.error > least)
                    break;  // its error may have been cut short: make every error exact first
                fan.rejected = true;  // unless it wins below
                if (!mesh_.plan_collapse(u, fan.apex, min_cos_, w.plan, &w.ring, &w.ring_v))
                    continue;
                double centroid = 0;
                if (!bounded::agree_with_input(in_, index_, normals_, w.plan.new_faces, centroid,
                                               hint_))
                    continue;
                best = fan.apex;
                return std::max(fan.error, centroid);
            }
            if (exact || w.fans.empty())
                return infinity;
            // Every fan that tied the least was invalid or disagrees with the input: the ones cut
            // short (infinity; a finite error is whole) need their whole errors.
            for (EvalScratch::Fan& fan : w.fans) {
                if (!fan.rejected && std::isinf(fan.error)) {
                    w.raw.assign(
                        w.fan_faces.begin() + static_cast<std::ptrdiff_t>(fan.first),
                        w.fan_faces.begin() + static_cast<std::ptrdiff_t>(fan.first + fan.count));
                    fan.error = fan_error(w.raw, w.points, infinity);
                }
            }
        }
    }

    //! Plans u -> v again (its link may have changed since it was evaluated).
    bool replan(std::uint32_t u, std::uint32_t v)
    {
        return mesh_.plan_collapse(u, v, min_cos_, plan_);
    }
    const CollapsePlan& plan() const { return plan_; }

    //! Hands the covered vertices of the planned removal to the new faces; before apply().
    void commit()
    {
        gather(plan_.u, points_);
        for (std::uint32_t f : plan_.removed) std::vector<std::uint32_t>().swap(covered_[f]);
        for (std::uint32_t f : plan_.modified) {
            covered_[f].clear();
            error_[f] = 0;
        }
        for (std::uint32_t p : points_) {
            const Vec3& x = in_.positions[p];
            std::size_t nearest = 0;
            double d = infinity;
            for (std::size_t i = 0; i < plan_.new_faces.size(); ++i) {
                const Face& t = plan_.new_faces[i];
                const double di = point_triangle_sq(x, in_.positions[t[0]], in_.positions[t[1]],
                                                    in_.positions[t[2]]);
                if (di < d) {
                    d = di;
                    nearest = i;
                }
            }
            const std::uint32_t f = plan_.modified[nearest];
            covered_[f].push_back(p);
            error_[f] = std::max(error_[f], std::sqrt(d));
        }
        for (std::size_t i = 0; i < plan_.new_faces.size(); ++i) {
            const Face& t = plan_.new_faces[i];
            const std::uint32_t f = plan_.modified[i];
            error_[f] =
                std::max(error_[f], bounded::closest_to_centroid(in_, index_, t, hint_).distance);
        }
    }

    double max_error() const
    {
        double m = 0;
        for (std::uint32_t f = 0; f < error_.size(); ++f)
            if (mesh_.alive(f))
                m = std::max(m, error_[f]);
        return m;
    }

private:
    //! points = u and every removed vertex covered by u's faces.
    void gather(std::uint32_t u, std::vector<std::uint32_t>& points) const
    {
        points.assign(1, u);
        for (std::uint32_t f : mesh_.star(u))
            points.insert(points.end(), covered_[f].begin(), covered_[f].end());
    }

    //! max over `points` of the distance to the nearest of `faces`; infinity once it exceeds
    //! `cutoff` (that fan can neither win nor tie). The test is on the rounded square root, as
    //! the errors are compared, so a fan whose error rounds to the cutoff is never cut.
    double fan_error(const std::vector<Face>& faces, const std::vector<std::uint32_t>& points,
                     double cutoff) const
    {
        const double cut2 = cutoff * cutoff;
        double worst = 0;
        for (std::uint32_t p : points) {
            const Vec3& x = in_.positions[p];
            double d = infinity;
            for (const Face& t : faces) {
                d = std::min(d, point_triangle_sq(x, in_.positions[t[0]], in_.positions[t[1]],
                                                  in_.positions[t[2]]));
                if (d <= worst)
                    break;  // this point cannot raise the maximum
            }
            worst = std::max(worst, d);
            if (worst > cut2 && std::sqrt(worst) > cutoff)
                return infinity;
        }
        return std::sqrt(worst);
    }

    const TriangleMesh& in_;
    const DynamicMesh& mesh_;
    double min_cos_;
    //! Where a centroid query starts: a current face at the vertex (its id is an input face's,
    //! near it; any face gives the same answer, a near one gives it sooner).
    struct Hint
    {
        const DynamicMesh* mesh;
        std::uint32_t operator()(std::uint32_t v) const
        {
            const auto& star = mesh->star(v);
            return star.empty() ? no_face : star[0];
        }
    } hint_{&mesh_};
    TriangleBvh index_;
    std::vector<Vec3> normals_;
    std::vector<std::vector<std::uint32_t>> covered_;  // per current face
    std::vector<double> error_;                        // per current face
    std::vector<std::uint32_t> points_;                // commit()'s
    CollapsePlan plan_;                                // replan() and commit()'s
};

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const Settings& settings, Progress& progress)
{
    if (input.faces.empty())
        throw InvalidInputError("jade: the input has no faces");
    if (!(settings.max_error >= 0))
        throw InvalidInputError("jade: max_error must be >= 0, got " +
                                format_param(settings.max_error));
    DynamicMesh mesh(input);
    const double min_cos = std::cos(settings.max_normal_change_deg * std::numbers::pi / 180.0);
    GlobalError tracker(input, mesh, min_cos);

    std::vector<std::uint32_t> apex(input.n_vertices(), 0);
    // Lazy updates unless eager_updates (bounded::VertexQueue). The bound is unaffected: every
    // removal's error is tracked exactly, whatever the order.
    bounded::VertexQueue queue(input.n_vertices(), !settings.eager_updates);
    EvalScratch own;  // the evaluations made one by one
    // u's key: its least removal error; infinity (no entry) when it is not removable.
    auto key_of = [&](std::uint32_t u, EvalScratch& w) {
        return mesh.removable(u) ? tracker.evaluate(u, apex[u], w) : infinity;
    };
    auto evaluate = [&](std::uint32_t u) { queue.put(u, key_of(u, own)); };
    // Evaluations read only, so those with no removal between them run at once: every vertex
    // at the start. (Each run of stale entries met in a row at the top, about 11 on 1M -> 100k,
    // was tried too: slower on 2 cores, 11.7 s against 11.1 s on one.)
    {
        bounded::ScratchPool<EvalScratch> scratches;  // one per running thread
        std::vector<double> keys(input.n_vertices());
        parallel_for(
            input.n_vertices(), settings.threads,
            [&](std::size_t b0, std::size_t b1) {
                std::unique_ptr<EvalScratch> w = scratches.take();
                for (std::size_t u = b0; u < b1; ++u)
                    keys[u] = key_of(static_cast<std::uint32_t>(u), *w);
                scratches.give_back(std::move(w));
            },
            8);
        for (std::uint32_t u = 0; u < input.n_vertices(); ++u) queue.put(u, keys[u]);
    }

    const std::size_t start_faces = mesh.face_count();
    const std::size_t target = settings.target_faces;
    std::size_t removals = 0, pops = 0;
    double global = 0;
    std::vector<std::uint32_t> ring;
    std::uint32_t u = 0;
    double error = 0;
    bool stale = false;
    while (mesh.face_count() > target && queue.pop(u, error, stale)) {
        if (!mesh.removable(u))
            continue;
        if (stale) {
            evaluate(u);
            continue;
        }
        if (error > settings.max_error)
            break;
        if (++pops % 1024 == 0) {
            const double done =
                static_cast<double>(start_faces - mesh.face_count()) /
                static_cast<double>(start_faces - std::min(target, start_faces) + 1);
            progress.check(std::min(1.0, done), "jade");
        }
        if (!tracker.replan(u, apex[u])) {
            // The link changed around u since it was evaluated: evaluate it again.
            evaluate(u);
            continue;
        }
        mesh.neighbours(u, ring);
        tracker.commit();
        mesh.apply(tracker.plan());
        global = std::max(global, error);
        ++removals;
        for (std::uint32_t w : ring)
            if (queue.changed_near(w))
                evaluate(w);
    }

    SimplifyResult result;
    result.mesh = mesh.extract(result.vertex_origin);
    result.reported_error = tracker.max_error();
    if (target > 0 && mesh.face_count() > target) {
        result.warnings.push_back("target " + std::to_string(target) +
                                  " faces not reached: " + std::to_string(mesh.face_count()) +
                                  " faces (no valid vertex removal is left)");
    }
    result.scalars = {{"tracked_vertex_error", result.reported_error},
                      {"largest_removal_error", global},
                      {"removals", static_cast<double>(removals)},
                      {"locked_vertices", static_cast<double>(mesh.locked_vertices())}};
    return result;
}

}  // namespace meshdiff::jade
