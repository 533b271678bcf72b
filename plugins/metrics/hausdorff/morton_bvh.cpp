// SPDX-License-Identifier: MIT
#include "morton_bvh.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "meshdiff/errors.h"

namespace meshdiff::hausdorff {

namespace {

constexpr std::size_t leaf_size = 4;
constexpr double inf = std::numeric_limits<double>::infinity();

// Spreads the low 21 bits of x to every third bit (for a 63-bit Morton code).
std::uint64_t spread_bits(std::uint64_t x)
{
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
}

// Largest float <= x and smallest float >= x: float boxes that still contain the double ones.
float float_down(double x)
{
    const float f = static_cast<float>(x);
    return static_cast<double>(f) <= x ? f : std::nextafter(f, -HUGE_VALF);
}
float float_up(double x)
{
    const float f = static_cast<float>(x);
    return static_cast<double>(f) >= x ? f : std::nextafter(f, HUGE_VALF);
}

}  // namespace

std::uint64_t morton_code(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a) {
        const double extent = hi[a] - lo[a];
        const double t = extent > 0 ? std::clamp((p[a] - lo[a]) / extent, 0.0, 1.0) : 0.0;
        code |= spread_bits(static_cast<std::uint64_t>(t * 2097151.0)) << a;
    }
    return code;
}

MortonBvh::MortonBvh(const TriangleMesh& mesh) : mesh_(&mesh)
{
    const std::size_t nf = mesh.n_faces();
    if (nf == 0 || nf >= no_face) {
        throw InvalidInputError("hausdorff index: the mesh has no faces or too many");
    }
    auto face_box = [&](std::size_t f, Vec3& lo, Vec3& hi) {
        lo = hi = mesh.positions[mesh.faces[f][0]];
        for (int k = 1; k < 3; ++k) {
            const Vec3& p = mesh.positions[mesh.faces[f][k]];
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], p[a]);
                hi[a] = std::max(hi[a], p[a]);
            }
        }
    };
    // note: every pass below reads the faces in their own order (the order of most files is
    // spatially coherent, so the positions stay in cache); only the leaf boxes are written
    // out of order.
    Vec3 all_lo{inf, inf, inf}, all_hi{-inf, -inf, -inf};
    for (const Vec3& p : mesh.positions) {
        for (int a = 0; a < 3; ++a) {
            all_lo[a] = std::min(all_lo[a], p[a]);
            all_hi[a] = std::max(all_hi[a], p[a]);
        }
    }
    // One 64-bit key per face: 30 bits of Morton code (a 1024^3 grid is fine enough to order
    // faces), then the face id, so one integer sort orders by code and breaks ties by id.
    std::vector<std::uint64_t> keys(nf);
    for (std::size_t f = 0; f < nf; ++f) {
        Vec3 lo, hi;
        face_box(f, lo, hi);
        keys[f] = (morton_code((lo + hi) * 0.5, all_lo, all_hi) >> 33) << 32 | f;
    }
    std::sort(keys.begin(), keys.end());
    order_.resize(nf);
    std::vector<std::uint32_t> rank(nf);
    for (std::size_t i = 0; i < nf; ++i) {
        order_[i] = static_cast<std::uint32_t>(keys[i]);
        rank[order_[i]] = static_cast<std::uint32_t>(i);
    }
    keys = {};

    const std::size_t used_leaves = (nf + leaf_size - 1) / leaf_size;
    leaves_ = 1;
    while (leaves_ < used_leaves) {
        leaves_ *= 2;
    }
    const Box empty{{HUGE_VALF, HUGE_VALF, HUGE_VALF}, {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF}};
    nodes_.assign(2 * leaves_ - 1, empty);
    for (std::size_t f = 0; f < nf; ++f) {
        Vec3 lo, hi;
        face_box(f, lo, hi);
        Box& b = nodes_[leaves_ - 1 + rank[f] / leaf_size];
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = std::min(b.lo[a], float_down(lo[a]));
            b.hi[a] = std::max(b.hi[a], float_up(hi[a]));
        }
    }
    for (std::size_t i = leaves_ - 1; i-- > 0;) {
        const Box& l = nodes_[2 * i + 1];
        const Box& r = nodes_[2 * i + 2];
        for (int a = 0; a < 3; ++a) {
            nodes_[i].lo[a] = std::min(l.lo[a], r.lo[a]);
            nodes_[i].hi[a] = std::max(l.hi[a], r.hi[a]);
        }
    }
}

ClosestPoint MortonBvh::closest(const Vec3& p, double max_distance) const
{
    auto box_distance2 = [&](const Box& b) {
        double d2 = 0;
        for (int a = 0; a < 3; ++a) {
            const double d = std::max(
                {static_cast<double>(b.lo[a]) - p[a], 0.0, p[a] - static_cast<double>(b.hi[a])});
            d2 += d * d;
        }
        return d2;  // an empty box gives inf
    };
    ClosestPoint best;
    double best2 = max_distance < inf ? max_distance * max_distance : inf;
    struct Entry
    {
        std::size_t node;
        double d2;
    };
    // note: the tree is complete, so its depth is log2(leaves) < 64.
    Entry stack[128];
    int top = 0;
    stack[top++] = {0, box_distance2(nodes_[0])};
    while (top > 0) {
        const Entry e = stack[--top];
        if (e.d2 > best2) {
            continue;
        }
        if (e.node >= leaves_ - 1) {
            const std::size_t l = e.node - (leaves_ - 1);
            const std::size_t end = std::min(order_.size(), (l + 1) * leaf_size);
            for (std::size_t i = l * leaf_size; i < end; ++i) {
                const std::uint32_t f = order_[i];
                const Face& t = mesh_->faces[f];
                const ClosestPoint c = closest_point_on_triangle(
                    p, mesh_->positions[t[0]], mesh_->positions[t[1]], mesh_->positions[t[2]]);
                const double d2 = c.distance * c.distance;
                if (d2 < best2 || (d2 == best2 && f < best.face)) {
                    best2 = d2;
                    best = c;
                    best.face = f;
                }
            }
            continue;
        }
        const std::size_t l = 2 * e.node + 1, r = l + 1;
        const double dl = box_distance2(nodes_[l]), dr = box_distance2(nodes_[r]);
        // The farther child first on the stack, so that the nearer one is searched first.
        if (dl <= dr) {
            if (dr <= best2)
                stack[top++] = {r, dr};
            if (dl <= best2)
                stack[top++] = {l, dl};
        } else {
            if (dl <= best2)
                stack[top++] = {l, dl};
            if (dr <= best2)
                stack[top++] = {r, dr};
        }
    }
    return best;
}

std::size_t MortonBvh::memory_bytes() const
{
    return order_.capacity() * sizeof(std::uint32_t) + nodes_.capacity() * sizeof(Box);
}

}  // namespace meshdiff::hausdorff
