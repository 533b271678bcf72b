// SPDX-License-Identifier: MIT
#include "obj_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <string_view>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff::obj {
namespace {

// Largest 1-based vertex index a Face (uint32) can hold.
constexpr std::int64_t max_index = 0xFFFFFFFFLL;

bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}

//! Splits one logical line into blank-separated tokens.
class Tokens
{
public:
    explicit Tokens(std::string_view s) : s_(s) {}
    std::string_view next()
    {
        while (pos_ < s_.size() && is_blank(s_[pos_])) {
            ++pos_;
        }
        const std::size_t start = pos_;
        while (pos_ < s_.size() && !is_blank(s_[pos_])) {
            ++pos_;
        }
        return s_.substr(start, pos_ - start);
    }

private:
    std::string_view s_;
    std::size_t pos_ = 0;
};

std::string shown(std::string_view tok)
{
    if (tok.empty()) {
        return "nothing";
    }
    std::string s = "'";
    for (char c : tok.substr(0, 32)) {
        const auto u = static_cast<unsigned char>(c);
        s += (u < 32 || u > 126) ? '?' : c;
    }
    return s + (tok.size() > 32 ? "...'" : "'");
}

//! True for an optional sign followed by digits only: an integer, if perhaps a huge one.
bool is_integer_text(std::string_view tok)
{
    if (!tok.empty() && (tok[0] == '-' || tok[0] == '+')) {
        tok.remove_prefix(1);
    }
    return !tok.empty() &&
           std::all_of(tok.begin(), tok.end(), [](char c) { return c >= '0' && c <= '9'; });
}

//! Removes trailing blanks and, when the line then ends with a backslash, the backslash.
//! \return true when the line continues on the next one.
bool strip_continuation(std::string_view& s)
{
    while (!s.empty() && is_blank(s.back())) {
        s.remove_suffix(1);
    }
    if (!s.empty() && s.back() == '\\') {
        s.remove_suffix(1);
        return true;
    }
    return false;
}

// Statements of the format that carry nothing for a triangle mesh. Listing them (instead of
// ignoring every unknown word) is what makes binary garbage or a mislabelled file an error.
constexpr std::string_view ignored_statements[] = {
    "o",        "g",      "s",      "usemtl",     "mtllib",    "l",     "p",
    "vp",       "cstype", "deg",    "bmat",       "step",      "curv",  "curv2",
    "surf",     "parm",   "trim",   "hole",       "scrv",      "sp",    "end",
    "con",      "mg",     "ctech",  "stech",      "lod",       "bevel", "c_interp",
    "d_interp", "maplib", "usemap", "shadow_obj", "trace_obj", "call",  "csh"};

bool is_ignored(std::string_view kw)
{
    return std::find(std::begin(ignored_statements), std::end(ignored_statements), kw) !=
           std::end(ignored_statements);
}

//! A face corner that points past the elements defined so far: legal in OBJ as long as the
//! rest of the file defines them, so it is checked at the end.
struct ForwardRef
{
    std::size_t line;
    char kind;           // 'v', 't' or 'n'
    std::int64_t index;  // 1-based
};

class Parser
{
public:
    Parser(const ReadInput& input, Progress& progress) : input_(input), progress_(progress) {}

    TriangleMesh run()
    {
        std::string_view bytes = input_.bytes;
        if (bytes.substr(0, 3) == "\xEF\xBB\xBF") {
            bytes.remove_prefix(3);
        }
        TextScanner in(bytes, input_.source);
        std::string joined;  // only used for lines continued with a backslash
        std::size_t statements = 0;
        while (in.remaining() > 0) {
            line_ = in.line();
            std::string_view text = in.line_rest();
            if (strip_continuation(text)) {
                joined.assign(text);
                bool more = true;
                while (more && in.remaining() > 0) {
                    std::string_view next = in.line_rest();
                    more = strip_continuation(next);
                    joined += ' ';
                    joined.append(next);
                }
                text = joined;
            }
            if (const auto hash = text.find('#'); hash != std::string_view::npos) {
                text = text.substr(0, hash);
            }
            Tokens tokens(text);
            const std::string_view kw = tokens.next();
            if (kw.empty()) {
                continue;
            }
            if (kw == "v") {
                vertex(tokens);
            } else if (kw == "f") {
                face(tokens);
            } else if (kw == "vn") {
                normal(tokens);
            } else if (kw == "vt") {
                texcoord(tokens);
            } else if (!is_ignored(kw)) {
                fail("unknown statement " + shown(kw));
            }
            if ((++statements & 0xFFFF) == 0) {
                progress_.check(static_cast<double>(in.offset()) / bytes.size(), "reading OBJ");
            }
        }
        if (statements == 0) {
            line_ = 1;
            fail("empty file (no OBJ statements)");
        }
        line_ = in.line();
        return finish();
    }

private:
    std::string where() const { return input_.source + ":" + std::to_string(line_) + ": "; }
    [[noreturn]] void fail(const std::string& message) const { throw IOError(where() + message); }
    [[noreturn]] void invalid(const std::string& message) const
    {
        throw InvalidInputError(where() + message);
    }

    double number(std::string_view tok, std::string_view what) const
    {
        double v = 0;
        if (!parse_double(tok, v)) {
            fail("expected " + std::string(what) + ", found " + shown(tok));
        }
        return v;
    }

    void vertex(Tokens& tokens)
    {
        double c[7];
        int n = 0;
        for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
            if (n == 7) {
                fail("a vertex has at most 7 numbers (x y z [w] [r g b]), this one has more");
            }
            c[n++] = number(tok, "a vertex coordinate");
        }
        if (n < 3 || n == 5) {
            fail("a vertex needs x y z [w] [r g b], found " + std::to_string(n) + " number" +
                 (n == 1 ? "" : "s"));
        }
        const Vec3 p{c[0], c[1], c[2]};
        if (!is_finite(p)) {
            invalid("non-finite vertex coordinate");
        }
        if (static_cast<std::int64_t>(mesh_.positions.size()) >= max_index) {
            invalid("more than 4294967295 vertices");
        }
        mesh_.positions.push_back(p);
        if (normals_ok_) {
            normal_of_.push_back(-1);
        }
        // note: colours are kept only when every vertex has one, so the first vertex without
        // a colour ends the bookkeeping for the rest of the file.
        if (n >= 6 && all_colored_) {
            const double r = c[n - 3], g = c[n - 2], b = c[n - 1];
            if (!std::isfinite(r) || !std::isfinite(g) || !std::isfinite(b)) {
                invalid("non-finite vertex colour");
            }
            colors_255_ = colors_255_ || r > 1 || g > 1 || b > 1;
            colors_.push_back(
                {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), 1.f});
        } else if (all_colored_) {
            all_colored_ = false;
            std::vector<Rgba>().swap(colors_);
        }
    }

    void texcoord(Tokens& tokens)
    {
        int n = 0;
        for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
            number(tok, "a texture coordinate");
            ++n;
        }
        if (n < 1 || n > 3) {
            fail("a texture coordinate needs u [v [w]], found " + std::to_string(n) + " numbers");
        }
        ++n_texcoords_;
    }

    void normal(Tokens& tokens)
    {
        double c[3];
        int n = 0;
        for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
            if (n == 3) {
                fail("a normal needs x y z, this one has more numbers");
            }
            c[n++] = number(tok, "a normal component");
        }
        if (n != 3) {
            fail("a normal needs x y z, found " + std::to_string(n) + " number" +
                 (n == 1 ? "" : "s"));
        }
        if (normals_ok_) {
            normals_.push_back({c[0], c[1], c[2]});
        }
        ++n_normals_;
    }

    //! Turns a 1-based or negative index into a 0-based one. Forward references are recorded.
    std::int64_t resolve(std::string_view tok, char kind, std::size_t defined, const char* what)
    {
        std::int64_t i = 0;
        if (!parse_int(tok, i)) {
            if (is_integer_text(tok)) {
                invalid(std::string(what) + " index " + shown(tok) + " is too large");
            }
            fail(std::string("expected a ") + what + " index, found " + shown(tok));
        }
        if (i == 0) {
            invalid(std::string(what) +
                    " index 0 is not valid: OBJ indices start at 1 (negative ones count back)");
        }
        if (i < 0) {
            // note: written as -(i + 1) >= defined so that INT64_MIN cannot overflow.
            if (static_cast<std::uint64_t>(-(i + 1)) >= defined) {
                invalid(std::string(what) + " index " + std::to_string(i) + " refers to no " +
                        what + ": " + std::to_string(defined) + " defined before this line");
            }
            return static_cast<std::int64_t>(defined) + i;
        }
        if (i > max_index) {
            invalid(std::string(what) + " index " + std::to_string(i) + " is too large");
        }
        if (static_cast<std::uint64_t>(i) > defined) {
            forward_.push_back({line_, kind, i});
        }
        return i - 1;
    }

    void face(Tokens& tokens)
    {
        corners_.clear();
        for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
            const std::size_t s1 = tok.find('/');
            std::string_view vpart = tok.substr(0, s1), tpart, npart;
            bool has_n_slot = false;
            if (s1 != std::string_view::npos) {
                const std::string_view rest = tok.substr(s1 + 1);
                const std::size_t s2 = rest.find('/');
                tpart = rest.substr(0, s2);
                if (s2 != std::string_view::npos) {
                    npart = rest.substr(s2 + 1);
                    has_n_slot = true;
                    if (npart.find('/') != std::string_view::npos) {
                        fail("malformed face corner " + shown(tok) +
                             " (expected i, i/t, i/t/n or i//n)");
                    }
                }
                if ((tpart.empty() && !has_n_slot) || (has_n_slot && npart.empty())) {
                    fail("malformed face corner " + shown(tok) +
                         " (expected i, i/t, i/t/n or i//n)");
                }
            }
            const std::int64_t v = resolve(vpart, 'v', mesh_.positions.size(), "vertex");
            if (!tpart.empty()) {
                resolve(tpart, 't', n_texcoords_, "texture coordinate");
            }
            std::int64_t n = -1;
            if (!npart.empty()) {
                n = resolve(npart, 'n', n_normals_, "normal");
            }
            track_normal(v, n);
            corners_.push_back(static_cast<std::uint32_t>(v));
        }
        if (corners_.size() < 3) {
            invalid("a face needs at least 3 corners, this one has " +
                    std::to_string(corners_.size()));
        }
        ++polygons_;
        any_polygon_ = any_polygon_ || corners_.size() > 3;
        for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {
            mesh_.faces.push_back({corners_[0], corners_[k], corners_[k + 1]});
        }
    }

    //! Normals are usable only if each vertex gets the same `vn` from every corner using it.
    void track_normal(std::int64_t v, std::int64_t n)
    {
        if (!normals_ok_) {
            return;
        }
        if (n < 0 || static_cast<std::size_t>(v) >= normal_of_.size()) {
            drop_normals();
            return;
        }
        std::int64_t& slot = normal_of_[static_cast<std::size_t>(v)];
        if (slot < 0) {
            slot = n;
        } else if (slot != n) {
            drop_normals();
        }
    }

    void drop_normals()
    {
        normals_ok_ = false;
        std::vector<std::int64_t>().swap(normal_of_);
        std::vector<Vec3>().swap(normals_);
    }

    TriangleMesh finish()
    {
        const std::size_t last_line = line_;
        for (const ForwardRef& ref : forward_) {
            const std::size_t defined = ref.kind == 'v'   ? mesh_.positions.size()
                                        : ref.kind == 't' ? n_texcoords_
                                                          : n_normals_;
            if (static_cast<std::uint64_t>(ref.index) > defined) {
                const char* what = ref.kind == 'v'   ? "vertex"
                                   : ref.kind == 't' ? "texture coordinate"
                                                     : "normal";
                line_ = ref.line;
                invalid(std::string("face uses ") + what + " " + std::to_string(ref.index) +
                        ", but the file defines " + std::to_string(defined));
            }
        }
        if (mesh_.faces.empty()) {
            line_ = last_line;
            invalid("the file has no faces (" + std::to_string(mesh_.positions.size()) +
                    " vertices; `l` and `p` statements make no triangles)");
        }
        if (any_polygon_) {
            mesh_.source_polygons = polygons_;
        }
        if (all_colored_ && colors_.size() == mesh_.positions.size()) {
            for (Rgba& c : colors_) {
                const float scale = colors_255_ ? 1.f / 255.f : 1.f;
                c.r = std::clamp(c.r * scale, 0.f, 1.f);
                c.g = std::clamp(c.g * scale, 0.f, 1.f);
                c.b = std::clamp(c.b * scale, 0.f, 1.f);
            }
            mesh_.colors = std::move(colors_);
        }
        if (normals_ok_ && normal_of_.size() == mesh_.positions.size()) {
            std::vector<Vec3> normals;
            normals.reserve(normal_of_.size());
            for (const std::int64_t n : normal_of_) {
                if (n < 0 || !is_finite(normals_[static_cast<std::size_t>(n)])) {
                    normals.clear();
                    break;
                }
                normals.push_back(normals_[static_cast<std::size_t>(n)]);
            }
            mesh_.normals = std::move(normals);
        }
        return std::move(mesh_);
    }

    const ReadInput& input_;
    Progress& progress_;
    std::size_t line_ = 1;  // line where the current statement starts
    TriangleMesh mesh_;
    std::vector<std::uint32_t> corners_;
    std::size_t polygons_ = 0;
    bool any_polygon_ = false;
    std::size_t n_texcoords_ = 0;
    std::size_t n_normals_ = 0;
    std::vector<ForwardRef> forward_;
    bool all_colored_ = true;
    bool colors_255_ = false;
    std::vector<Rgba> colors_;
    bool normals_ok_ = true;
    std::vector<Vec3> normals_;            // the `vn` values, while they may still be used
    std::vector<std::int64_t> normal_of_;  // per vertex: its `vn` (0-based), -1 while unseen
};

}  // namespace

std::optional<MeshCounts> count_obj(std::string_view head, std::uint64_t total_bytes)
{
    double v_lines = 0, v_bytes = 0, f_lines = 0, f_bytes = 0;
    std::size_t at = 0;
    // Only whole lines: the last one of the head may be cut.
    for (std::size_t end; (end = head.find('\n', at)) != std::string_view::npos; at = end + 1) {
        const std::string_view line = head.substr(at, end + 1 - at);
        if (line.starts_with("v ")) {
            ++v_lines;
            v_bytes += double(line.size());
        } else if (line.starts_with("f ")) {
            ++f_lines;
            f_bytes += double(line.size());
        }
    }
    if (v_lines == 0) {
        return std::nullopt;
    }
    const double lv = v_bytes / v_lines;
    const double lf = f_lines > 0 ? f_bytes / f_lines : 0.8 * lv;
    const double faces = double(total_bytes) / (lf + lv / 2);
    return MeshCounts{.vertices = faces / 2, .faces = faces, .exact = false};
}

TriangleMesh read_obj(const ReadInput& input, Progress& progress)
{
    TriangleMesh mesh = Parser(input, progress).run();
    progress.check(1.0, "reading OBJ");  // the contract kit's "progress reaches 100 %"
    return mesh;
}

std::string write_obj(const TriangleMesh& mesh)
{
    const bool colors = !mesh.colors.empty();
    const bool normals = !mesh.normals.empty();
    std::string out;
    out.reserve(mesh.n_vertices() * (colors ? 90 : 60) * (normals ? 2 : 1) +
                mesh.n_faces() * (normals ? 48 : 24) + 64);
    out += "# written by meshdiff: " + std::to_string(mesh.n_vertices()) + " vertices, " +
           std::to_string(mesh.n_faces()) + " triangles\n";
    char buf[192];
    for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
        const Vec3& p = mesh.positions[v];
        int n = std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g", p.x, p.y, p.z);
        out.append(buf, static_cast<std::size_t>(n));
        if (colors) {
            const Rgba& c = mesh.colors[v];
            n = std::snprintf(buf, sizeof buf, " %.9g %.9g %.9g", c.r, c.g, c.b);
            out.append(buf, static_cast<std::size_t>(n));
        }
        out += '\n';
    }
    if (normals) {
        for (const Vec3& d : mesh.normals) {
            const int n = std::snprintf(buf, sizeof buf, "vn %.17g %.17g %.17g\n", d.x, d.y, d.z);
            out.append(buf, static_cast<std::size_t>(n));
        }
    }
    for (const Face& f : mesh.faces) {
        const unsigned a = f[0] + 1u, b = f[1] + 1u, c = f[2] + 1u;
        const int n =
            normals ? std::snprintf(buf, sizeof buf, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c)
                    : std::snprintf(buf, sizeof buf, "f %u %u %u\n", a, b, c);
        out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
}

}  // namespace meshdiff::obj
