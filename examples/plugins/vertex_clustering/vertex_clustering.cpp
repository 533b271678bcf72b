// SPDX-License-Identifier: MIT
#include "vertex_clustering.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <set>
#include <unordered_map>

namespace vertex_clustering {

using meshdiff::Face;
using meshdiff::Vec3;

meshdiff::SimplifyResult cluster(const meshdiff::TriangleMesh& input, double cell,
                                 meshdiff::Progress& progress)
{
    const meshdiff::Aabb box = meshdiff::bounding_box(input);
    // The cell of a point: three signed cell indices (a cell a millionth of the box still has
    // exact indices; 64 bits hold any finite ratio check_mesh admits).
    using Cell = std::array<std::int64_t, 3>;
    struct CellHash
    {
        std::size_t operator()(const Cell& c) const
        {
            return static_cast<std::size_t>(
                static_cast<std::uint64_t>(c[0]) * 0x9e3779b97f4a7c15ULL ^
                static_cast<std::uint64_t>(c[1]) * 0xc2b2ae3d27d4eb4fULL ^
                static_cast<std::uint64_t>(c[2]) * 0x165667b19e3779f9ULL);
        }
    };
    auto key = [&](const Vec3& p) {
        return Cell{static_cast<std::int64_t>(std::floor((p.x - box.min.x) / cell)),
                    static_cast<std::int64_t>(std::floor((p.y - box.min.y) / cell)),
                    static_cast<std::int64_t>(std::floor((p.z - box.min.z) / cell))};
    };
    // Only referenced vertices take part: an unreferenced one would add an isolated output vertex.
    std::vector<char> used(input.n_vertices(), 0);
    for (const Face& f : input.faces) {
        for (std::uint32_t v : f) {
            used[v] = 1;
        }
    }
    std::unordered_map<Cell, std::uint32_t, CellHash> cell_index;
    std::vector<std::uint32_t> vertex_cell(input.n_vertices(), 0);
    meshdiff::SimplifyResult r;
    std::vector<double> count;
    for (std::uint32_t v = 0; v < input.n_vertices(); ++v) {
        if (!used[v]) {
            continue;
        }
        const auto [it, fresh] =
            cell_index.emplace(key(input.positions[v]), static_cast<std::uint32_t>(count.size()));
        if (fresh) {
            count.push_back(0);
            r.mesh.positions.push_back({0, 0, 0});
            r.vertex_origin.push_back(v);  // the cell's first vertex, in input order
        }
        vertex_cell[v] = it->second;
        r.mesh.positions[it->second] = r.mesh.positions[it->second] + input.positions[v];
        count[it->second] += 1;
        if (v % 65536 == 0) {
            progress.check(0.5 * v / static_cast<double>(input.n_vertices()), "vertex clustering");
        }
    }
    for (std::size_t c = 0; c < count.size(); ++c) {
        r.mesh.positions[c] = (1.0 / count[c]) * r.mesh.positions[c];
    }
    for (std::uint32_t v = 0; v < input.n_vertices(); ++v) {
        if (used[v]) {
            r.reported_error = std::max(
                r.reported_error, norm(input.positions[v] - r.mesh.positions[vertex_cell[v]]));
        }
    }
    // Faces of three distinct cells, each once (two input faces can land on one cell triple).
    std::set<std::array<std::uint32_t, 3>> seen;
    for (const Face& f : input.faces) {
        const Face t{vertex_cell[f[0]], vertex_cell[f[1]], vertex_cell[f[2]]};
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            continue;
        }
        // The same triangle with either orientation is one: keyed by the sorted triple.
        std::array<std::uint32_t, 3> s{t[0], t[1], t[2]};
        std::sort(s.begin(), s.end());
        if (seen.insert(s).second) {
            r.mesh.faces.push_back(t);
        }
    }
    // Vertices no face uses any more are dropped, keeping the order of the others.
    std::vector<std::uint32_t> remap(r.mesh.n_vertices(), UINT32_MAX);
    for (const Face& f : r.mesh.faces) {
        for (std::uint32_t v : f) {
            remap[v] = 0;
        }
    }
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < remap.size(); ++v) {
        if (remap[v] == 0) {
            r.mesh.positions[next] = r.mesh.positions[v];
            r.vertex_origin[next] = r.vertex_origin[v];
            remap[v] = next++;
        }
    }
    r.mesh.positions.resize(next);
    r.vertex_origin.resize(next);
    for (Face& f : r.mesh.faces) {
        for (std::uint32_t& v : f) {
            v = remap[v];
        }
    }
    progress.check(1.0, "vertex clustering");
    return r;
}

meshdiff::SimplifyResult simplify_to_faces(const meshdiff::TriangleMesh& input,
                                           std::size_t target_faces, meshdiff::Progress& progress)
{
    const double diag = meshdiff::bounding_box(input).diagonal();
    double lo = std::log(diag * 1e-7), hi = std::log(diag);  // fine: all faces; coarse: none
    meshdiff::SimplifyResult best;
    double best_miss = INFINITY;
    for (int step = 0; step < 40; ++step) {
        const double mid = 0.5 * (lo + hi);
        meshdiff::SimplifyResult r = cluster(input, std::exp(mid), meshdiff::Progress::none());
        const double faces = static_cast<double>(r.mesh.n_faces());
        const double miss = std::abs(faces - static_cast<double>(target_faces));
        if (miss < best_miss && !r.mesh.faces.empty()) {
            best_miss = miss;
            best = std::move(r);
        }
        (faces > static_cast<double>(target_faces) ? lo : hi) = mid;
        progress.check((step + 1) / 40.0, "vertex clustering");
    }
    if (best.mesh.n_faces() != target_faces) {
        best.warnings.push_back("target " + std::to_string(target_faces) +
                                " faces: " + std::to_string(best.mesh.n_faces()) +
                                " is the nearest count a uniform grid gives");
    }
    return best;
}

}  // namespace vertex_clustering
