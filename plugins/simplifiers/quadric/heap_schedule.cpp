// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "editable_mesh.h"
#include "schedules.h"

namespace meshdiff::quadric {
namespace {

struct HeapEntry
{
    double cost;
    std::uint32_t v;
};

bool before(const HeapEntry& a, const HeapEntry& b)
{
    return a.cost < b.cost || (a.cost == b.cost && a.v < b.v);
}

//! The heap schedule (Schedule::Heap): always the cheapest queued collapse next.
class HeapDecimator : public EditableMesh
{
public:
    using EditableMesh::EditableMesh;

    void run(std::size_t face_target, Progress& progress)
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

private:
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
        std::uint32_t best = nil;
        EdgeEval best_eval;
        for_each_neighbour(v, [&](std::uint32_t n) {
            const EdgeEval e = evaluate(v, n);
            if (e.cost < best_eval.cost) {
                best_eval = e;
                best = n;
            }
        });
        stalled_[v] = 0;
        set_best(v, best, best_eval);
    }

    //! v's cheapest edge was rejected: queue its cheapest edge that passes the checks now, or
    //! park v until a collapse next to it changes its neighbourhood.
    void reconsider(std::uint32_t v)
    {
        candidates_.clear();
        for_each_neighbour(v, [&](std::uint32_t n) {
            const EdgeEval e = evaluate(v, n);
            if (e.cost < infinite)
                candidates_.push_back({e, n});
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

    std::vector<std::uint32_t> heap_index_;  //!< position of each vertex in heap_ (compact)
    std::vector<std::uint32_t> best_;        //!< heap: the other end of each vertex's queued edge
    std::vector<float> best_cost_;           //!< heap: its cost, rounded
    std::vector<HeapEntry> heap_;
    std::vector<EdgeEval> ring_eval_;
    std::vector<std::pair<EdgeEval, std::uint32_t>> candidates_;
};

}  // namespace

SimplifyResult run_heap_schedule(const TriangleMesh& input, const Settings& settings,
                                 std::size_t face_target, double max_error, Progress& progress)
{
    HeapDecimator d(input, settings);
    d.set_error_limit(max_error);
    d.run(face_target, progress);
    return d.result();
}

}  // namespace meshdiff::quadric
