// SPDX-License-Identifier: MIT
#include "stl_reader.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/warnings.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff::stl {
namespace {

constexpr std::size_t header_bytes = 84;  // 80-byte header + uint32 triangle count
constexpr std::size_t triangle_bytes = 50;
constexpr std::size_t progress_interval = 65536;

//! \brief Turns corner positions into vertex indices, merging equal positions.
//!
//! Open addressing over the three coordinate bit patterns: the table stores vertex index + 1
//! (0 = empty) and compares against mesh.positions, so it costs 4 bytes per slot and no
//! allocation per vertex. Load factor stays at or below 1/2.
class Welder
{
public:
    Welder(std::vector<Vec3>& positions, std::size_t expected_vertices) : positions_(positions)
    {
        std::size_t capacity = 64;
        while (capacity < 2 * expected_vertices) {
            capacity *= 2;
        }
        slots_.assign(capacity, 0);
    }

    //! \pre fewer than 2^32 - 1 vertices so far (the Builder checks).
    std::uint32_t add(Vec3 p)
    {
        // note: adding +0.0 turns -0.0 into +0.0, so the two zeros weld (they are the same
        // point) while every other value is compared bit for bit. NaN never gets here.
        p.x += 0.0;
        p.y += 0.0;
        p.z += 0.0;
        std::size_t mask = slots_.size() - 1;
        for (std::size_t i = hash(p) & mask;; i = (i + 1) & mask) {
            const std::uint32_t s = slots_[i];
            if (s == 0) {
                positions_.push_back(p);
                const auto index = static_cast<std::uint32_t>(positions_.size() - 1);
                slots_[i] = index + 1;
                if (2 * positions_.size() > slots_.size()) {
                    grow();
                }
                return index;
            }
            if (positions_[s - 1] == p) {
                return s - 1;
            }
        }
    }

private:
    static std::size_t hash(const Vec3& p)
    {
        std::uint64_t h = std::bit_cast<std::uint64_t>(p.x) * 0x9E3779B97F4A7C15ull;
        h ^= std::bit_cast<std::uint64_t>(p.y) * 0xC2B2AE3D27D4EB4Full;
        h ^= std::bit_cast<std::uint64_t>(p.z) * 0x165667B19E3779F9ull;
        // float32 inputs leave the low 29 mantissa bits zero: fold the high bits down.
        h ^= h >> 29;
        h *= 0xBF58476D1CE4E5B9ull;
        h ^= h >> 32;
        return static_cast<std::size_t>(h);
    }

    void grow()
    {
        slots_.assign(slots_.size() * 2, 0);
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t v = 0; v < positions_.size(); ++v) {
            std::size_t i = hash(positions_[v]) & mask;
            while (slots_[i] != 0) {
                i = (i + 1) & mask;
            }
            slots_[i] = static_cast<std::uint32_t>(v + 1);
        }
    }

    std::vector<Vec3>& positions_;
    std::vector<std::uint32_t> slots_;
};

//! Collects triangles either welded or with 3 fresh vertices each.
class Builder
{
public:
    Builder(TriangleMesh& mesh, bool weld, std::size_t expected_triangles,
            const std::string& source)
        : mesh_(mesh),
          source_(source),
          weld_(weld),
          welder_(mesh.positions, weld ? expected_triangles / 2 + 16 : 0)
    {
        mesh_.faces.reserve(expected_triangles);
        if (!weld_) {
            mesh_.positions.reserve(3 * expected_triangles);
        }
    }

    std::uint32_t corner(const Vec3& p)
    {
        // note: unreachable below ~200 GB of binary STL, but a Face must be able to index it.
        if (mesh_.positions.size() >= 0xFFFFFFFFu) {
            throw InvalidInputError(source_ + ": triangle " + std::to_string(mesh_.faces.size()) +
                                    ": more than 4294967295 vertices");
        }
        if (weld_) {
            return welder_.add(p);
        }
        mesh_.positions.push_back(p);
        return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
    }

private:
    TriangleMesh& mesh_;
    const std::string& source_;
    bool weld_;
    Welder welder_;
};

float load_f32(const char* p)
{
    std::uint32_t u;
    std::memcpy(&u, p, 4);
    if constexpr (std::endian::native == std::endian::big) {
        u = (u >> 24) | ((u >> 8) & 0xFF00u) | ((u << 8) & 0xFF0000u) | (u << 24);
    }
    return std::bit_cast<float>(u);
}

std::uint32_t load_u32(const char* p)
{
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
           (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

char lower(char c)
{
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool iequals(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower(a[i]) != b[i]) {
            return false;
        }
    }
    return true;
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

//! True when the first word of the file is `solid` (any case).
bool starts_with_solid(std::string_view bytes)
{
    std::size_t i = 0;
    while (i < bytes.size() && is_space(bytes[i])) {
        ++i;
    }
    return iequals(bytes.substr(i, 5), "solid") &&
           (i + 5 == bytes.size() || is_space(bytes[i + 5]));
}

//! True when the bytes hold a control character that no text file has.
bool has_binary_bytes(std::string_view bytes)
{
    for (const char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 && !is_space(c)) || u == 0x7F) {
            return true;
        }
    }
    return false;
}

std::string shown(std::string_view tok)
{
    if (tok.empty()) {
        return "end of file";
    }
    std::string s = "'";
    for (char c : tok.substr(0, 32)) {
        const auto u = static_cast<unsigned char>(c);
        s += (u < 32 || u > 126) ? '?' : c;
    }
    return s + (tok.size() > 32 ? "...'" : "'");
}

TriangleMesh read_binary(const ReadInput& input, bool weld, Progress& progress)
{
    const std::string_view bytes = input.bytes;
    const std::string& src = input.source;
    if (bytes.size() < header_bytes) {
        throw IOError(src + ": byte " + std::to_string(bytes.size()) +
                      ": unexpected end of file in the binary STL header (" +
                      std::to_string(bytes.size()) +
                      " bytes; the header and triangle count "
                      "take 84), and the file is not ascii STL either");
    }
    const std::uint32_t count = load_u32(bytes.data() + 80);
    if (count == 0) {
        throw InvalidInputError(src + ": byte 80: no triangles (the binary STL header says 0)");
    }
    const std::size_t held = (bytes.size() - header_bytes) / triangle_bytes;
    if (count > held) {
        throw IOError(src + ": byte 80: truncated: header says " + std::to_string(count) +
                      " triangles, file holds " + std::to_string(held));
    }
    // Bytes past the declared triangles are read by no one: say so (a wrong count is common in
    // exporters, so this is a warning, and the triangles the header declares are read).
    const std::size_t used = header_bytes + std::size_t{count} * triangle_bytes;
    if (bytes.size() > used) {
        const std::size_t extra = bytes.size() - used;
        warn(src + ": byte " + std::to_string(used) + ": the header says " + std::to_string(count) +
             (count == 1 ? " triangle" : " triangles") + ", but " + std::to_string(extra) +
             " more bytes follow" +
             (extra >= triangle_bytes
                  ? " (" + std::to_string(extra / triangle_bytes) + " more triangles)"
                  : std::string()) +
             "; they are ignored");
    }
    TriangleMesh mesh;
    // note: count <= held here, so the reservation is bounded by the file size.
    Builder build(mesh, weld, safe_reserve(count, triangle_bytes, bytes.size() - header_bytes),
                  src);
    const char* p = bytes.data() + header_bytes;
    for (std::uint32_t t = 0; t < count; ++t, p += triangle_bytes) {
        if (t % progress_interval == 0 && t != 0) {
            progress.check(static_cast<double>(t) / count, "reading STL");
        }
        Face f;
        for (int k = 0; k < 3; ++k) {
            const char* c = p + 12 + 12 * k;
            const Vec3 v{load_f32(c), load_f32(c + 4), load_f32(c + 8)};
            if (!is_finite(v)) {
                throw InvalidInputError(src + ": triangle " + std::to_string(t) +
                                        ": non-finite coordinate in corner " + std::to_string(k));
            }
            f[k] = build.corner(v);
        }
        mesh.faces.push_back(f);
    }
    return mesh;
}

//! Ascii STL. `facets` counts the facets read so far, also when this throws.
TriangleMesh read_ascii(const ReadInput& input, bool weld, Progress& progress, std::size_t& facets)
{
    TextScanner in(input.bytes, input.source);
    TriangleMesh mesh;
    // A facet takes at least ~85 bytes of text; exporters write ~250.
    Builder build(mesh, weld, input.bytes.size() / 256, input.source);
    auto expect = [&](std::string_view keyword, std::string_view context) {
        const std::string_view tok = in.token();
        if (!iequals(tok, keyword)) {
            in.fail("expected '" + std::string(keyword) + "'" + std::string(context) + ", found " +
                    shown(tok));
        }
    };
    std::vector<std::uint32_t> corners;
    std::size_t polygons = 0;
    bool any_polygon = false;
    while (!in.at_end()) {
        expect("solid", " to start a solid");
        in.line_rest();  // the name
        for (;;) {
            const std::string_view tok = in.token();
            if (iequals(tok, "endsolid")) {
                in.line_rest();
                break;
            }
            if (!iequals(tok, "facet")) {
                in.fail("expected 'facet' or 'endsolid', found " + shown(tok));
            }
            expect("normal", " after 'facet'");
            for (int k = 0; k < 3; ++k) {
                in.number("a facet normal component");  // ignored; NaN is fine
            }
            expect("outer", " after the facet normal");
            expect("loop", " after 'outer'");
            corners.clear();
            for (;;) {
                const std::string_view word = in.token();
                if (iequals(word, "endloop")) {
                    break;
                }
                if (!iequals(word, "vertex")) {
                    in.fail("expected 'vertex' or 'endloop', found " + shown(word));
                }
                Vec3 v;
                v.x = in.number("a vertex coordinate");
                v.y = in.number("a vertex coordinate");
                v.z = in.number("a vertex coordinate");
                if (!is_finite(v)) {
                    in.invalid("facet " + std::to_string(facets) + ": non-finite coordinate");
                }
                corners.push_back(build.corner(v));
            }
            if (corners.size() < 3) {
                in.invalid("facet " + std::to_string(facets) + " has " +
                           std::to_string(corners.size()) + " vertices; a facet needs 3");
            }
            expect("endfacet", " after 'endloop'");
            any_polygon = any_polygon || corners.size() > 3;
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
                mesh.faces.push_back({corners[0], corners[k], corners[k + 1]});
            }
            ++polygons;
            ++facets;
            if (facets % progress_interval == 0) {
                progress.check(static_cast<double>(in.offset()) / input.bytes.size(),
                               "reading STL");
            }
        }
        // Some exporters pad the file with NUL or ^Z after the last solid.
        std::string_view rest = in.rest();
        while (!rest.empty() && (rest[0] == '\0' || rest[0] == '\x1a' || is_space(rest[0]))) {
            rest.remove_prefix(1);
        }
        if (rest.empty()) {
            break;
        }
    }
    if (mesh.faces.empty()) {
        in.invalid("no triangles (the file has solids but no facets)");
    }
    if (any_polygon) {
        mesh.source_polygons = polygons;
    }
    return mesh;
}

}  // namespace

std::optional<MeshCounts> count_stl(std::string_view head, std::uint64_t total_bytes, bool weld)
{
    double faces = 0;
    bool exact = false;
    if (head.size() >= 84) {
        const auto* b = reinterpret_cast<const unsigned char*>(head.data() + 80);
        const std::uint64_t n = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint64_t{b[3]} << 24);
        exact = total_bytes == 84 + 50 * n;
        faces = exact ? double(n) : 0;
    }
    if (!exact) {
        // Ascii: the bytes per facet of the head's whole facets, else 250 (an exporter's
        // "facet normal", "outer loop", three "vertex" lines at %e precision, two ends).
        double facets = 0;
        std::size_t last_end = 0;
        for (std::size_t at = head.find("endfacet"); at != std::string_view::npos;
             at = head.find("endfacet", at + 8)) {
            ++facets;
            last_end = at + 8;
        }
        const double per_facet = facets >= 2 ? double(last_end) / facets : 250;
        faces = double(total_bytes) / per_facet;
    }
    return MeshCounts{.vertices = weld ? faces / 2 : 3 * faces, .faces = faces, .exact = exact};
}

TriangleMesh read_stl(const ReadInput& input, bool weld, Progress& progress)
{
    const std::string_view bytes = input.bytes;
    if (bytes.empty()) {
        throw InvalidInputError(input.source + ": byte 0: empty file (no triangles)");
    }
    if (bytes.size() >= header_bytes &&
        header_bytes + triangle_bytes * std::uint64_t{load_u32(bytes.data() + 80)} ==
            bytes.size()) {
        return read_binary(input, weld, progress);
    }
    if (starts_with_solid(bytes)) {
        std::size_t facets = 0;
        try {
            return read_ascii(input, weld, progress, facets);
        } catch (const IOError&) {
            // A text that parsed for a while is ascii with an error in it; one that fails at
            // once and holds control bytes is a binary file whose header says "solid".
            if (facets > 0 || bytes.size() < header_bytes || !has_binary_bytes(bytes)) {
                throw;
            }
        }
    }
    return read_binary(input, weld, progress);
}

void check_stl_head(const Reader& reader, const ReadInput& head, std::uint64_t total_bytes,
                    const ParamSet& params)
{
    const std::string_view bytes = head.bytes;
    if (bytes.size() < header_bytes) {
        return;
    }
    const std::uint32_t count = load_u32(bytes.data() + 80);
    // The trailer's size is mod 2^32: compare the binary size the same way.
    if (((header_bytes + triangle_bytes * std::uint64_t{count}) & 0xFFFFFFFFu) ==
        (total_bytes & 0xFFFFFFFFu)) {
        return;
    }
    if (starts_with_solid(bytes)) {
        check_head_by_parsing(reader, head, params);
    } else if (count == 0) {
        throw InvalidInputError(head.source +
                                ": byte 80: no triangles (the binary STL header says 0)");
    }
}

}  // namespace meshdiff::stl
