// SPDX-License-Identifier: MIT
#include "ply_reader.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "meshdiff/byte_reader.h"
#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"
#include "ply_fixed_layout.h"
#include "ply_header.h"
#include "ply_layout.h"
#include "ply_records.h"
#include "ply_sources.h"

// The general element loops over any source and the entry point; the header parser, the
// property layouts, the fixed-layout fast paths and the writer are in the other ply_* files.
namespace meshdiff::ply {

using namespace detail;

namespace {

template <class Source>
void skip_list(Source& in, const Slot& s)
{
    const std::int64_t n = in.integer(s.count_type, s.what);
    in.check_list(n, s.type);
    for (std::int64_t k = 0; k < n; ++k) {
        in.skip(s.type, s.what);
    }
}

template <class Source>
void read_vertices(Source& in, const Element& e, const Layout& layout, Builder& b,
                   Progress& progress)
{
    if constexpr (requires { Source::little; }) {
        if (read_vertices_fixed(in, e, layout, b, progress)) {
            return;
        }
    }
    const std::size_t reserve = safe_reserve(
        e.count, std::max<std::size_t>(1, Source::min_record_bytes(e)), in.remaining());
    TriangleMesh& mesh = b.mesh;
    mesh.positions.reserve(reserve);
    if (layout.normals) {
        mesh.normals.reserve(reserve);
    }
    if (layout.colors) {
        mesh.colors.reserve(reserve);
    }
    b.vertex_values.assign(layout.fields.size(), {});
    for (auto& values : b.vertex_values) {
        values.reserve(reserve);
    }
    for (std::uint64_t v = 0; v < e.count; ++v) {
        if (v % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, v);
        double val[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
        for (const Slot& s : layout.slots) {
            switch (s.role) {
                case Role::Field:
                    b.vertex_values[s.field].push_back(in.scalar(s.type, s.what));
                    break;
                case Role::Skip:
                    if (s.list) {
                        skip_list(in, s);
                    } else {
                        in.skip(s.type, s.what);
                    }
                    break;
                default:
                    val[static_cast<int>(s.role)] = in.scalar(s.type, s.what) * s.scale;
                    break;
            }
        }
        in.finish();
        const Vec3 p{val[0], val[1], val[2]};
        if (!is_finite(p)) {
            in.invalid("non-finite coordinate (" + std::to_string(p.x) + ", " +
                       std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
        }
        mesh.positions.push_back(p);
        if (layout.normals) {
            mesh.normals.push_back({val[3], val[4], val[5]});
        }
        if (layout.colors) {
            auto channel = [&](int i) {
                return std::min(1.f, std::max(0.f, static_cast<float>(val[i])));
            };
            mesh.colors.push_back({channel(6), channel(7), channel(8), channel(9)});
        }
    }
}

template <class Source>
void read_faces(Source& in, const Element& e, const Layout& layout, Builder& b, Progress& progress)
{
    // A valid face holds at least three corners.
    std::size_t min_bytes = Source::min_record_bytes(e);
    for (const Slot& s : layout.slots) {
        if (s.role == Role::Indices) {
            min_bytes += 3 * Source::min_entry_bytes(s.type);
        }
    }
    const std::size_t reserve = safe_reserve(e.count, min_bytes, in.remaining());
    TriangleMesh& mesh = b.mesh;
    mesh.faces.reserve(mesh.faces.size() + reserve);
    for (auto& values : b.face_values) {
        values.reserve(values.size() + reserve);
    }
    std::uint64_t first = 0;
    if constexpr (requires { Source::little; }) {
        first = read_triangles_fixed(in, e, layout, b, progress);
    }
    std::vector<std::uint32_t> poly;
    std::vector<double> field(layout.fields.size());
    for (std::uint64_t f = first; f < e.count; ++f) {
        if (f % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, f);
        poly.clear();
        for (const Slot& s : layout.slots) {
            if (s.role == Role::Indices) {
                const std::int64_t n = in.integer(s.count_type, s.what);
                in.check_list(n, s.type);
                if (n < 3) {
                    in.invalid("a face with " + std::to_string(n) +
                               " corners; a face needs at least 3");
                }
                for (std::int64_t k = 0; k < n; ++k) {
                    const std::int64_t i = in.integer(s.type, s.what);
                    if (i < 0 || static_cast<std::uint64_t>(i) >= b.vertex_count) {
                        in.invalid("uses vertex " + std::to_string(i) + ", but there are " +
                                   std::to_string(b.vertex_count) + " vertices");
                    }
                    poly.push_back(static_cast<std::uint32_t>(i));
                }
            } else if (s.role == Role::Field) {
                field[s.field] = in.scalar(s.type, s.what);
            } else if (s.list) {
                skip_list(in, s);
            } else {
                in.skip(s.type, s.what);
            }
        }
        in.finish();
        ++b.polygons;
        b.any_polygon = b.any_polygon || poly.size() > 3;
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
            mesh.faces.push_back({poly[0], poly[k], poly[k + 1]});
            for (std::size_t j = 0; j < field.size(); ++j) {
                b.face_values[j].push_back(field[j]);
            }
        }
    }
}

template <class Source>
void read_strips(Source& in, const Element& e, const Layout& layout, Builder& b, Progress& progress)
{
    TriangleMesh& mesh = b.mesh;
    constexpr double no_value = std::numeric_limits<double>::quiet_NaN();
    for (std::uint64_t r = 0; r < e.count; ++r) {
        if (r % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, r);
        for (const Slot& s : layout.slots) {
            if (s.role != Role::Indices) {
                if (s.list) {
                    skip_list(in, s);
                } else {
                    in.skip(s.type, s.what);
                }
                continue;
            }
            const std::int64_t n = in.integer(s.count_type, s.what);
            in.check_list(n, s.type);
            mesh.faces.reserve(mesh.faces.size() + static_cast<std::size_t>(n));
            // Triangle t of a strip is (s[t], s[t+1], s[t+2]), with the first two swapped on odd
            // t so that every triangle keeps the winding of the first. Joined strips repeat an
            // index to flip parity; those zero-area joints are not triangles of the surface.
            std::uint32_t a = 0, c = 0;
            std::uint64_t in_strip = 0;
            for (std::int64_t k = 0; k < n; ++k) {
                std::int64_t i = in.integer(s.type, s.what);
                if (s.type == Type::UInt32 && i == std::numeric_limits<std::uint32_t>::max()) {
                    i = -1;  // -1 written through an unsigned type
                }
                if (i == -1) {
                    in_strip = 0;
                    continue;
                }
                if (i < 0 || static_cast<std::uint64_t>(i) >= b.vertex_count) {
                    in.invalid("uses vertex " + std::to_string(i) + ", but there are " +
                               std::to_string(b.vertex_count) + " vertices");
                }
                const auto v = static_cast<std::uint32_t>(i);
                if (in_strip >= 2 && a != c && c != v && a != v) {
                    mesh.faces.push_back(in_strip % 2 == 0 ? Face{a, c, v} : Face{c, a, v});
                    for (auto& values : b.face_values) {
                        values.push_back(no_value);
                    }
                    ++b.strip_triangles;
                }
                a = c;
                c = v;
                ++in_strip;
            }
        }
        in.finish();
    }
}

template <class Source>
void skip_element(Source& in, const Element& e, Progress& progress)
{
    // An element without properties takes no bytes, however many records it claims.
    if (e.props.empty()) {
        return;
    }
    Layout layout;
    for (const Property& p : e.props) {
        layout.slots.push_back(make_slot(e, p, Role::Skip));
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
        if (r % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, r);
        for (const Slot& s : layout.slots) {
            if (s.list) {
                skip_list(in, s);
            } else {
                in.skip(s.type, s.what);
            }
        }
        in.finish();
    }
}

template <class Source>
TriangleMesh read_body(Source& in, const Header& h, const std::string& source, Progress& progress,
                       int threads)
{
    Builder b;
    b.threads = threads;
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    for (const Element& e : h.elements) {
        if (e.name == "vertex") {
            vertex = &e;
        } else if (e.name == "face") {
            face = &e;
        }
    }
    if (!vertex) {
        fail_at(source, h.end_line, "the header declares no vertex element");
    }
    if (vertex->count > std::numeric_limits<std::uint32_t>::max()) {
        fail_at(source, vertex->line,
                std::to_string(vertex->count) + " vertices: more than 32-bit indices can address");
    }
    b.vertex_count = vertex->count;
    const Layout vertex_fields = vertex_layout(*vertex, source);
    Layout face_fields;
    if (face) {
        face_fields = index_layout(*face, source, true);
        // Created before any element is read, so that strip triangles read first get NaN too.
        b.face_values.assign(face_fields.fields.size(), {});
    }
    for (const Element& e : h.elements) {
        if (&e == vertex) {
            read_vertices(in, e, vertex_fields, b, progress);
        } else if (&e == face) {
            read_faces(in, e, face_fields, b, progress);
        } else if (e.name == "tristrips") {
            read_strips(in, e, index_layout(e, source, false), b, progress);
        } else {
            skip_element(in, e, progress);
        }
    }
    TriangleMesh& mesh = b.mesh;
    if (mesh.faces.empty()) {
        const bool strips = std::any_of(h.elements.begin(), h.elements.end(),
                                        [](const Element& e) { return e.name == "tristrips"; });
        invalid_at(source, face ? face->line : h.end_line,
                   face || strips ? "the file has no triangles"
                                  : "the file has no faces (no face or tristrips element)");
    }
    if (b.any_polygon) {
        mesh.source_polygons = b.polygons + b.strip_triangles;
    }
    for (std::size_t i = 0; i < vertex_fields.fields.size(); ++i) {
        mesh.set_vertex_field(vertex_fields.fields[i], std::move(b.vertex_values[i]));
    }
    for (std::size_t i = 0; i < face_fields.fields.size(); ++i) {
        mesh.set_face_field(face_fields.fields[i], std::move(b.face_values[i]));
    }
    progress.check(1.0, "reading PLY");  // the contract kit's "progress reaches 100 %"
    return std::move(b.mesh);
}

}  // namespace

std::optional<MeshCounts> count_ply(std::string_view head)
{
    try {
        TextScanner in(head, "head");
        const Header h = parse_header(in);
        MeshCounts c{.exact = true};
        bool faces = false;
        for (const Element& e : h.elements) {
            if (e.name == "vertex") {
                c.vertices = static_cast<double>(e.count);
            } else if (e.name == "face") {
                c.faces = static_cast<double>(e.count);
                faces = true;
            }
        }
        return faces ? std::optional(c) : std::nullopt;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

TriangleMesh read_ply(const ReadInput& input, Progress& progress)
{
    TextScanner in(input.bytes, input.source);
    const Header h = parse_header(in);
    switch (h.format) {
        case Format::Ascii: {
            AsciiSource src(in);
            return read_body(src, h, input.source, progress, input.threads);
        }
        case Format::BinaryLittle: {
            BinarySource<true> src(input.bytes, in.offset(), input.source);
            return read_body(src, h, input.source, progress, input.threads);
        }
        case Format::BinaryBig: {
            BinarySource<false> src(input.bytes, in.offset(), input.source);
            return read_body(src, h, input.source, progress, input.threads);
        }
    }
    return {};
}

}  // namespace meshdiff::ply
