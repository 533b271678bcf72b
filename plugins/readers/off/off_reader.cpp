// SPDX-License-Identifier: MIT
#include "off_reader.h"

#include <algorithm>
#include <cstdio>

#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff::off {

std::optional<MeshCounts> count_off(std::string_view head)
{
    try {
        TextScanner in(head, "head");
        if (in.at_end('#')) {
            return std::nullopt;
        }
        const std::string_view word = in.token('#');
        if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") {
            in = TextScanner(head, "head");  // headerless: the counts come first
        }
        const std::int64_t nv = in.integer("the vertex count", '#');
        const std::int64_t nf = in.integer("the face count", '#');
        if (nv < 0 || nf < 0) {
            return std::nullopt;
        }
        return MeshCounts{.vertices = double(nv), .faces = double(nf), .exact = true};
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

TriangleMesh read_off(const ReadInput& input, Progress& progress)
{
    TextScanner in(input.bytes, input.source);
    if (in.at_end('#')) {
        in.fail("empty file");
    }
    bool colors = false, normals = false;
    std::string_view head = in.token('#');
    // Header keyword: [ST][C][N][4][n]OFF; we read the 3-D forms.
    if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
        const std::string_view flags = head.substr(0, head.size() - 3);
        if (flags.find('4') != std::string_view::npos ||
            flags.find('n') != std::string_view::npos) {
            in.fail("'" + std::string(head) + "': only 3-D OFF is supported");
        }
        if (flags.find("ST") != std::string_view::npos) {
            in.fail("texture-coordinate OFF (STOFF) is not supported");
        }
        colors = flags.find('C') != std::string_view::npos;
        normals = flags.find('N') != std::string_view::npos;
    } else {
        // Headerless OFF starts directly with the counts.
        in = TextScanner(input.bytes, input.source);
    }
    const std::int64_t nv = in.integer("the vertex count", '#');
    const std::int64_t nf = in.integer("the face count", '#');
    const std::size_t counts_line = in.line();
    // The edge count is optional in practice; when present it is ignored (torus.off has 120).
    if (!in.at_line_end()) {
        in.integer("the edge count", '#');
    }
    if (nv < 0 || nf < 0) {
        in.fail("negative vertex or face count");
    }
    (void)counts_line;

    TriangleMesh mesh;
    // A vertex line needs at least "0 0 0\n" (6 bytes); a face at least "3 0 0 0\n" (8).
    mesh.positions.reserve(safe_reserve(static_cast<std::uint64_t>(nv), 6, in.remaining()));
    const int per_vertex = 3 + (normals ? 3 : 0);
    const double n_bytes = static_cast<double>(std::max<std::size_t>(input.bytes.size(), 1));
    for (std::int64_t v = 0; v < nv; ++v) {
        if ((v & 0xFFFF) == 0xFFFF) {
            progress.check(static_cast<double>(in.offset()) / n_bytes, "reading OFF");
        }
        if (in.at_end('#')) {
            in.fail("file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                    " vertices");
        }
        double c[6];
        for (int k = 0; k < per_vertex; ++k) {
            c[k] = in.number(k < 3 ? "a vertex coordinate" : "a vertex normal", '#');
        }
        const Vec3 p{c[0], c[1], c[2]};
        if (!is_finite(p)) {
            in.invalid("vertex " + std::to_string(v) + " has a non-finite coordinate");
        }
        mesh.positions.push_back(p);
        if (normals) {
            mesh.normals.push_back({c[3], c[4], c[5]});
        }
        if (colors) {
            float rgba[4] = {0, 0, 0, 1};
            int k = 0;
            while (!in.at_line_end() && k < 4) {
                rgba[k++] = static_cast<float>(in.number("a colour component", '#'));
            }
            // Integer colours are 0..255, float colours 0..1 (Geomview's convention).
            const bool bytes = rgba[0] > 1 || rgba[1] > 1 || rgba[2] > 1;
            for (int i = 0; i < (k == 4 ? 4 : 3); ++i) {
                rgba[i] = bytes ? rgba[i] / 255.f : rgba[i];
            }
            mesh.colors.push_back({rgba[0], rgba[1], rgba[2], rgba[3]});
        }
        // Anything else on a vertex line (texture coordinates, ...) is ignored.
        in.line_rest();
    }
    mesh.faces.reserve(safe_reserve(static_cast<std::uint64_t>(nf), 8, in.remaining()));
    std::vector<std::uint32_t> poly;
    std::size_t polygons = 0;
    bool any_polygon = false;
    for (std::int64_t f = 0; f < nf; ++f) {
        if ((f & 0xFFFF) == 0xFFFF) {
            progress.check(static_cast<double>(in.offset()) / n_bytes, "reading OFF");
        }
        if (in.at_end('#')) {
            in.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                    " faces");
        }
        const std::int64_t n = in.integer("the corner count of a face", '#');
        if (n < 3) {
            in.invalid("face " + std::to_string(f) + " has " + std::to_string(n) +
                       " corners; a face needs at least 3");
        }
        if (static_cast<std::uint64_t>(n) > in.remaining()) {
            in.fail("face " + std::to_string(f) + " claims " + std::to_string(n) +
                    " corners, more than the file holds");
        }
        poly.clear();
        for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t i = in.integer("a vertex index", '#');
            if (i < 0 || i >= nv) {
                in.invalid("face " + std::to_string(f) + " uses vertex " + std::to_string(i) +
                           ", but there are " + std::to_string(nv) + " vertices");
            }
            poly.push_back(static_cast<std::uint32_t>(i));
        }
        in.line_rest();  // optional face colour
        any_polygon = any_polygon || n > 3;
        ++polygons;
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
            mesh.faces.push_back({poly[0], poly[k], poly[k + 1]});
        }
    }
    // More faces than declared, or garbage after them, means the counts or the file are wrong:
    // an error, since reading the declared part alone would drop data in silence.
    if (!in.at_end('#')) {
        const std::size_t line = in.line();
        std::string_view extra = in.line_rest();
        while (!extra.empty() && (extra.back() == '\r' || extra.back() == ' ')) {
            extra.remove_suffix(1);
        }
        std::string shown;
        for (const char c : extra.substr(0, 40)) {
            const auto u = static_cast<unsigned char>(c);
            shown += u < 32 || u > 126 ? '?' : c;
        }
        throw IOError(in.source() + ":" + std::to_string(line) + ": data after the " +
                      std::to_string(nf) + " faces the header declares: '" + shown +
                      (extra.size() > 40 ? "...'" : "'") +
                      " (is the face count wrong, or the file damaged?)");
    }
    if (any_polygon) {
        mesh.source_polygons = polygons;
    }
    if (mesh.faces.empty()) {
        in.invalid("the file has no faces");
    }
    return mesh;
}

std::string write_off(const TriangleMesh& mesh)
{
    const bool colors = !mesh.colors.empty();
    std::string out;
    out.reserve(mesh.n_vertices() * 60 + mesh.n_faces() * 24 + 64);
    out += colors ? "COFF\n" : "OFF\n";
    out += std::to_string(mesh.n_vertices()) + " " + std::to_string(mesh.n_faces()) + " 0\n";
    char buf[160];
    for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
        const Vec3& p = mesh.positions[v];
        int n = std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", p.x, p.y, p.z);
        out.append(buf, static_cast<std::size_t>(n));
        if (colors) {
            const Rgba& c = mesh.colors[v];
            n = std::snprintf(buf, sizeof buf, " %.9g %.9g %.9g %.9g", c.r, c.g, c.b, c.a);
            out.append(buf, static_cast<std::size_t>(n));
        }
        out += '\n';
    }
    for (const Face& f : mesh.faces) {
        const int n = std::snprintf(buf, sizeof buf, "3 %u %u %u\n", f[0], f[1], f[2]);
        out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
}

}  // namespace meshdiff::off
