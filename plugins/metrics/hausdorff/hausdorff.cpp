// SPDX-License-Identifier: MIT
#include "hausdorff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/projection_bound.h"
#include "morton_bvh.h"

namespace meshdiff::hausdorff {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A point of S with a face f of S' and d = d(point, f): an upper bound of d(point, S'), exact
// when f is the closest face.
struct Point
{
    Vec3 p;
    double d = inf;
    std::uint32_t f = no_face;
};

struct SubTriangle
{
    Point c[3];
    std::uint32_t face = 0;   // the face of S it lies in
    std::uint32_t depth = 0;  // subdivision level, 1 for the children of a face
};

// Heap entry: a face of S (sub == 0, id = face) or a pooled sub-triangle (sub == 1, id = slot).
struct Entry
{
    double u;
    std::uint32_t id;
    std::uint32_t sub;
};

// Max-heap on u with a total order, so the visiting order is fixed by the inputs alone.
bool heap_less(const Entry& a, const Entry& b)
{
    if (a.u != b.u) {
        return a.u < b.u;
    }
    if (a.sub != b.sub) {
        return a.sub > b.sub;
    }
    return a.id > b.id;
}

// The vertices with used[v], sorted along a Morton (Z-order) curve over their bounding box.
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& p, const std::vector<bool>& used)
{
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (std::size_t v = 0; v < p.size(); ++v) {
        if (used[v]) {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], p[v][k]);
                hi[k] = std::max(hi[k], p[v][k]);
            }
        }
    }
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
    for (std::size_t v = 0; v < p.size(); ++v) {
        if (!used[v]) {
            continue;
        }
        keys.emplace_back(morton_code(p[v], lo, hi), static_cast<std::uint32_t>(v));
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::uint32_t> order(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        order[i] = keys[i].second;
    }
    return order;
}

// What is known of a vertex of S: a face f of S' and d = d(vertex, f).
struct Hit
{
    double d = inf;
    std::uint32_t f = no_face;
};

// One direction h(S, S'): the vertex pass, the initial bound of every face and the best-first
// refinement described in hausdorff.h. Single use: run() once.
// Index: TriangleBvh or MortonBvh (closest(p, max_distance) over S').
template <class Index>
class Refiner
{
public:
    Refiner(const TriangleMesh& s, const TriangleMesh& other, const Index& index,
            std::span<const ClosestPoint> pairs, const MeshAdjacency& adjacency,
            const FaceSides& sides, const Settings& settings, Progress& progress)
        : s_(s),
          other_(other),
          index_(index),
          pairs_(pairs),
          settings_(settings),
          progress_(progress),
          adjacency_(adjacency),
          across_(sides)
    {
    }

    OneSided run();

private:
    ClosestPoint on_face(const Vec3& p, std::uint32_t g) const
    {
        const Face& t = other_.faces[g];
        return closest_point_on_triangle(p, other_.positions[t[0]], other_.positions[t[1]],
                                         other_.positions[t[2]]);
    }
    // |p - closest point of face g|^2 (Ericson, Real-Time Collision Detection, §5.1.5), inline
    // and without barycentric coordinates: the convex bound evaluates this most.
    double squared_distance(const Vec3& p, std::uint32_t g) const
    {
        const Face& t = other_.faces[g];
        const Vec3& a = other_.positions[t[0]];
        const Vec3& b = other_.positions[t[1]];
        const Vec3& c = other_.positions[t[2]];
        const Vec3 ab = b - a, ac = c - a, ap = p - a;
        if (!(squared_norm(cross(ab, ac)) > 0)) {
            const double d = on_face(p, g).distance;  // zero-area face: core's edge fallback
            return d * d;
        }
        const double d1 = dot(ab, ap), d2 = dot(ac, ap);
        if (d1 <= 0 && d2 <= 0) {
            return squared_norm(ap);
        }
        const Vec3 bp = p - b;
        const double d3 = dot(ab, bp), d4 = dot(ac, bp);
        if (d3 >= 0 && d4 <= d3) {
            return squared_norm(bp);
        }
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            return squared_norm(ap - ab * (d1 / (d1 - d3)));
        }
        const Vec3 cp = p - c;
        const double d5 = dot(ab, cp), d6 = dot(ac, cp);
        if (d6 >= 0 && d5 <= d6) {
            return squared_norm(cp);
        }
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            return squared_norm(ap - ac * (d2 / (d2 - d6)));
        }
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            return squared_norm(bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
        }
        const double denom = va + vb + vc;
        if (!(denom > 0) || !std::isfinite(denom)) {
            const double d = on_face(p, g).distance;
            return d * d;
        }
        return squared_norm(ap - ab * (vb / denom) - ac * (vc / denom));
    }

    Point corner(std::uint32_t v) const
    {
        // Given the comparison pairs, they are the hits: read in place rather than copied into
        // 16 bytes more per vertex (a 50M-triangle BASE: 400 MB).
        if (hits_.empty()) {
            return {s_.positions[v], pairs_[v].distance, pairs_[v].face};
        }
        return {s_.positions[v], hits_[v].d, hits_[v].f};
    }

    // u(T) = min over the corners' faces g of max_i d(c_i, g) (Tang et al. 2009): stops as soon
    // as one face proves u <= `enough`, since then the triangle is culled anyway. Where that
    // is not enough, the projection bound may be (coarse T over fine S').
    double bound(const Point* const c[3], double enough, ProjectionScratch& scratch) const
    {
        const double convex = convex_bound(c, enough);
        if (convex <= enough) {
            return convex;
        }
        return std::min(convex,
                        projection_bound(other_, across_, c[0]->p, c[1]->p, c[2]->p,
                                         {c[0]->f, c[1]->f, c[2]->f}, enough, convex, scratch));
    }

    // In squared distances, so that each evaluation saves a square root.
    double convex_bound(const Point* const c[3], double enough) const
    {
        const double enough2 = enough > 0 ? enough * enough : -1;
        double best = inf;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t g = c[k]->f;
            if ((k > 0 && g == c[0]->f) || (k > 1 && g == c[1]->f)) {
                continue;
            }
            double b = c[k]->d * c[k]->d;
            for (int j = 0; j < 3 && b < best; ++j) {
                if (j != k && c[j]->f != g) {
                    b = std::max(b, squared_distance(c[j]->p, g));
                } else {
                    b = std::max(b, c[j]->d * c[j]->d);
                }
            }
            best = std::min(best, b);
            if (best <= enough2) {
                break;
            }
        }
        return std::sqrt(best);
    }

    void descend(Point& best, ClosestPoint cp, int steps) const;
    void locate_vertices();
    Point locate(const Vec3& m, const Point* const parent[3]);
    void record_leaf(std::uint32_t face, double u);
    std::uint32_t store(const SubTriangle& t);

    const TriangleMesh& s_;
    const TriangleMesh& other_;
    const Index& index_;
    std::span<const ClosestPoint> pairs_;
    const Settings& settings_;
    Progress& progress_;
    const MeshAdjacency& adjacency_;
    const FaceSides& across_;
    ProjectionScratch scratch_;

    OneSided out_;
    std::vector<Hit> hits_;  // per vertex of S
    double leaf_max_ = 0;
    std::vector<SubTriangle> pool_;
    std::vector<std::uint32_t> free_;
};

// Greedy descent from `best` (with cp = its closest point on best.f) over the faces that share
// the feature of best.f that p is closest to: d(p, f) restricted to one face is minimal in its
// interior only if the closest point is interior; on an edge the face across it, on a corner
// the faces around it may be nearer.
template <class Index>
void Refiner<Index>::descend(Point& best, ClosestPoint cp, int steps) const
{
    for (int step = 0; step < steps; ++step) {
        int inside = 0, edge = -1;
        for (int k = 0; k < 3; ++k) {
            if (cp.bary[k] > 0) {
                ++inside;
            } else {
                edge = (k + 1) % 3;  // the edge opposite corner k
            }
        }
        if (inside == 3) {
            return;
        }
        std::uint32_t next = best.f;
        double next_d = best.d;
        ClosestPoint next_cp;
        auto consider = [&](std::uint32_t g) {
            if (g == best.f) {
                return;
            }
            const ClosestPoint c = on_face(best.p, g);
            if (c.distance < next_d) {
                next = g;
                next_d = c.distance;
                next_cp = c;
            }
        };
        const std::uint32_t across = inside == 2 ? across_[best.f][edge] : no_face;
        if (inside == 2 && across != no_face && across != FaceSides::many) {
            consider(across);
        } else {
            const Face& t = other_.faces[best.f];
            for (int k = 0; k < 3; ++k) {
                if (cp.bary[k] <= 0) {
                    continue;
                }
                const std::uint32_t v = t[k];
                for (std::uint32_t g : adjacency_.faces_of(v)) {
                    consider(g);
                }
            }
        }
        if (next == best.f) {
            return;
        }
        best.f = next;
        best.d = next_d;
        cp = next_cp;
    }
}

// The vertices of S: from the comparison pairs when given (all exact), else by a descent
// from the previous vertex's face, made exact only where it could raise the lower bound
// (most vertices cannot, and then any nearby face serves the bounds as well). Chunks of a
// fixed size, each with its own running lower bound, keep this deterministic in parallel.
template <class Index>
void Refiner<Index>::locate_vertices()
{
    const std::size_t nv = s_.n_vertices();
    std::vector<bool> used(nv, false);
    for (const Face& f : s_.faces) {
        for (std::uint32_t v : f) {
            used[v] = true;
        }
    }
    if (!pairs_.empty()) {
        for (std::size_t v = 0; v < nv; ++v) {
            const ClosestPoint& c = pairs_[v];
            if (!used[v]) {
                continue;
            }
            if (c.face == no_face) {
                throw InvalidInputError("hausdorff: vertex " + std::to_string(v) +
                                        " has no closest point on the other mesh");
            }
            out_.lower = std::max(out_.lower, c.distance);
        }
        return;  // hits_ stays empty: corner() reads the pairs
    }
    hits_.assign(nv, Hit{});

    // Spatial (Morton) order, so that each vertex starts its descent from the face found for
    // a vertex near it; ties go to the lower id, so the order is fixed by the mesh alone.
    const std::vector<std::uint32_t> order = morton_order(s_.positions, used);
    used = {};

    // Every 64th vertex of that order exactly first: their maximum starts every chunk's lower
    // bound near its final value, so that few of the others need an exact query.
    constexpr std::size_t stride = 64;
    const std::size_t n = order.size();
    std::vector<double> sampled((n + stride - 1) / stride, 0.0);
    parallel_for(sampled.size(), settings_.threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
            const std::uint32_t v = order[i * stride];
            const ClosestPoint c = index_.closest(s_.positions[v]);
            hits_[v] = {c.distance, c.face};
            sampled[i] = c.distance;
        }
    });
    const double seed = sampled.empty() ? 0 : *std::max_element(sampled.begin(), sampled.end());
    out_.lower = seed;
    out_.exact_queries += sampled.size();
    sampled = {};

    // Chunks of the order: each starts at a sampled vertex and has its own running lower bound.
    constexpr std::size_t chunk = 64 * stride;
    const std::size_t chunks = (n + chunk - 1) / chunk;
    std::vector<double> chunk_lower(chunks, 0.0);
    std::vector<std::size_t> chunk_queries(chunks, 0);
    parallel_for(
        chunks, settings_.threads,
        [&](std::size_t cb, std::size_t ce) {
            for (std::size_t c = cb; c < ce && !progress_.cancelled(); ++c) {
                double lower = seed;
                std::uint32_t last = no_face;
                for (std::size_t i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
                    const std::uint32_t v = order[i];
                    if (i % stride == 0) {
                        last = hits_[v].f;
                        continue;
                    }
                    Point best{s_.positions[v], inf, no_face};
                    const ClosestPoint cp = on_face(best.p, last);
                    best.d = cp.distance;
                    best.f = last;
                    descend(best, cp, 16);
                    if (best.d > lower) {
                        const ClosestPoint e = index_.closest(best.p, best.d);
                        ++chunk_queries[c];
                        if (e.face != no_face && e.distance <= best.d) {
                            best.d = e.distance;
                            best.f = e.face;
                        }
                        lower = std::max(lower, best.d);
                    }
                    hits_[v] = {best.d, best.f};
                    last = best.f;
                }
                chunk_lower[c] = lower;
            }
        },
        1);
    progress_.check(0.0, "hausdorff");
    for (std::size_t c = 0; c < chunks; ++c) {
        out_.lower = std::max(out_.lower, chunk_lower[c]);
        out_.exact_queries += chunk_queries[c];
    }
}

// A new point m of S: the best of its parent's faces, improved by descent, then made exact
// when it could raise `lower` (the query radius is the distance already known, which prunes
// most of the BVH).
template <class Index>
Point Refiner<Index>::locate(const Vec3& m, const Point* const parent[3])
{
    Point best{m, inf, no_face};
    ClosestPoint best_cp;
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t g = parent[k]->f;
        if ((k > 0 && g == parent[0]->f) || (k > 1 && g == parent[1]->f)) {
            continue;
        }
        const ClosestPoint c = on_face(m, g);
        if (c.distance < best.d) {
            best.d = c.distance;
            best.f = g;
            best_cp = c;
        }
    }
    descend(best, best_cp, 8);
    if (best.d > out_.lower) {
        const ClosestPoint c = index_.closest(m, best.d);
        ++out_.exact_queries;
        if (c.face != no_face && c.distance <= best.d) {
            best.d = c.distance;
            best.f = c.face;
        }
        out_.lower = std::max(out_.lower, best.d);
    }
    return best;
}

template <class Index>
void Refiner<Index>::record_leaf(std::uint32_t face, double u)
{
    leaf_max_ = std::max(leaf_max_, u);
    if (settings_.face_bounds) {
        out_.face_upper[face] = std::max(out_.face_upper[face], u);
    }
}

template <class Index>
std::uint32_t Refiner<Index>::store(const SubTriangle& t)
{
    if (!free_.empty()) {
        const std::uint32_t slot = free_.back();
        free_.pop_back();
        pool_[slot] = t;
        return slot;
    }
    pool_.push_back(t);
    return static_cast<std::uint32_t>(pool_.size() - 1);
}

template <class Index>
OneSided Refiner<Index>::run()
{
    const std::size_t nf = s_.n_faces();
    const double tol = settings_.tolerance;

    locate_vertices();

    // Initial bound of every face, in parallel: per-index writes only.
    std::vector<double> u0(nf);
    const double enough0 = out_.lower + tol;
    parallel_for(
        nf, settings_.threads,
        [&](std::size_t b, std::size_t e) {
            if (progress_.cancelled()) {
                return;
            }
            ProjectionScratch scratch;
            for (std::size_t f = b; f < e; ++f) {
                const Face& t = s_.faces[f];
                const Point c0 = corner(t[0]), c1 = corner(t[1]), c2 = corner(t[2]);
                const Point* c[3] = {&c0, &c1, &c2};
                u0[f] = bound(c, enough0, scratch);
            }
        },
        4096);
    progress_.check(0.0, "hausdorff");

    std::vector<Entry> heap;
    for (std::size_t f = 0; f < nf; ++f) {
        if (u0[f] > out_.lower + tol) {
            heap.push_back({u0[f], static_cast<std::uint32_t>(f), 0});
            u0[f] = 0;
        } else {
            leaf_max_ = std::max(leaf_max_, u0[f]);
        }
    }
    std::make_heap(heap.begin(), heap.end(), heap_less);
    if (settings_.face_bounds) {
        out_.face_upper = std::move(u0);
    } else {
        u0 = {};
    }
    const double gap0 = heap.empty() ? 0 : heap.front().u - out_.lower;

    // note: past the pending limit the refinement stops; what is pending still bounds h.
    const std::size_t max_pending = settings_.max_pending > 0
                                        ? settings_.max_pending
                                        : std::max<std::size_t>(65536, (nf + other_.n_faces()) / 2);
    std::size_t pops = 0;
    while (!heap.empty() && heap.front().u > out_.lower + tol) {
        if (heap.size() > max_pending) {
            out_.converged = false;
            break;
        }
        std::pop_heap(heap.begin(), heap.end(), heap_less);
        const Entry e = heap.back();
        heap.pop_back();
        if ((++pops & 4095) == 0) {
            const double gap = heap.empty() ? 0 : heap.front().u - out_.lower;
            progress_.check(gap0 > 0 ? std::clamp(1 - gap / gap0, 0.0, 1.0) : 1.0, "hausdorff");
        }

        SubTriangle t;
        if (e.sub) {
            t = pool_[e.id];
            free_.push_back(e.id);
        } else {
            const Face& f = s_.faces[e.id];
            t.c[0] = corner(f[0]);
            t.c[1] = corner(f[1]);
            t.c[2] = corner(f[2]);
            t.face = e.id;
            t.depth = 0;
        }
        if (static_cast<int>(t.depth) >= settings_.max_depth) {
            out_.converged = false;
            record_leaf(t.face, e.u);
            continue;
        }
        ++out_.subdivisions;

        const Point* parent[3] = {&t.c[0], &t.c[1], &t.c[2]};
        const Point m01 = locate((t.c[0].p + t.c[1].p) * 0.5, parent);
        const Point m12 = locate((t.c[1].p + t.c[2].p) * 0.5, parent);
        const Point m20 = locate((t.c[2].p + t.c[0].p) * 0.5, parent);

        const Point* children[4][3] = {{&t.c[0], &m01, &m20},
                                       {&m01, &t.c[1], &m12},
                                       {&m20, &m12, &t.c[2]},
                                       {&m01, &m12, &m20}};
        const double threshold = out_.lower + tol;
        for (const auto& child : children) {
            const double u = bound(child, threshold, scratch_);
            if (u <= threshold) {
                record_leaf(t.face, u);
                continue;
            }
            SubTriangle c;
            c.c[0] = *child[0];
            c.c[1] = *child[1];
            c.c[2] = *child[2];
            c.face = t.face;
            c.depth = t.depth + 1;
            heap.push_back({u, store(c), 1});
            std::push_heap(heap.begin(), heap.end(), heap_less);
        }
        out_.peak_heap = std::max(out_.peak_heap, heap.size());
    }

    // What is left is below lower + tol: each entry is a leaf with its bound.
    for (const Entry& e : heap) {
        record_leaf(e.sub ? pool_[e.id].face : e.id, e.u);
    }
    out_.upper = std::max(out_.lower, leaf_max_);
    progress_.check(1.0, "hausdorff");
    return std::move(out_);
}

// The adjacency of `other` (the one given in `settings`, or the call's own) and its face sides,
// which only this call reads: built here and freed on return.
struct Neighbours
{
    std::unique_ptr<const MeshAdjacency> own_adjacency;
    const MeshAdjacency* adjacency;
    FaceSides sides;

    Neighbours(const TriangleMesh& other, const Settings& settings)
        : adjacency(adjacency_of(other, settings, own_adjacency)),
          sides(*adjacency, settings.threads)
    {
    }

    static const MeshAdjacency* adjacency_of(const TriangleMesh& other, const Settings& settings,
                                             std::unique_ptr<const MeshAdjacency>& own)
    {
        if (settings.adjacency) {
            if (&settings.adjacency->mesh() != &other) {
                throw InvalidInputError("hausdorff: the adjacency given is not of the other mesh");
            }
            return settings.adjacency;
        }
        own = std::make_unique<const MeshAdjacency>(other, settings.threads);
        return own.get();
    }
};

}  // namespace

OneSided one_sided(const TriangleMesh& s, const TriangleBvh& other_index,
                   std::span<const ClosestPoint> vertex_pairs, const Settings& settings,
                   Progress& progress)
{
    if (!vertex_pairs.empty() && vertex_pairs.size() != s.n_vertices()) {
        throw InvalidInputError("hausdorff: " + std::to_string(vertex_pairs.size()) +
                                " vertex pairs for " + std::to_string(s.n_vertices()) +
                                " vertices");
    }
    if (!(settings.tolerance > 0) || !std::isfinite(settings.tolerance)) {
        throw InvalidInputError("hausdorff: the tolerance must be finite and > 0");
    }
    const Neighbours n(other_index.mesh(), settings);
    Refiner<TriangleBvh> r(s, other_index.mesh(), other_index, vertex_pairs, *n.adjacency, n.sides,
                           settings, progress);
    return r.run();
}

OneSided one_sided(const TriangleMesh& s, const TriangleMesh& other, const Settings& settings,
                   Progress& progress)
{
    if (!(settings.tolerance > 0) || !std::isfinite(settings.tolerance)) {
        throw InvalidInputError("hausdorff: the tolerance must be finite and > 0");
    }
    const MortonBvh index(other);
    const Neighbours n(other, settings);
    Refiner<MortonBvh> r(s, other, index, {}, *n.adjacency, n.sides, settings, progress);
    return r.run();
}

Result compute(const Comparison& cmp, double relative_tolerance, Progress& progress)
{
    if (!(relative_tolerance > 0) || !std::isfinite(relative_tolerance)) {
        throw InvalidInputError("hausdorff: the tolerance must be finite and > 0");
    }
    Result r;
    // note: a BASE of a single point has diagonal 0; OTHER's then gives the scale.
    const double diagonal = cmp.diagonal() > 0 ? cmp.diagonal() : cmp.reversed().diagonal();
    r.tolerance = relative_tolerance * (diagonal > 0 ? diagonal : 1.0);
    // BASE's vertex pairs and OTHER's index are shared with metric.distance, and both meshes'
    // adjacencies with the curvature metrics. The reverse direction needs few exact queries
    // (see locate_vertices), for which a light index of BASE of its own costs a fraction of
    // building the shared one.
    // The face sides (12 bytes per face) only this metric reads: built per direction and freed
    // after it, as before the adjacency was shared, so that both never add up.
    const auto other_adjacency = shared_adjacency(cmp, cmp.other());
    Settings s{.tolerance = r.tolerance,
               .threads = cmp.threads(),
               .face_bounds = true,
               .adjacency = other_adjacency.get()};
    r.base_to_other = one_sided(cmp.base(), cmp.other_index(),
                                cmp.pairs(NormalCheck::Count, progress), s, progress);
    const auto base_adjacency = shared_adjacency(cmp, cmp.base());
    s.face_bounds = false;
    s.adjacency = base_adjacency.get();
    r.other_to_base = one_sided(cmp.other(), cmp.base(), s, progress);
    r.symmetric_lower = std::max(r.base_to_other.lower, r.other_to_base.lower);
    r.symmetric_upper = std::max(r.base_to_other.upper, r.other_to_base.upper);
    return r;
}

}  // namespace meshdiff::hausdorff
