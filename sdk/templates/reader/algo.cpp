#include "template_name.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <meshdiff/errors.h>

namespace template_name {

namespace {

// The next whitespace-separated token of `line` from `pos`, or "".
std::string_view token(std::string_view line, std::size_t& pos)
{
    while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r')) {
        ++pos;
    }
    const std::size_t start = pos;
    while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t' && line[pos] != '\r') {
        ++pos;
    }
    return line.substr(start, pos - start);
}

}  // namespace

meshdiff::TriangleMesh read(std::string_view bytes, const std::string& source,
                            meshdiff::Progress& progress)
{
    meshdiff::TriangleMesh mesh;
    std::size_t line_no = 0;
    std::size_t at = 0;
    while (at < bytes.size()) {
        const std::size_t nl = bytes.find('\n', at);
        const std::string_view line =
            bytes.substr(at, nl == std::string_view::npos ? std::string_view::npos : nl - at);
        at = nl == std::string_view::npos ? bytes.size() : nl + 1;
        ++line_no;
        if (line_no % 65536 == 0) {
            progress.check(static_cast<double>(at) / static_cast<double>(bytes.size()), "read");
        }
        const std::string where = source + ":" + std::to_string(line_no) + ": ";
        std::size_t pos = 0;
        const std::string_view tag = token(line, pos);
        if (tag.empty() || tag[0] == '#') {
            continue;
        }
        if (tag == "v") {
            double c[3];
            for (double& x : c) {
                const std::string_view t = token(line, pos);
                const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
                if (t.empty() || ec != std::errc() || end != t.data() + t.size()) {
                    throw meshdiff::IOError(where + "expected three numbers after 'v'");
                }
                if (!std::isfinite(x)) {
                    throw meshdiff::InvalidInputError(where + "coordinate is not finite");
                }
            }
            mesh.positions.push_back({c[0], c[1], c[2]});
        } else if (tag == "f") {
            meshdiff::Face f;
            for (std::uint32_t& v : f) {
                const std::string_view t = token(line, pos);
                const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
                if (t.empty() || ec != std::errc() || end != t.data() + t.size()) {
                    throw meshdiff::IOError(where + "expected three vertex indices after 'f'");
                }
                if (v >= mesh.positions.size()) {
                    throw meshdiff::InvalidInputError(
                        where + "vertex " + std::string(t) + " is not defined yet (" +
                        std::to_string(mesh.positions.size()) + " so far)");
                }
            }
            mesh.faces.push_back(f);
        } else {
            throw meshdiff::IOError(where + "unknown line '" + std::string(tag.substr(0, 20)) +
                                    "'");
        }
        if (!token(line, pos).empty()) {
            throw meshdiff::IOError(where + "extra text at the end of the line");
        }
    }
    if (mesh.faces.empty()) {
        throw meshdiff::InvalidInputError(source + ": no triangles");
    }
    progress.check(1.0, "read");
    return mesh;
}

std::string write(const meshdiff::TriangleMesh& mesh)
{
    std::string out = "# template_name\n";
    char buf[96];
    for (const auto& p : mesh.positions) {
        std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
        out += buf;
    }
    for (const auto& f : mesh.faces) {
        std::snprintf(buf, sizeof buf, "f %u %u %u\n", f[0], f[1], f[2]);
        out += buf;
    }
    return out;
}

}  // namespace template_name
