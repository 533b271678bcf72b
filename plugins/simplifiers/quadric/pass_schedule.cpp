// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "editable_mesh.h"
#include "meshdiff/parallel.h"
#include "schedules.h"

namespace meshdiff::quadric {
namespace {

//! The passes schedule (Schedule::Passes), after meshoptimizer's: see quadric.h.
class PassDecimator : public EditableMesh
{
public:
    using EditableMesh::EditableMesh;

    void run(std::size_t face_target, Progress& progress)
    {
        const std::size_t start = live_faces_;
        const double span = start > face_target ? static_cast<double>(start - face_target) : 1.0;
        Big<Candidate> cand, scratch;
        // the pass in which a vertex last survived a collapse (state_'s low bits): its edges'
        // costs are stale then
        std::uint32_t pass = 0;
        std::size_t iteration = 0;
        while (live_faces_ > face_target) {
            progress.check(std::min(1.0, static_cast<double>(start - live_faces_) / span),
                           "simplify");
            if (4 * live_faces_ < 3 * frec_.size()) {
                compact();  // clears the passes
                pass = 0;
            }
            if (pass == pass_mask) {
                for (std::uint32_t& w : state_) w &= ~pass_mask;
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
                // one word per end: the pass and the alive flag
                const std::uint32_t sx = state_[x], sy = state_[y];
                if ((sx & pass_mask) == pass || (sy & pass_mask) == pass || !(sx & alive_bit) ||
                    !(sy & alive_bit))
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
                state_[survivor] = (state_[survivor] & ~pass_mask) | pass;
                max_error_ = std::max(max_error_, e.error);
                ++collapses_;
                ++done;
            }
            if (done == 0)
                break;
        }
    }

private:
    //! One collapse candidate of a pass: a half-edge standing for its edge, and the edge's cost
    //! rounded to float. The half-edge's face gives the ends as they are now (see run_passes).
    struct Candidate
    {
        std::uint32_t key;  //!< the bits of the cost rounded to float; ~0 for no collapse
        std::uint32_t he;   //!< half-edge 3·face + k: corner k to corner k + 1
    };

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
            prefetch_line(&state_[x]);
            prefetch_line(&state_[y]);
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

    //! Stable counting sort by the cost's exponent and top 3 mantissa bits (costs within
    //! 1/8 of each other share a bin), after meshoptimizer's sortEdgeCollapses [Kapoulkine,
    //! simplifier.cpp], which keeps 4; non-negative floats order as their bit patterns, and no
    //! collapse (key ~0) goes last. A bin keeps the collection order, which is face order: a
    //! total, thread-independent order.
    //! note: why coarse: in a bin the collapses are tried in memory order, so a 50M-face pass
    //! sweeps its arrays instead of jumping at random (measured: 10M -> 100k 6.3 s against 8.3 s
    //! with the full 32-bit order, 50M -> 500k 32 s against 48 s with 4 bits, and 26.9 s against
    //! 30.5 s with 3 bits against 4, interleaved). The width moves the distances no more than any
    //! other change of order: over 13 meshes at 10 % and 2 %, the largest distance against a
    //! full sort's was +0.5 % (2 bits), +1.3 % (3), -4.3 % (4), -2.6 % (5), -1.7 % (6) as a
    //! geometric mean, single meshes moving by up to +-50 % at every width; means within 1 %.
    static void sort_candidates(Big<Candidate>& c, Big<Candidate>& scratch)
    {
        constexpr int bits = 3;  // mantissa bits kept of the 23
        constexpr int shift = 23 - bits;
        constexpr std::uint32_t none = (0xFFu << bits) + 1;  // above +inf's bin
        std::vector<std::uint32_t> start(none + 2, 0);
        auto bin = [](const Candidate& x) {
            return x.key == ~std::uint32_t{0} ? none : std::min(none - 1, x.key >> shift);
        };
        for (const Candidate& x : c) ++start[bin(x) + 1];
        for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
        scratch.resize(c.size());
        for (const Candidate& x : c) scratch[start[bin(x)]++] = x;
        c.swap(scratch);
    }

    //! collect_candidates: slots before each face block, and each block's collapses
    std::vector<std::uint32_t> block_count_, block_valid_;
    std::size_t valid_candidates_ = 0;
};

}  // namespace

SimplifyResult run_pass_schedule(const TriangleMesh& input, const Settings& settings,
                                 std::size_t face_target, double max_error, Progress& progress)
{
    PassDecimator d(input, settings);
    d.set_error_limit(max_error);
    d.run(face_target, progress);
    return d.result();
}

}  // namespace meshdiff::quadric
