// SPDX-License-Identifier: MIT
#include "dynamic_mesh.h"

#include <algorithm>
#include <utility>

namespace meshdiff::bounded {

DynamicMesh::DynamicMesh(const TriangleMesh& input)
    : input_(&input),
      faces_(input.faces),
      alive_(input.n_faces(), 1),
      star_(input.n_vertices()),
      state_(input.n_vertices(), interior),
      face_count_(input.n_faces())
{
    std::vector<std::uint32_t> degree(input.n_vertices(), 0);
    for (const Face& f : faces_)
        for (std::uint32_t v : f) ++degree[v];
    for (std::size_t v = 0; v < star_.size(); ++v) star_[v].reserve(degree[v]);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
        const Face& t = faces_[f];
        // A face with a repeated corner is entered once per distinct corner.
        for (int k = 0; k < 3; ++k) {
            if (k > 0 && t[k] == t[0])
                continue;
            if (k > 1 && t[k] == t[1])
                continue;
            star_[t[k]].push_back(static_cast<std::uint32_t>(f));
        }
    }
    classify();
}

void DynamicMesh::classify()
{
    // Per vertex v: for each face (v, a, b) in counter-clockwise order, a is reached along an
    // outgoing edge and b along an incoming one. A manifold, consistently oriented star has each
    // neighbour at most once per direction, and its faces form one fan (closed, or open with two
    // boundary neighbours).
    std::vector<std::pair<std::uint32_t, int>> ends;
    std::vector<std::array<std::uint32_t, 2>> fan;  // (a, b) of each face
    for (std::size_t v = 0; v < star_.size(); ++v) {
        if (star_[v].empty()) {
            state_[v] = locked;
            continue;
        }
        bool ok = true;
        ends.clear();
        fan.clear();
        for (std::uint32_t f : star_[v]) {
            const Face& t = faces_[f];
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
                ok = false;
                break;
            }
            const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
            const std::uint32_t a = t[(k + 1) % 3];
            const std::uint32_t b = t[(k + 2) % 3];
            ends.emplace_back(a, 0);
            ends.emplace_back(b, 1);
            fan.push_back({a, b});
        }
        std::size_t boundary_edges = 0;
        if (ok) {
            std::sort(ends.begin(), ends.end());
            for (std::size_t i = 0; i < ends.size();) {
                std::size_t j = i;
                int out = 0, in = 0;
                while (j < ends.size() && ends[j].first == ends[i].first) {
                    (ends[j].second == 0 ? out : in) += 1;
                    ++j;
                }
                if (out > 1 || in > 1)
                    ok = false;
                if (out + in == 1)
                    ++boundary_edges;
                i = j;
            }
        }
        if (ok && boundary_edges != 0 && boundary_edges != 2)
            ok = false;
        if (ok) {
            // Walk the fan from face to face across shared edges (b of one is a of the next).
            std::size_t start = 0;
            if (boundary_edges == 2) {
                for (std::size_t i = 0; i < fan.size(); ++i) {
                    const bool has_before = std::any_of(
                        fan.begin(), fan.end(), [&](const auto& g) { return g[1] == fan[i][0]; });
                    if (!has_before)
                        start = i;
                }
            }
            std::size_t visited = 1;
            std::size_t cur = start;
            while (visited <= fan.size()) {
                std::size_t next = fan.size();
                for (std::size_t i = 0; i < fan.size(); ++i)
                    if (fan[i][0] == fan[cur][1])
                        next = i;
                if (next == fan.size() || next == start)
                    break;
                cur = next;
                ++visited;
            }
            if (visited != fan.size())
                ok = false;
        }
        state_[v] = !ok ? locked : (boundary_edges ? boundary : interior);
    }
}

std::size_t DynamicMesh::locked_vertices() const
{
    std::size_t n = 0;
    for (std::size_t v = 0; v < state_.size(); ++v)
        if (state_[v] == locked && !star_[v].empty())
            ++n;
    return n;
}

void DynamicMesh::neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const
{
    out.clear();
    for (std::uint32_t f : star_[v])
        for (std::uint32_t w : faces_[f])
            if (w != v)
                out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

bool DynamicMesh::plan_collapse(std::uint32_t u, std::uint32_t v, double min_normal_cos,
                                CollapsePlan& plan, const std::vector<std::uint32_t>* ring_u,
                                std::vector<std::uint32_t>* ring_v) const
{
    plan.u = u;
    plan.v = v;
    plan.removed.clear();
    plan.modified.clear();
    plan.new_faces.clear();
    if (u == v || !removable(u) || !removable(v))
        return false;
    for (std::uint32_t f : star_[u]) {
        const Face& t = faces_[f];
        const bool has_v = t[0] == v || t[1] == v || t[2] == v;
        (has_v ? plan.removed : plan.modified).push_back(f);
    }
    const std::size_t shared = plan.removed.size();
    if (shared == 0 || shared > 2 || plan.modified.empty())
        return false;
    // A boundary u may only slide along the boundary; an interior edge has two faces.
    if ((state_[u] == boundary) != (shared == 1))
        return false;

    // Link condition (Dey et al.; Hoppe et al. 1993): the common neighbours of u and v are
    // exactly the corners opposite the edge, else the collapse pinches the surface.
    if (ring_u == nullptr) {
        neighbours(u, scratch_u_);
        ring_u = &scratch_u_;
    }
    const std::vector<std::uint32_t>& nu = *ring_u;
    std::vector<std::uint32_t>& nv = ring_v != nullptr ? *ring_v : scratch_v_;
    neighbours(v, nv);
    std::uint32_t opposite[2] = {u, u};
    for (std::size_t i = 0; i < shared; ++i)
        for (std::uint32_t w : faces_[plan.removed[i]])
            if (w != u && w != v)
                opposite[i] = w;
    std::size_t common = 0;
    for (std::size_t i = 0, j = 0; i < nu.size() && j < nv.size();) {
        if (nu[i] < nv[j]) {
            ++i;
        } else if (nv[j] < nu[i]) {
            ++j;
        } else {
            const std::uint32_t w = nu[i];
            if (w != opposite[0] && w != opposite[1])
                return false;
            ++common;
            ++i;
            ++j;
        }
    }
    if (common != shared)
        return false;

    const double cos_limit = std::max(0.0, min_normal_cos);
    for (std::uint32_t f : plan.modified) {
        Face t = faces_[f];
        for (std::uint32_t& w : t)
            if (w == u)
                w = v;
        // The face (v, a, b) must not exist already (a tetrahedron collapsing onto itself). By
        // the link condition a and b can both be neighbours of v only as the opposite corners.
        int at_opposite = 0;
        for (std::uint32_t w : t)
            if (w != v && (w == opposite[0] || w == opposite[1]))
                ++at_opposite;
        if (at_opposite == 2) {
            for (std::uint32_t g : star_[v]) {
                const Face& s = faces_[g];
                if (std::is_permutation(s.begin(), s.end(), t.begin()))
                    return false;
            }
        }
        const Face& old = faces_[f];
        const Vec3 n_old = triangle_normal(position(old[0]), position(old[1]), position(old[2]));
        const Vec3 n_new = triangle_normal(position(t[0]), position(t[1]), position(t[2]));
        const double l_old = norm(n_old), l_new = norm(n_new);
        const double longest = std::max({squared_norm(position(t[1]) - position(t[0])),
                                         squared_norm(position(t[2]) - position(t[1])),
                                         squared_norm(position(t[0]) - position(t[2]))});
        if (!(l_new > 1e-12 * longest) || !(l_old > 0))
            return false;
        if (!(dot(n_old, n_new) > cos_limit * l_old * l_new))
            return false;
        plan.new_faces.push_back(t);
    }
    return true;
}

void DynamicMesh::apply(const CollapsePlan& plan)
{
    for (std::uint32_t f : plan.removed) {
        alive_[f] = 0;
        --face_count_;
        for (std::uint32_t w : faces_[f]) {
            if (w == plan.u)
                continue;
            auto& s = star_[w];
            const auto it = std::find(s.begin(), s.end(), f);
            if (it != s.end()) {
                *it = s.back();
                s.pop_back();
            }
        }
    }
    for (std::size_t i = 0; i < plan.modified.size(); ++i) {
        faces_[plan.modified[i]] = plan.new_faces[i];
        star_[plan.v].push_back(plan.modified[i]);
    }
    star_[plan.u].clear();
    star_[plan.u].shrink_to_fit();
    state_[plan.u] = removed;
}

TriangleMesh DynamicMesh::extract(std::vector<std::uint32_t>& vertex_origin) const
{
    const TriangleMesh& in = *input_;
    std::vector<std::uint32_t> remap(in.n_vertices(), ~0u);
    for (std::size_t f = 0; f < faces_.size(); ++f)
        if (alive_[f])
            for (std::uint32_t w : faces_[f]) remap[w] = 0;
    TriangleMesh out;
    vertex_origin.clear();
    for (std::size_t v = 0; v < remap.size(); ++v) {
        if (remap[v] == ~0u)
            continue;
        remap[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(in.positions[v]);
        if (!in.normals.empty())
            out.normals.push_back(in.normals[v]);
        if (!in.colors.empty())
            out.colors.push_back(in.colors[v]);
        vertex_origin.push_back(static_cast<std::uint32_t>(v));
    }
    out.faces.reserve(face_count_);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
        if (!alive_[f])
            continue;
        const Face& t = faces_[f];
        out.faces.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    }
    return out;
}

}  // namespace meshdiff::bounded
