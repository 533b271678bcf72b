// SPDX-License-Identifier: MIT
#include "meshdiff/projection_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meshdiff/parallel.h"

namespace meshdiff {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t empty_key = std::numeric_limits<std::uint32_t>::max();
constexpr int max_patch = 192;  // faces of P
constexpr int max_seen = 1024;  // faces tested (P and its rejected neighbours)

struct P2
{
    double x, y;
};

inline P2 sub(P2 a, P2 b)
{
    return {a.x - b.x, a.y - b.y};
}
inline double cross2(P2 a, P2 b)
{
    return a.x * b.y - a.y * b.x;
}

// Open-addressing map from face ids to small ints; clear() costs only what was inserted.
template <int Capacity>
class SmallMap
{
public:
    SmallMap() { std::fill(keys_, keys_ + Capacity, empty_key); }
    // \return the value slot of `key` and whether it was inserted now (value then `init`).
    std::pair<int*, bool> insert(std::uint32_t key, int init)
    {
        std::uint32_t i = (key * 2654435761u) & (Capacity - 1);
        while (keys_[i] != empty_key) {
            if (keys_[i] == key) {
                return {&values_[i], false};
            }
            i = (i + 1) & (Capacity - 1);
        }
        keys_[i] = key;
        values_[i] = init;
        used_[n_++] = i;
        return {&values_[i], true};
    }
    //! \return the value of `key`, or `missing`.
    int find(std::uint32_t key, int missing) const
    {
        std::uint32_t i = (key * 2654435761u) & (Capacity - 1);
        while (keys_[i] != empty_key) {
            if (keys_[i] == key) {
                return values_[i];
            }
            i = (i + 1) & (Capacity - 1);
        }
        return missing;
    }
    int size() const { return n_; }
    void clear()
    {
        for (int k = 0; k < n_; ++k) {
            keys_[used_[k]] = empty_key;
        }
        n_ = 0;
    }

private:
    std::uint32_t keys_[Capacity];
    int values_[Capacity];
    std::uint32_t used_[Capacity];
    int n_ = 0;
};

// T in its own plane: A = (0, 0), B = (bx, 0), C = (cx, cy) with cy > 0 (counter-clockwise),
// with the separating axes of its edges prepared once.
struct Frame
{
    Vec3 a, e1, e2, n;
    P2 t[3];
    double margin;
    P2 axis[3];
    double lo[3], hi[3];  // T's interval on each axis, widened by the margin

    void prepare()
    {
        for (int i = 0; i < 3; ++i) {
            const P2 d = sub(t[(i + 1) % 3], t[i]);
            axis[i] = {-d.y, d.x};
            const double m = margin * std::sqrt(d.x * d.x + d.y * d.y);
            lo[i] = inf;
            hi[i] = -inf;
            for (const P2& p : t) {
                const double s = p.x * axis[i].x + p.y * axis[i].y;
                lo[i] = std::min(lo[i], s);
                hi[i] = std::max(hi[i], s);
            }
            lo[i] -= m;
            hi[i] += m;
        }
    }

    P2 project(const Vec3& p, double& h) const
    {
        const Vec3 d = p - a;
        h = dot(d, n);
        return {dot(d, e1), dot(d, e2)};
    }
};

// Whether the convex hull of q (a projected face, nq = 3, or edge, nq = 2) comes within
// `margin` of T. Faces are tested on T's three edge normals only: a face near a corner of T
// may pass without touching T, which only adds a face that covers nothing (harmless, see
// clipped_height). Edges, which must miss T for the bound to hold, are also tested on their
// own normal (the separating axis theorem for a triangle and a segment in the plane).
bool near_triangle(const Frame& fr, const P2* q, int nq)
{
    for (int i = 0; i < 3; ++i) {
        double q_lo = inf, q_hi = -inf;
        for (int k = 0; k < nq; ++k) {
            const double s = q[k].x * fr.axis[i].x + q[k].y * fr.axis[i].y;
            q_lo = std::min(q_lo, s);
            q_hi = std::max(q_hi, s);
        }
        if (q_lo > fr.hi[i] || q_hi < fr.lo[i]) {
            return false;
        }
    }
    if (nq != 2) {
        return true;
    }
    const P2 d = sub(q[1], q[0]);
    const P2 axis{-d.y, d.x};
    const double len2 = axis.x * axis.x + axis.y * axis.y;
    if (!(len2 > 0)) {
        return true;
    }
    double t_lo = inf, t_hi = -inf;
    for (const P2& p : fr.t) {
        const double s = p.x * axis.x + p.y * axis.y;
        t_lo = std::min(t_lo, s);
        t_hi = std::max(t_hi, s);
    }
    const double s = q[0].x * axis.x + q[0].y * axis.y;  // both ends project here
    const double m = fr.margin * std::sqrt(len2);
    return !(s > t_hi + m || s < t_lo - m);
}

// max over proj(F) ∩ T of |t_F|, with t_F the linear interpolation of the heights h of F's
// projected corners q; `fallback` (the largest corner |h|) where proj(F) is too thin to
// interpolate in. Sutherland–Hodgman clipping of T by the three sides of proj(F).
double clipped_height(const Frame& fr, const P2 q_in[3], const double h_in[3], double fallback)
{
    P2 q[3] = {q_in[0], q_in[1], q_in[2]};
    double h[3] = {h_in[0], h_in[1], h_in[2]};
    double area = cross2(sub(q[1], q[0]), sub(q[2], q[0]));
    if (area < 0) {
        std::swap(q[1], q[2]);
        std::swap(h[1], h[2]);
        area = -area;
    }
    const P2 u = sub(q[1], q[0]), v = sub(q[2], q[0]);
    const double scale2 =
        std::max({fr.t[1].x * fr.t[1].x, fr.t[2].x * fr.t[2].x + fr.t[2].y * fr.t[2].y,
                  u.x * u.x + u.y * u.y, v.x * v.x + v.y * v.y});
    if (!(area > 1e-9 * scale2)) {
        return fallback;
    }
    P2 poly[9], next[9];
    int n = 3;
    std::copy(fr.t, fr.t + 3, poly);
    for (int e = 0; e < 3 && n > 0; ++e) {
        const P2 p0 = q[e], dir = sub(q[(e + 1) % 3], q[e]);
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const P2 s = poly[i], t = poly[(i + 1) % n];
            const double ds = cross2(dir, sub(s, p0)), dt = cross2(dir, sub(t, p0));
            if (ds >= 0) {
                next[m++] = s;
            }
            if ((ds >= 0) != (dt >= 0)) {
                const double r = ds / (ds - dt);
                next[m++] = {s.x + r * (t.x - s.x), s.y + r * (t.y - s.y)};
            }
        }
        n = m;
        std::copy(next, next + n, poly);
    }
    if (n == 0) {
        return 0;  // proj(F) misses T: F covers nothing of T
    }
    double best = 0;
    for (int i = 0; i < n; ++i) {
        const P2 x = poly[i];
        const double l1 = cross2(sub(q[2], q[0]), sub(x, q[0])) / -area;
        const double l2 = cross2(sub(q[1], q[0]), sub(x, q[0])) / area;
        const double t = h[0] + l1 * (h[1] - h[0]) + l2 * (h[2] - h[0]);
        best = std::max(best, std::abs(t));
    }
    return std::min(best, fallback);
}

// Whether face o has the directed edge v -> u (the edge u -> v of a neighbour, run backwards).
bool runs_opposite(const Face& o, std::uint32_t u, std::uint32_t v)
{
    return (o[0] == v && o[1] == u) || (o[1] == v && o[2] == u) || (o[2] == v && o[0] == u);
}

}  // namespace

struct ProjectionScratch::Impl
{
    // Face of S' -> its index in the patch, or -1 when it was tested and misses T.
    SmallMap<2 * max_seen> seen;
    std::uint32_t patch[max_patch];
    int sign[max_patch];  // the face's coefficient in the chain
    P2 q[max_patch][3];
};

ProjectionScratch::ProjectionScratch() : impl(std::make_unique<Impl>()) {}
ProjectionScratch::~ProjectionScratch() = default;

double projection_bound(const TriangleMesh& other, const FaceSides& across, const Vec3& a,
                        const Vec3& b, const Vec3& c, const std::array<std::uint32_t, 3>& seeds,
                        double enough, double cap, ProjectionScratch& scratch)
{
    const Vec3 ab = b - a, ac = c - a;
    const Vec3 normal = cross(ab, ac);
    const double area2 = norm(normal), lab = norm(ab);
    const double longest = std::max({lab, norm(ac), norm(c - b)});
    if (!(area2 > 1e-12 * longest * longest)) {
        return inf;
    }
    Frame fr;
    fr.a = a;
    fr.n = normal / area2;
    fr.e1 = ab / lab;
    fr.e2 = cross(fr.n, fr.e1);
    fr.t[0] = {0, 0};
    fr.t[1] = {lab, 0};
    fr.t[2] = {dot(ac, fr.e1), dot(ac, fr.e2)};
    fr.margin = 1e-9 * longest;
    fr.prepare();

    ProjectionScratch::Impl& s = *scratch.impl;
    s.seen.clear();
    int n_patch = 0;
    double bound = 0;

    // Tests face g once; \return false to give up. A face whose projection meets T joins P
    // with coefficient `sign`.
    auto visit = [&](std::uint32_t g, int sign) {
        auto [slot, fresh] = s.seen.insert(g, -1);
        if (!fresh) {
            return true;
        }
        if (s.seen.size() >= max_seen) {
            return false;
        }
        const Face& t = other.faces[g];
        P2 q[3];
        double h[3];
        for (int k = 0; k < 3; ++k) {
            q[k] = fr.project(other.positions[t[k]], h[k]);
        }
        if (!near_triangle(fr, q, 3)) {
            return true;
        }
        if (n_patch == max_patch) {
            return false;
        }
        const double corner_max = std::max({std::abs(h[0]), std::abs(h[1]), std::abs(h[2])});
        bound = std::max(bound,
                         corner_max <= enough ? corner_max : clipped_height(fr, q, h, corner_max));
        if (bound >= cap) {
            return false;
        }
        *slot = n_patch;
        s.patch[n_patch] = g;
        s.sign[n_patch] = sign;
        std::copy(q, q + 3, s.q[n_patch]);
        ++n_patch;
        return true;
    };

    // Breadth first across edges from the seeds; a seed that misses T still leads to its
    // neighbours, which may not. A face reached across an edge gets the coefficient that makes
    // that edge cancel, so inconsistently oriented meshes need no special case.
    auto expand = [&](std::uint32_t f, int sign) {
        const Face& t = other.faces[f];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = across[f][k];
            if (n == no_face || n == FaceSides::many) {
                continue;
            }
            const int hint = runs_opposite(other.faces[n], t[k], t[(k + 1) % 3]) ? sign : -sign;
            if (!visit(n, hint)) {
                return false;
            }
        }
        return true;
    };
    // note: each seed's component is completed before the next seed starts one, so a seed
    // reached from an earlier one keeps the coefficient that cancels their shared edges.
    int head = 0;
    for (std::uint32_t g : seeds) {
        if (g == no_face || s.seen.find(g, -2) != -2) {
            continue;
        }
        if (!visit(g, 1) || (s.seen.find(g, -1) < 0 && !expand(g, 1))) {
            return inf;
        }
        for (; head < n_patch; ++head) {
            if (!expand(s.patch[head], s.sign[head])) {
                return inf;
            }
        }
    }
    if (n_patch == 0) {
        return inf;
    }

    // The chain's boundary: each edge of P whose face across is not in P. It must miss T
    // (known when the face across was tested and misses T), and the boundary must wind around
    // T's centre; then every point of T is covered.
    const P2 centre{(fr.t[1].x + fr.t[2].x) / 3, (fr.t[1].y + fr.t[2].y) / 3};
    int winding = 0;
    for (int i = 0; i < n_patch; ++i) {
        const std::uint32_t f = s.patch[i];
        const Face& t = other.faces[f];
        for (int k = 0; k < 3; ++k) {
            const int l = (k + 1) % 3;
            const std::uint32_t n = across[f][k];
            const P2 p = s.q[i][k], r = s.q[i][l];
            if (n == FaceSides::many) {
                if (t[k] == t[l]) {
                    continue;  // a loop of length zero bounds nothing
                }
                return inf;
            }
            if (n != no_face) {
                const int j = s.seen.find(n, -1);
                if (j >= 0) {
                    // Shared with a face of P: cancels when the two coefficients make the
                    // edge run both ways; otherwise the patch is not orientable here.
                    const bool opposite = runs_opposite(other.faces[n], t[k], t[l]);
                    if (opposite == (s.sign[i] == s.sign[j])) {
                        continue;
                    }
                    return inf;
                }
            } else {
                const P2 seg[2] = {p, r};
                if (near_triangle(fr, seg, 2)) {
                    return inf;
                }
            }
            // Crossings of the ray from the centre towards +x (Sunday's winding number).
            const double side = cross2(sub(r, p), sub(centre, p));
            if (p.y <= centre.y && r.y > centre.y && side > 0) {
                winding += s.sign[i];
            } else if (r.y <= centre.y && p.y > centre.y && side < 0) {
                winding -= s.sign[i];
            }
        }
    }
    return winding != 0 ? bound : inf;
}

}  // namespace meshdiff
