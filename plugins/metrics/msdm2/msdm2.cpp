// SPDX-License-Identifier: MIT
#include "msdm2.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff::msdm2 {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// One sample of a window at one scale: the curvature and Gaussian weight on each side.
struct Sample
{
    double c1, w1, c2, w2;
};

// A vertex a window walk reached: the first scale whose ball holds it and its squared distances
// to the centre and (its image) to the centre's image.
struct Reached
{
    std::uint32_t v;
    int level;
    double d1, d2;
};

// Where the edge u -> w leaves the ball of one scale: the fraction `ratio` of the edge and the
// squared distances of the point and its image.
struct Crossing
{
    std::uint32_t u, w;
    int scale;
    double ratio, d1, d2;
};

// Per-thread working memory of the ball walks: visit marks (one per vertex, reset by bumping the
// stamp), the walk's stack and the window's samples. One per concurrent chunk, reused, so that
// no walk allocates once the buffers have grown.
struct Scratch
{
    std::vector<std::uint32_t> mark;
    std::uint32_t stamp = 0;
    std::vector<std::uint32_t> stack;
    std::vector<int> stack_levels;
    std::vector<Sample> samples;
    std::vector<Reached> reached;
    std::vector<Crossing> crossings;

    void next_walk()
    {
        if (++stamp == 0) {
            std::fill(mark.begin(), mark.end(), 0);
            stamp = 1;
        }
    }
    bool visit(std::uint32_t v)
    {
        if (mark[v] == stamp) {
            return false;
        }
        mark[v] = stamp;
        return true;
    }
};

class ScratchPool
{
public:
    explicit ScratchPool(std::size_t n_vertices) : n_(n_vertices) {}
    std::unique_ptr<Scratch> take()
    {
        {
            std::lock_guard lock(mutex_);
            if (!free_.empty()) {
                auto s = std::move(free_.back());
                free_.pop_back();
                return s;
            }
        }
        auto s = std::make_unique<Scratch>();
        s->mark.assign(n_, 0);
        return s;
    }
    void give(std::unique_ptr<Scratch> s)
    {
        std::lock_guard lock(mutex_);
        free_.push_back(std::move(s));
    }

private:
    std::size_t n_;
    std::mutex mutex_;
    std::vector<std::unique_ptr<Scratch>> free_;
};

// body(v, scratch) for every v < n, in parallel; each vertex's result depends only on v.
template <class Body>
void for_vertices(std::size_t n, int threads, ScratchPool& pool, Body&& body)
{
    parallel_for(n, threads, [&](std::size_t b, std::size_t e) {
        std::unique_ptr<Scratch> s = pool.take();
        for (std::size_t v = b; v < e; ++v) {
            body(static_cast<std::uint32_t>(v), *s);
        }
        pool.give(std::move(s));
    });
}

Vec3 unit_normal(const TriangleMesh& m, std::uint32_t f)
{
    const Face& t = m.faces[f];
    const Vec3& a = m.positions[t[0]];
    return normalized(cross(m.positions[t[1]] - a, m.positions[t[2]] - a));
}

// Whether face f holds the directed edge a -> b.
bool holds(const Face& t, std::uint32_t a, std::uint32_t b)
{
    for (int k = 0; k < 3; ++k) {
        if (t[k] == a && t[(k + 1) % 3] == b) {
            return true;
        }
    }
    return false;
}

// β(v -> w) of an edge with exactly the two faces fa and fb (EdgeGraph).
double edge_angle(const TriangleMesh& m, std::uint32_t v, std::uint32_t w, std::uint32_t fa,
                  std::uint32_t fb)
{
    const Face& ta = m.faces[fa];
    const Face& tb = m.faces[fb];
    std::uint32_t f1, f2;  // f1 holds w -> v, f2 holds v -> w
    if (holds(ta, w, v) && holds(tb, v, w)) {
        f1 = fa;
        f2 = fb;
    } else if (holds(tb, w, v) && holds(ta, v, w)) {
        f1 = fb;
        f2 = fa;
    } else {
        return 0;  // the two faces disagree on the orientation: no signed angle
    }
    const Vec3 e = m.positions[w] - m.positions[v];
    const double len = norm(e);
    if (!(len > 0)) {
        return 0;
    }
    const double sine = dot(cross(unit_normal(m, f1), unit_normal(m, f2)), e) / len;
    // The reference's asin of the sine (so a dihedral angle above 90 degrees folds back).
    return sine >= 1 ? std::numbers::pi / 2
                     : (sine <= -1 ? -std::numbers::pi / 2 : std::asin(sine));
}

// The sum of the two largest eigenvalue magnitudes of the symmetric matrix
// [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]] (closed form, Smith 1961).
double two_largest_magnitudes(const std::array<double, 6>& m)
{
    const double xx = m[0], xy = m[1], xz = m[2], yy = m[3], yz = m[4], zz = m[5];
    double e[3];
    const double p1 = xy * xy + xz * xz + yz * yz;
    if (p1 == 0) {
        e[0] = xx;
        e[1] = yy;
        e[2] = zz;
    } else {
        const double q = (xx + yy + zz) / 3;
        const double a = xx - q, b = yy - q, c = zz - q;
        const double p2 = a * a + b * b + c * c + 2 * p1;
        const double p = std::sqrt(p2 / 6);
        // det(A - qI) / (2 p^3)
        const double det =
            a * (b * c - yz * yz) - xy * (xy * c - yz * xz) + xz * (xy * yz - b * xz);
        const double r = std::clamp(det / (2 * p * p * p), -1.0, 1.0);
        const double phi = std::acos(r) / 3;
        e[0] = q + 2 * p * std::cos(phi);
        e[2] = q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3);
        e[1] = 3 * q - e[0] - e[2];
    }
    const double a0 = std::abs(e[0]), a1 = std::abs(e[1]), a2 = std::abs(e[2]);
    return a0 + a1 + a2 - std::min({a0, a1, a2});
}

// The reference's clipping of the edge p -> p + vec by the sphere of radius r about o (MSDM2's
// variant, sphere_clip_vector_msdm2). Returns false when p + vec is inside (the walk goes on to
// it); otherwise true with `ratio` the fraction of the edge inside (1 where the reference keeps
// the whole edge after a rounding failure).
bool clip_window(const Vec3& po, const Vec3& vec, double a, double r2, double& ratio)
{
    const double b = 2 * dot(vec, po);
    const double c = dot(po, po) - r2;
    const double delta = b * b - 4 * a * c;
    if (delta < 0) {
        ratio = 1;
        return true;
    }
    const double t = (-b + std::sqrt(delta)) / (2 * a);
    if (t < 0) {
        ratio = 1;
        return true;
    }
    if (t >= 1) {
        return false;
    }
    ratio = t < 1e-16 ? 0.01 : t;
    return true;
}

double largest_side(const TriangleMesh& m)
{
    const Aabb box = bounding_box(m);
    const Vec3 d = box.max - box.min;
    return std::max({d.x, d.y, d.z});
}

// The closest points of the pivot's vertices on the other mesh, compactly: q and its face, with
// the corners of nonzero barycentric weight in the face index's top bits (TriangleBvh holds fewer
// than 2^29 faces). 28 bytes per vertex where a ClosestPoint and q would take 64.
struct Matches
{
    std::vector<Vec3> nearest;
    std::vector<std::uint32_t> face_corners;
    static constexpr std::uint32_t face_mask = (1u << 29) - 1;

    void set(std::size_t v, const ClosestPoint& c, const TriangleMesh& other)
    {
        std::uint32_t corners = 0;
        for (int k = 0; k < 3; ++k) {
            corners |= c.bary[k] != 0 ? 1u << k : 0u;
        }
        nearest[v] = c.point(other);
        face_corners[v] = c.face | corners << 29;
    }
};

Matches compact(const TriangleMesh& other, std::span<const ClosestPoint> pairs, int threads)
{
    Matches m;
    m.nearest.resize(pairs.size());
    m.face_corners.resize(pairs.size());
    parallel_for(pairs.size(), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            m.set(v, pairs[v], other);
        }
    });
    return m;
}

// The matches of BASE's vertices come from the Comparison's pairs, which the engine makes before
// any metric; those of OTHER's vertices from a tree of our own, dropped as soon as they are made,
// where the Comparison's reversed pairs would keep BASE's tree and 40-byte pairs for the whole
// run (NOTES.md: memory).
Matches match(const Comparison& cmp, bool reversed, int threads, Progress& progress)
{
    if (!reversed) {
        return compact(cmp.other(), cmp.pairs(NormalCheck::Count, progress), threads);
    }
    const TriangleMesh& pivot = cmp.other();
    const TriangleMesh& other = cmp.base();
    const TriangleBvh tree(other, threads);
    progress.check(0.02, "msdm2: closest points of OTHER");
    Matches m;
    m.nearest.resize(pivot.n_vertices());
    m.face_corners.resize(pivot.n_vertices());
    parallel_for(pivot.n_vertices(), threads, [&](std::size_t b, std::size_t e) {
        std::uint32_t hint = no_face;
        for (std::size_t v = b; v < e; ++v) {
            // The exact closest point whatever the hint (the previous vertex's face, usually
            // near), as the Comparison's pairs, so the matches do not depend on the chunks.
            const ClosestPoint c = tree.closest_from(pivot.positions[v], hint);
            hint = c.face;
            m.set(v, c, other);
        }
    });
    return m;
}

// One direction's inputs: the pivot, its graph, the other mesh's adjacency and the matches.
struct Pivot
{
    const TriangleMesh& mesh;
    const EdgeGraph& graph;
    const MeshAdjacency& other_adjacency;
    const Matches& matches;
};

template <class T>
double face_matched_value_of(const TriangleMesh& other, std::uint32_t face, const Vec3& p,
                             std::span<const T> values)
{
    const Face& f = other.faces[face];
    const Vec3& x1 = other.positions[f[0]];
    const Vec3& x2 = other.positions[f[1]];
    const Vec3& x3 = other.positions[f[2]];
    const double c1 = values[f[0]], c2 = values[f[1]], c3 = values[f[2]];
    const double t1 = norm(x1 - p), t2 = norm(x2 - p), t3 = norm(x3 - p);
    // p at a corner: that corner's value, the limit of the weights below (and exact, so that a
    // mesh against itself reads its own values).
    if (t1 == 0) {
        return c1;
    }
    if (t2 == 0) {
        return c2;
    }
    if (t3 == 0) {
        return c3;
    }
    const double l1 = norm(x3 - x2), l2 = norm(x1 - x3), l3 = norm(x1 - x2);
    auto heron = [](double a, double b, double c) {
        const double s = (a + b + c) / 2;
        const double q = s * (s - a) * (s - b) * (s - c);
        return q > 0 ? std::sqrt(q) : 0.0;
    };
    const double a1 = heron(l1, t2, t3), a2 = heron(l2, t3, t1), a3 = heron(l3, t1, t2);
    const double sum = a1 + a2 + a3;
    return sum > 0 ? (a1 * c1 + a2 * c2 + a3 * c3) / sum : (c1 + c2 + c3) / 3;
}

template <class T>
double matched_value_of(const MeshAdjacency& other, std::uint32_t face, std::uint8_t corners,
                        const Vec3& p, std::span<const T> values)
{
    const TriangleMesh& mesh = other.mesh();
    const Face& f = mesh.faces[face];
    const int zeros = 3 - std::popcount(static_cast<unsigned>(corners & 7u));
    if (zeros == 0 || zeros == 3) {
        return face_matched_value_of(mesh, face, p, values);
    }
    // q on an edge or at a vertex: the faces that share it, averaged (see the header).
    std::uint32_t a = 0, b = 0;  // the corners of nonzero weight (a == b at a vertex)
    bool first = true;
    for (int k = 0; k < 3; ++k) {
        if ((corners >> k & 1u) != 0) {
            (first ? a : b) = f[k];
            if (first) {
                b = f[k];
            }
            first = false;
        }
    }
    if (zeros == 2 && mesh.positions[a] == p) {
        return values[a];
    }
    double sum = 0;
    int n = 0;
    for (std::uint32_t g : other.faces_of(a)) {
        const Face& t = mesh.faces[g];
        if (other.face_collapsed(g) || (t[0] != b && t[1] != b && t[2] != b)) {
            continue;
        }
        sum += face_matched_value_of(mesh, g, p, values);
        ++n;
    }
    return n > 0 ? sum / n : face_matched_value_of(mesh, face, p, values);
}

std::vector<float> matched_values(const Pivot& d, std::span<const float> other_values, int threads)
{
    std::vector<float> out(d.mesh.n_vertices());
    const TriangleMesh& other = d.other_adjacency.mesh();
    parallel_for(out.size(), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            const std::uint32_t fc = d.matches.face_corners[v];
            const Vec3& p = d.mesh.positions[v];
            // A vertex at the position of the other mesh's vertex of the same index reads that
            // vertex: the closest point is ambiguous where sheets touch (a mesh against itself
            // with coincident vertices), and this reading makes such a mesh score 0.
            if (d.matches.nearest[v] == p && v < other.n_vertices() && other.positions[v] == p &&
                !d.other_adjacency.faces_of(v).empty()) {
                out[v] = other_values[v];
                continue;
            }
            out[v] = matched_value_of(d.other_adjacency, fc & Matches::face_mask,
                                      static_cast<std::uint8_t>(fc >> 29), p, other_values);
        }
    });
    return out;
}

// Adds Σ_s local_s(p) to `local` for every vertex p of the pivot, all scales from one walk.
// k1[s]: the pivot's curvature at scale s; k2[s]: the other's, matched (K'); h[s]: the window
// radii, non-decreasing.
//
// One walk at the largest radius serves every scale: an outward edge leads farther from the
// centre (|w − o|² = |u − o|² + 2 (w − u)·(u − o) + |w − u|²), so the vertices a walk of radius
// h reaches are those of the largest walk within h of the centre, and the samples of scale s are
// the centre, the reached vertices inside h[s] and the points where edges from those cross the
// sphere of radius h[s] (inside-ness tested on the squared distance, where the reference solves
// its quadratic: the same up to rounding at the sphere).
void add_windows(const Pivot& d, const std::vector<std::vector<float>>& k1,
                 const std::vector<std::vector<float>>& k2, const std::vector<double>& h,
                 ScratchPool& pool, int threads, std::vector<double>& local)
{
    const auto& pos = d.mesh.positions;
    const auto& near = d.matches.nearest;
    const int n = static_cast<int>(h.size());
    std::vector<double> h2(h.size()), inv_two_var(h.size());
    for (int s = 0; s < n; ++s) {
        h2[s] = h[s] * h[s];
        const double sigma = h[s] / 2;  // the reference's Gaussian: half the window radius
        inv_two_var[s] = 1 / (2 * sigma * sigma);
    }
    // The first scale whose ball holds a point at squared distance d2 (n: none).
    auto level_of = [&](double dist2) {
        int s = 0;
        while (s < n && !(dist2 <= h2[s])) {
            ++s;
        }
        return s;
    };
    for_vertices(d.mesh.n_vertices(), threads, pool, [&](std::uint32_t v0, Scratch& s) {
        const Vec3 o = pos[v0];
        const Vec3 o2 = near[v0];
        s.next_walk();
        s.reached.clear();
        s.crossings.clear();
        s.stack.clear();
        s.reached.push_back({v0, 0, 0.0, 0.0});
        s.visit(v0);
        s.stack.push_back(v0);
        s.stack_levels.clear();
        s.stack_levels.push_back(0);
        while (!s.stack.empty()) {
            const std::uint32_t u = s.stack.back();
            const int lu = s.stack_levels.back();
            s.stack.pop_back();
            s.stack_levels.pop_back();
            const Vec3 p = pos[u];
            const Vec3 po = p - o;
            for (std::uint32_t w : d.graph.neighbours(u)) {
                const Vec3 vec = pos[w] - p;
                if (u != v0 && !(dot(vec, po) > 0)) {
                    continue;  // only edges that lead away from the centre
                }
                const double a = dot(vec, vec);
                auto cross_at = [&](int scale, double ratio) {
                    // Interpolated alike on both sides: the image of the point moves with the
                    // images of the edge's ends.
                    const Vec3 x1 = p + ratio * vec;
                    const Vec3 x2 = near[u] + ratio * (near[w] - near[u]);
                    s.crossings.push_back(
                        {u, w, scale, ratio, squared_norm(x1 - o), squared_norm(x2 - o2)});
                };
                if (a == 0) {
                    // A zero-length edge: the reference takes the far end's values, no further.
                    for (int sc = lu; sc < n; ++sc) {
                        cross_at(sc, 1.0);
                    }
                    continue;
                }
                const double dw = squared_norm(pos[w] - o);
                const int lw = level_of(dw);
                if (lw < n && s.visit(w)) {
                    s.stack.push_back(w);
                    s.stack_levels.push_back(lw);
                    s.reached.push_back({w, lw, dw, squared_norm(near[w] - o2)});
                }
                // The edge leaves the balls of the scales lu .. lw - 1: a sample where it does.
                for (int sc = lu; sc < lw; ++sc) {
                    double ratio = 1;
                    if (!clip_window(po, vec, a, h2[sc], ratio)) {
                        ratio = 1;  // inside by rounding: the far end
                    }
                    cross_at(sc, ratio);
                }
            }
        }
        double total = 0;
        for (int sc = 0; sc < n; ++sc) {
            const std::vector<float>& c1 = k1[sc];
            const std::vector<float>& c2 = k2[sc];
            s.samples.clear();
            bool same = true;  // every sample has the same values on both sides
            auto add = [&](double x1, double d1, double x2, double d2) {
                same = same && x1 == x2 && d1 == d2;
                s.samples.push_back(
                    {x1, std::exp(-d1 * inv_two_var[sc]), x2, std::exp(-d2 * inv_two_var[sc])});
            };
            for (const Reached& r : s.reached) {
                if (r.level <= sc) {
                    add(c1[r.v], r.d1, c2[r.v], r.d2);
                }
            }
            for (const Crossing& c : s.crossings) {
                if (c.scale == sc) {
                    add((1 - c.ratio) * c1[c.u] + c.ratio * c1[c.w], c.d1,
                        (1 - c.ratio) * c2[c.u] + c.ratio * c2[c.w], c.d2);
                }
            }
            double sw1 = 0, sw2 = 0, m1 = 0, m2 = 0;
            for (const Sample& x : s.samples) {
                sw1 += x.w1;
                sw2 += x.w2;
                m1 += x.c1 * x.w1;
                m2 += x.c2 * x.w2;
            }
            m1 /= sw1;
            m2 /= sw2;
            double var1 = 0, var2 = 0, cov = 0;
            for (const Sample& x : s.samples) {
                const double d1 = x.c1 - m1, d2 = x.c2 - m2;
                var1 += x.w1 * d1 * d1;
                var2 += x.w2 * d2 * d2;
                cov += x.w2 * d1 * d2;
            }
            var1 /= sw1;
            var2 /= sw2;
            cov /= sw1;
            const double s1 = std::sqrt(var1), s2 = std::sqrt(var2);
            const double s12 = std::sqrt(var1 * var2);
            const double luminance = std::abs(m1 - m2) / (std::max(m1, m2) + 1);
            const double contrast = std::abs(s1 - s2) / (std::max(s1, s2) + 1);
            const double structure = same ? 0.0 : std::abs(s12 - cov) / (s12 + 1);
            total += (luminance + contrast + 0.5 * structure) / 2.5;
        }
        local[v0] = total;
    });
}

Direction finish(std::vector<double> local, const MeshAdjacency& adjacency, int scales,
                 double exponent)
{
    Direction d;
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t v = 0; v < local.size(); ++v) {
        if (adjacency.faces_of(v).empty()) {
            local[v] = nan;
            ++d.undefined;
            continue;
        }
        local[v] /= scales;
        sum += std::pow(local[v], exponent);
        ++n;
    }
    d.global = n > 0 ? std::pow(sum / static_cast<double>(n), 1 / exponent) : nan;
    d.local = std::move(local);
    return d;
}

void check_settings(const Settings& s)
{
    auto require = [](bool ok, const char* what) {
        if (!ok) {
            throw InvalidInputError(std::string("msdm2: ") + what);
        }
    };
    require(s.scales >= 1 && s.scales <= 100, "scales must be in 1..100");
    require(std::isfinite(s.base_radius) && s.base_radius > 0, "base_radius must be > 0");
    require(std::isfinite(s.radius_step) && s.radius_step >= 0, "radius_step must be >= 0");
    require(std::isfinite(s.window_factor) && s.window_factor > 0, "window_factor must be > 0");
    require(std::isfinite(s.pooling_exponent) && s.pooling_exponent > 0,
            "pooling_exponent must be > 0");
}

}  // namespace

EdgeGraph::EdgeGraph(const MeshAdjacency& adjacency, int threads)
    : mesh_(&adjacency.mesh()), offsets_(adjacency.mesh().n_vertices() + 1, 0)
{
    const std::size_t n = mesh_->n_vertices();
    parallel_for(n, threads, [&](std::size_t b, std::size_t e) {
        std::vector<std::uint64_t> scratch;
        for (std::size_t v = b; v < e; ++v) {
            std::uint32_t count = 0;
            for_each_edge_of(adjacency, static_cast<std::uint32_t>(v), scratch,
                             [&](std::uint32_t, const std::uint64_t*, std::size_t) { ++count; });
            offsets_[v + 1] = count;
        }
    });
    for (std::size_t v = 0; v < n; ++v) {
        offsets_[v + 1] += offsets_[v];
    }
    neighbours_.resize(offsets_[n]);
    angles_.resize(offsets_[n]);
    parallel_for(n, threads, [&](std::size_t b, std::size_t e) {
        std::vector<std::uint64_t> scratch;
        for (std::size_t v = b; v < e; ++v) {
            std::uint32_t i = offsets_[v];
            const auto vv = static_cast<std::uint32_t>(v);
            for_each_edge_of(
                adjacency, vv, scratch,
                [&](std::uint32_t w, const std::uint64_t* halves, std::size_t k) {
                    neighbours_[i] = w;
                    angles_[i] = k == 2 ? static_cast<float>(edge_angle(
                                              *mesh_, vv, w, static_cast<std::uint32_t>(halves[0]),
                                              static_cast<std::uint32_t>(halves[1])))
                                        : 0.0f;
                    ++i;
                });
        }
    });
}

std::size_t EdgeGraph::memory_bytes() const
{
    return offsets_.capacity() * sizeof(std::uint32_t) +
           neighbours_.capacity() * sizeof(std::uint32_t) + angles_.capacity() * sizeof(float);
}

namespace {

// curvature() with the walks' working memory from `pool`. \pre pool's vertex count >= the
// graph's.
template <class T>
std::vector<T> curvature_of(const EdgeGraph& graph, double radius, double scale, int threads,
                            ScratchPool& pool)
{
    const auto& pos = graph.mesh().positions;
    const std::size_t n = graph.n_vertices();
    const double r2 = radius * radius;
    const double area = std::numbers::pi * r2;
    std::vector<T> k(n);
    for_vertices(n, threads, pool, [&](std::uint32_t v0, Scratch& s) {
        const Vec3 o = pos[v0];
        std::array<double, 6> t{};  // xx, xy, xz, yy, yz, zz
        s.next_walk();
        s.stack.clear();
        s.visit(v0);
        s.stack.push_back(v0);
        while (!s.stack.empty()) {
            const std::uint32_t u = s.stack.back();
            s.stack.pop_back();
            const Vec3 p = pos[u];
            const Vec3 po = p - o;
            const auto nb = graph.neighbours(u);
            const auto beta = graph.angles(u);
            for (std::size_t i = 0; i < nb.size(); ++i) {
                const std::uint32_t w = nb[i];
                Vec3 vec = pos[w] - p;
                if (u != v0 && !(dot(vec, po) > 0)) {
                    continue;  // only edges that lead away from the centre
                }
                const double a = dot(vec, vec);
                bool inside = true;  // the far end is inside the ball: the walk goes on to it
                if (a > 0) {
                    // The reference's curvature clipping (sphere_clip_vector): no t < 0 test.
                    const double b = 2 * dot(vec, po);
                    const double c = dot(po, po) - r2;
                    const double delta = b * b - 4 * a * c;
                    if (delta < 0) {
                        inside = false;
                    } else {
                        const double tt = (-b + std::sqrt(delta)) / (2 * a);
                        if (tt < 1) {
                            vec *= tt;
                            inside = false;
                        }
                    }
                    const double len = norm(vec);
                    if (beta[i] != 0 && len > 0) {
                        const double f = beta[i] / len;
                        t[0] += f * vec.x * vec.x;
                        t[1] += f * vec.x * vec.y;
                        t[2] += f * vec.x * vec.z;
                        t[3] += f * vec.y * vec.y;
                        t[4] += f * vec.y * vec.z;
                        t[5] += f * vec.z * vec.z;
                    }
                }
                if (inside && s.visit(w)) {
                    s.stack.push_back(w);
                }
            }
        }
        for (double& x : t) {
            x /= area;
        }
        k[v0] = static_cast<T>(scale * two_largest_magnitudes(t) / 2);
    });
    return k;
}

}  // namespace

std::vector<double> curvature(const EdgeGraph& graph, double radius, double scale, int threads)
{
    ScratchPool pool(graph.n_vertices());
    return curvature_of<double>(graph, radius, scale, threads, pool);
}

double face_matched_value(const TriangleMesh& other, std::uint32_t face, const Vec3& p,
                          std::span<const double> values)
{
    return face_matched_value_of(other, face, p, values);
}

double matched_value(const MeshAdjacency& other, std::uint32_t face, std::uint8_t corners,
                     const Vec3& p, std::span<const double> values)
{
    return matched_value_of(other, face, corners, p, values);
}

namespace {

// MSDM2 with `pivot` as the pivot (see the header sketch).
Direction one_direction(const Comparison& cmp, bool reversed, const Matches& matches,
                        const EdgeGraph& pivot_graph, const EdgeGraph& other_graph,
                        const MeshAdjacency& pivot_adjacency, const MeshAdjacency& other_adjacency,
                        const Settings& settings, int threads, ScratchPool& pool,
                        Progress& progress, double from, double to)
{
    const TriangleMesh& pivot = reversed ? cmp.other() : cmp.base();
    const double side = largest_side(pivot);
    const Pivot d{pivot, pivot_graph, other_adjacency, matches};
    const int n = settings.scales;
    // The curvatures of every scale (floats: the statistics need them together), then one walk
    // per vertex for all scales.
    std::vector<std::vector<float>> kp(n), matched(n);
    std::vector<double> windows(n);
    for (int s = 0; s < n; ++s) {
        // Both meshes' curvature at the radius of the pivot's scale, in units of its side L.
        const double r = (settings.base_radius + s * settings.radius_step) * side;
        kp[s] = curvature_of<float>(pivot_graph, r, side, threads, pool);
        matched[s] =
            matched_values(d, curvature_of<float>(other_graph, r, side, threads, pool), threads);
        windows[s] = settings.window_factor * r;
        progress.check(from + (to - from) * 0.3 * (s + 1.0) / n, "msdm2: curvature");
    }
    std::vector<double> local(pivot.n_vertices(), 0.0);
    add_windows(d, kp, matched, windows, pool, threads, local);
    progress.check(to, "msdm2: windows");
    return finish(std::move(local), pivot_adjacency, n, settings.pooling_exponent);
}

}  // namespace

Result compute(const Comparison& cmp, const Settings& settings, bool both_directions,
               Progress& progress)
{
    check_settings(settings);
    const int threads = cmp.threads();
    const TriangleMesh& base = cmp.base();
    const TriangleMesh& other = cmp.other();
    // OTHER's matches first: the tree they need is freed before the graphs take its memory.
    std::optional<Matches> backward;
    if (both_directions) {
        backward = match(cmp, true, threads, progress);
    }
    const auto base_adjacency = shared_adjacency(cmp, base);
    const auto other_adjacency = shared_adjacency(cmp, other);
    const EdgeGraph base_graph(*base_adjacency, threads);
    const EdgeGraph other_graph(*other_adjacency, threads);
    progress.check(0.05, "msdm2: edge graphs");
    ScratchPool pool(std::max(base.n_vertices(), other.n_vertices()));
    Result r;
    r.base_to_other = one_direction(cmp, false, match(cmp, false, threads, progress), base_graph,
                                    other_graph, *base_adjacency, *other_adjacency, settings,
                                    threads, pool, progress, 0.05, both_directions ? 0.5 : 1.0);
    if (both_directions) {
        r.other_to_base =
            one_direction(cmp, true, *backward, other_graph, base_graph, *other_adjacency,
                          *base_adjacency, settings, threads, pool, progress, 0.5, 1.0);
        r.symmetric = (r.base_to_other.global + r.other_to_base->global) / 2;
    }
    return r;
}

}  // namespace meshdiff::msdm2
