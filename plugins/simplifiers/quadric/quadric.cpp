// SPDX-License-Identifier: MIT
#include "quadric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "meshdiff/errors.h"

namespace meshdiff::quadric {
namespace {

constexpr std::uint32_t nil = ~std::uint32_t{0};
constexpr double infinite = std::numeric_limits<double>::infinity();

//! Symmetric plane quadric (GH eq. 2): Q(p) = pᵀAp + 2bᵀp + c, with w the summed plane weights.
struct Quadric
{
    double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
    double b0 = 0, b1 = 0, b2 = 0, c = 0, w = 0;

    void add_plane(const Vec3& n, double d, double weight)
    {
        a00 += weight * n.x * n.x;
        a01 += weight * n.x * n.y;
        a02 += weight * n.x * n.z;
        a11 += weight * n.y * n.y;
        a12 += weight * n.y * n.z;
        a22 += weight * n.z * n.z;
        b0 += weight * d * n.x;
        b1 += weight * d * n.y;
        b2 += weight * d * n.z;
        c += weight * d * d;
        w += weight;
    }
    Quadric& operator+=(const Quadric& o)
    {
        a00 += o.a00;
        a01 += o.a01;
        a02 += o.a02;
        a11 += o.a11;
        a12 += o.a12;
        a22 += o.a22;
        b0 += o.b0;
        b1 += o.b1;
        b2 += o.b2;
        c += o.c;
        w += o.w;
        return *this;
    }
    double eval(const Vec3& p) const
    {
        const double ax = a00 * p.x + a01 * p.y + a02 * p.z;
        const double ay = a01 * p.x + a11 * p.y + a12 * p.z;
        const double az = a02 * p.x + a12 * p.y + a22 * p.z;
        return p.x * ax + p.y * ay + p.z * az + 2 * (b0 * p.x + b1 * p.y + b2 * p.z) + c;
    }
    //! Minimiser of Q (A x = −b) by Cramer's rule; false when A is near singular relative to
    //! its trace (then the minimiser is not unique or numerically meaningless).
    bool minimiser(Vec3& x) const
    {
        const double c00 = a11 * a22 - a12 * a12;
        const double c01 = a02 * a12 - a01 * a22;
        const double c02 = a01 * a12 - a02 * a11;
        const double det = a00 * c00 + a01 * c01 + a02 * c02;
        const double trace = a00 + a11 + a22;
        if (!(std::abs(det) > 1e-12 * trace * trace * trace))
            return false;
        const double c11 = a00 * a22 - a02 * a02;
        const double c12 = a01 * a02 - a00 * a12;
        const double c22 = a00 * a11 - a01 * a01;
        const double inv = -1.0 / det;
        x = {(c00 * b0 + c01 * b1 + c02 * b2) * inv, (c01 * b0 + c11 * b1 + c12 * b2) * inv,
             (c02 * b0 + c12 * b1 + c22 * b2) * inv};
        return is_finite(x);
    }
};

Quadric operator+(Quadric a, const Quadric& b)
{
    a += b;
    return a;
}

struct EdgeEval
{
    double cost = infinite;   //!< Q(p): the order of collapses (GH's summed weighted error)
    double error = infinite;  //!< Q(p) / W, squared mesh units: reported and bounded
    Vec3 pos;
};

//! The cost rounded to float, saturating (a double above FLT_MAX must not be converted).
float rounded(double cost)
{
    return cost < std::numeric_limits<float>::max() ? static_cast<float>(cost)
                                                    : std::numeric_limits<float>::infinity();
}

struct HeapEntry
{
    double cost;
    std::uint32_t v;
};

bool before(const HeapEntry& a, const HeapEntry& b)
{
    return a.cost < b.cost || (a.cost == b.cost && a.v < b.v);
}

//! 4√3·area / Σ edge², from the doubled-area normal.
double triangle_quality(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& n)
{
    const double s = squared_norm(p1 - p0) + squared_norm(p2 - p1) + squared_norm(p0 - p2);
    return s > 0 ? 2 * std::numbers::sqrt3 * norm(n) / s : 0;
}

class Decimator
{
public:
    Decimator(const TriangleMesh& input, const Settings& settings)
        : settings_(settings),
          memoryless_(settings.placement == Placement::Memoryless),
          cos_limit_(std::cos(settings.max_normal_change_deg * std::numbers::pi / 180.0)),
          n_vertices_(input.n_vertices())
    {
        vert_.resize(n_vertices_);
        for (std::size_t v = 0; v < n_vertices_; ++v) vert_[v].pos = input.positions[v];
        frec_.reserve(input.n_faces());
        for (const Face& f : input.faces) {
            if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
                ++dropped_faces_;
                continue;
            }
            FaceRec r;
            r.v = f;
            const Vec3 n = normalized(
                cross(vert_[f[1]].pos - vert_[f[0]].pos, vert_[f[2]].pos - vert_[f[0]].pos));
            if (is_finite(n))
                r.n = {float(n.x), float(n.y), float(n.z)};
            frec_.push_back(r);
        }
        live_faces_ = frec_.size();
        for (std::size_t f = 0; f < frec_.size(); ++f) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t c = static_cast<std::uint32_t>(3 * f + k);
                frec_[f].next[k] = vert_[frec_[f].v[k]].head;
                vert_[frec_[f].v[k]].head = c;
            }
        }
        const std::size_t nv = n_vertices_;
        alive_.assign(nv, 0);
        for (std::size_t v = 0; v < nv; ++v) alive_[v] = vert_[v].head != nil;
        locked_.assign(nv, 0);
        boundary_.assign(nv, 0);
        stalled_.assign(nv, 0);
        count_.assign(nv, 0);
        local_.assign(nv, 0);
        if (memoryless_)
            boundary_quadric_.assign(nv, Quadric{});
        heap_index_.assign(nv, nil);
        classify_vertices();
        for (std::size_t f = 0; f < frec_.size(); ++f) add_face_planes(f);
        if (memoryless_) {
            for (std::size_t v = 0; v < nv; ++v) vert_[v].q += boundary_quadric_[v];
        }
        initial_costs();
    }

    void run(std::size_t face_target, double max_error, Progress& progress)
    {
        max_error_limit_ = max_error;
        const std::size_t start = live_faces_;
        const double span = start > face_target ? static_cast<double>(start - face_target) : 1.0;
        std::size_t iteration = 0;
        while (live_faces_ > face_target && !heap_.empty()) {
            if ((++iteration & 4095u) == 0) {
                progress.check(std::min(1.0, static_cast<double>(start - live_faces_) / span),
                               "simplify");
            }
            const std::uint32_t v = heap_[0].v;
            const std::uint32_t w = vert_[v].best;
            if (w == nil || !alive_[w]) {
                update_full(v);
                continue;
            }
            // lazy update: a cost may have grown since it was queued (memoryless quadrics of the
            // 2-ring change without notice); requeue with the true cost and look again.
            const EdgeEval e = evaluate(v, w);
            if (e.cost > heap_[0].cost) {
                update_full(v);
                continue;
            }
            std::uint32_t survivor = v;
            if (e.error > max_error_limit_ || !acceptable(v, w, e.pos, survivor)) {
                reconsider(v);
                continue;
            }
            const std::uint32_t removed = survivor == v ? w : v;
            collapse(survivor, removed, e.pos);
            max_error_ = std::max(max_error_, e.error);
            ++collapses_;
        }
    }

    SimplifyResult result() const
    {
        SimplifyResult r;
        std::vector<std::uint32_t> remap(n_vertices_, nil);
        for (std::size_t f = 0; f < frec_.size(); ++f) {
            if (!frec_[f].alive)
                continue;
            for (std::uint32_t v : frec_[f].v) remap[v] = 0;
        }
        for (std::size_t v = 0; v < n_vertices_; ++v) {
            if (remap[v] == nil)
                continue;
            remap[v] = static_cast<std::uint32_t>(r.mesh.positions.size());
            r.mesh.positions.push_back(vert_[v].pos);
            r.vertex_origin.push_back(static_cast<std::uint32_t>(v));
        }
        r.mesh.faces.reserve(live_faces_);
        for (std::size_t f = 0; f < frec_.size(); ++f) {
            if (!frec_[f].alive)
                continue;
            const Face& g = frec_[f].v;
            r.mesh.faces.push_back({remap[g[0]], remap[g[1]], remap[g[2]]});
        }
        r.reported_error = std::sqrt(std::max(0.0, max_error_));
        r.scalars = {{"collapses", static_cast<double>(collapses_)},
                     {"locked_vertices", static_cast<double>(locked_count_)},
                     {"dropped_faces", static_cast<double>(dropped_faces_)}};
        if (dropped_faces_ > 0) {
            r.warnings.push_back(std::to_string(dropped_faces_) +
                                 " faces with a repeated vertex index were dropped");
        }
        if (nonmanifold_locked_ > 0) {
            r.warnings.push_back(std::to_string(nonmanifold_locked_) +
                                 " non-manifold vertices were locked (kept in place)");
        }
        return r;
    }

    std::size_t live_faces() const { return live_faces_; }

private:
    //! Visits the live corners of v, unlinking the corners of dead faces on the way.
    template <class Fn>
    void for_corners(std::uint32_t v, Fn&& fn)
    {
        std::uint32_t* link = &vert_[v].head;
        while (*link != nil) {
            const std::uint32_t c = *link;
            if (!frec_[c / 3].alive) {
                *link = frec_[(c) / 3].next[(c) % 3];
                continue;
            }
            fn(c);
            link = &frec_[(c) / 3].next[(c) % 3];
        }
    }
    std::uint32_t corner_vertex(std::uint32_t c, int offset) const
    {
        return frec_[c / 3].v[(c % 3 + offset) % 3];
    }
    std::uint32_t new_token()
    {
        if (++token_ == 0) {
            for (Vertex& x : vert_) x.mark = 0;
            token_ = 1;
        }
        return token_;
    }

    //! Boundary and non-manifold flags, and the boundary constraint planes (GH §6.2).
    void classify_vertices()
    {
        std::vector<std::uint32_t> ring;
        std::vector<std::uint32_t> parent;
        for (std::uint32_t v = 0; v < n_vertices_; ++v) {
            if (!alive_[v])
                continue;
            const std::uint32_t t = new_token();
            ring.clear();
            for_corners(v, [&](std::uint32_t c) {
                for (int o = 1; o <= 2; ++o) {
                    const std::uint32_t n = corner_vertex(c, o);
                    if (vert_[n].mark != t) {
                        vert_[n].mark = t;
                        count_[n] = 0;
                        local_[n] = static_cast<std::uint32_t>(ring.size());
                        ring.push_back(n);
                    }
                    ++count_[n];
                }
            });
            bool nonmanifold = false;
            for (std::uint32_t n : ring) {
                if (count_[n] == 1)
                    boundary_[v] = 1;
                if (count_[n] > 2)
                    nonmanifold = true;
            }
            if (!nonmanifold) {
                // one fan: the link (an edge between the two other corners of each face) must be
                // connected.
                parent.resize(ring.size());
                for (std::size_t i = 0; i < ring.size(); ++i)
                    parent[i] = static_cast<std::uint32_t>(i);
                auto find = [&](std::uint32_t i) {
                    while (parent[i] != i) i = parent[i] = parent[parent[i]];
                    return i;
                };
                std::size_t components = ring.size();
                for_corners(v, [&](std::uint32_t c) {
                    const std::uint32_t i = find(local_[corner_vertex(c, 1)]);
                    const std::uint32_t j = find(local_[corner_vertex(c, 2)]);
                    if (i != j) {
                        parent[i] = j;
                        --components;
                    }
                });
                nonmanifold = components > 1;
            }
            if (nonmanifold) {
                locked_[v] = 1;
                ++nonmanifold_locked_;
            }
            if (boundary_[v] && settings_.preserve_boundary)
                locked_[v] = 1;
            if (settings_.boundary_weight > 0) {
                for_corners(v, [&](std::uint32_t c) {
                    const std::uint32_t n = corner_vertex(c, 1);
                    if (count_[n] == 1)
                        add_boundary_plane(c, v, n);
                });
            }
            locked_count_ += locked_[v];
        }
    }

    void add_boundary_plane(std::uint32_t c, std::uint32_t v, std::uint32_t n)
    {
        const Face& f = frec_[c / 3].v;
        const Vec3 normal =
            cross(vert_[f[1]].pos - vert_[f[0]].pos, vert_[f[2]].pos - vert_[f[0]].pos);
        const Vec3 e = vert_[n].pos - vert_[v].pos;
        const Vec3 m = cross(e, normal);
        const double len = norm(m);
        if (!(len > 0))
            return;
        const Vec3 u = m / len;
        const double d = -dot(u, vert_[v].pos);
        const double weight =
            settings_.boundary_weight * (settings_.area_weighted ? squared_norm(e) : 1.0);
        (memoryless_ ? boundary_quadric_[v] : vert_[v].q).add_plane(u, d, weight);
        (memoryless_ ? boundary_quadric_[n] : vert_[n].q).add_plane(u, d, weight);
    }

    //! Adds face f's plane (GH eq. 2, weighted by area when area_weighted) to its 3 corners.
    void add_face_planes(std::size_t f)
    {
        Quadric q;
        if (!face_plane(f, q))
            return;
        for (std::uint32_t v : frec_[f].v) vert_[v].q += q;
    }
    bool face_plane(std::size_t f, Quadric& q) const
    {
        const Face& g = frec_[f].v;
        const Vec3 n = cross(vert_[g[1]].pos - vert_[g[0]].pos, vert_[g[2]].pos - vert_[g[0]].pos);
        const double len = norm(n);
        if (!(len > 0))
            return false;
        const Vec3 u = n / len;
        q.add_plane(u, -dot(u, vert_[g[0]].pos), settings_.area_weighted ? 0.5 * len : 1.0);
        return true;
    }
    //! Memoryless quadric of v: the current faces' planes plus the accumulated boundary planes.
    void rebuild_quadric(std::uint32_t v)
    {
        Quadric q = boundary_quadric_[v];
        for_corners(v, [&](std::uint32_t c) {
            Quadric p;
            if (face_plane(c / 3, p))
                q += p;
        });
        vert_[v].q = q;
    }

    EdgeEval evaluate(std::uint32_t a, std::uint32_t b) const
    {
        EdgeEval e;
        if (locked_[a] && locked_[b])
            return e;
        const Quadric q = vert_[a].q + vert_[b].q;
        const double norm_w = q.w > 0 ? 1.0 / q.w : 1.0;
        const Vec3& pa = vert_[a].pos;
        const Vec3& pb = vert_[b].pos;
        if (locked_[a] || locked_[b]) {
            e.pos = locked_[a] ? pa : pb;
            e.cost = std::max(0.0, q.eval(e.pos));
            e.error = e.cost * norm_w;
            return e;
        }
        const double ea = q.eval(pa);
        const double eb = q.eval(pb);
        e.pos = ea <= eb ? pa : pb;
        double best = std::min(ea, eb);
        if (settings_.placement != Placement::Endpoints) {
            Vec3 x;
            const Vec3 mid = 0.5 * (pa + pb);
            const double edge2 = squared_norm(pb - pa);
            if (q.minimiser(x) && squared_norm(x - mid) <= edge2) {
                // an endpoint within rounding of the minimiser wins, so exact corners stay exact
                const double ex = q.eval(x);
                if (ex + 1e-12 * edge2 * q.w < best) {
                    best = ex;
                    e.pos = x;
                }
            } else {
                const double em = q.eval(mid);
                if (em + 1e-12 * edge2 * q.w < best) {
                    best = em;
                    e.pos = mid;
                }
            }
        }
        e.cost = std::max(0.0, best);
        e.error = e.cost * norm_w;
        return e;
    }

    //! Topology and geometry checks of collapsing edge (v, w) to p; sets the survivor.
    bool acceptable(std::uint32_t v, std::uint32_t w, const Vec3& p, std::uint32_t& survivor)
    {
        if (locked_[v] && locked_[w])
            return false;
        if (locked_[v])
            survivor = v;
        else if (locked_[w])
            survivor = w;
        else
            survivor = squared_norm(vert_[w].pos - p) < squared_norm(vert_[v].pos - p) ? w : v;

        const std::uint32_t t = new_token();
        std::size_t shared = 0;
        std::size_t nv = 0;
        for_corners(v, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (n == w)
                    ++shared;
                if (n != w && vert_[n].mark != t) {
                    vert_[n].mark = t;
                    ++nv;
                }
            }
        });
        const std::uint32_t t2 = new_token();
        std::size_t common = 0;
        std::size_t nw_only = 0;
        for_corners(w, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (n == v || vert_[n].mark == t2)
                    continue;
                if (vert_[n].mark == t)
                    ++common;
                else
                    ++nw_only;
                vert_[n].mark = t2;
            }
        });
        if (shared == 0 || shared > 2 || common != shared)
            return false;
        const bool on_boundary = boundary_[v] || boundary_[w];
        if (shared == 2 && boundary_[v] && boundary_[w])
            return false;
        if (nv + nw_only < (on_boundary ? 2u : 3u))
            return false;

        return geometry_ok(v, w, p) && geometry_ok(w, v, p);
    }

    //! Faces of x that survive (those without `other`) with x moved to p: no normal turns by
    //! more than the limit, no face becomes degenerate or a needle (quality check).
    bool geometry_ok(std::uint32_t x, std::uint32_t other, const Vec3& p)
    {
        bool ok = true;
        for_corners(x, [&](std::uint32_t c) {
            if (!ok)
                return;
            const Face& f = frec_[c / 3].v;
            if (f[0] == other || f[1] == other || f[2] == other)
                return;
            const int k = static_cast<int>(c % 3);
            const Vec3& q1 = vert_[f[(k + 1) % 3]].pos;
            const Vec3& q2 = vert_[f[(k + 2) % 3]].pos;
            const Vec3& q0 = vert_[x].pos;
            const Vec3 n_old = cross(q1 - q0, q2 - q0);
            const Vec3 n_new = cross(q1 - p, q2 - p);
            const double len_new = norm(n_new);
            const double len_old = norm(n_old);
            if (!(len_new > 0)) {
                ok = len_old == 0 && settings_.min_triangle_quality == 0;
                return;
            }
            if (len_old > 0 && dot(n_old, n_new) < cos_limit_ * len_old * len_new) {
                ok = false;
                return;
            }
            // also against the face's input normal, so small turns cannot add up to a flip
            const std::array<float, 3>& n0 = frec_[c / 3].n;
            const bool has_n0 = n0[0] != 0 || n0[1] != 0 || n0[2] != 0;
            if (has_n0 &&
                n_new.x * n0[0] + n_new.y * n0[1] + n_new.z * n0[2] < cos_limit_ * len_new) {
                ok = false;
                return;
            }
            const double q_new = triangle_quality(p, q1, q2, n_new);
            if (q_new < settings_.min_triangle_quality &&
                q_new < triangle_quality(q0, q1, q2, n_old)) {
                ok = false;
            }
        });
        return ok;
    }

    void collapse(std::uint32_t s, std::uint32_t r, const Vec3& p)
    {
        std::uint32_t* link = &vert_[r].head;
        while (*link != nil) {
            const std::uint32_t c = *link;
            const std::uint32_t f = c / 3;
            if (!frec_[f].alive) {
                *link = frec_[(c) / 3].next[(c) % 3];
                continue;
            }
            Face& g = frec_[f].v;
            if (g[0] == s || g[1] == s || g[2] == s) {
                frec_[f].alive = 0;
                --live_faces_;
                *link = frec_[(c) / 3].next[(c) % 3];
                continue;
            }
            g[c % 3] = s;
            link = &frec_[(c) / 3].next[(c) % 3];
        }
        *link = vert_[s].head;
        vert_[s].head = vert_[r].head;
        vert_[r].head = nil;
        vert_[s].pos = p;
        boundary_[s] = boundary_[s] || boundary_[r];
        alive_[r] = 0;
        heap_remove(r);
        vert_[r].best = nil;
        if (memoryless_) {
            boundary_quadric_[s] += boundary_quadric_[r];
        } else {
            vert_[s].q += vert_[r].q;
        }

        const std::uint32_t t = new_token();
        ring_.clear();
        for_corners(s, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (vert_[n].mark != t) {
                    vert_[n].mark = t;
                    ring_.push_back(n);
                }
            }
        });
        if (memoryless_) {
            rebuild_quadric(s);
            for (std::uint32_t n : ring_) rebuild_quadric(n);
        }
        ring_eval_.resize(ring_.size());
        std::uint32_t best = nil;
        EdgeEval best_eval;
        for (std::size_t i = 0; i < ring_.size(); ++i) {
            ring_eval_[i] = evaluate(s, ring_[i]);
            if (ring_eval_[i].cost < best_eval.cost) {
                best_eval = ring_eval_[i];
                best = ring_[i];
            }
        }
        stalled_[s] = 0;
        set_best(s, best, best_eval);
        for (std::size_t i = 0; i < ring_.size(); ++i) {
            const std::uint32_t n = ring_[i];
            if (memoryless_ || stalled_[n] || vert_[n].best == s || vert_[n].best == r ||
                vert_[n].best == nil) {
                update_full(n);
            } else if (rounded(ring_eval_[i].cost) < vert_[n].best_cost) {
                set_best(n, s, ring_eval_[i]);
            }
        }
    }

    //! Recomputes v's cheapest edge over its whole ring.
    void update_full(std::uint32_t v)
    {
        const std::uint32_t t = new_token();
        std::uint32_t best = nil;
        EdgeEval best_eval;
        for_corners(v, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (vert_[n].mark == t)
                    continue;
                vert_[n].mark = t;
                const EdgeEval e = evaluate(v, n);
                if (e.cost < best_eval.cost) {
                    best_eval = e;
                    best = n;
                }
            }
        });
        stalled_[v] = 0;
        set_best(v, best, best_eval);
    }

    //! v's cheapest edge was rejected: queue its cheapest edge that passes the checks now, or
    //! park v until a collapse next to it changes its neighbourhood.
    void reconsider(std::uint32_t v)
    {
        const std::uint32_t t = new_token();
        candidates_.clear();
        for_corners(v, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (vert_[n].mark == t)
                    continue;
                vert_[n].mark = t;
                const EdgeEval e = evaluate(v, n);
                if (e.cost < infinite)
                    candidates_.push_back({e, n});
            }
        });
        std::sort(candidates_.begin(), candidates_.end(), [](const auto& a, const auto& b) {
            return a.first.cost < b.first.cost ||
                   (a.first.cost == b.first.cost && a.second < b.second);
        });
        for (const auto& [e, n] : candidates_) {
            std::uint32_t survivor = v;
            if (e.error <= max_error_limit_ && acceptable(v, n, e.pos, survivor)) {
                set_best(v, n, e);
                return;
            }
        }
        set_best(v, nil, EdgeEval{});
        stalled_[v] = 1;
    }

    void initial_costs()
    {
        std::vector<double> cost(n_vertices_, infinite);
        for (std::uint32_t v = 0; v < n_vertices_; ++v) {
            if (!alive_[v])
                continue;
            const std::uint32_t t = new_token();
            for_corners(v, [&](std::uint32_t c) {
                for (int o = 1; o <= 2; ++o) {
                    const std::uint32_t n = corner_vertex(c, o);
                    if (n < v || vert_[n].mark == t)
                        continue;
                    vert_[n].mark = t;
                    const EdgeEval e = evaluate(v, n);
                    if (e.cost < cost[v]) {
                        cost[v] = e.cost;
                        vert_[v].best = n;
                    }
                    if (e.cost < cost[n]) {
                        cost[n] = e.cost;
                        vert_[n].best = v;
                    }
                }
            });
        }
        for (std::uint32_t v = 0; v < n_vertices_; ++v) {
            if (alive_[v] && cost[v] < infinite) {
                heap_index_[v] = static_cast<std::uint32_t>(heap_.size());
                heap_.push_back({cost[v], v});
            }
        }
        for (std::uint32_t v = 0; v < n_vertices_; ++v) {
            vert_[v].best_cost = rounded(cost[v]);
        }
        for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(i);
    }

    void set_best(std::uint32_t v, std::uint32_t target, const EdgeEval& e)
    {
        vert_[v].best = target;
        vert_[v].best_cost = rounded(e.cost);
        if (target == nil || !(e.cost < infinite)) {
            vert_[v].best = nil;
            heap_remove(v);
            return;
        }
        if (heap_index_[v] == nil) {
            heap_index_[v] = static_cast<std::uint32_t>(heap_.size());
            heap_.push_back({e.cost, v});
            sift_up(heap_.size() - 1);
            return;
        }
        const std::size_t i = heap_index_[v];
        const double old = heap_[i].cost;
        heap_[i].cost = e.cost;
        if (e.cost < old)
            sift_up(i);
        else
            sift_down(i);
    }

    void heap_remove(std::uint32_t v)
    {
        const std::uint32_t i = heap_index_[v];
        if (i == nil)
            return;
        heap_index_[v] = nil;
        const HeapEntry last = heap_.back();
        heap_.pop_back();
        if (i == heap_.size())
            return;
        heap_[i] = last;
        heap_index_[last.v] = i;
        sift_up(i);
        sift_down(heap_index_[last.v]);
    }

    void sift_up(std::size_t i)
    {
        const HeapEntry e = heap_[i];
        while (i > 0) {
            const std::size_t parent = (i - 1) / 2;
            if (!before(e, heap_[parent]))
                break;
            heap_[i] = heap_[parent];
            heap_index_[heap_[i].v] = static_cast<std::uint32_t>(i);
            i = parent;
        }
        heap_[i] = e;
        heap_index_[e.v] = static_cast<std::uint32_t>(i);
    }

    void sift_down(std::size_t i)
    {
        const HeapEntry e = heap_[i];
        const std::size_t n = heap_.size();
        while (true) {
            std::size_t child = 2 * i + 1;
            if (child >= n)
                break;
            if (child + 1 < n && before(heap_[child + 1], heap_[child]))
                ++child;
            if (!before(heap_[child], e))
                break;
            heap_[i] = heap_[child];
            heap_index_[heap_[i].v] = static_cast<std::uint32_t>(i);
            i = child;
        }
        heap_[i] = e;
        heap_index_[e.v] = static_cast<std::uint32_t>(i);
    }

    Settings settings_;
    bool memoryless_;
    double cos_limit_;
    //! Everything a collapse reads of a vertex, in two cache lines.
    struct alignas(64) Vertex
    {
        Quadric q;
        Vec3 pos;
        std::uint32_t head = nil;  //!< first corner (3·face + k) of the vertex's list
        std::uint32_t mark = 0;    //!< visit token
        std::uint32_t best = nil;  //!< the other end of the cheapest queued edge
        float best_cost = std::numeric_limits<float>::infinity();  //!< its cost, rounded
    };
    //! A face, the next corner of each corner's vertex list, and the input normal (zero when
    //! degenerate; single precision to save memory).
    struct FaceRec
    {
        Face v{};
        std::array<std::uint32_t, 3> next{nil, nil, nil};
        std::array<float, 3> n{0, 0, 0};
        std::uint32_t alive = 1;
    };
    std::size_t n_vertices_;
    std::vector<Vertex> vert_;
    std::vector<FaceRec> frec_;
    std::vector<char> alive_, locked_, boundary_, stalled_;
    std::vector<std::uint32_t> count_, local_;
    std::uint32_t token_ = 0;
    std::vector<Quadric> boundary_quadric_;
    std::vector<std::uint32_t> heap_index_;  //!< position of each vertex in heap_ (compact)
    std::vector<HeapEntry> heap_;
    std::vector<std::uint32_t> ring_;
    std::vector<EdgeEval> ring_eval_;
    std::vector<std::pair<EdgeEval, std::uint32_t>> candidates_;
    std::size_t live_faces_ = 0;
    std::size_t dropped_faces_ = 0;
    std::size_t locked_count_ = 0;
    std::size_t nonmanifold_locked_ = 0;
    std::size_t collapses_ = 0;
    double max_error_ = 0;
    double max_error_limit_ = infinite;  //!< collapses with a larger error are never done
};

void check_settings(const Settings& s)
{
    if (!(s.boundary_weight >= 0) || !std::isfinite(s.boundary_weight)) {
        throw ParamError("boundary_weight must be finite and >= 0");
    }
    if (!(s.max_normal_change_deg > 0 && s.max_normal_change_deg <= 180)) {
        throw ParamError("max_normal_change_deg must be in (0, 180]");
    }
    if (!(s.min_triangle_quality >= 0 && s.min_triangle_quality < 1)) {
        throw ParamError("min_triangle_quality must be in [0, 1)");
    }
}

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress)
{
    check_mesh(input, "simplify input");
    check_settings(settings);
    if (target.kind == SimplifyTarget::Kind::Ratio && !(target.value > 0 && target.value <= 1)) {
        throw ParamError("ratio target must be in (0, 1]");
    }
    if (target.kind == SimplifyTarget::Kind::MaxError &&
        !(target.value >= 0 && std::isfinite(target.value))) {
        throw ParamError("max-error target must be finite and >= 0");
    }
    Decimator d(input, settings);
    const bool by_error = target.kind == SimplifyTarget::Kind::MaxError;
    const std::size_t face_target = by_error ? 0 : target.faces_for(input.n_faces());
    const double max_cost = by_error ? target.value * target.value : infinite;
    d.run(face_target, max_cost, progress);
    SimplifyResult r = d.result();
    if (!by_error && r.mesh.n_faces() > face_target) {
        r.warnings.push_back("target " + std::to_string(face_target) +
                             " faces not reached: " + std::to_string(r.mesh.n_faces()) +
                             " faces (no collapse left that passes the checks)");
    }
    if (r.mesh.faces.empty()) {
        throw InvalidInputError("simplify input: no triangle with three distinct vertices");
    }
    return r;
}

}  // namespace meshdiff::quadric
