// SPDX-License-Identifier: MIT
#include "mean_curvature.h"

#include <limits>
#include <span>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/parallel.h"

namespace meshdiff::curvature {

Normalization normalization_from(std::string_view name)
{
    if (name == "standard") {
        return Normalization::Standard;
    }
    if (name == "paper") {
        return Normalization::Paper;
    }
    throw ParamError("normalization: '" + std::string(name) + "' is not one of standard, paper");
}

namespace {

std::vector<std::uint8_t> flags_of(const MeshNeighbourhood& nb, int threads)
{
    std::vector<std::uint8_t> bits = nb.vertex_flags();
    parallel_for(
        bits.size(), threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t v = begin; v < end; ++v) {
                if (bits[v] & undefined_bits) {
                    continue;
                }
                for (std::uint32_t f : nb.faces_of(v)) {
                    if (nb.face_degenerate(f) && !nb.face_collapsed(f)) {
                        bits[v] |= bit(VertexFlag::DegenerateNeighbour);
                        break;
                    }
                }
            }
        },
        4096);
    return bits;
}

}  // namespace

std::vector<std::uint8_t> mean_curvature_flags(const MeshNeighbourhood& nb)
{
    return flags_of(nb, 1);
}

namespace {

// Standard divides by 4·A/3, the paper by 4A.
double scale_of(Normalization n)
{
    return n == Normalization::Standard ? 0.75 : 0.25;
}

// One pass over the vertices filling out[i] at scales[i]: each value is what a pass at that
// scale alone gives, to the last bit (the scale enters as scale * |sum| / A in both).
void mean_curvature_at(const MeshNeighbourhood& nb, const std::vector<Vec3>& normals, int threads,
                       std::vector<std::uint8_t>* flags_out, std::span<const double> scales,
                       std::span<std::vector<double>> out)
{
    const TriangleMesh& mesh = nb.mesh();
    if (normals.size() != mesh.n_vertices()) {
        throw InvalidInputError("mean curvature: " + std::to_string(normals.size()) +
                                " vertex normals for " + std::to_string(mesh.n_vertices()) +
                                " vertices");
    }
    std::vector<std::uint8_t> flags = flags_of(nb, threads);
    const auto& area = nb.incident_area();
    for (auto& h : out) {
        h.assign(mesh.n_vertices(), 0.0);
    }
    parallel_for(
        mesh.n_vertices(), threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t v = begin; v < end; ++v) {
                if (flags[v] & undefined_bits) {
                    for (auto& h : out) {
                        h[v] = std::numeric_limits<double>::quiet_NaN();
                    }
                    continue;
                }
                // The faces of v in face order: each term is added as a face-by-face pass adds
                // it, so the sum is the same to the last bit.
                Vec3 sum{};
                for (std::uint32_t f : nb.faces_of(v)) {
                    if (nb.face_collapsed(f)) {
                        // A repeated corner: the face's area is zero wherever its vertices move.
                        continue;
                    }
                    const Face& t = mesh.faces[f];
                    const int i = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
                    const int j = (i + 1) % 3, k = (i + 2) % 3;
                    const Vec3* p[3] = {&mesh.positions[t[0]], &mesh.positions[t[1]],
                                        &mesh.positions[t[2]]};
                    // cot γ = (u · w) / |u × w|, and |u × w| is twice the area at every corner.
                    const double twice_area = norm(cross(*p[1] - *p[0], *p[2] - *p[0]));
                    const double cot_j = dot(*p[k] - *p[j], *p[i] - *p[j]) / twice_area;
                    const double cot_k = dot(*p[i] - *p[k], *p[j] - *p[k]) / twice_area;
                    // Edge ij is opposite corner k, edge ik opposite corner j (eq. 4, one face's
                    // share).
                    sum += cot_k * (*p[i] - *p[j]) + cot_j * (*p[i] - *p[k]);
                }
                const bool negative = dot(sum, normals[v]) < 0;
                for (std::size_t s = 0; s < scales.size(); ++s) {
                    const double magnitude = scales[s] * norm(sum) / area[v];
                    out[s][v] = negative ? -magnitude : magnitude;
                }
            }
        },
        1024);
    if (flags_out) {
        *flags_out = std::move(flags);
    }
}

}  // namespace

std::vector<double> mean_curvature(const MeshNeighbourhood& nb, Normalization normalization,
                                   const std::vector<Vec3>& normals, int threads,
                                   std::vector<std::uint8_t>* flags_out)
{
    const double scale[1] = {scale_of(normalization)};
    std::vector<double> h[1];
    mean_curvature_at(nb, normals, threads, flags_out, scale, h);
    return std::move(h[0]);
}

std::pair<std::vector<double>, std::vector<double>> mean_curvature_both(
    const MeshNeighbourhood& nb, const std::vector<Vec3>& normals, int threads,
    std::vector<std::uint8_t>* flags)
{
    const double scales[2] = {scale_of(Normalization::Standard), scale_of(Normalization::Paper)};
    std::vector<double> h[2];
    mean_curvature_at(nb, normals, threads, flags, scales, h);
    return {std::move(h[0]), std::move(h[1])};
}

std::vector<double> mean_curvature(const TriangleMesh& mesh, Normalization normalization,
                                   CurvatureFlags* flags, const std::vector<Vec3>* vertex_normals)
{
    const MeshNeighbourhood nb(mesh);
    std::vector<std::uint8_t> bits;
    std::vector<double> h =
        vertex_normals
            ? mean_curvature(nb, normalization, *vertex_normals, 1, &bits)
            : mean_curvature(nb, normalization, meshdiff::vertex_normals(mesh), 1, &bits);
    if (flags) {
        *flags = CurvatureFlags::from_bits(std::move(bits));
    }
    return h;
}

}  // namespace meshdiff::curvature
