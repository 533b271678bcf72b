// SPDX-License-Identifier: MIT
#include "quadric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <new>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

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
        alive_.assign(nv, 0);
        for (std::size_t v = 0; v < nv; ++v) alive_[v] = hot_[v].head != nil;
        locked_.assign(nv, 0);
        boundary_.assign(nv, 0);
        twoway_.assign(nv, 0);
        stalled_.assign(nv, 0);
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

    void run(std::size_t face_target, double max_error, Progress& progress)
    {
        max_error_limit_ = max_error;
        if (settings_.schedule == Schedule::Heap) {
            run_heap(face_target, progress);
        } else {
            run_passes(face_target, progress);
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

private:
    //! The heap schedule (Schedule::Heap): always the cheapest queued collapse next.
    void run_heap(std::size_t face_target, Progress& progress)
    {
        heap_index_.assign(n_vertices_, nil);
        best_.assign(n_vertices_, nil);
        best_cost_.assign(n_vertices_, std::numeric_limits<float>::infinity());
        initial_costs();
        const std::size_t start = live_faces_;
        const double span = start > face_target ? static_cast<double>(start - face_target) : 1.0;
        std::size_t iteration = 0;
        while (live_faces_ > face_target && !heap_.empty()) {
            if ((++iteration & 4095u) == 0) {
                progress.check(std::min(1.0, static_cast<double>(start - live_faces_) / span),
                               "simplify");
            }
            const std::uint32_t v = heap_[0].v;
            const std::uint32_t w = best_[v];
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

    //! One collapse candidate of a pass: a half-edge standing for its edge, and the edge's cost
    //! rounded to float. The half-edge's face gives the ends as they are now (see run_passes).
    struct Candidate
    {
        std::uint32_t key;  //!< the bits of the cost rounded to float; ~0 for no collapse
        std::uint32_t he;   //!< half-edge 3·face + k: corner k to corner k + 1
    };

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
            alive_[nn] = 1;
            locked_[nn] = locked_[v];
            boundary_[nn] = boundary_[v];
            twoway_[nn] = twoway_[v];
            stalled_[nn] = stalled_[v];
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
        for (auto* a : {&alive_, &locked_, &boundary_, &twoway_, &stalled_}) a->resize(nn);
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

    //! The passes schedule (Schedule::Passes), after meshoptimizer's: see the header.
    void run_passes(std::size_t face_target, Progress& progress)
    {
        const std::size_t start = live_faces_;
        const double span = start > face_target ? static_cast<double>(start - face_target) : 1.0;
        Big<Candidate> cand, scratch;
        // the pass in which a vertex last survived a collapse: its edges' costs are stale then
        std::vector<std::uint32_t> touched(n_vertices_, 0);
        std::uint32_t pass = 0;
        std::size_t iteration = 0;
        while (live_faces_ > face_target) {
            progress.check(std::min(1.0, static_cast<double>(start - live_faces_) / span),
                           "simplify");
            if (4 * live_faces_ < 3 * frec_.size()) {
                compact();
                touched.assign(n_vertices_, 0);
                pass = 0;
            }
            collect_candidates(cand);
            if (valid_candidates_ == 0)
                break;
            sort_candidates(cand, scratch);
            cand.resize(valid_candidates_);
            // goal: the collapses that would reach the target (2 faces each); the pass stops at
            // 1.5x the cost of the goal-th cheapest once it did a sixth of them (many edges
            // are skipped because they share a vertex with a collapse of this pass).
            const std::size_t goal = std::max<std::size_t>(1, (live_faces_ - face_target) / 2);
            const float cost_goal =
                goal < cand.size() ? 1.5f * cost_of(cand[goal]) : std::numeric_limits<float>::max();
            ++pass;
            std::size_t done = 0;
            for (std::size_t ci = 0; ci < cand.size(); ++ci) {
                const Candidate& c = cand[ci];
                prefetch(cand, ci);
                if (live_faces_ <= face_target)
                    break;
                if (cost_of(c) > cost_goal && done > goal / 6)
                    break;
                // the face's corners now: a vertex replaced in this pass is a touched survivor,
                // and a face that died in this pass holds one too (or the removed vertex)
                const Face& g = frec_[c.he / 3].v;
                const std::uint32_t x = g[c.he % 3];
                const std::uint32_t y = g[(c.he % 3 + 1) % 3];
                if (touched[x] == pass || touched[y] == pass || !alive_[x] || !alive_[y])
                    continue;
                const Edge ce{std::min(x, y), std::max(x, y)};
                if ((++iteration & 4095u) == 0) {
                    progress.check(std::min(1.0, static_cast<double>(start - live_faces_) / span),
                                   "simplify");
                }
                // evaluated again: exact in double (and current when memoryless)
                const EdgeEval e = evaluate(ce.a, ce.b);
                std::uint32_t survivor = ce.a;
                if (!(e.cost < infinite) || e.error > max_error_limit_ ||
                    !acceptable(ce.a, ce.b, e.pos, survivor)) {
                    continue;
                }
                const std::uint32_t removed = survivor == ce.a ? ce.b : ce.a;
                merge(survivor, removed, e.pos, false);
                touched[survivor] = pass;
                max_error_ = std::max(max_error_, e.error);
                ++collapses_;
                ++done;
            }
            if (done == 0)
                break;
        }
    }

    //! The candidates' order is spatially random: fetch what the next ones read ahead of time
    //! (their face now, their endpoints and those endpoints' first faces a little later).
    void prefetch(const Big<Candidate>& cand, std::size_t i) const
    {
        constexpr std::size_t far = 16, near = 8;
        if (i + far < cand.size())
            prefetch_line(&frec_[cand[i + far].he / 3]);
        if (i + near < cand.size()) {
            const std::uint32_t he = cand[i + near].he;
            const Face& g = frec_[he / 3].v;
            const std::uint32_t x = g[he % 3];
            const std::uint32_t y = g[(he % 3 + 1) % 3];
            prefetch_line(&hot_[x]);
            prefetch_line(&hot_[y]);
            prefetch_line(&vert_[x]);
            prefetch_line(&vert_[y]);
            prefetch_line(reinterpret_cast<const char*>(&vert_[x]) + 64);
            prefetch_line(reinterpret_cast<const char*>(&vert_[y]) + 64);
        }
        if (i + 4 < cand.size()) {
            const std::uint32_t he = cand[i + 4].he;
            const Face& g = frec_[he / 3].v;
            const std::uint32_t hx = hot_[g[he % 3]].head;
            const std::uint32_t hy = hot_[g[(he % 3 + 1) % 3]].head;
            if (hx != nil)
                prefetch_line(&frec_[hx / 3]);
            if (hy != nil)
                prefetch_line(&frec_[hy / 3]);
        }
    }

    //! Every live edge with a finite cost and E(p) within the limit into `out`, once each, from
    //! the live faces in order: half-edge a->b of a face stands for its edge when a < b, which
    //! sees every edge of a consistently oriented manifold once; an edge between two two-way
    //! vertices (boundary, non-manifold, or on an edge whose faces disagree in orientation) is
    //! taken from its live face of lowest index. Faces are split into fixed blocks evaluated in
    //! parallel, each writing its own slots (counted first), so the list does not depend on the
    //! thread count.
    void collect_candidates(Big<Candidate>& out)
    {
        constexpr std::size_t block = 4096;
        const std::size_t n_faces = frec_.size();
        const std::size_t n_blocks = (n_faces + block - 1) / block;
        block_count_.assign(n_blocks + 1, 0);
        block_valid_.assign(n_blocks, 0);
        auto taken = [&](std::uint32_t a, std::uint32_t b, std::size_t f) {
            if (locked_[a] && locked_[b])
                return false;
            if (!(twoway_[a] && twoway_[b]))
                return a < b;
            // the live face of lowest index on edge {a, b} stands for it (read only: the lists
            // may hold dead corners, skipped here)
            for (std::uint32_t c = hot_[a].head; c != nil; c = frec_[c / 3].next[c % 3]) {
                const std::size_t g = c / 3;
                if (g < f && frec_[g].alive) {
                    const Face& h = frec_[g].v;
                    if (h[0] == b || h[1] == b || h[2] == b)
                        return false;
                }
            }
            return true;
        };
        // half-edges per block, then each block writes its slots (no collapse: key ~0, which
        // sorts last and is cut off)
        parallel_for(
            n_blocks, settings_.threads,
            [&](std::size_t b0, std::size_t b1) {
                for (std::size_t bi = b0; bi < b1; ++bi) {
                    std::uint32_t n = 0;
                    const std::size_t f1 = std::min(n_faces, (bi + 1) * block);
                    for (std::size_t f = bi * block; f < f1; ++f) {
                        const FaceRec& r = frec_[f];
                        if (!r.alive)
                            continue;
                        n += taken(r.v[0], r.v[1], f) + taken(r.v[1], r.v[2], f) +
                             taken(r.v[2], r.v[0], f);
                    }
                    block_count_[bi + 1] = n;
                }
            },
            1);
        for (std::size_t bi = 0; bi < n_blocks; ++bi) block_count_[bi + 1] += block_count_[bi];
        out.resize(block_count_[n_blocks]);
        parallel_for(
            n_blocks, settings_.threads,
            [&](std::size_t b0, std::size_t b1) {
                for (std::size_t bi = b0; bi < b1; ++bi) {
                    std::size_t at = block_count_[bi];
                    std::uint32_t valid = 0;
                    const std::size_t f1 = std::min(n_faces, (bi + 1) * block);
                    for (std::size_t f = bi * block; f < f1; ++f) {
                        const FaceRec& r = frec_[f];
                        if (!r.alive)
                            continue;
                        for (std::uint32_t k = 0; k < 3; ++k) {
                            const std::uint32_t a = r.v[k];
                            const std::uint32_t b = r.v[(k + 1) % 3];
                            if (!taken(a, b, f))
                                continue;
                            const EdgeEval e = evaluate(std::min(a, b), std::max(a, b));
                            Candidate& c = out[at++];
                            c.he = static_cast<std::uint32_t>(3 * f + k);
                            c.key = ~std::uint32_t{0};
                            if (e.cost < infinite && e.error <= max_error_limit_) {
                                const float cost = rounded(e.cost);
                                std::memcpy(&c.key, &cost, sizeof cost);
                                ++valid;
                            }
                        }
                    }
                    block_valid_[bi] = valid;
                }
            },
            1);
        std::size_t valid = 0;
        for (std::uint32_t v : block_valid_) valid += v;
        valid_candidates_ = valid;
    }

    static float cost_of(const Candidate& c)
    {
        float cost;
        std::memcpy(&cost, &c.key, sizeof cost);
        return cost;
    }

    //! Stable LSD radix sort by cost (non-negative floats order as their bit patterns), so
    //! equal costs keep the collection order: a total, thread-independent order.
    static void sort_candidates(Big<Candidate>& c, Big<Candidate>& scratch)
    {
        constexpr int bits = 11;
        constexpr std::uint32_t mask = (1u << bits) - 1;
        std::array<std::array<std::uint32_t, 1u << bits>, 3> hist{};
        auto key = [](const Candidate& x) { return x.key; };
        for (const Candidate& x : c) {
            const std::uint32_t k = key(x);
            ++hist[0][k & mask];
            ++hist[1][(k >> bits) & mask];
            ++hist[2][k >> (2 * bits)];
        }
        scratch.resize(c.size());
        for (int d = 0; d < 3; ++d) {
            auto& h = hist[static_cast<std::size_t>(d)];
            if (std::find(h.begin(), h.end(), static_cast<std::uint32_t>(c.size())) != h.end())
                continue;  // one bucket holds everything: the pass would not move anything
            std::uint32_t sum = 0;
            for (std::uint32_t& x : h) {
                const std::uint32_t n = x;
                x = sum;
                sum += n;
            }
            for (const Candidate& x : c) scratch[h[(key(x) >> (d * bits)) & mask]++] = x;
            c.swap(scratch);
        }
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

        const std::uint32_t t = new_token();
        ring_.clear();
        for_corners(s, [&](std::uint32_t c) {
            for (int o = 1; o <= 2; ++o) {
                const std::uint32_t n = corner_vertex(c, o);
                if (hot_[n].mark != t) {
                    hot_[n].mark = t;
                    ring_.push_back(n);
                }
            }
        });
        if (memoryless_) {
            rebuild_quadric(s);
            for (std::uint32_t n : ring_) rebuild_quadric(n);
        }
    }

    //! The heap schedule's collapse: merge, then s's new cheapest edge and its ring's.
    void collapse(std::uint32_t s, std::uint32_t r, const Vec3& p)
    {
        merge(s, r, p, true);
        heap_remove(r);
        best_[r] = nil;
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
            if (memoryless_ || stalled_[n] || best_[n] == s || best_[n] == r || best_[n] == nil) {
                update_full(n);
            } else if (rounded(ring_eval_[i].cost) < best_cost_[n]) {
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
                if (hot_[n].mark == t)
                    continue;
                hot_[n].mark = t;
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
                if (hot_[n].mark == t)
                    continue;
                hot_[n].mark = t;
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
                    if (n < v || hot_[n].mark == t)
                        continue;
                    hot_[n].mark = t;
                    const EdgeEval e = evaluate(v, n);
                    if (e.cost < cost[v]) {
                        cost[v] = e.cost;
                        best_[v] = n;
                    }
                    if (e.cost < cost[n]) {
                        cost[n] = e.cost;
                        best_[n] = v;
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
            best_cost_[v] = rounded(cost[v]);
        }
        for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(i);
    }

    void set_best(std::uint32_t v, std::uint32_t target, const EdgeEval& e)
    {
        best_[v] = target;
        best_cost_[v] = rounded(e.cost);
        if (target == nil || !(e.cost < infinite)) {
            best_[v] = nil;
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
    std::vector<char> alive_, locked_, boundary_, stalled_;
    //! Edges between two two-way vertices are collected from their first face (not by index
    //! order): set on boundary and non-manifold vertices, and on both ends of an edge whose
    //! faces disagree in orientation (kept through collapses).
    std::vector<char> twoway_;
    std::vector<std::uint32_t> count_, local_;
    std::uint32_t token_ = 0;
    std::vector<Quadric> boundary_quadric_;
    //! The input vertex of each vertex once compact() renumbered them (empty before).
    std::vector<std::uint32_t> origin_;
    std::vector<std::uint32_t> heap_index_;  //!< position of each vertex in heap_ (compact)
    std::vector<std::uint32_t> best_;        //!< heap: the other end of each vertex's queued edge
    std::vector<float> best_cost_;           //!< heap: its cost, rounded
    std::vector<HeapEntry> heap_;
    std::vector<std::uint32_t> ring_;
    std::vector<EdgeEval> ring_eval_;
    std::vector<std::pair<EdgeEval, std::uint32_t>> candidates_;
    //! collect_candidates: slots before each face block, and each block's collapses
    std::vector<std::uint32_t> block_count_, block_valid_;
    std::size_t valid_candidates_ = 0;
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
