// SPDX-License-Identifier: MIT
// The editable mesh of simplifier.quadric (internal): faces with per-vertex corner lists,
// vertex quadrics, the boundary and lock flags, the checks a collapse must pass and the collapse
// itself. The two schedules (heap_schedule.cpp, pass_schedule.cpp) derive from it.
//
// note: everything here is defined in the class and in an unnamed namespace on purpose: each
// schedule's translation unit inlines the evaluations, checks and walks into its loop, as when
// the whole simplifier was one file (the same code, compiled once per schedule).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "meshdiff/mesh.h"
#include "meshdiff/simplifier.h"
#include "plane_quadric.h"
#include "quadric.h"

namespace meshdiff::quadric {
namespace {

using simplifier_common::Quadric;

constexpr std::uint32_t nil = ~std::uint32_t{0};
constexpr double infinite = std::numeric_limits<double>::infinity();

//! Allocator of the large arrays: on Linux, blocks of 4 MiB and more are 2 MiB aligned and
//! marked for transparent huge pages (where THP is "madvise"), which halves the cost of first
//! touching them: the page faults of ~150 MB of fresh arrays were a third of a 1M-face run.
template <class T>
struct BigAllocator
{
    using value_type = T;
    BigAllocator() = default;
    template <class U>
    BigAllocator(const BigAllocator<U>&)
    {
    }
    T* allocate(std::size_t n)
    {
        std::size_t bytes = n * sizeof(T);
        void* p = nullptr;
#ifdef __linux__
        constexpr std::size_t huge = std::size_t{2} << 20;
        if (bytes >= 2 * huge) {
            bytes = (bytes + huge - 1) / huge * huge;
            p = std::aligned_alloc(huge, bytes);
            if (p)
                madvise(p, bytes, MADV_HUGEPAGE);
        }
#endif
        if (!p)
            p = std::malloc(std::max<std::size_t>(bytes, 1));
        if (!p)
            throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t)
    {
        std::free(p);
    }
    template <class U>
    bool operator==(const BigAllocator<U>&) const
    {
        return true;
    }
};
template <class T>
using Big = std::vector<T, BigAllocator<T>>;

//! A hint to fetch the cache line at p (no effect where the compiler has no such builtin).
inline void prefetch_line(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

struct Edge
{
    std::uint32_t a, b;
};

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

//! 4√3·area / Σ edge², from the doubled-area normal.
double triangle_quality(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& n)
{
    const double s = squared_norm(p1 - p0) + squared_norm(p2 - p1) + squared_norm(p0 - p2);
    return s > 0 ? 2 * std::numbers::sqrt3 * norm(n) / s : 0;
}

//! \brief One flag of every vertex, a bit of its state word, read and written as a char array
//! would be (flag[v], flag[v] = x).
class VertexFlag
{
public:
    VertexFlag(std::vector<std::uint32_t>& words, std::uint32_t bit) : words_(&words), bit_(bit) {}
    struct Ref
    {
        std::uint32_t& word;
        std::uint32_t bit;
        operator bool() const { return (word & bit) != 0; }
        Ref& operator=(bool x)
        {
            word = x ? (word | bit) : (word & ~bit);
            return *this;
        }
        Ref& operator=(const Ref& o) { return *this = static_cast<bool>(o); }
    };
    Ref operator[](std::size_t v) { return {(*words_)[v], bit_}; }
    bool operator[](std::size_t v) const { return ((*words_)[v] & bit_) != 0; }

private:
    std::vector<std::uint32_t>* words_;
    std::uint32_t bit_;
};

class EditableMesh
{
public:
    EditableMesh(const EditableMesh&) = delete;
    EditableMesh& operator=(const EditableMesh&) = delete;
    EditableMesh(const TriangleMesh& input, const Settings& settings)
        : settings_(settings),
          memoryless_(settings.placement == Placement::Memoryless),
          cos_limit_(std::cos(settings.max_normal_change_deg * std::numbers::pi / 180.0)),
          n_vertices_(input.n_vertices())
    {
        vert_.resize(n_vertices_);
        hot_.resize(n_vertices_);
        for (std::size_t v = 0; v < n_vertices_; ++v) hot_[v].pos = input.positions[v];
        frec_.reserve(input.n_faces());
        for (const Face& f : input.faces) {
            if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
                ++dropped_faces_;
                continue;
            }
            FaceRec r;
            r.v = f;
            const Vec3 n =
                normalized(cross(hot_[f[1]].pos - hot_[f[0]].pos, hot_[f[2]].pos - hot_[f[0]].pos));
            if (is_finite(n))
                r.n = {float(n.x), float(n.y), float(n.z)};
            frec_.push_back(r);
        }
        live_faces_ = frec_.size();
        for (std::size_t f = 0; f < frec_.size(); ++f) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t c = static_cast<std::uint32_t>(3 * f + k);
                frec_[f].next[k] = hot_[frec_[f].v[k]].head;
                hot_[frec_[f].v[k]].head = c;
            }
        }
        const std::size_t nv = n_vertices_;
        state_.assign(nv, 0);
        for (std::size_t v = 0; v < nv; ++v) alive_[v] = hot_[v].head != nil;
        count_.assign(nv, 0);
        local_.assign(nv, 0);
        if (memoryless_)
            boundary_quadric_.assign(nv, Quadric{});
        classify_vertices();
        for (std::size_t f = 0; f < frec_.size(); ++f) add_face_planes(f);
        if (memoryless_) {
            for (std::size_t v = 0; v < nv; ++v) vert_[v].q += boundary_quadric_[v];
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
            r.mesh.positions.push_back(hot_[v].pos);
            r.vertex_origin.push_back(origin_.empty() ? static_cast<std::uint32_t>(v) : origin_[v]);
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
    //! Collapses with a larger error (Q(p) / W, squared mesh units) are never done.
    void set_error_limit(double max_error) { max_error_limit_ = max_error; }

protected:
    //! Drops dead faces and vertices, keeping the order of the rest (so the output does not
    //! change): the next passes then walk dense arrays, which stay in cache much better.
    void compact()
    {
        if (origin_.empty()) {
            origin_.resize(n_vertices_);
            for (std::size_t v = 0; v < n_vertices_; ++v)
                origin_[v] = static_cast<std::uint32_t>(v);
        }
        std::vector<std::uint32_t>& remap = count_;  // free after classify_vertices
        std::uint32_t nn = 0;
        for (std::size_t v = 0; v < n_vertices_; ++v) {
            if (!alive_[v]) {
                remap[v] = nil;
                continue;
            }
            remap[v] = nn;
            vert_[nn] = vert_[v];
            hot_[nn].pos = hot_[v].pos;
            hot_[nn].head = nil;
            hot_[nn].mark = 0;
            state_[nn] = state_[v] & ~pass_mask;  // alive, with its flags; no pass yet
            origin_[nn] = origin_[v];
            if (memoryless_)
                boundary_quadric_[nn] = boundary_quadric_[v];
            ++nn;
        }
        std::size_t nf = 0;
        for (std::size_t f = 0; f < frec_.size(); ++f) {
            if (!frec_[f].alive)
                continue;
            FaceRec r = frec_[f];
            for (std::uint32_t& x : r.v) x = remap[x];
            frec_[nf++] = r;
        }
        n_vertices_ = nn;
        state_.resize(nn);
        vert_.resize(nn);
        hot_.resize(nn);
        origin_.resize(nn);
        count_.resize(nn);
        local_.resize(nn);
        if (memoryless_)
            boundary_quadric_.resize(nn);
        frec_.resize(nf);
        for (std::size_t f = 0; f < nf; ++f) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t c = static_cast<std::uint32_t>(3 * f + k);
                frec_[f].next[k] = hot_[frec_[f].v[k]].head;
                hot_[frec_[f].v[k]].head = c;
            }
        }
        token_ = 0;
    }

    //! Visits the live corners of v, unlinking the corners of dead faces on the way.
    template <class Fn>
    void for_corners(std::uint32_t v, Fn&& fn)
    {
        std::uint32_t* link = &hot_[v].head;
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
            for (Hot& x : hot_) x.mark = 0;
            token_ = 1;
        }
        return token_;
    }

    //! Calls f(n) once for each distinct neighbour n of v, in corner order (the order every
    //! schedule's results depend on). Uses a fresh token: f must not call it again.
    template <class F>
    void for_each_neighbour(std::uint32_t v, F&& f)
    {
        const std::uint32_t t = new_token();
        for_corners(v, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (hot_[n].mark != t) {
                    hot_[n].mark = t;
                    f(n);
                }
            }
        });
    }

    //! Boundary and non-manifold flags, and the boundary constraint planes (GH §6.2).
    void classify_vertices()
    {
        std::vector<std::uint32_t> ring;
        std::vector<std::uint32_t> parent;
        std::vector<std::uint32_t> outs(n_vertices_, 0);  // faces where the neighbour follows v
        for (std::uint32_t v = 0; v < n_vertices_; ++v) {
            if (!alive_[v])
                continue;
            const std::uint32_t t = new_token();
            ring.clear();
            for_corners(v, [&](std::uint32_t c) {
                for (int o = 1; o <= 2; ++o) {
                    const std::uint32_t n = corner_vertex(c, o);
                    if (hot_[n].mark != t) {
                        hot_[n].mark = t;
                        count_[n] = 0;
                        outs[n] = 0;
                        local_[n] = static_cast<std::uint32_t>(ring.size());
                        ring.push_back(n);
                    }
                    ++count_[n];
                    outs[n] += o == 1;
                }
            });
            bool nonmanifold = false;
            for (std::uint32_t n : ring) {
                if (count_[n] == 1)
                    boundary_[v] = 1;
                if (count_[n] > 2)
                    nonmanifold = true;
                if (count_[n] == 2 && outs[n] != 1)
                    twoway_[v] = 1;  // the edge's two faces disagree in orientation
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
            if (nonmanifold || boundary_[v])
                twoway_[v] = 1;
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
        const Vec3 normal = cross(hot_[f[1]].pos - hot_[f[0]].pos, hot_[f[2]].pos - hot_[f[0]].pos);
        const Vec3 e = hot_[n].pos - hot_[v].pos;
        const Vec3 m = cross(e, normal);
        const double len = norm(m);
        if (!(len > 0))
            return;
        const Vec3 u = m / len;
        const double d = -dot(u, hot_[v].pos);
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
        const Vec3 n = cross(hot_[g[1]].pos - hot_[g[0]].pos, hot_[g[2]].pos - hot_[g[0]].pos);
        const double len = norm(n);
        if (!(len > 0))
            return false;
        const Vec3 u = n / len;
        q.add_plane(u, -dot(u, hot_[g[0]].pos), settings_.area_weighted ? 0.5 * len : 1.0);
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
        const Vec3& pa = hot_[a].pos;
        const Vec3& pb = hot_[b].pos;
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
            survivor = squared_norm(hot_[w].pos - p) < squared_norm(hot_[v].pos - p) ? w : v;

        const std::uint32_t t = new_token();
        std::size_t shared = 0;
        std::size_t nv = 0;
        for_corners(v, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (n == w)
                    ++shared;
                if (n != w && hot_[n].mark != t) {
                    hot_[n].mark = t;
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
                if (n == v || hot_[n].mark == t2)
                    continue;
                if (hot_[n].mark == t)
                    ++common;
                else
                    ++nw_only;
                hot_[n].mark = t2;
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
            const Vec3& q1 = hot_[f[(k + 1) % 3]].pos;
            const Vec3& q2 = hot_[f[(k + 2) % 3]].pos;
            const Vec3& q0 = hot_[x].pos;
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

    //! Collapses r into s at p: r's faces move to s (the two faces of the edge die), s takes
    //! r's quadric and boundary flag. Fills ring_ with s's neighbours when `ring` is set or the
    //! quadrics are memoryless (then s's and the ring's quadrics are rebuilt).
    void merge(std::uint32_t s, std::uint32_t r, const Vec3& p, bool ring)
    {
        std::uint32_t* link = &hot_[r].head;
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
        *link = hot_[s].head;
        hot_[s].head = hot_[r].head;
        hot_[r].head = nil;
        hot_[s].pos = p;
        boundary_[s] = boundary_[s] || boundary_[r];
        twoway_[s] = twoway_[s] || twoway_[r];
        alive_[r] = 0;
        if (memoryless_) {
            boundary_quadric_[s] += boundary_quadric_[r];
        } else {
            vert_[s].q += vert_[r].q;
        }
        if (!ring && !memoryless_)
            return;

        ring_.clear();
        for_each_neighbour(s, [&](std::uint32_t n) { ring_.push_back(n); });
        if (memoryless_) {
            rebuild_quadric(s);
            for (std::uint32_t n : ring_) rebuild_quadric(n);
        }
    }

    Settings settings_;
    bool memoryless_;
    double cos_limit_;
    struct Vertex
    {
        Quadric q;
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
    Big<Vertex> vert_;
    //! What the checks' walks over neighbours read, apart from the quadrics (denser in cache).
    struct Hot
    {
        Vec3 pos;
        std::uint32_t head = nil;  //!< first corner (3·face + k) of the vertex's list
        std::uint32_t mark = 0;    //!< visit token
    };
    Big<Hot> hot_;
    Big<FaceRec> frec_;
    //! Per vertex, one word: the flags below in its top byte and, in the low 24 bits, the pass
    //! in which it last survived a collapse (the passes schedule; 0: none since the last
    //! compaction). Why one word: a collapse's checks read several flags of each endpoint and
    //! neighbour, and at 50M faces each separate array cost a cache miss of its own.
    std::vector<std::uint32_t> state_;
    static constexpr std::uint32_t pass_mask = (1u << 24) - 1;
    static constexpr std::uint32_t alive_bit = 1u << 24;
    VertexFlag alive_{state_, alive_bit}, locked_{state_, 1u << 25}, boundary_{state_, 1u << 26},
        stalled_{state_, 1u << 27};
    //! Edges between two two-way vertices are collected from their first face (not by index
    //! order): set on boundary and non-manifold vertices, and on both ends of an edge whose
    //! faces disagree in orientation (kept through collapses).
    VertexFlag twoway_{state_, 1u << 28};
    std::vector<std::uint32_t> count_, local_;
    std::uint32_t token_ = 0;
    std::vector<Quadric> boundary_quadric_;
    //! The input vertex of each vertex once compact() renumbered them (empty before).
    std::vector<std::uint32_t> origin_;
    std::vector<std::uint32_t> ring_;
    std::size_t live_faces_ = 0;
    std::size_t dropped_faces_ = 0;
    std::size_t locked_count_ = 0;
    std::size_t nonmanifold_locked_ = 0;
    std::size_t collapses_ = 0;
    double max_error_ = 0;
    double max_error_limit_ = infinite;  //!< collapses with a larger error are never done
};

}  // namespace
}  // namespace meshdiff::quadric
