// SPDX-License-Identifier: MIT
#include "scene_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace meshdiff::scene {

Matrix4 Matrix4::identity()
{
    Matrix4 r;
    for (int i = 0; i < 4; ++i) {
        r.m[i][i] = 1;
    }
    return r;
}

Matrix4 Matrix4::translation(const Vec3& t)
{
    Matrix4 r = identity();
    r.m[0][3] = t.x;
    r.m[1][3] = t.y;
    r.m[2][3] = t.z;
    return r;
}

Matrix4 Matrix4::scaling(const Vec3& s)
{
    Matrix4 r = identity();
    r.m[0][0] = s.x;
    r.m[1][1] = s.y;
    r.m[2][2] = s.z;
    return r;
}

Matrix4 Matrix4::rotation(const Vec3& axis, double angle)
{
    const double len = norm(axis);
    if (!(len > 0) || angle == 0) {
        return identity();
    }
    // Rodrigues: R = cI + s[k]x + (1 - c) k k^T.
    const Vec3 k = axis / len;
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    Matrix4 r = identity();
    r.m[0][0] = c + t * k.x * k.x;
    r.m[0][1] = t * k.x * k.y - s * k.z;
    r.m[0][2] = t * k.x * k.z + s * k.y;
    r.m[1][0] = t * k.y * k.x + s * k.z;
    r.m[1][1] = c + t * k.y * k.y;
    r.m[1][2] = t * k.y * k.z - s * k.x;
    r.m[2][0] = t * k.z * k.x - s * k.y;
    r.m[2][1] = t * k.z * k.y + s * k.x;
    r.m[2][2] = c + t * k.z * k.z;
    return r;
}

Vec3 Matrix4::apply(const Vec3& p) const
{
    double out[4];
    for (int i = 0; i < 4; ++i) {
        out[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3];
    }
    if (out[3] != 1) {
        return {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
    }
    return {out[0], out[1], out[2]};
}

double Matrix4::determinant3() const
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Matrix4 operator*(const Matrix4& a, const Matrix4& b)
{
    Matrix4 r;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) {
                s += a.m[i][k] * b.m[k][j];
            }
            r.m[i][j] = s;
        }
    }
    return r;
}

Matrix4 transform_matrix(const Vec3& translation, const Vec3& rotation_axis, double rotation_angle,
                         const Vec3& scale, const Vec3& scale_axis, double scale_angle,
                         const Vec3& center)
{
    return Matrix4::translation(translation) * Matrix4::translation(center) *
           Matrix4::rotation(rotation_axis, rotation_angle) *
           Matrix4::rotation(scale_axis, scale_angle) * Matrix4::scaling(scale) *
           Matrix4::rotation(scale_axis, -scale_angle) * Matrix4::translation(-center);
}

Matrix4 rotation_field(const std::string& source, const Node& node, std::string_view name)
{
    const double* r = fixed_numbers(source, node, name, 4);
    return r ? Matrix4::rotation({r[0], r[1], r[2]}, r[3]) : Matrix4::identity();
}

MeshBuilder::MeshBuilder(std::string source, std::size_t input_bytes)
    : source_(std::move(source)),
      budget_(std::max<std::size_t>(input_bytes > std::numeric_limits<std::size_t>::max() / 64
                                        ? std::numeric_limits<std::size_t>::max()
                                        : input_bytes * 64,
                                    std::size_t{1} << 20))
{
}

void MeshBuilder::spend(std::size_t work, std::size_t line)
{
    spent_ += work;
    if (spent_ > budget_) {
        invalid_input(source_, line,
                      "the scene expands (through USE) to more than " + std::to_string(budget_) +
                          " nodes, vertices and triangles, far more than the file holds");
    }
}

void MeshBuilder::visit(const Node& node)
{
    spend(1, node.line);
}

MeshBuilder::Block MeshBuilder::vertices(const Node& coords, const Field* points,
                                         const Matrix4& matrix)
{
    Key key{reinterpret_cast<std::uintptr_t>(&coords), {}};
    static_assert(sizeof(key.bits) == sizeof(matrix.m));
    std::memcpy(key.bits.data(), matrix.m.data(), sizeof(key.bits));
    if (const auto it = blocks_.find(key); it != blocks_.end()) {
        return it->second;
    }
    static const std::vector<double> none;
    const std::vector<double>& xyz = points ? numbers_of(source_, *points) : none;
    if (xyz.size() % 3 != 0) {
        syntax_error(source_, points->line,
                     "the field '" + std::string(points->name) + "' of " +
                         std::string(coords.type) + " holds " + std::to_string(xyz.size()) +
                         " numbers, not a multiple of 3");
    }
    const std::size_t n = xyz.size() / 3;
    const std::size_t line = points ? points->line : coords.line;
    if (mesh_.positions.size() + n > std::numeric_limits<std::uint32_t>::max()) {
        invalid_input(source_, line, "more than 2^32 - 1 vertices");
    }
    spend(n, line);
    const Block block{static_cast<std::uint32_t>(mesh_.positions.size()), n};
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3 p{xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
        if (!is_finite(p)) {
            invalid_input(source_, points->value.line_of(3 * k),
                          "point " + std::to_string(k) + " of " + std::string(coords.type) +
                              " is not finite");
        }
        const Vec3 q = matrix.apply(p);
        if (!is_finite(q)) {
            invalid_input(source_, points->value.line_of(3 * k),
                          "point " + std::to_string(k) + " of " + std::string(coords.type) +
                              " is not finite after its transforms");
        }
        mesh_.positions.push_back(q);
    }
    blocks_.emplace(key, block);
    return block;
}

void MeshBuilder::polygons(const Field& index, const Block& block, bool reverse)
{
    const std::vector<double>& idx = numbers_of(source_, index);
    const Value& v = index.value;
    std::vector<std::uint32_t> poly;
    std::size_t triangles_before = mesh_.faces.size();
    auto close = [&](std::size_t k) {
        if (poly.empty()) {
            return;
        }
        if (poly.size() < 3) {
            invalid_input(
                source_, v.line_of(k == 0 ? 0 : k - 1),
                "polygon " + std::to_string(polygons_) + " (ending at " + std::string(index.name) +
                    " element " + std::to_string(k) + ") has " + std::to_string(poly.size()) +
                    (poly.size() == 1 ? " corner" : " corners") + "; a polygon needs at least 3");
        }
        if (reverse) {
            std::reverse(poly.begin() + 1, poly.end());
        }
        for (std::size_t c = 1; c + 1 < poly.size(); ++c) {
            mesh_.faces.push_back({poly[0], poly[c], poly[c + 1]});
        }
        any_polygon_ = any_polygon_ || poly.size() > 3;
        ++polygons_;
        poly.clear();
    };
    for (std::size_t k = 0; k < idx.size(); ++k) {
        const double x = idx[k];
        if (x != std::floor(x) || std::fabs(x) > 9.0e15) {
            syntax_error(source_, v.line_of(k),
                         std::string(index.name) + " element " + std::to_string(k) +
                             " is not an integer index");
        }
        if (x == -1) {
            close(k);
            continue;
        }
        if (x < 0 || x >= static_cast<double>(block.count)) {
            invalid_input(source_, v.line_of(k),
                          std::string(index.name) + " element " + std::to_string(k) + " is " +
                              std::to_string(static_cast<long long>(x)) + ", but there are " +
                              std::to_string(block.count) + " points");
        }
        poly.push_back(block.first + static_cast<std::uint32_t>(x));
    }
    close(idx.size());
    spend(mesh_.faces.size() - triangles_before, index.line);
}

TriangleMesh MeshBuilder::finish(std::size_t last_line)
{
    if (mesh_.faces.empty()) {
        invalid_input(source_, last_line,
                      "the file has no faces (no IndexedFaceSet with a polygon was found)");
    }
    mesh_.source_polygons = any_polygon_ ? polygons_ : 0;
    return std::move(mesh_);
}

}  // namespace meshdiff::scene
