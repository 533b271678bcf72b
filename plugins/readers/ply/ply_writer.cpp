// SPDX-License-Identifier: MIT
#include "ply_reader.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/errors.h"
#include "ply_layout.h"

namespace meshdiff::ply {
namespace {

using detail::vertex_role;

//! A property name the reader reads back as the same field: a PLY word, no reserved meaning,
//! not used before in the same element.
std::string property_name(std::string_view name, std::vector<std::string>& used, bool vertex)
{
    std::string word;
    for (char c : name) {
        const auto u = static_cast<unsigned char>(c);
        word += (u <= 32 || u > 126) ? '_' : c;
    }
    if (word.empty()) {
        word = "field";
    }
    auto taken = [&](const std::string& w) {
        const bool reserved =
            vertex ? vertex_role(w).has_value() : (w == "vertex_indices" || w == "vertex_index");
        return reserved || std::find(used.begin(), used.end(), w) != used.end();
    };
    std::string out = word;
    for (int k = 2; taken(out); ++k) {
        out = word + "_" + std::to_string(k);
    }
    used.push_back(out);
    return out;
}

std::uint8_t to_byte(float c)
{
    const float v = std::round(std::min(1.f, std::max(0.f, c)) * 255.f);
    return static_cast<std::uint8_t>(v);
}

//! Stores `v` little endian at `p` and advances it.
template <class T>
void put(char*& p, T v)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
        std::reverse(b, b + sizeof(T));
    }
    std::memcpy(p, b, sizeof(T));
    p += sizeof(T);
}

template <class T>
void append_number(std::string& out, T v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

}  // namespace

void write_ply(const TriangleMesh& mesh, bool binary, ByteSink& sink)
{
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
    if (nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        throw InvalidInputError("PLY writer: " + std::to_string(nv) +
                                " vertices are more than a PLY int index can address");
    }
    const bool normals = !mesh.normals.empty();
    const bool colors = !mesh.colors.empty();

    std::string out = "ply\nformat ";
    out += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
    out += "comment written by meshdiff\n";
    out += "element vertex " + std::to_string(nv) + "\n";
    out += "property double x\nproperty double y\nproperty double z\n";
    if (normals) {
        out += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    if (colors) {
        out +=
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "property uchar alpha\n";
    }
    std::vector<std::string> used;
    for (const NamedField& f : mesh.vertex_fields) {
        out += "property float " + property_name(f.name, used, true) + "\n";
    }
    out += "element face " + std::to_string(nf) + "\n";
    out += "property list uchar int vertex_indices\n";
    used.clear();
    for (const NamedField& f : mesh.face_fields) {
        out += "property float " + property_name(f.name, used, false) + "\n";
    }
    out += "end_header\n";
    sink.append(out);
    out.clear();
    // The body in pieces of about 1 MiB: the file is never whole in memory.
    constexpr std::size_t piece = std::size_t{1} << 20;

    if (binary) {
        const std::size_t vertex_bytes =
            24 + (normals ? 12 : 0) + (colors ? 4 : 0) + 4 * mesh.vertex_fields.size();
        const std::size_t face_bytes = 13 + 4 * mesh.face_fields.size();
        const std::size_t per_piece = std::max<std::size_t>(1, piece / vertex_bytes);
        for (std::size_t begin = 0; begin < nv; begin += per_piece) {
            const std::size_t end = std::min(nv, begin + per_piece);
            out.resize((end - begin) * vertex_bytes);
            char* p = out.data();
            for (std::size_t v = begin; v < end; ++v) {
                const Vec3& x = mesh.positions[v];
                put(p, x.x);
                put(p, x.y);
                put(p, x.z);
                if (normals) {
                    const Vec3& n = mesh.normals[v];
                    put(p, static_cast<float>(n.x));
                    put(p, static_cast<float>(n.y));
                    put(p, static_cast<float>(n.z));
                }
                if (colors) {
                    const Rgba& c = mesh.colors[v];
                    put(p, to_byte(c.r));
                    put(p, to_byte(c.g));
                    put(p, to_byte(c.b));
                    put(p, to_byte(c.a));
                }
                for (const NamedField& f : mesh.vertex_fields) {
                    put(p, static_cast<float>(f.values[v]));
                }
            }
            sink.append(out);
        }
        const std::size_t faces_per_piece = std::max<std::size_t>(1, piece / face_bytes);
        for (std::size_t begin = 0; begin < nf; begin += faces_per_piece) {
            const std::size_t end = std::min(nf, begin + faces_per_piece);
            out.resize((end - begin) * face_bytes);
            char* p = out.data();
            for (std::size_t i = begin; i < end; ++i) {
                const Face& f = mesh.faces[i];
                put(p, std::uint8_t{3});
                put(p, static_cast<std::int32_t>(f[0]));
                put(p, static_cast<std::int32_t>(f[1]));
                put(p, static_cast<std::int32_t>(f[2]));
                for (const NamedField& field : mesh.face_fields) {
                    put(p, static_cast<float>(field.values[i]));
                }
            }
            sink.append(out);
        }
        return;
    }

    out.reserve(piece + 4096);
    auto flush_if_full = [&] {
        if (out.size() >= piece) {
            sink.append(out);
            out.clear();
        }
    };
    for (std::size_t v = 0; v < nv; ++v) {
        const Vec3& x = mesh.positions[v];
        append_number(out, x.x);
        out += ' ';
        append_number(out, x.y);
        out += ' ';
        append_number(out, x.z);
        if (normals) {
            const Vec3& n = mesh.normals[v];
            for (double c : {n.x, n.y, n.z}) {
                out += ' ';
                append_number(out, static_cast<float>(c));
            }
        }
        if (colors) {
            const Rgba& c = mesh.colors[v];
            for (float ch : {c.r, c.g, c.b, c.a}) {
                out += ' ';
                append_number(out, static_cast<unsigned>(to_byte(ch)));
            }
        }
        for (const NamedField& f : mesh.vertex_fields) {
            out += ' ';
            append_number(out, static_cast<float>(f.values[v]));
        }
        out += '\n';
        flush_if_full();
    }
    for (std::size_t i = 0; i < nf; ++i) {
        const Face& f = mesh.faces[i];
        out += '3';
        for (std::uint32_t c : f) {
            out += ' ';
            append_number(out, c);
        }
        for (const NamedField& field : mesh.face_fields) {
            out += ' ';
            append_number(out, static_cast<float>(field.values[i]));
        }
        out += '\n';
        flush_if_full();
    }
    sink.append(out);
}

std::string write_ply(const TriangleMesh& mesh, bool binary)
{
    StringSink out;
    write_ply(mesh, binary, out);
    return std::move(out.text);
}

}  // namespace meshdiff::ply
