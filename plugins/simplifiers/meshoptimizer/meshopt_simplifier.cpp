// SPDX-License-Identifier: MIT
#include "meshopt_simplifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <meshoptimizer.h>

#include "meshdiff/errors.h"

namespace meshdiff::meshopt {

namespace {

std::string format_number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// Keeps the vertices the index buffer uses, numbered in order of first use.
void compact(const TriangleMesh& input, const std::vector<unsigned>& indices, std::size_t count,
             SimplifyResult& result)
{
    std::vector<std::uint32_t> remap(input.n_vertices(), std::numeric_limits<std::uint32_t>::max());
    result.mesh.faces.reserve(count / 3);
    for (std::size_t i = 0; i + 2 < count; i += 3) {
        Face f;
        for (int k = 0; k < 3; ++k) {
            const unsigned v = indices[i + k];
            if (remap[v] == std::numeric_limits<std::uint32_t>::max()) {
                remap[v] = static_cast<std::uint32_t>(result.mesh.positions.size());
                result.mesh.positions.push_back(input.positions[v]);
                result.vertex_origin.push_back(v);
            }
            f[k] = remap[v];
        }
        result.mesh.faces.push_back(f);
    }
}

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress)
{
    if (input.empty())
        throw InvalidInputError("the input mesh has no faces");
    if (input.n_faces() * 3 > std::numeric_limits<unsigned>::max())
        throw InvalidInputError("meshoptimizer takes at most 2^32 - 1 indices");
    progress.check(0, "meshoptimizer");

    std::vector<float> positions;
    positions.reserve(input.n_vertices() * 3);
    for (const Vec3& p : input.positions) {
        positions.insert(positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y),
                                           static_cast<float>(p.z)});
    }
    std::vector<unsigned> indices;
    indices.reserve(input.n_faces() * 3);
    for (const Face& f : input.faces) indices.insert(indices.end(), {f[0], f[1], f[2]});

    // meshopt_simplifyScale is the extent that meshoptimizer's relative errors refer to.
    const double scale =
        meshopt_simplifyScale(positions.data(), input.n_vertices(), sizeof(float) * 3);
    const std::size_t target_faces = target.faces_for(input.n_faces());
    const bool max_error = target.kind == SimplifyTarget::Kind::MaxError;
    const double relative_limit =
        max_error ? (scale > 0 ? target.value / scale : 0.0) : settings.target_error;

    std::vector<unsigned> out(indices.size());
    float relative_error = 0;
    std::size_t count = 0;
    const std::size_t target_indices = target_faces * 3;
    if (settings.mode == Mode::Simplify) {
        const unsigned options =
            settings.lock_border ? static_cast<unsigned>(meshopt_SimplifyLockBorder) : 0u;
        count = meshopt_simplify(out.data(), indices.data(), indices.size(), positions.data(),
                                 input.n_vertices(), sizeof(float) * 3, target_indices,
                                 static_cast<float>(relative_limit), options, &relative_error);
    } else {
        // note: sloppy picks the finest grid whose result stays under the target and whose cell
        // size is within target_error; the next finer grid jumps above the target, so the result
        // can be several percent below it. With target 0 the error alone picks the grid.
        count = meshopt_simplifySloppy(out.data(), indices.data(), indices.size(), positions.data(),
                                       input.n_vertices(), sizeof(float) * 3, target_indices,
                                       static_cast<float>(relative_limit), &relative_error);
    }
    progress.check(0.9, "meshoptimizer");

    SimplifyResult result;
    compact(input, out, count, result);
    result.reported_error = static_cast<double>(relative_error) * scale;
    result.scalars.emplace_back("relative_error", static_cast<double>(relative_error));
    result.scalars.emplace_back("scale", scale);

    const std::size_t faces = result.mesh.n_faces();
    if (faces == 0) {
        // Sloppy clustering can collapse everything into one cell; keep a usable mesh instead.
        result = SimplifyResult{};
        compact(input, indices, indices.size(), result);
        result.scalars = {{"relative_error", 0.0}, {"scale", scale}};
        result.warnings.push_back("meshoptimizer removed every face (target " +
                                  std::to_string(target_faces) + "); returned the input");
    } else if (!max_error && faces > target_faces + target_faces / 200) {
        result.warnings.push_back("target " + std::to_string(target_faces) +
                                  " faces not reached: " + std::to_string(faces) +
                                  " faces, error " + format_number(result.reported_error) +
                                  " (target_error " + format_number(relative_limit) +
                                  " of the extent)");
    } else if (!max_error && faces + target_faces / 200 < target_faces) {
        result.warnings.push_back("target " + std::to_string(target_faces) + " faces: " +
                                  (settings.mode == Mode::Sloppy
                                       ? "the nearest clustering grid gives "
                                       : "meshopt_simplify went below it to ") +
                                  std::to_string(faces) + " faces");
    } else if (max_error && result.reported_error > target.value) {
        result.warnings.push_back("max error " + format_number(target.value) +
                                  " exceeded: reached " + format_number(result.reported_error) +
                                  " with " + std::to_string(faces) + " faces");
    }
    progress.check(1, "meshoptimizer");
    return result;
}

}  // namespace meshdiff::meshopt
