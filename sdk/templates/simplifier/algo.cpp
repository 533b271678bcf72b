#include "template_name.h"

#include <algorithm>
#include <queue>
#include <tuple>
#include <vector>

namespace template_name {

using meshdiff::Face;
using meshdiff::Vec3;

meshdiff::SimplifyResult simplify(const meshdiff::TriangleMesh& input, std::size_t target_faces,
                                  meshdiff::Progress& progress)
{
    std::vector<Vec3> pos = input.positions;
    std::vector<Face> faces = input.faces;
    std::vector<char> alive(faces.size(), 1);
    std::vector<std::vector<std::uint32_t>> star(pos.size());
    for (std::uint32_t f = 0; f < faces.size(); ++f) {
        for (std::uint32_t v : faces[f]) {
            star[v].push_back(f);
        }
    }
    std::vector<std::uint32_t> merged_into(pos.size());
    std::vector<std::uint32_t> stamp(pos.size(), 0);  // bumped when a vertex moves
    for (std::uint32_t v = 0; v < pos.size(); ++v) {
        merged_into[v] = v;
    }
    // (squared length, a, b, stamp of a, stamp of b): ties broken by index, so the result is
    // the same on every run.
    using Edge = std::tuple<double, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
    std::priority_queue<Edge, std::vector<Edge>, std::greater<>> heap;
    auto push = [&](std::uint32_t a, std::uint32_t b) {
        if (a > b) {
            std::swap(a, b);
        }
        const Vec3 d = pos[a] - pos[b];
        heap.emplace(dot(d, d), a, b, stamp[a], stamp[b]);
    };
    for (const Face& f : faces) {
        for (int k = 0; k < 3; ++k) {
            push(f[k], f[(k + 1) % 3]);
        }
    }
    std::size_t live = faces.size();
    const std::size_t to_remove = live > target_faces ? live - target_faces : 0;
    std::size_t collapses = 0;
    while (live > target_faces && !heap.empty()) {
        const auto [len, a, b, sa, sb] = heap.top();
        heap.pop();
        if (merged_into[a] != a || merged_into[b] != b || stamp[a] != sa || stamp[b] != sb) {
            continue;  // an edge of a vertex that moved or went away
        }
        pos[a] = 0.5 * (pos[a] + pos[b]);
        ++stamp[a];
        merged_into[b] = a;
        for (std::uint32_t f : star[b]) {
            if (!alive[f]) {
                continue;
            }
            Face& t = faces[f];
            for (std::uint32_t& v : t) {
                v = v == b ? a : v;
            }
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
                alive[f] = 0;
                --live;
            } else {
                star[a].push_back(f);
            }
        }
        star[b].clear();
        std::erase_if(star[a], [&](std::uint32_t f) { return !alive[f]; });
        for (std::uint32_t f : star[a]) {
            for (std::uint32_t v : faces[f]) {
                if (v != a) {
                    push(a, v);
                }
            }
        }
        if (++collapses % 1024 == 0) {
            progress.check(static_cast<double>(input.n_faces() - live) /
                               static_cast<double>(std::max<std::size_t>(to_remove, 1)),
                           "template_name");
        }
    }
    // The surviving vertices in input order, and the faces over them.
    meshdiff::SimplifyResult r;
    std::vector<std::uint32_t> index(pos.size(), UINT32_MAX);
    for (std::uint32_t f = 0; f < faces.size(); ++f) {
        if (!alive[f]) {
            continue;
        }
        Face t = faces[f];
        for (std::uint32_t& v : t) {
            if (index[v] == UINT32_MAX) {
                index[v] = static_cast<std::uint32_t>(r.mesh.positions.size());
                r.mesh.positions.push_back(pos[v]);
                r.vertex_origin.push_back(v);
            }
            v = index[v];
        }
        r.mesh.faces.push_back(t);
    }
    if (r.mesh.faces.size() > target_faces) {
        r.warnings.push_back("target " + std::to_string(target_faces) +
                             " not reached: " + std::to_string(r.mesh.faces.size()) + " faces");
    }
    progress.check(1.0, "template_name");
    return r;
}

}  // namespace template_name
