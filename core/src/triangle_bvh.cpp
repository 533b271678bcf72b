// SPDX-License-Identifier: MIT
#include "meshdiff/triangle_bvh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "closest_point_kernel.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

namespace meshdiff {

//! \brief A 4-wide node (128 bytes, two cache lines): the float boxes of its up to four children
//! side by side (one array per bound), so one SSE instruction per bound tests all four. The boxes
//! are rounded outward from the exact triangles, so they always contain them; the query prunes
//! with a margin that covers the float arithmetic (see TriangleBvh::query), so the answer is the
//! exact double-precision one. A child reference is a node index · 8, or a leaf: the index of
//! its first face in leaf_faces_ · 8 + its face count (1-7, the leaf size at most); `valid` has bit
//! i set for every child that exists (the others have inverted boxes).
struct alignas(64) TriangleBvh::Node
{
    float lo[3][4];
    float hi[3][4];
    std::uint32_t child[4];
    std::uint8_t valid;
};

//! A node of the binary SAH tree the 4-wide tree is collapsed from.
struct TriangleBvh::BinaryNode
{
    //! Leaves every member unset: the build writes every node it appends.
    BinaryNode() {}
    float lo[3], hi[3];
    std::uint32_t first;  // internal: index of the left child (right = first + 1)
    std::uint32_t count;  // leaf: number of faces in [first, first + count); 0: internal
    double half_area() const
    {
        const double dx = double(hi[0]) - lo[0], dy = double(hi[1]) - lo[1],
                     dz = double(hi[2]) - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
};

namespace {

constexpr int sah_bins = 12;
//! Child references keep a leaf's face count in their low 3 bits (see TriangleBvh::Node).
constexpr std::size_t max_faces = std::size_t{1} << 29;
//! Set in LeafFace::face for a triangle that is_regular (faces stay below 2^29).
constexpr std::uint32_t regular_bit = 0x80000000u;

//! Four floats in one register (GCC/Clang vector extension: one minps/maxps/addps on x86).
using F4 = float __attribute__((vector_size(16)));
using U4 = std::uint32_t __attribute__((vector_size(16)));

inline F4 min4(F4 a, F4 b)
{
    return a < b ? a : b;
}

inline F4 max4(F4 a, F4 b)
{
    return a > b ? a : b;
}

inline F4 load4(const float* p)
{
    F4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

//! \brief One triangle while the tree is built: its box rounded outward to float (so every
//! node box built from it still contains the exact triangle) and its face, in one 32-byte
//! record whose halves load as two registers. The build partitions these records in place, so
//! every pass reads memory in order (the index-into-arrays version spent two thirds of a
//! 1M-face build on cache misses). The centroid is not stored: lo + hi (twice the centroid)
//! orders the triangles the same.
struct alignas(16) Prim
{
    //! Unset: every record is written by the parallel pass that makes them, which also faults
    //! their pages in (on both threads, where a zero-filling constructor did it on one).
    Prim() {}
    float lo[3];
    std::uint32_t face;  //!< the fourth lane of lo: masked off before any arithmetic
    float hi[3];
    float zero;  //!< 0, so the fourth lane of every box and centroid stays 0
    //! The lower corner with the face's lane cleared (a face index read as a float is a
    //! denormal, which some CPUs add slowly).
    F4 lo4() const
    {
        U4 bits;
        std::memcpy(&bits, lo, sizeof bits);
        const U4 xyz = {~0u, ~0u, ~0u, 0u};
        return reinterpret_cast<F4>(bits & xyz);
    }
    F4 hi4() const { return load4(hi); }
    float centroid2(int axis) const { return lo[axis] + hi[axis]; }
};
static_assert(sizeof(Prim) == 32);

//! An axis-aligned float box in two registers (the fourth lanes are unused and stay 0).
struct FBox
{
    F4 lo = {HUGE_VALF, HUGE_VALF, HUGE_VALF, 0}, hi = {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF, 0};
    void grow(F4 l, F4 h)
    {
        lo = min4(lo, l);
        hi = max4(hi, h);
    }
    void grow(const FBox& b) { grow(b.lo, b.hi); }
    double half_area() const
    {
        const double dx = double(hi[0]) - lo[0], dy = double(hi[1]) - lo[1],
                     dz = double(hi[2]) - lo[2];
        return dx < 0 ? 0 : dx * dy + dy * dz + dz * dx;
    }
};

//! \brief x rounded to a float that is <= x (lower) or >= x (upper), without branches: the
//! nearest float moved outward by at least one unit in the last place (|f|·2^-23 is at least
//! an ulp of f for normal floats; 2^-126 covers zero and denormals). Inputs beyond the float
//! range give ±FLT_MAX or ±inf on the safe side.
inline F4 round_outward(double x, double y, double z, bool upper)
{
    const float big = 3.4028234663852886e38f;
    auto cvt = [&](double v) {
        return static_cast<float>(upper ? std::max(v, -double(big)) : std::min(v, double(big)));
    };
    const F4 f = {cvt(x), cvt(y), cvt(z), 0};
    const F4 a = f < 0 ? -f : f;
    const F4 pad = a * 0x1p-23f + F4{0x1p-126f, 0x1p-126f, 0x1p-126f, 0};
    return upper ? f + pad : f - pad;
}

//! Squared distances from q to the four float boxes of a node, in float.
#if defined(__SSE2__)
inline __m128 box_distances(const float (&lo)[3][4], const float (&hi)[3][4], __m128 qx, __m128 qy,
                            __m128 qz)
{
    const __m128 zero = _mm_setzero_ps();
    const __m128 q[3] = {qx, qy, qz};
    __m128 sum = zero;
    for (int k = 0; k < 3; ++k) {
        const __m128 below = _mm_sub_ps(_mm_load_ps(lo[k]), q[k]);
        const __m128 above = _mm_sub_ps(q[k], _mm_load_ps(hi[k]));
        const __m128 g = _mm_max_ps(_mm_max_ps(below, above), zero);
        sum = _mm_add_ps(sum, _mm_mul_ps(g, g));
    }
    return sum;
}
#else
inline void box_distances(const float (&lo)[3][4], const float (&hi)[3][4], const float* q,
                          float* out)
{
    for (int i = 0; i < 4; ++i) {
        float sum = 0;
        for (int k = 0; k < 3; ++k) {
            const float below = lo[k][i] - q[k], above = q[k] - hi[k][i];
            float g = below > above ? below : above;
            g = g > 0 ? g : 0.0f;
            sum += g * g;
        }
        out[i] = sum;
    }
}
#endif

//! A range of prims [begin, end) that becomes binary node `node`, with the bounds of its prim
//! boxes and centroids (lo + hi) when the parent's bins already gave them (`known`).
struct BuildTask
{
    std::uint32_t node, begin, end, depth;
    bool known = false;
    FBox box{};
    FBox centroids{};
};

//! The SAH bins of one range: box, centroid (lo + hi) bounds and count per bin.
struct Bins
{
    FBox box[sah_bins], centroids[sah_bins];
    std::uint32_t count[sah_bins] = {};
    void merge(const Bins& o)
    {
        for (int b = 0; b < sah_bins; ++b) {
            box[b].grow(o.box[b]);
            centroids[b].grow(o.centroids[b]);
            count[b] += o.count[b];
        }
    }
};

//! Ranges of at least `parallel_range` prims are binned and partitioned in fixed pieces of
//! `piece` prims on several threads. Binning is min, max and counts, and a partition's sides
//! are sets, so the tree does not depend on how the pieces are spread over threads.
constexpr std::uint32_t parallel_range = 1u << 17;
constexpr std::uint32_t piece = 1u << 15;

template <class BinOf>
void bin_prims(const Prim* prims, std::uint32_t begin, std::uint32_t end, const BinOf& bin_of,
               Bins& out)
{
    for (std::uint32_t i = begin; i < end; ++i) {
        const Prim& p = prims[i];
        const F4 lo = p.lo4(), hi = p.hi4(), c = lo + hi;
        const int b = bin_of(p);
        out.box[b].grow(lo, hi);
        out.centroids[b].grow(c, c);
        ++out.count[b];
    }
}

//! Partitions prims[begin, end) by pred and returns the first prim of the second side. Long
//! ranges are partitioned piece by piece in parallel, then each piece's first side is swapped
//! into place ([L R][L' R'] -> [L L' R' R]: min(|R|, |L'|) swaps).
template <class Pred>
std::uint32_t partition_prims(Prim* prims, std::uint32_t begin, std::uint32_t end, const Pred& pred,
                              int threads)
{
    if (end - begin < parallel_range) {
        return static_cast<std::uint32_t>(std::partition(prims + begin, prims + end, pred) - prims);
    }
    const std::uint32_t pieces = (end - begin + piece - 1) / piece;
    std::vector<std::uint32_t> mids(pieces);
    parallel_for(
        pieces, threads,
        [&](std::size_t b, std::size_t e) {
            for (std::size_t k = b; k < e; ++k) {
                const std::uint32_t pb = begin + static_cast<std::uint32_t>(k) * piece;
                const std::uint32_t pe = std::min(end, pb + piece);
                mids[k] = static_cast<std::uint32_t>(std::partition(prims + pb, prims + pe, pred) -
                                                     prims);
            }
        },
        1);
    std::uint32_t mid = mids[0];
    for (std::uint32_t k = 1; k < pieces; ++k) {
        const std::uint32_t pb = begin + k * piece;
        const std::uint32_t n_swap = std::min(pb - mid, mids[k] - pb);
        Prim* const from = prims + mid;
        Prim* const to = prims + mids[k] - n_swap;
        parallel_for(
            n_swap, n_swap >= piece ? threads : 1,
            [&](std::size_t b, std::size_t e) { std::swap_ranges(from + b, from + e, to + b); },
            piece);
        mid += mids[k] - pb;
    }
    return mid;
}

//! \brief Splits prims[root.begin, root.end) into the binary SAH tree below bin[root.node]
//! (which must exist), appending nodes to `bin`. With `deferred`, ranges of at most `defer`
//! prims are not split but listed there, in a fixed order, for the caller.
template <class Node>
void build_binary(std::vector<Prim>& prims, std::vector<Node>& bin, BuildTask root,
                  std::uint32_t leaf_size, std::uint32_t defer, std::vector<BuildTask>* deferred,
                  int threads)
{
    auto allocate_pair = [&] {
        const auto index = static_cast<std::uint32_t>(bin.size());
        bin.emplace_back();
        bin.emplace_back();
        return index;
    };
    std::vector<BuildTask> stack{root};
    while (!stack.empty()) {
        const BuildTask t = stack.back();
        stack.pop_back();
        if (deferred && t.end - t.begin <= defer) {
            deferred->push_back(t);
            continue;
        }
        // One pass less per level: a child's bounds are the union of its parent's bins.
        FBox box = t.box, cbox = t.centroids;
        if (!t.known) {
            for (std::uint32_t i = t.begin; i < t.end; ++i) {
                const F4 lo = prims[i].lo4(), hi = prims[i].hi4(), c = lo + hi;
                box.grow(lo, hi);
                cbox.grow(c, c);
            }
        }
        for (int k = 0; k < 3; ++k) {
            bin[t.node].lo[k] = box.lo[k];
            bin[t.node].hi[k] = box.hi[k];
        }
        const std::uint32_t n = t.end - t.begin;
        if (n <= leaf_size) {
            bin[t.node].first = t.begin;
            bin[t.node].count = n;
            continue;
        }
        // Binned SAH over the centroid box's widest axis.
        int axis = 0;
        const float extent[3] = {cbox.hi[0] - cbox.lo[0], cbox.hi[1] - cbox.lo[1],
                                 cbox.hi[2] - cbox.lo[2]};
        if (extent[1] > extent[axis]) {
            axis = 1;
        }
        if (extent[2] > extent[axis]) {
            axis = 2;
        }
        std::uint32_t mid = t.begin + n / 2;
        bool median = false;
        // Past depth 48 splits are medians, so the tree stays under ~90 levels whatever the
        // input (the query stack holds 256).
        if (extent[axis] > 0 && t.depth < 48) {
            const float lo_axis = cbox.lo[axis];
            const float scale = sah_bins / extent[axis];
            auto bin_of = [&](const Prim& p) {
                return std::min(sah_bins - 1,
                                static_cast<int>((p.centroid2(axis) - lo_axis) * scale));
            };
            Bins bins;
            if (n >= parallel_range) {
                const std::uint32_t pieces = (n + piece - 1) / piece;
                std::vector<Bins> part(pieces);
                parallel_for(
                    pieces, threads,
                    [&](std::size_t b, std::size_t e) {
                        for (std::size_t k = b; k < e; ++k) {
                            const std::uint32_t pb =
                                t.begin + static_cast<std::uint32_t>(k) * piece;
                            bin_prims(prims.data(), pb, std::min(t.end, pb + piece), bin_of,
                                      part[k]);
                        }
                    },
                    1);
                for (const Bins& b : part) {
                    bins.merge(b);
                }
            } else {
                bin_prims(prims.data(), t.begin, t.end, bin_of, bins);
            }
            double right_area[sah_bins];
            std::uint32_t right_count[sah_bins];
            FBox acc;
            std::uint32_t cnt = 0;
            for (int b = sah_bins - 1; b > 0; --b) {
                acc.grow(bins.box[b]);
                cnt += bins.count[b];
                right_area[b] = acc.half_area();
                right_count[b] = cnt;
            }
            FBox left;
            std::uint32_t lcount = 0;
            double best = HUGE_VAL;
            int best_split = -1;
            for (int b = 1; b < sah_bins; ++b) {
                left.grow(bins.box[b - 1]);
                lcount += bins.count[b - 1];
                if (lcount == 0 || right_count[b] == 0) {
                    continue;
                }
                const double cost = left.half_area() * lcount + right_area[b] * right_count[b];
                if (cost < best) {
                    best = cost;
                    best_split = b;
                }
            }
            if (best_split > 0 && best < HUGE_VAL) {
                mid = partition_prims(
                    prims.data(), t.begin, t.end,
                    [&](const Prim& p) { return bin_of(p) < best_split; }, threads);
                BuildTask left_task{0, t.begin, mid, t.depth + 1, true};
                BuildTask right_task{0, mid, t.end, t.depth + 1, true};
                for (int b = 0; b < sah_bins; ++b) {
                    BuildTask& side = b < best_split ? left_task : right_task;
                    side.box.grow(bins.box[b]);
                    side.centroids.grow(bins.centroids[b]);
                }
                const std::uint32_t left_index = allocate_pair();
                bin[t.node].first = left_index;
                bin[t.node].count = 0;
                left_task.node = left_index;
                right_task.node = left_index + 1;
                stack.push_back(right_task);
                stack.push_back(left_task);
                continue;
            } else {
                median = true;
            }
        } else {
            median = true;
        }
        if (median) {
            std::nth_element(prims.begin() + t.begin, prims.begin() + mid, prims.begin() + t.end,
                             [&](const Prim& a, const Prim& b) {
                                 const float ca = a.centroid2(axis), cb = b.centroid2(axis);
                                 return ca < cb || (ca == cb && a.face < b.face);
                             });
        }
        const std::uint32_t left_index = allocate_pair();
        bin[t.node].first = left_index;
        bin[t.node].count = 0;
        stack.push_back({left_index + 1, mid, t.end, t.depth + 1});
        stack.push_back({left_index, t.begin, mid, t.depth + 1});
    }
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh, int threads, int leaf_size) : mesh_(&mesh)
{
    if (leaf_size < 1 || leaf_size > 7) {
        throw InvalidInputError("spatial index: leaf size " + std::to_string(leaf_size) +
                                " is outside 1-7");
    }
    const auto leaf = static_cast<std::uint32_t>(leaf_size);
    const std::size_t nf = mesh.n_faces();
    if (nf == 0) {
        throw InvalidInputError("spatial index: the mesh has no faces");
    }
    if (nf >= max_faces) {
        throw InvalidInputError("spatial index: " + std::to_string(nf) +
                                " faces; at most 2^29 - 1 are supported");
    }
    std::vector<Prim> prims(nf);
    std::mutex magnitude_mutex;
    parallel_for(
        nf, threads,
        [&](std::size_t begin, std::size_t end) {
            double magnitude = 0;
            for (std::size_t f = begin; f < end; ++f) {
                const Face& t = mesh.faces[f];
                const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]],
                           &c = mesh.positions[t[2]];
                const Vec3 lo{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}),
                              std::min({a.z, b.z, c.z})};
                const Vec3 hi{std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}),
                              std::max({a.z, b.z, c.z})};
                magnitude = std::max({magnitude, -lo.x, -lo.y, -lo.z, hi.x, hi.y, hi.z});
                const F4 l = round_outward(lo.x, lo.y, lo.z, false);
                const F4 h = round_outward(hi.x, hi.y, hi.z, true);
                Prim& p = prims[f];
                std::memcpy(p.lo, &l, sizeof p.lo);
                p.face = static_cast<std::uint32_t>(f);
                std::memcpy(p.hi, &h, sizeof h);
            }
            const std::lock_guard<std::mutex> lock(magnitude_mutex);
            magnitude_ = std::max(magnitude_, magnitude);
        },
        4096);
    // A binary SAH tree first, then collapsed into 4-wide nodes. The top levels are split here
    // (long ranges binned and partitioned in parallel pieces); ranges below `defer` faces
    // become subtrees built in parallel into their own node arrays and appended in a fixed
    // order, so the tree is the same at any thread count. (Writing the subtrees in place into
    // worst-case-sized slots of one array was tried: with huge pages every sparsely used slot
    // range became resident, +22 MB on a 1M-face mesh.)
    const auto defer = static_cast<std::uint32_t>(std::max<std::size_t>(nf / 64, 8192));
    std::vector<BinaryNode> bin;
    bin.reserve(4 * (nf / defer + 1) + 3);
    bin.emplace_back();
    std::vector<BuildTask> subtrees;
    build_binary(prims, bin, {0, 0, static_cast<std::uint32_t>(nf), 0}, leaf, defer, &subtrees,
                 threads);
    std::vector<std::vector<BinaryNode>> local(subtrees.size());
    parallel_for(
        subtrees.size(), threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                // A binary SAH tree with leaves of at most `leaf` faces has about 2.2/leaf
                // nodes per face (measured: 1.09-1.18 at 2, 0.59-0.63 at 4): reserved with
                // room, so that the array does not double (and hold both copies) as it grows.
                const std::size_t n = subtrees[i].end - subtrees[i].begin;
                local[i].reserve(std::min(2 * n, n * 13 / (5 * leaf)) + 16);
                local[i].emplace_back();
                BuildTask task = subtrees[i];
                task.node = 0;
                build_binary(prims, local[i], task, leaf, 0, nullptr, 1);
            }
        },
        1);
    // The primitives' order is all the leaves need from them now: kept (4 bytes per face) and
    // the primitives freed before the binary nodes are merged and collapsed, so that the build
    // never holds primitives, two copies of the binary nodes and the leaf faces at once.
    std::vector<std::uint32_t> order(nf);
    parallel_for(
        nf, threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                order[i] = prims[i].face;
            }
        },
        1 << 16);
    std::vector<Prim>().swap(prims);
    std::size_t total = bin.size();
    for (const auto& l : local) {
        total += l.size() - 1;
    }
    bin.reserve(total);
    for (std::size_t i = 0; i < subtrees.size(); ++i) {
        // Local node j > 0 goes to bin[offset + j]; the local root replaces the placeholder.
        const auto offset = static_cast<std::uint32_t>(bin.size() - 1);
        for (BinaryNode& n : local[i]) {
            if (n.count == 0) {
                n.first += offset;
            }
        }
        bin[subtrees[i].node] = local[i][0];
        bin.insert(bin.end(), local[i].begin() + 1, local[i].end());
        std::vector<BinaryNode>().swap(local[i]);
    }
    nodes_.reserve(nf / (leaf + 2) + 1);
    collapse(bin, 0);
    std::vector<BinaryNode>().swap(bin);
    leaf_faces_.resize(nf);
    parallel_for(
        nf, threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const Face& f = mesh.faces[order[i]];
                const bool regular =
                    is_regular(mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]]);
                leaf_faces_[i] = {f, order[i] | (regular ? regular_bit : 0u)};
            }
        },
        4096);
}

std::uint32_t TriangleBvh::collapse(const std::vector<BinaryNode>& bin, std::uint32_t b)
{
    // The up to four grandchildren that replace a binary node: open the largest internal child
    // (by surface area) until there are four (Wald et al. 2008, "Getting rid of packets").
    std::uint32_t kids[4];
    int n = 0;
    if (bin[b].count > 0) {
        kids[n++] = b;  // a leaf root
    } else {
        kids[n++] = bin[b].first;
        kids[n++] = bin[b].first + 1;
    }
    while (n < 4) {
        int open = -1;
        double best = -1;
        for (int i = 0; i < n; ++i) {
            if (bin[kids[i]].count == 0 && bin[kids[i]].half_area() > best) {
                best = bin[kids[i]].half_area();
                open = i;
            }
        }
        if (open < 0) {
            break;
        }
        const std::uint32_t first = bin[kids[open]].first;
        kids[open] = first;
        kids[n++] = first + 1;
    }
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_[index].valid = 0;
    for (int i = 0; i < 4; ++i) {
        Node& node = nodes_[index];
        if (i >= n) {
            for (int k = 0; k < 3; ++k) {
                node.lo[k][i] = HUGE_VALF;
                node.hi[k][i] = -HUGE_VALF;
            }
            node.child[i] = 0;
            continue;
        }
        const BinaryNode& c = bin[kids[i]];
        for (int k = 0; k < 3; ++k) {
            node.lo[k][i] = c.lo[k];
            node.hi[k][i] = c.hi[k];
        }
        node.valid |= static_cast<std::uint8_t>(1u << i);
        node.child[i] = c.count > 0 ? c.first * 8 + c.count : 0;
    }
    for (int i = 0; i < n; ++i) {
        if (bin[kids[i]].count == 0) {
            const std::uint32_t child = collapse(bin, kids[i]);
            nodes_[index].child[i] = child * 8;  // nodes_ may have moved: index again
        }
    }
    return index;
}

TriangleBvh::~TriangleBvh() = default;
TriangleBvh::TriangleBvh(TriangleBvh&&) noexcept = default;
TriangleBvh& TriangleBvh::operator=(TriangleBvh&&) noexcept = default;

std::size_t TriangleBvh::memory_bytes() const
{
    return nodes_.capacity() * sizeof(Node) + leaf_faces_.capacity() * sizeof(LeafFace);
}

template <class Accept>
ClosestPoint TriangleBvh::query(const Vec3& p, double max_distance, const Accept& accept,
                                std::uint32_t hint) const
{
    ClosestPoint best;
    double best2 = max_distance < HUGE_VAL ? max_distance * max_distance : HUGE_VAL;
    const auto& pos = mesh_->positions;
    // The float box distances are pruned against (best + δ)² only: δ covers rounding the query
    // to float (2^-24 of its magnitude per axis), the float subtractions (2^-24 of the largest
    // coordinate) and the float squares and sum (a few 2^-24 relative), with room to spare. So a
    // box is skipped only when its exact distance is above the best distance, and the answer is
    // the one an exact double-precision traversal gives.
    const double scale =
        std::max({magnitude_, std::abs(p.x), std::abs(p.y), std::abs(p.z)}) * 0x1p-19;
    auto limit_of = [&](double b2) {
        if (!(b2 < HUGE_VAL)) {
            return HUGE_VALF;
        }
        const double b = std::sqrt(b2);
        const double l = (b + scale + b * 0x1p-19);
        return static_cast<float>(l * l * (1 + 0x1p-19));
    };
    // `tagged`: the face, with regular_bit set where the build found the triangle regular (its
    // closest point then skips that test).
    auto test_face = [&](const Face& v, std::uint32_t tagged) {
        const std::uint32_t face = tagged & ~regular_bit;
        if (!accept(face)) {
            return;
        }
        const Vec3 &a = pos[v[0]], &b = pos[v[1]], &t = pos[v[2]];
        // No box test of the triangle itself first: of the faces in leaves the walk reaches,
        // 4 in 5 pass it (leaves of 2 on a 1M / 100k pair), so it cost more than it saved
        // (4-7% of the query time, leaves of 2 and 4).
        ClosestPoint c = (tagged & regular_bit) != 0 ? closest_on_regular(p, a, b, t)
                                                     : closest_on_triangle(p, a, b, t);
        const double d2 = c.distance * c.distance;
        // Ties go to the lowest face index, so the answer does not depend on the visiting
        // order (nor on the hint).
        if (d2 < best2 || (d2 == best2 && face < best.face)) {
            best2 = d2;
            best = c;
            best.face = face;
        }
    };
    if (hint != no_face) {
        test_face(mesh_->faces[hint], hint);
    }
    float limit = limit_of(best2);
    const float q[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
#if defined(__SSE2__)
    const __m128 qx = _mm_set1_ps(q[0]), qy = _mm_set1_ps(q[1]), qz = _mm_set1_ps(q[2]);
#endif
    // Children still to visit, each with the squared float distance of its box: 8 bytes, so a
    // pop is one load. A reference is a node index · 8 or a leaf (see Node).
    struct Entry
    {
        float d2;
        std::uint32_t ref;
    };
    constexpr int stack_size = 256;
    Entry stack[stack_size];
    int top = 0;
    std::uint32_t ref = 0;  // the root
    for (;;) {
        if ((ref & 7) != 0) {
            const std::uint32_t first = ref >> 3, end = first + (ref & 7);
            for (std::uint32_t i = first; i < end; ++i) {
                // The hint was tested first; its leaf is usually among the first reached.
                if ((leaf_faces_[i].face & ~regular_bit) != hint) {
                    test_face(leaf_faces_[i].v, leaf_faces_[i].face);
                }
            }
            limit = limit_of(best2);
        } else {
            const Node& node = nodes_[ref >> 3];
            alignas(16) float d2[4];
#if defined(__SSE2__)
            const __m128 sum = box_distances(node.lo, node.hi, qx, qy, qz);
            _mm_store_ps(d2, sum);
            unsigned hits =
                static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(sum, _mm_set1_ps(limit))));
#else
            box_distances(node.lo, node.hi, q, d2);
            unsigned hits = 0;
            for (int i = 0; i < 4; ++i) {
                hits |= (d2[i] <= limit ? 1u : 0u) << i;
            }
#endif
            hits &= node.valid;
            if (hits != 0) {
                // Visit the nearest child next; the others wait on the stack.
                int nearest = __builtin_ctz(hits);
                for (unsigned h = hits & (hits - 1); h != 0; h &= h - 1) {
                    const int i = __builtin_ctz(h);
                    if (d2[i] < d2[nearest]) {
                        nearest = i;
                    }
                }
                if (top + 4 > stack_size) {
                    throw Error("spatial index: tree too deep");
                }
                for (unsigned h = hits & ~(1u << nearest); h != 0; h &= h - 1) {
                    const int i = __builtin_ctz(h);
                    stack[top++] = {d2[i], node.child[i]};
                }
                ref = node.child[nearest];
                continue;
            }
        }
        // Next: the most recently pushed child still within the (possibly shrunk) limit.
        for (;;) {
            if (top == 0) {
                return best;
            }
            const Entry e = stack[--top];
            if (e.d2 <= limit) {
                ref = e.ref;
                break;
            }
        }
    }
}

ClosestPoint TriangleBvh::closest(const Vec3& p, double max_distance) const
{
    return query(
        p, max_distance, [](std::uint32_t) { return true; }, no_face);
}

ClosestPoint TriangleBvh::closest_from(const Vec3& p, std::uint32_t hint) const
{
    if (hint != no_face && hint >= leaf_faces_.size()) {
        throw InvalidInputError("spatial index: hint face " + std::to_string(hint) +
                                " is not a face of the mesh");
    }
    return query(
        p, HUGE_VAL, [](std::uint32_t) { return true; }, hint);
}

ClosestPoint TriangleBvh::closest_if(const Vec3& p,
                                     const std::function<bool(std::uint32_t)>& accept,
                                     double max_distance) const
{
    return query(p, max_distance, accept, no_face);
}

ClosestPoints TriangleBvh::closest_all(std::span<const Vec3> points, int threads,
                                       Progress& progress) const
{
    ClosestPoints out(points.size());
    closest_all(points, out, threads, progress);
    return out;
}

void TriangleBvh::closest_all(std::span<const Vec3> points, std::span<ClosestPoint> out,
                              int threads, Progress& progress) const
{
    if (out.size() != points.size()) {
        throw InvalidInputError("closest points: " + std::to_string(out.size()) + " results for " +
                                std::to_string(points.size()) + " queries");
    }
    // Chunks of 4096 queries: coarse enough to keep progress and cancellation cheap.
    parallel_chunks(points.size(), 4096, threads, progress, "closest points",
                    [&](std::size_t begin, std::size_t end) {
                        // Each query starts from the face of the query before it: neighbouring
                        // vertices are neighbours in space, so that face's distance is a tight
                        // bound from the start. The answer does not depend on it (ties go to
                        // the lowest face index).
                        std::uint32_t hint = no_face;
                        for (std::size_t i = begin; i < end; ++i) {
                            out[i] = query(
                                points[i], HUGE_VAL, [](std::uint32_t) { return true; }, hint);
                            hint = out[i].face;
                        }
                    });
    progress.check(1.0, "closest points");
}

}  // namespace meshdiff
