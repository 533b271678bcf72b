// SPDX-License-Identifier: MIT
#include "stl_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/warnings.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

using Corner = std::array<float, 3>;
using Triangle = std::array<Corner, 3>;

TriangleMesh read(std::string_view bytes, bool weld = true, const std::string& source = "test.stl")
{
    return stl::read_stl(ReadInput{source, bytes}, weld);
}

template <class E>
std::string error_of(std::string_view bytes, const std::string& source = "test.stl")
{
    return test::error_message<E>([&] { read(bytes, true, source); });
}

void put_u32(std::string& out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i) {
        out += static_cast<char>((v >> (8 * i)) & 0xFF);
    }
}

void put_f32(std::string& out, float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put_u32(out, u);
}

//! Binary STL with the given header text (padded with NUL to 80 bytes) and triangle count.
std::string binary_stl(const std::vector<Triangle>& tris, std::string header = "meshdiff test",
                       std::uint32_t count = std::numeric_limits<std::uint32_t>::max())
{
    header.resize(80, '\0');
    std::string out = header;
    put_u32(out, count == std::numeric_limits<std::uint32_t>::max()
                     ? static_cast<std::uint32_t>(tris.size())
                     : count);
    for (const Triangle& t : tris) {
        for (int k = 0; k < 3; ++k) {
            put_f32(out, 0.f);  // normal: ignored by the reader
        }
        for (const Corner& c : t) {
            for (float f : c) {
                put_f32(out, f);
            }
        }
        out += std::string(2, '\0');
    }
    return out;
}

std::string ascii_stl(const std::vector<Triangle>& tris, const std::string& name = "tet")
{
    std::string out = "solid " + name + "\n";
    char buf[128];
    for (const Triangle& t : tris) {
        out += "  facet normal 0 0 0\n    outer loop\n";
        for (const Corner& c : t) {
            std::snprintf(buf, sizeof buf, "      vertex %.9g %.9g %.9g\n", c[0], c[1], c[2]);
            out += buf;
        }
        out += "    endloop\n  endfacet\n";
    }
    return out + "endsolid " + name + "\n";
}

// clang-format off
const std::vector<Triangle> tetrahedron = {
    {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}},
    {{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
    {{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}},
    {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
};
// clang-format on

void expect_welded_tetrahedron(const TriangleMesh& m)
{
    ASSERT_EQ(m.n_vertices(), 4u);
    // First appearance order: (0,0,0), (0,1,0), (1,0,0), (0,0,1).
    EXPECT_EQ(m.positions[0], (Vec3{0, 0, 0}));
    EXPECT_EQ(m.positions[1], (Vec3{0, 1, 0}));
    EXPECT_EQ(m.positions[2], (Vec3{1, 0, 0}));
    EXPECT_EQ(m.positions[3], (Vec3{0, 0, 1}));
    const std::vector<Face> want = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {2, 1, 3}};
    EXPECT_EQ(m.faces, want);
    EXPECT_EQ(m.source_polygons, 0u);
    EXPECT_TRUE(m.normals.empty());
}

}  // namespace

TEST(StlReader, SpiderHasTheDocumentedCountsAfterWelding)
{
    MESHDIFF_REQUIRE_DATA("Spider_binary.stl");
    const std::string bytes = test::read_bytes(data_path_);
    const TriangleMesh m = stl::read_stl(ReadInput{data_path_.string(), bytes}, true);
    EXPECT_EQ(m.n_vertices(), 722u);
    EXPECT_EQ(m.n_faces(), 1368u);  // degenerate triangles included
    EXPECT_NO_THROW(check_mesh(m, data_path_.string()));
    const std::size_t degenerate =
        static_cast<std::size_t>(std::count_if(m.faces.begin(), m.faces.end(), [](const Face& f) {
            return f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
        }));
    EXPECT_GT(degenerate, 0u);

    const TriangleMesh raw = stl::read_stl(ReadInput{data_path_.string(), bytes}, false);
    EXPECT_EQ(raw.n_vertices(), 3u * 1368u);
}

TEST(StlReader, AsciiAndBinaryTetrahedronGiveTheSameWeldedMesh)
{
    const std::string ascii = ascii_stl(tetrahedron);
    const std::string binary = binary_stl(tetrahedron);
    const TriangleMesh a = read(ascii);
    const TriangleMesh b = read(binary);
    expect_welded_tetrahedron(a);
    expect_welded_tetrahedron(b);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.faces, b.faces);
}

TEST(StlReader, BinaryWhoseHeaderBeginsWithSolidIsReadAsBinary)
{
    expect_welded_tetrahedron(read(binary_stl(tetrahedron, "solid tet exported by a CAD tool")));
    expect_welded_tetrahedron(read(binary_stl(tetrahedron, "SOLID")));
    // Even a header that looks like the start of an ascii facet.
    expect_welded_tetrahedron(read(binary_stl(tetrahedron, "solid x\nfacet normal 0 0 1\n")));
}

TEST(StlReader, DamagedBinaryWithSolidHeaderGetsTheBinaryDiagnosis)
{
    std::string bytes = binary_stl(tetrahedron, "solid tet");
    bytes.resize(bytes.size() - 30);
    const std::string msg = error_of<IOError>(bytes);
    EXPECT_NE(msg.find("truncated: header says 4 triangles, file holds 3"), std::string::npos)
        << msg;
}

TEST(StlReader, WithoutWeldingEveryTriangleHasItsOwnCorners)
{
    const TriangleMesh m = read(binary_stl(tetrahedron), false);
    ASSERT_EQ(m.n_vertices(), 12u);
    ASSERT_EQ(m.n_faces(), 4u);
    for (std::uint32_t f = 0; f < 4; ++f) {
        EXPECT_EQ(m.faces[f], (Face{3 * f, 3 * f + 1, 3 * f + 2}));
        for (int k = 0; k < 3; ++k) {
            const Corner& c = tetrahedron[f][static_cast<std::size_t>(k)];
            EXPECT_EQ(m.positions[3 * f + static_cast<std::uint32_t>(k)], (Vec3{c[0], c[1], c[2]}));
        }
    }
    EXPECT_EQ(read(ascii_stl(tetrahedron), false).positions, m.positions);
}

TEST(StlReader, DegenerateTrianglesAreKept)
{
    const std::vector<Triangle> tris = {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                                        {{{1, 0, 0}, {1, 0, 0}, {0, 1, 0}}}};
    const TriangleMesh m = read(binary_stl(tris));
    EXPECT_EQ(m.n_vertices(), 3u);
    const std::vector<Face> want = {{0, 1, 2}, {1, 1, 2}};
    EXPECT_EQ(m.faces, want);
}

TEST(StlReader, WeldingComparesBitsButTreatsBothZerosAlike)
{
    const float tiny = std::nextafter(0.f, 1.f);
    const std::vector<Triangle> tris = {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                                        {{{-0.f, 0, -0.f}, {tiny, 0, 0}, {0, 1, 0}}}};
    const TriangleMesh m = read(binary_stl(tris));
    EXPECT_EQ(m.n_vertices(), 4u);  // -0 welds with 0; the smallest subnormal does not
    const std::vector<Face> want = {{0, 1, 2}, {0, 3, 2}};
    EXPECT_EQ(m.faces, want);
}

TEST(StlReader, WeldingALargeGridIsCorrect)
{
    // 300 x 300 quads: 180000 triangles over 301^2 distinct corners, enough to grow the table.
    const int n = 300;
    std::vector<Triangle> tris;
    tris.reserve(2 * n * n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const auto x0 = static_cast<float>(i) * 0.01f, x1 = static_cast<float>(i + 1) * 0.01f;
            const auto y0 = static_cast<float>(j) * 0.01f, y1 = static_cast<float>(j + 1) * 0.01f;
            tris.push_back({{{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}}});
            tris.push_back({{{x0, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}});
        }
    }
    const TriangleMesh m = read(binary_stl(tris));
    EXPECT_EQ(m.n_vertices(), static_cast<std::size_t>((n + 1) * (n + 1)));
    EXPECT_EQ(m.n_faces(), tris.size());
    EXPECT_NO_THROW(check_mesh(m, "grid"));
    for (std::size_t f = 0; f < tris.size(); f += 997) {
        for (int k = 0; k < 3; ++k) {
            const Corner& c = tris[f][static_cast<std::size_t>(k)];
            EXPECT_EQ(m.positions[m.faces[f][static_cast<std::size_t>(k)]],
                      (Vec3{c[0], c[1], c[2]}));
        }
    }
}

TEST(StlReader, AsciiWithSeveralSolidsCrlfAndUpperCase)
{
    std::string text = ascii_stl({tetrahedron[0], tetrahedron[1]}, "first") +
                       ascii_stl({tetrahedron[2], tetrahedron[3]}, "second");
    std::string crlf;
    for (char c : text) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    }
    expect_welded_tetrahedron(read(crlf));

    const std::string upper =
        "SOLID Part\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\n"
        "VERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID Part\n";
    EXPECT_EQ(read(upper).n_faces(), 1u);
}

TEST(StlReader, AsciiNanNormalsAndTrailingPaddingAreAccepted)
{
    const std::string text =
        "solid t\nfacet normal -nan nan inf\nouter loop\nvertex 0 0 0\n"
        "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    EXPECT_EQ(read(text + std::string(5, '\0')).n_faces(), 1u);
}

TEST(StlReader, AsciiPolygonFacetBecomesAFan)
{
    const std::string text =
        "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n";
    const TriangleMesh m = read(text);
    const std::vector<Face> want = {{0, 1, 2}, {0, 2, 3}};
    EXPECT_EQ(m.faces, want);
    EXPECT_EQ(m.source_polygons, 1u);
}

TEST(StlReader, BinaryTrailingBytesAreIgnored)
{
    expect_welded_tetrahedron(read(binary_stl(tetrahedron) + "trailing junk"));
}

TEST(StlReader, BytesPastTheDeclaredTrianglesAreNamedInAWarning)
{
    // The header said 1 triangle, the file held 4: one face was read with exit 0 and no word.
    std::vector<std::string> warnings;
    const auto old = set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
    const TriangleMesh m = read(binary_stl(tetrahedron, "short count", 1), true, "c.stl");
    EXPECT_EQ(m.n_faces(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "c.stl: byte 134: the header says 1 triangle, but 150 more bytes "
              "follow (3 more triangles); they are ignored");
    warnings.clear();
    read(binary_stl(tetrahedron) + "junk", true, "j.stl");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "j.stl: byte 284: the header says 4 triangles, but 4 more bytes "
              "follow; they are ignored");
    warnings.clear();
    read(binary_stl(tetrahedron));
    EXPECT_TRUE(warnings.empty());
    set_warning_handler(old);
}

TEST(StlReader, TruncatedBinaryNamesClaimAndContent)
{
    std::string bytes = binary_stl(tetrahedron, "x", 12);
    bytes.resize(bytes.size() - 60);
    const std::string msg = error_of<IOError>(bytes);
    EXPECT_EQ(msg, "test.stl: byte 80: truncated: header says 12 triangles, file holds 2");
}

TEST(StlReader, HugeClaimedCountDoesNotAllocate)
{
    // 2^31 and 2^32 - 1 triangles would be 100 GiB and 200 GiB: refused before any allocation.
    EXPECT_NE(error_of<IOError>(binary_stl(tetrahedron, "x", 0x80000000u)).find("file holds 4"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>(binary_stl({}, "x", 0xFFFFFFFFu - 1)).find("file holds 0"),
              std::string::npos);
}

TEST(StlReader, EmptyAndZeroTriangleFilesAreErrors)
{
    EXPECT_NE(error_of<InvalidInputError>("").find("test.stl: byte 0: empty file"),
              std::string::npos);
    EXPECT_NE(error_of<InvalidInputError>(binary_stl({})).find("no triangles"), std::string::npos);
    EXPECT_NE(error_of<InvalidInputError>("solid a\nendsolid a\n").find("no triangles"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>("hello").find("test.stl: byte 5:"), std::string::npos);
}

TEST(StlReader, NonFiniteCoordinatesNameTheTriangle)
{
    std::vector<Triangle> tris = tetrahedron;
    tris[2][1][0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(error_of<InvalidInputError>(binary_stl(tris)).find("test.stl: triangle 2:"),
              std::string::npos);
    tris[2][1][0] = std::numeric_limits<float>::infinity();
    const std::string ascii = ascii_stl(tris);
    const std::string msg = error_of<InvalidInputError>(ascii);
    // solid line, then 7 lines per facet: facet 2's second vertex is on line 1 + 14 + 4 = 19.
    EXPECT_NE(msg.find("test.stl:19: facet 2: non-finite"), std::string::npos) << msg;
}

TEST(StlReader, AsciiErrorsNameTheLine)
{
    const std::string two =
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "endloop\nendfacet\nendsolid t\n";
    const std::string msg = error_of<InvalidInputError>(two);
    EXPECT_NE(msg.find("test.stl:6: facet 0 has 2 vertices"), std::string::npos) << msg;

    std::string bad = ascii_stl(tetrahedron);
    bad.replace(bad.find("vertex 1 0 0"), 12, "vertex 1 O 0");
    EXPECT_NE(error_of<IOError>(bad).find("test.stl:6: expected a vertex coordinate"),
              std::string::npos);

    const std::string cut = ascii_stl(tetrahedron).substr(0, 100);
    EXPECT_NE(error_of<IOError>(cut).find("test.stl:"), std::string::npos);
}

TEST(StlBadInput, EveryCorpusFileGivesOneClearError)
{
    const auto files = test::bad_files("stl");
    ASSERT_FALSE(files.empty());
    for (const fs::path& path : files) {
        const std::string bytes = test::read_bytes(path);
        for (const bool weld : {true, false}) {
            test::expect_located_error(
                [&] {
                    // As load_mesh: the reader, then core's common validation.
                    check_mesh(stl::read_stl(ReadInput{path.string(), bytes}, weld), path.string());
                },
                path.string());
        }
    }
}

TEST(StlPlugin, WeldParameterReachesTheReader)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const ComponentInfo& info = reg.find(ComponentKind::Reader, "stl");
    ASSERT_EQ(info.params.size(), 1u);
    EXPECT_EQ(info.params[0].key, "weld");
    EXPECT_EQ(std::get<bool>(info.params[0].default_value), true);
    const fs::path path = test::temp_dir() / "tet.stl";
    const std::string bytes = binary_stl(tetrahedron);
    write_file_atomic(path, bytes);
    EXPECT_EQ(load_mesh(reg, path.string()).n_vertices(), 4u);
    EXPECT_EQ(load_mesh(reg, path.string(), {{"stl.weld", "false"}}).n_vertices(), 12u);
}
