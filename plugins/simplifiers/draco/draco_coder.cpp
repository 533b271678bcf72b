// SPDX-License-Identifier: MIT
#include "draco_coder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include "meshdiff/errors.h"
#include "meshdiff/point_kd_tree.h"

namespace meshdiff::draco_coder {

namespace {

std::string format_number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// The input as a Draco mesh; `with_ids` adds each point's input index as a generic attribute.
std::unique_ptr<draco::Mesh> to_draco(const TriangleMesh& input, bool with_ids)
{
    auto mesh = std::make_unique<draco::Mesh>();
    const std::size_t n = input.n_vertices();
    mesh->set_num_points(static_cast<std::uint32_t>(n));
    draco::GeometryAttribute pos;
    pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
             sizeof(float) * 3, 0);
    const int pos_id = mesh->AddAttribute(pos, true, static_cast<std::uint32_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = input.positions[i];
        const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                              static_cast<float>(p.z)};
        mesh->attribute(pos_id)->SetAttributeValue(draco::AttributeValueIndex(i), xyz);
    }
    if (with_ids) {
        draco::GeometryAttribute ids;
        ids.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32, false,
                 sizeof(std::uint32_t), 0);
        const int ids_id = mesh->AddAttribute(ids, true, static_cast<std::uint32_t>(n));
        for (std::size_t i = 0; i < n; ++i) {
            const auto v = static_cast<std::uint32_t>(i);
            mesh->attribute(ids_id)->SetAttributeValue(draco::AttributeValueIndex(i), &v);
        }
    }
    for (const Face& f : input.faces) {
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
            continue;
        mesh->AddFace({draco::PointIndex(f[0]), draco::PointIndex(f[1]), draco::PointIndex(f[2])});
    }
    return mesh;
}

draco::EncoderBuffer encode(const draco::Mesh& mesh, const Settings& s)
{
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, s.quantization_bits);
    const int speed = 10 - s.compression_level;
    encoder.SetSpeedOptions(speed, speed);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
    if (!status.ok())
        throw InvalidInputError("Draco could not encode the mesh: " + status.error_msg_string());
    return buffer;
}

std::unique_ptr<draco::Mesh> decode(const draco::EncoderBuffer& encoded)
{
    draco::DecoderBuffer buffer;
    buffer.Init(encoded.data(), encoded.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok())
        throw InvalidInputError("Draco could not decode its own stream: " +
                                decoded.status().error_msg_string());
    return std::move(decoded).value();
}

using Key = std::array<float, 3>;

struct KeyHash
{
    std::size_t operator()(const Key& k) const
    {
        std::uint32_t b[3];
        std::memcpy(b, k.data(), sizeof b);
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t x : b) h = (h ^ x) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};

Key decoded_position(const draco::PointAttribute& att, draco::PointIndex p)
{
    Key k{};
    att.ConvertValue<float, 3>(att.mapped_index(p), k.data());
    return k;
}

// The triangles of a decoded mesh as sorted corner positions, each rotated to start at its
// smallest corner (orientation kept).
std::vector<std::array<Key, 3>> triangle_set(const draco::Mesh& mesh,
                                             const draco::PointAttribute& pos)
{
    std::vector<std::array<Key, 3>> t;
    t.reserve(mesh.num_faces());
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
        const draco::Mesh::Face& face = mesh.face(f);
        std::array<Key, 3> c{decoded_position(pos, face[0]), decoded_position(pos, face[1]),
                             decoded_position(pos, face[2])};
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        t.push_back(c);
    }
    std::sort(t.begin(), t.end());
    return t;
}

// Whether two decoded meshes have the same triangles (as positions), up to point and face order.
bool same_triangles(const draco::Mesh& a, const draco::PointAttribute& a_pos, const draco::Mesh& b,
                    const draco::PointAttribute& b_pos)
{
    return a.num_faces() == b.num_faces() && triangle_set(a, a_pos) == triangle_set(b, b_pos);
}

}  // namespace

double quantization_bound(const TriangleMesh& input, int bits)
{
    if (bits < 1 || bits > 30)
        throw ParamError("quantization_bits: must be in 1..30");
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
                   std::numeric_limits<float>::lowest()};
    double max_abs = 0;
    for (const Vec3& p : input.positions) {
        for (int a = 0; a < 3; ++a) {
            const float c = static_cast<float>(p[a]);
            lo[a] = std::min(lo[a], c);
            hi[a] = std::max(hi[a], c);
            max_abs = std::max(max_abs, std::abs(p[a]));
        }
    }
    double range = 0;
    for (int a = 0; a < 3 && !input.positions.empty(); ++a)
        range = std::max(range, static_cast<double>(hi[a]) - static_cast<double>(lo[a]));
    if (range <= 0)
        range = 1;  // Draco's choice for a zero extent
    const double delta = range / static_cast<double>((std::uint64_t{1} << bits) - 1);
    const double float_slack = 8.0 * std::ldexp(1.0, -24) * (max_abs + range);
    return std::sqrt(3.0) * (0.5 * delta + float_slack);
}

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress)
{
    if (settings.quantization_bits < 1 || settings.quantization_bits > 30)
        throw ParamError("quantization_bits: must be in 1..30");
    if (settings.compression_level < 0 || settings.compression_level > 10)
        throw ParamError("compression_level: must be in 0..10");
    std::size_t repeated = 0;
    for (const Face& f : input.faces) repeated += (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]);
    if (repeated == input.n_faces())
        throw InvalidInputError("no face with three distinct corners for Draco to encode");
    progress.check(0, "draco");

    const draco::EncoderBuffer stream = encode(*to_draco(input, false), settings);
    progress.check(0.3, "draco");
    const draco::EncoderBuffer id_stream = encode(*to_draco(input, true), settings);
    progress.check(0.6, "draco");
    const std::unique_ptr<draco::Mesh> decoded = decode(stream);
    const std::unique_ptr<draco::Mesh> with_ids = decode(id_stream);
    progress.check(0.8, "draco");

    const draco::PointAttribute* id_pos =
        with_ids->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    const draco::PointAttribute* ids =
        with_ids->GetNamedAttribute(draco::GeometryAttribute::GENERIC);
    const draco::PointAttribute* pos =
        decoded->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (id_pos == nullptr || ids == nullptr || pos == nullptr)
        throw InvalidInputError("Draco's decoded stream lacks its position or id attribute");

    SimplifyResult result;
    const bool exact = same_triangles(*decoded, *pos, *with_ids, *id_pos);
    const draco::Mesh& source = exact ? *with_ids : *decoded;
    const draco::PointAttribute& source_pos = exact ? *id_pos : *pos;
    const std::uint32_t n_points = source.num_points();
    result.mesh.positions.reserve(n_points);
    result.vertex_origin.reserve(n_points);
    if (exact) {
        // The id stream decodes to the same triangles: take it, with its exact ids.
        for (draco::PointIndex p(0); p < n_points; ++p) {
            const Key k = decoded_position(source_pos, p);
            result.mesh.positions.push_back({k[0], k[1], k[2]});
            std::uint32_t id = 0;
            ids->ConvertValue<std::uint32_t, 1>(ids->mapped_index(p), &id);
            if (id >= input.n_vertices())
                throw InvalidInputError("Draco's id attribute decoded out of range");
            result.vertex_origin.push_back(id);
        }
    } else {
        // Decoded position -> smallest input index decoded there, from the id stream.
        std::unordered_map<Key, std::uint32_t, KeyHash> origin_at;
        std::vector<Vec3> id_points;
        std::vector<std::uint32_t> id_values;
        for (draco::PointIndex p(0); p < with_ids->num_points(); ++p) {
            const Key k = decoded_position(*id_pos, p);
            std::uint32_t id = 0;
            ids->ConvertValue<std::uint32_t, 1>(ids->mapped_index(p), &id);
            if (id >= input.n_vertices())
                throw InvalidInputError("Draco's id attribute decoded out of range");
            auto [it, inserted] = origin_at.emplace(k, id);
            if (!inserted)
                it->second = std::min(it->second, id);
            id_points.push_back({k[0], k[1], k[2]});
            id_values.push_back(id);
        }
        std::unique_ptr<PointKdTree> nearest;  // only if a point was not decoded identically
        for (draco::PointIndex p(0); p < n_points; ++p) {
            const Key k = decoded_position(source_pos, p);
            const Vec3 v{k[0], k[1], k[2]};
            result.mesh.positions.push_back(v);
            const auto it = origin_at.find(k);
            if (it != origin_at.end()) {
                result.vertex_origin.push_back(it->second);
            } else {
                if (!nearest)
                    nearest = std::make_unique<PointKdTree>(id_points);
                result.vertex_origin.push_back(id_values[nearest->nearest(v)]);
            }
        }
        result.warnings.push_back(
            "vertex_origin matched by decoded position (the id stream decoded to other "
            "triangles): vertices that share a grid point map to the smallest such input index");
    }
    result.mesh.faces.reserve(source.num_faces());
    for (draco::FaceIndex f(0); f < source.num_faces(); ++f) {
        const draco::Mesh::Face& face = source.face(f);
        result.mesh.faces.push_back({face[0].value(), face[1].value(), face[2].value()});
    }
    // Points no face uses (unreferenced input vertices Draco kept) are dropped, order kept.
    constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(n_points, unused);
    for (const Face& f : result.mesh.faces)
        for (std::uint32_t v : f) remap[v] = 0;
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < n_points; ++i) {
        if (remap[i] == unused)
            continue;
        remap[i] = kept;
        result.mesh.positions[kept] = result.mesh.positions[i];
        result.vertex_origin[kept] = result.vertex_origin[i];
        ++kept;
    }
    result.mesh.positions.resize(kept);
    result.vertex_origin.resize(kept);
    for (Face& f : result.mesh.faces)
        for (std::uint32_t& v : f) v = remap[v];
    progress.check(0.95, "draco");

    const double bound = quantization_bound(input, settings.quantization_bits);
    const Aabb box = bounding_box(input);
    const Vec3 extent = box.max - box.min;
    const double range = std::max({extent.x, extent.y, extent.z}) > 0
                             ? std::max({extent.x, extent.y, extent.z})
                             : 1.0;
    const double step =
        range / static_cast<double>((std::uint64_t{1} << settings.quantization_bits) - 1);
    result.reported_error = bound;
    result.compressed_bytes = stream.size();
    const double bytes = static_cast<double>(stream.size());
    result.scalars = {{"compressed_bytes", bytes},
                      {"bits_per_vertex", 8.0 * bytes / static_cast<double>(input.n_vertices())},
                      {"quantization_step", step},
                      {"quantization_bits", static_cast<double>(settings.quantization_bits)}};
    if (repeated > 0) {
        result.warnings.push_back(
            std::to_string(repeated) +
            " faces with a repeated corner dropped (Draco cannot encode them)");
    }
    const std::size_t faces = result.mesh.n_faces();
    const std::size_t target_faces = target.faces_for(input.n_faces());
    if (target.kind != SimplifyTarget::Kind::MaxError && target_faces < faces) {
        result.warnings.push_back("target " + std::to_string(target_faces) +
                                  " faces not reached: Draco does not reduce faces, kept " +
                                  std::to_string(faces));
    } else if (target.kind == SimplifyTarget::Kind::MaxError && bound > target.value) {
        result.warnings.push_back("max error " + format_number(target.value) +
                                  " not guaranteed: the quantization bound at " +
                                  std::to_string(settings.quantization_bits) + " bits is " +
                                  format_number(bound) + "; raise quantization_bits");
    }
    progress.check(1, "draco");
    return result;
}

}  // namespace meshdiff::draco_coder
