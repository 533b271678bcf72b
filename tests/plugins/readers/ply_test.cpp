// SPDX-License-Identifier: MIT
#include "ply_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/warnings.h"
#include "test_support.h"

namespace {

using namespace meshdiff;
namespace fs = std::filesystem;

TriangleMesh read(const std::string& bytes, const std::string& source = "test.ply")
{
    return ply::read_ply({source, bytes});
}

//! Builds binary PLY bodies value by value in either byte order.
class Bytes
{
public:
    explicit Bytes(bool little) : little_(little) {}
    template <class T>
    Bytes& put(T v)
    {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if (little_ != (std::endian::native == std::endian::little)) {
            std::reverse(b, b + sizeof(T));
        }
        data_.append(reinterpret_cast<const char*>(b), sizeof(T));
        return *this;
    }
    const std::string& str() const { return data_; }

private:
    bool little_;
    std::string data_;
};

//! What one read mesh holds, for comparing meshes (NaN-free fields compare with ==).
void expect_same(const TriangleMesh& a, const TriangleMesh& b)
{
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.faces, b.faces);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.source_polygons, b.source_polygons);
    ASSERT_EQ(a.vertex_fields.size(), b.vertex_fields.size());
    for (std::size_t i = 0; i < a.vertex_fields.size(); ++i) {
        EXPECT_EQ(a.vertex_fields[i].name, b.vertex_fields[i].name);
        EXPECT_EQ(a.vertex_fields[i].values, b.vertex_fields[i].values);
    }
    ASSERT_EQ(a.face_fields.size(), b.face_fields.size());
    for (std::size_t i = 0; i < a.face_fields.size(); ++i) {
        EXPECT_EQ(a.face_fields[i].name, b.face_fields[i].name);
        EXPECT_EQ(a.face_fields[i].values, b.face_fields[i].values);
    }
}

template <class E>
std::string error_of(const std::string& bytes, const std::string& source = "t.ply")
{
    return test::error_message<E>([&] { read(bytes, source); });
}

// ---------------------------------------------------------------------------------------------
// Real meshes (../shared/data, SOURCES.md)

struct RealFile
{
    const char* name;
    std::size_t vertices;
    std::size_t faces;
};

class RealPly : public ::testing::TestWithParam<RealFile>
{
};

TEST_P(RealPly, CountsMatchSources)
{
    const RealFile& f = GetParam();
    MESHDIFF_REQUIRE_DATA(f.name);
    const TriangleMesh mesh = read(test::read_bytes(data_path_), data_path_.string());
    EXPECT_EQ(mesh.n_vertices(), f.vertices) << f.name;
    EXPECT_EQ(mesh.n_faces(), f.faces) << f.name;
    EXPECT_EQ(mesh.source_polygons, 0u) << f.name << " has only triangles";
    EXPECT_NO_THROW(check_mesh(mesh, f.name));
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, RealPly,
    ::testing::Values(RealFile{"bun_zipper.ply", 35947, 69451},
                      RealFile{"bun_zipper_res2.ply", 8171, 16301},
                      RealFile{"bun_zipper_res3.ply", 1889, 3851},
                      RealFile{"bun_zipper_res4.ply", 453, 948}, RealFile{"cow.ply", 2903, 5804},
                      RealFile{"cow_burkardt.ply", 2903, 5804}, RealFile{"horse.ply", 48485, 96966},
                      RealFile{"igea.ply", 134345, 268686}, RealFile{"footbones.ply", 2154, 4204}),
    [](const auto& info) {
        std::string n = info.param.name;
        std::replace_if(
            n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
        return n;
    });

TEST(PlyReal, BunnyKeepsConfidenceAndIntensityAsFields)
{
    MESHDIFF_REQUIRE_DATA("bun_zipper.ply");
    const TriangleMesh mesh = read(test::read_bytes(data_path_));
    ASSERT_NE(mesh.vertex_field("confidence"), nullptr);
    ASSERT_NE(mesh.vertex_field("intensity"), nullptr);
    EXPECT_EQ(mesh.vertex_fields.size(), 2u);
    EXPECT_EQ(mesh.vertex_field("confidence")->values.size(), mesh.n_vertices());
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.colors.empty());
    // First vertex line of the file: -0.0378297 0.12794 0.00447467 0.850855 0.5
    EXPECT_EQ(mesh.positions[0].x, static_cast<double>(-0.0378297f));
    EXPECT_EQ(mesh.vertex_field("confidence")->values[0], static_cast<double>(0.850855f))
        << "ascii values are rounded to their declared type, as binary ones are";
    EXPECT_EQ(mesh.vertex_field("intensity")->values[0], 0.5);
}

TEST(PlyReal, HorseHasNormalsAsStored)
{
    MESHDIFF_REQUIRE_DATA("horse.ply");
    const TriangleMesh mesh = read(test::read_bytes(data_path_));
    ASSERT_EQ(mesh.normals.size(), mesh.n_vertices());
    EXPECT_TRUE(mesh.vertex_fields.empty());
    // VCG wrote unnormalised (area-weighted) normals; they are kept as read.
    EXPECT_EQ(mesh.normals[0], (Vec3{1.7324599027633667, -1.2141895294189453, 6.249112129211426}));
    EXPECT_EQ(mesh.positions[0].y, static_cast<double>(-0.0401785f));
}

// cow.ply (tristrips) and cow.off (faces) hold the same triangles, winding included: this pins
// the strip decoding rule (swap the first two corners of every odd triangle).
TEST(PlyReal, CowStripsDecodeToTheTrianglesOfCowOff)
{
    MESHDIFF_REQUIRE_DATA("cow.ply");
    const fs::path off = test::shared_data_dir() / "cow.off";
    if (!fs::exists(off)) {
        GTEST_SKIP() << "cow.off not found";
    }
    const TriangleMesh mesh = read(test::read_bytes(data_path_));
    std::istringstream text(test::read_bytes(off));
    std::string magic;
    std::size_t nv = 0, nf = 0, ne = 0;
    text >> magic >> nv >> nf >> ne;
    std::string line;
    std::getline(text, line);
    for (std::size_t i = 0; i < nv; ++i) {
        std::getline(text, line);
    }
    auto canonical = [](Face f) {
        std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
        return f;
    };
    std::set<Face> expected;
    for (std::size_t i = 0; i < nf; ++i) {
        std::size_t n = 0;
        Face f{};
        text >> n >> f[0] >> f[1] >> f[2];
        std::getline(text, line);
        expected.insert(canonical(f));
    }
    std::set<Face> got;
    for (const Face& f : mesh.faces) {
        got.insert(canonical(f));
    }
    EXPECT_EQ(got, expected);
}

// ---------------------------------------------------------------------------------------------
// One small mesh in the three encodings

// 5 vertices (x y z nx ny nz red green blue quality), a quad and a triangle (with a face
// property `flags`), and an unknown element `material` before the faces with a list and a
// scalar, which must be stepped over.
const char* const small_header_tail =
    "comment a quad and a triangle\n"
    "obj_info made by hand\n"
    "element vertex 5\n"
    "property float x\nproperty float y\nproperty double z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "property float quality\n"
    "element material 2\n"
    "property list ushort float coefficients\n"
    "property int32 id\n"
    "element face 2\n"
    "property list uchar int vertex_indices\n"
    "property short flags\n"
    "end_header\n";

struct SmallVertex
{
    float x, y;
    double z;
    float nx, ny, nz;
    unsigned char r, g, b;
    float quality;
};

const SmallVertex small_vertices[5] = {
    {0, 0, 0, 0, 0, 1, 255, 0, 0, 0.5f},
    {1, 0, 0, 0, 0, 1, 0, 255, 0, 1.25f},
    {1, 1, 0.1, 0, 0, 1, 0, 0, 255, -2},
    {0, 1, 0, 0, 0, 1, 51, 102, 153, 3},
    {0.5f, 0.5f, 1.0 / 3.0, 0, 1, 0, 10, 20, 30, 1e-3f},
};

std::string small_ascii()
{
    std::string s = std::string("ply\nformat ascii 1.0\n") + small_header_tail;
    char buf[256];
    for (const SmallVertex& v : small_vertices) {
        std::snprintf(buf, sizeof buf, "%.9g %.9g %.17g %.9g %.9g %.9g %d %d %d %.9g\n", v.x, v.y,
                      v.z, v.nx, v.ny, v.nz, v.r, v.g, v.b, v.quality);
        s += buf;
    }
    s += "3 0.25 0.5 0.75 7\n0 8\n";
    s += "4 0 1 2 3 -1\n3 1 4 2 12\n";
    return s;
}

std::string small_binary(bool little)
{
    Bytes b(little);
    for (const SmallVertex& v : small_vertices) {
        b.put(v.x).put(v.y).put(v.z).put(v.nx).put(v.ny).put(v.nz).put(v.r).put(v.g).put(v.b);
        b.put(v.quality);
    }
    b.put(std::uint16_t{3}).put(0.25f).put(0.5f).put(0.75f).put(std::int32_t{7});
    b.put(std::uint16_t{0}).put(std::int32_t{8});
    b.put(std::uint8_t{4}).put(0).put(1).put(2).put(3).put(std::int16_t{-1});
    b.put(std::uint8_t{3}).put(1).put(4).put(2).put(std::int16_t{12});
    return std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
           " 1.0\n" + small_header_tail + b.str();
}

TEST(PlyEncodings, AsciiLittleAndBigEndianGiveTheSameMesh)
{
    const TriangleMesh a = read(small_ascii());
    const TriangleMesh le = read(small_binary(true));
    const TriangleMesh be = read(small_binary(false));
    expect_same(a, le);
    expect_same(a, be);
}

TEST(PlyEncodings, SmallMeshContent)
{
    const TriangleMesh m = read(small_binary(true));
    ASSERT_EQ(m.n_vertices(), 5u);
    ASSERT_EQ(m.n_faces(), 3u);
    EXPECT_EQ(m.source_polygons, 2u) << "a quad and a triangle";
    EXPECT_EQ(m.faces[0], (Face{0, 1, 2}));
    EXPECT_EQ(m.faces[1], (Face{0, 2, 3}));
    EXPECT_EQ(m.faces[2], (Face{1, 4, 2}));
    EXPECT_EQ(m.positions[4], (Vec3{0.5, 0.5, 1.0 / 3.0}));
    ASSERT_EQ(m.normals.size(), 5u);
    EXPECT_EQ(m.normals[4], (Vec3{0, 1, 0}));
    ASSERT_EQ(m.colors.size(), 5u);
    EXPECT_EQ(m.colors[0], (Rgba{1, 0, 0, 1}));
    EXPECT_EQ(m.colors[3], (Rgba{51 / 255.f, 102 / 255.f, 153 / 255.f, 1}));
    ASSERT_EQ(m.vertex_fields.size(), 1u);
    const NamedField* q = m.vertex_field("quality");
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->values, (std::vector<double>{0.5, 1.25, -2, 3, static_cast<double>(1e-3f)}));
    ASSERT_EQ(m.face_fields.size(), 1u);
    const NamedField* flags = m.face_field("flags");
    ASSERT_NE(flags, nullptr);
    EXPECT_EQ(flags->values, (std::vector<double>{-1, -1, 12})) << "per triangle";
}

TEST(PlyEncodings, EveryScalarTypeName)
{
    // One vertex property per type name; the sized and the classic names are the same types.
    const char* names[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                           "float", "double", "int8",    "uint8",  "int16", "uint16",
                           "int32", "uint32", "float32", "float64"};
    std::string header =
        "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n";
    for (const char* n : names) {
        header += std::string("property ") + n + " p_" + n + "\n";
    }
    header += "element face 1\nproperty list uint16 uint32 vertex_indices\nend_header\n";
    Bytes b(false);
    for (int v = 0; v < 3; ++v) {
        b.put(float(v)).put(float(v * v)).put(0.f);
        for (int k = 0; k < 2; ++k) {
            b.put(std::int8_t(-v)).put(std::uint8_t(200 + v)).put(std::int16_t(-300 * v));
            b.put(std::uint16_t(60000 + v)).put(std::int32_t(-70000 * v));
            b.put(std::uint32_t(4000000000u + v)).put(0.25f * v).put(1e300 * v);
        }
    }
    b.put(std::uint16_t{3}).put(0u).put(1u).put(2u);
    const TriangleMesh m = read(header + b.str());
    ASSERT_EQ(m.vertex_fields.size(), 16u);
    const double expected[8] = {-2, 202, -600, 60002, -140000, 4000000002.0, 0.5, 2e300};
    for (int k = 0; k < 16; ++k) {
        const std::string name = std::string("p_") + names[k];
        ASSERT_NE(m.vertex_field(name), nullptr) << name;
        EXPECT_EQ(m.vertex_field(name)->values[2], expected[k % 8]) << name;
    }
    EXPECT_EQ(m.faces[0], (Face{0, 1, 2}));
}

TEST(PlyEncodings, CrlfHeaderAndBodyAndFloatColours)
{
    const std::string text =
        "ply\r\nformat ascii 1.0\r\ncomment crlf\r\nelement vertex 3\r\n"
        "property float32 x\r\nproperty float32 y\r\nproperty float32 z\r\n"
        "property float red\r\nproperty float green\r\nproperty float blue\r\n"
        "property float alpha\r\n"
        "element face 1\r\nproperty list uint8 int32 vertex_indices\r\n"
        "end_header\r\n"
        "0 0 0 1 0.5 0 0.25\r\n1 0 0 0 0 0 1\r\n0 1 0 2 -1 0 1\r\n"
        "3 0 1 2\r\n";
    const TriangleMesh m = read(text);
    ASSERT_EQ(m.n_faces(), 1u);
    ASSERT_EQ(m.colors.size(), 3u);
    EXPECT_EQ(m.colors[0], (Rgba{1, 0.5f, 0, 0.25f}));
    EXPECT_EQ(m.colors[2], (Rgba{1, 0, 0, 1})) << "float channels are clamped to 0..1";
}

TEST(PlyEncodings, FacesBeforeVerticesAndTrailingUnknownElement)
{
    const std::string text =
        "ply\nformat ascii 1.0\nelement face 1\n"
        "property list uchar uint vertex_index\n"
        "element vertex 3\nproperty double x\nproperty double y\n"
        "property double z\nelement extra 2\nproperty list int int stuff\n"
        "end_header\n3 2 1 0\n0 0 0\n1 0 0\n0 1 0\n2 5 6\n0\n";
    const TriangleMesh m = read(text);
    EXPECT_EQ(m.faces[0], (Face{2, 1, 0}));
    EXPECT_EQ(m.n_vertices(), 3u);
}

TEST(PlyEncodings, UnknownBinaryElementWithListsIsSteppedOver)
{
    Bytes b(true);
    b.put(std::int32_t{2}).put(1.0).put(2.0).put(std::uint8_t{9});
    b.put(std::int32_t{0}).put(std::uint8_t{9});
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
        b.put(v);
    }
    b.put(std::uint8_t{3}).put(0).put(1).put(2);
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement junk 2\n"
        "property list int double values\nproperty uchar tag\n"
        "element vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    const TriangleMesh m = read(header + b.str());
    EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
    EXPECT_EQ(m.faces[0], (Face{0, 1, 2}));
}

// ---------------------------------------------------------------------------------------------
// Triangle strips

TEST(PlyStrips, RestartAlternatingWindingAndDegenerateJoints)
{
    // Strip 0 1 2 3 -> (0 1 2) (2 1 3); -1 restarts; strip 4 5 6 6 7 8: (4 5 6), (5 6 6) and
    // (6 6 7) are joints and dropped, (6 7 8) is the 4th triangle of its strip: odd, swapped.
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\n"
        "property float y\nproperty float z\nelement tristrips 1\n"
        "property list int int vertex_indices\nend_header\n";
    std::string body;
    for (int v = 0; v < 9; ++v) {
        body +=
            std::to_string(v) + " " + std::to_string(v % 3) + " " + std::to_string(v / 3) + "\n";
    }
    body += "11 0 1 2 3 -1 4 5 6 6 7 8\n";
    const TriangleMesh m = read(header + body);
    ASSERT_EQ(m.n_faces(), 4u);
    EXPECT_EQ(m.faces[0], (Face{0, 1, 2}));
    EXPECT_EQ(m.faces[1], (Face{2, 1, 3}));
    EXPECT_EQ(m.faces[2], (Face{4, 5, 6}));
    EXPECT_EQ(m.faces[3], (Face{7, 6, 8}));
    EXPECT_EQ(m.source_polygons, 0u);
}

TEST(PlyStrips, BinaryBigEndianStripsAndStripIndexOutOfRange)
{
    const std::string header =
        "ply\nformat binary_big_endian 1.0\nelement vertex 4\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element tristrips 1\nproperty list int int vertex_indices\n"
        "end_header\n";
    Bytes b(false);
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f}) {
        b.put(v);
    }
    Bytes good = b;
    good.put(std::int32_t{4}).put(0).put(1).put(2).put(3);
    const TriangleMesh m = read(header + good.str());
    ASSERT_EQ(m.n_faces(), 2u);
    EXPECT_EQ(m.faces[1], (Face{2, 1, 3}));

    b.put(std::int32_t{4}).put(0).put(1).put(2).put(4);
    const std::string what = error_of<InvalidInputError>(header + b.str(), "s.ply");
    EXPECT_NE(what.find("s.ply: tristrips 0 (byte "), std::string::npos) << what;
    EXPECT_NE(what.find("uses vertex 4, but there are 4 vertices"), std::string::npos) << what;
}

// ---------------------------------------------------------------------------------------------
// Writer

TriangleMesh writer_mesh()
{
    TriangleMesh m;
    m.positions = {{0.1, 1.0 / 3.0, -0.0}, {1e-300, 2.5, 7}, {-3, 1e300, 0.7}, {5, 6, 7}};
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    m.normals = {{0, 0, 1}, {0.5, 0.25, 0.125}, {1, 0, 0}, {0, -1, 0}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 0}, {51 / 255.f, 1, 0, 1}, {0, 0, 1, 128 / 255.f}};
    m.set_vertex_field("distance", {0.5, 0.25, -1, 3});
    m.set_vertex_field("mean curvature", {1, 2, 3, 4});
    m.set_vertex_field("x", {9, 8, 7, 6});
    m.set_face_field("area", {0.75, 1.5});
    return m;
}

void expect_round_trip(bool binary)
{
    const TriangleMesh in = writer_mesh();
    const std::string bytes = ply::write_ply(in, binary);
    EXPECT_EQ(bytes.find(binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n"), 4u);
    const TriangleMesh out = read(bytes);
    EXPECT_EQ(out.positions, in.positions) << "doubles are exact";
    EXPECT_TRUE(std::signbit(out.positions[0].z)) << "-0 stays -0";
    EXPECT_EQ(out.faces, in.faces);
    EXPECT_EQ(out.normals, in.normals);
    EXPECT_EQ(out.colors, in.colors);
    ASSERT_EQ(out.vertex_fields.size(), 3u);
    EXPECT_EQ(out.vertex_fields[0].name, "distance");
    EXPECT_EQ(out.vertex_fields[0].values, in.vertex_fields[0].values);
    EXPECT_EQ(out.vertex_fields[1].name, "mean_curvature") << "whitespace becomes _";
    EXPECT_EQ(out.vertex_fields[1].values, in.vertex_fields[1].values);
    EXPECT_EQ(out.vertex_fields[2].name, "x_2") << "a reserved name gets a suffix";
    EXPECT_EQ(out.vertex_fields[2].values, in.vertex_fields[2].values);
    ASSERT_EQ(out.face_fields.size(), 1u);
    EXPECT_EQ(out.face_fields[0].name, "area");
    EXPECT_EQ(out.face_fields[0].values, in.face_fields[0].values);
    EXPECT_EQ(ply::write_ply(out, binary).size(), bytes.size());
}

TEST(PlyWriter, BinaryRoundTrip)
{
    expect_round_trip(true);
}
TEST(PlyWriter, AsciiRoundTrip)
{
    expect_round_trip(false);
}

TEST(PlyWriter, BareMeshAndFieldsStoredAsFloat)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.faces = {{0, 1, 2}};
    m.set_vertex_field("d", {0.1, 0.2, std::numeric_limits<double>::quiet_NaN()});
    for (bool binary : {true, false}) {
        const std::string bytes = ply::write_ply(m, binary);
        EXPECT_EQ(bytes.find("nx"), std::string::npos);
        EXPECT_EQ(bytes.find("red"), std::string::npos);
        EXPECT_NE(bytes.find("property float d\n"), std::string::npos);
        const TriangleMesh out = read(bytes);
        EXPECT_EQ(out.positions, m.positions);
        EXPECT_TRUE(out.normals.empty());
        EXPECT_TRUE(out.colors.empty());
        EXPECT_EQ(out.vertex_field("d")->values[0], static_cast<double>(0.1f));
        EXPECT_TRUE(std::isnan(out.vertex_field("d")->values[2]));
    }
}

TEST(PlyWriter, RealMeshRoundTrip)
{
    MESHDIFF_REQUIRE_DATA("bun_zipper_res2.ply");
    const TriangleMesh in = read(test::read_bytes(data_path_));
    for (bool binary : {true, false}) {
        const TriangleMesh out = read(ply::write_ply(in, binary));
        expect_same(in, out);
    }
}

// ---------------------------------------------------------------------------------------------
// Errors

const std::string tri_header_ascii =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";
const std::string tri_header_binary =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 2\n"
    "property list uchar int vertex_indices\nend_header\n";

std::string three_vertices_le()
{
    Bytes b(true);
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
        b.put(v);
    }
    return b.str();
}

TEST(PlyErrors, HeaderErrorsNameTheLine)
{
    EXPECT_EQ(error_of<IOError>(""), "t.ply:1: empty file; a PLY file starts with the line 'ply'");
    EXPECT_EQ(error_of<IOError>("OFF\n3 1 0\n"),
              "t.ply:1: not a PLY file: the first line must be 'ply'");
    EXPECT_EQ(error_of<IOError>("ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\n"),
              "t.ply:4: expected 'property TYPE NAME' with a PLY type, found 'property flot x'");
    EXPECT_EQ(error_of<IOError>("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
              "t.ply:5: the header has no end_header line");
    EXPECT_EQ(error_of<IOError>("ply\nformat ascii 1.0\nelement vertex -3\n"),
              "t.ply:3: expected 'element NAME COUNT' with a count of 0 or more, found "
              "'element vertex -3'");
    EXPECT_EQ(error_of<IOError>("ply\nformat utf8 1.0\nend_header\n"),
              "t.ply:2: unknown encoding 'utf8' (ascii, binary_little_endian or "
              "binary_big_endian)");
    const std::string no_z =
        "ply\r\nformat ascii 1.0\r\nelement vertex 1\r\nproperty float x\r\n"
        "property float y\r\nend_header\r\n";
    EXPECT_EQ(error_of<IOError>(no_z), "t.ply:3: the vertex element has no 'z' property");
}

TEST(PlyErrors, AsciiSyntaxAndTruncation)
{
    EXPECT_EQ(error_of<IOError>(tri_header_ascii + "0 0 0\n1 0 zero\n"),
              "t.ply:11: expected vertex property 'z', found 'zero'");
    EXPECT_EQ(error_of<IOError>(tri_header_ascii + "0 0 0\n1 0 0\n"),
              "t.ply:12: vertex 2: the file is truncated: it ends after 2 of 3 vertex records");
    EXPECT_EQ(error_of<IOError>(tri_header_ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1"),
              "t.ply:13: face 0: the file is truncated before face list 'vertex_indices'");
    EXPECT_EQ(error_of<IOError>(tri_header_ascii + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
              "t.ply:11: vertex 1: the line ends before vertex property 'z'");
    EXPECT_EQ(error_of<IOError>(tri_header_ascii + "0 0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              "t.ply:10: vertex 0: more values on the line than the 3 properties of a vertex "
              "record");
}

TEST(PlyErrors, SemanticErrorsAreInvalidInput)
{
    EXPECT_EQ(error_of<InvalidInputError>(tri_header_ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
              "t.ply:13: face 0: uses vertex 3, but there are 3 vertices");
    EXPECT_EQ(error_of<InvalidInputError>(tri_header_ascii + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
              "t.ply:13: face 0: a face with 2 corners; a face needs at least 3");
    EXPECT_EQ(error_of<InvalidInputError>(tri_header_ascii + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
              "t.ply:11: vertex 1: non-finite coordinate (1.000000, nan, 0.000000)");
    const std::string no_faces =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
        "property float y\nproperty float z\nelement face 0\n"
        "property list uchar int vertex_indices\nend_header\n0 0 0\n";
    EXPECT_EQ(error_of<InvalidInputError>(no_faces), "t.ply:7: the file has no triangles");

    Bytes face(true);
    face.put(std::uint8_t{3}).put(0).put(1).put(2);
    face.put(std::uint8_t{3}).put(0).put(-5).put(2);
    const std::string what =
        error_of<InvalidInputError>(tri_header_binary + three_vertices_le() + face.str());
    const std::size_t face1 = tri_header_binary.size() + 36 + 13;
    EXPECT_EQ(what, "t.ply: face 1 (byte " + std::to_string(face1) +
                        "): uses vertex -5, but there are 3 vertices");
}

// The plain binary layout (x y z only, triangles of uchar/int lists) is read by a fixed-stride
// fast path; it must give what the general loop gives, including where it hands over.
TEST(PlyEncodings, FixedLayoutFastPathMatchesTheGeneralReader)
{
    for (const bool little : {true, false}) {
        for (const char* type : {"float", "double"}) {
            const std::string header = std::string("ply\nformat ") +
                                       (little ? "binary_little_endian" : "binary_big_endian") +
                                       " 1.0\nelement vertex 5\nproperty " + type +
                                       " x\nproperty " + type + " y\nproperty " + type +
                                       " z\nelement face 4\n"
                                       "property list uchar int vertex_indices\nend_header\n";
            std::string ascii =
                "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\n"
                "property double y\nproperty double z\nelement face 4\n"
                "property list uchar int vertex_indices\nend_header\n";
            Bytes b(little);
            const double xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
            for (const auto& v : xyz) {
                for (double c : v) {
                    if (std::string(type) == "float") {
                        b.put(static_cast<float>(c));
                    } else {
                        b.put(c);
                    }
                }
                ascii += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " +
                         std::to_string(v[2]) + "\n";
            }
            // Two triangles, then a quad (the fast path hands over), then a triangle.
            b.put(std::uint8_t{3}).put(0).put(1).put(4);
            b.put(std::uint8_t{3}).put(1).put(2).put(4);
            b.put(std::uint8_t{4}).put(0).put(3).put(2).put(1);
            b.put(std::uint8_t{3}).put(2).put(3).put(4);
            ascii += "3 0 1 4\n3 1 2 4\n4 0 3 2 1\n3 2 3 4\n";
            const TriangleMesh fast = read(header + b.str());
            expect_same(fast, read(ascii));
            EXPECT_EQ(fast.n_faces(), 5u);
            EXPECT_EQ(fast.source_polygons, 4u);
        }
    }
}

TEST(PlyErrors, FastPathNonFiniteCoordinateNamesVertexAndByte)
{
    Bytes b(true);
    for (float v :
         {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::infinity(), 0.f, 0.f, 1.f, 0.f}) {
        b.put(v);
    }
    b.put(std::uint8_t{3}).put(0).put(1).put(2).put(std::uint8_t{3}).put(0).put(1).put(2);
    EXPECT_EQ(error_of<InvalidInputError>(tri_header_binary + b.str()),
              "t.ply: vertex 1 (byte " + std::to_string(tri_header_binary.size() + 12) +
                  "): non-finite coordinate (1.000000, inf, 0.000000)");
}

TEST(PlyErrors, BinaryTruncationNamesTheElement)
{
    const std::string v = three_vertices_le();
    const std::size_t body = tri_header_binary.size();
    EXPECT_EQ(error_of<IOError>(tri_header_binary + v.substr(0, 30)),
              "t.ply: vertex 2 (byte " + std::to_string(body + 24) +
                  "): the file is truncated: it ends at byte " + std::to_string(body + 30) +
                  " inside vertex 2 of 3");
    Bytes face(true);
    face.put(std::uint8_t{3}).put(0).put(1).put(2).put(std::uint8_t{3}).put(0);
    EXPECT_EQ(error_of<IOError>(tri_header_binary + v + face.str()),
              "t.ply: face 1 (byte " + std::to_string(body + 36 + 13) +
                  "): a list of 3 entries needs 3 x 4 bytes, but only 4 remain (truncated or "
                  "corrupt file)");
}

TEST(PlyErrors, HugeClaimsFailWithoutAllocating)
{
    // 2^40 faces of a few bytes each: the reserve is bounded by the bytes, the loop by the data.
    std::string header = tri_header_binary;
    header.replace(header.find("face 2"), 6, "face 1099511627776");
    Bytes face(true);
    face.put(std::uint8_t{3}).put(0).put(1).put(2);
    const std::string what = error_of<IOError>(header + three_vertices_le() + face.str());
    EXPECT_NE(what.find("t.ply: face 1 (byte "), std::string::npos) << what;
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;

    std::string counts = tri_header_binary;
    counts.replace(counts.find("uchar int"), 9, "int int");
    Bytes neg(true);
    neg.put(-1);
    EXPECT_EQ(
        error_of<IOError>(counts + three_vertices_le() + neg.str()),
        "t.ply: face 0 (byte " + std::to_string(counts.size() + 36) + "): negative list count -1");
    Bytes huge(true);
    huge.put(std::numeric_limits<std::int32_t>::max()).put(0).put(1).put(2);
    EXPECT_NE(error_of<IOError>(counts + three_vertices_le() + huge.str())
                  .find("a list of 2147483647 entries needs"),
              std::string::npos);

    std::string vertices = tri_header_binary;
    vertices.replace(vertices.find("vertex 3"), 8, "vertex 1099511627776");
    EXPECT_EQ(error_of<IOError>(vertices + three_vertices_le()),
              "t.ply:3: 1099511627776 vertices: more than 32-bit indices can address");

    // An element with no properties and 2^60 records takes no bytes and no time.
    std::string empty = tri_header_ascii;
    empty.replace(empty.find("end_header"), 10, "element nothing 1152921504606846976\nend_header");
    EXPECT_EQ(read(empty + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").n_faces(), 1u);
}

// ---------------------------------------------------------------------------------------------
// tests/data/bad/ply: every file is refused with its name and a position in the message.

TEST(PlyBadCorpus, EveryFileFailsWithNameAndPosition)
{
    const auto files = test::bad_files("ply");
    EXPECT_GE(files.size(), 12u);
    for (const fs::path& path : files) {
        const std::string bytes = test::read_bytes(path);
        // Through the reader and core's common validation, as load_mesh does (the coordinate
        // range is checked there, for every reader).
        test::expect_located_error(
            [&] {
                check_mesh(ply::read_ply({path.string(), bytes}), path.string());
            },
            path.string());
    }
}

}  // namespace

namespace {

//! A binary little-endian grid of n × n vertices (float) and 2 (n − 1)² triangles, with a
//! quad in place of the triangle pair at `quad_at` (none when past the end).
std::string big_grid(int n, std::size_t quad_at, std::size_t nan_vertex, std::size_t bad_face)
{
    const std::size_t nv = static_cast<std::size_t>(n) * n;
    std::vector<std::array<std::uint32_t, 4>> cells;
    for (int y = 0; y + 1 < n; ++y) {
        for (int x = 0; x + 1 < n; ++x) {
            const auto v = static_cast<std::uint32_t>(y * n + x);
            cells.push_back({v, v + 1, v + 1 + static_cast<std::uint32_t>(n),
                             v + static_cast<std::uint32_t>(n)});
        }
    }
    Bytes b(true);
    for (std::size_t v = 0; v < nv; ++v) {
        b.put(static_cast<float>(v % n)).put(static_cast<float>(v / n));
        b.put(v == nan_vertex ? std::numeric_limits<float>::quiet_NaN() : 0.5f);
    }
    std::size_t faces = 0, polygons = 0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto& q = cells[c];
        if (c == quad_at) {
            b.put(std::uint8_t{4}).put(q[0]).put(q[1]).put(q[2]).put(q[3]);
            ++polygons;
            continue;
        }
        for (const auto& t : {std::array<std::uint32_t, 3>{q[0], q[1], q[2]},
                              std::array<std::uint32_t, 3>{q[0], q[2], q[3]}}) {
            b.put(std::uint8_t{3}).put(t[0]).put(faces == bad_face ? std::uint32_t(nv + 7) : t[1]);
            b.put(t[2]);
            ++faces;
            ++polygons;
        }
    }
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
           std::to_string(polygons) + "\nproperty list uchar uint vertex_indices\nend_header\n" +
           b.str();
}

}  // namespace

TEST(PlyEncodings, ParallelDecodeGivesTheSameMeshAndErrorsAtAnyThreadCount)
{
    // 300 × 300 vertices and ~180k faces: past the size where the fixed-layout paths go
    // parallel. A quad in the middle ends the run of triangle records (the rest is read by the
    // general loop); a NaN or a bad index deep inside is reported at the same element.
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    const std::string plain = big_grid(300, none, none, none);
    const std::string quad = big_grid(300, 50000, none, none);
    for (const std::string* bytes : {&plain, &quad}) {
        const TriangleMesh one = ply::read_ply({"g.ply", *bytes, 1});
        for (int threads : {2, 3, 0}) {
            expect_same(ply::read_ply({"g.ply", *bytes, threads}), one);
        }
        EXPECT_EQ(one.n_vertices(), 90000u);
        EXPECT_EQ(one.n_faces(), 2u * 299 * 299);
    }
    const std::pair<std::string, std::string> cases[] = {
        {big_grid(300, none, 70001, none), "g.ply: vertex 70001 (byte "},
        {big_grid(300, none, none, 123457), "g.ply: face 123457 (byte "}};
    for (const auto& [bad, where] : cases) {
        const std::string want = test::error_message<InvalidInputError>([&] {
            ply::read_ply({"g.ply", bad, 1});
        });
        EXPECT_EQ(want.rfind(where, 0), 0u) << want;
        for (int threads : {2, 3}) {
            EXPECT_EQ(test::error_message<InvalidInputError>([&] {
                          ply::read_ply({"g.ply", bad, threads});
                      }),
                      want);
        }
    }
}

TEST(PlyHeader, UnknownWordLinesAreSkippedWithOneWarningQuotingThem)
{
    // Blender 2.47 wrote this bare line into the header; other tools load such files.
    std::vector<std::string> warnings;
    const auto old = set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
    std::string blender = small_ascii();
    blender.insert(blender.find("element"),
                   "Created by Blender3D 247 - www.blender.org, source file: 'cube.blend'\n");
    const TriangleMesh m = read(blender, "b.ply");
    EXPECT_EQ(m.n_faces(), read(small_ascii()).n_faces());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "b.ply:5: ignored a header line that is not PLY: 'Created by Blender3D "
              "247 - www.blender.org, source file: 'cube.blend''");
    std::string two = blender;
    two.insert(two.find("end_header"), "Exported by Something\n");
    warnings.clear();
    read(two, "c.ply");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("c.ply:5: ignored 2 header lines that are not PLY, the first: "),
              std::string::npos)
        << warnings[0];
    set_warning_handler(old);
    // Malformed elements and properties, and data where the header should end, still fail.
    EXPECT_THROW(read("ply\nformat ascii 1.0\nelement vertex x\nend_header\n"), IOError);
    EXPECT_THROW(read("ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\nend_header\n"),
                 IOError);
    EXPECT_EQ(error_of<IOError>("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0 0 "
                                "0\n"),
              "t.ply:5: not a PLY header line: '0 0 0' (is end_header missing?)");
}

namespace {

//! A sink that records the size of each piece it is given.
class PieceSink final : public meshdiff::ByteSink
{
public:
    void append(std::string_view bytes) override
    {
        text.append(bytes);
        pieces.push_back(bytes.size());
    }
    std::string text;
    std::vector<std::size_t> pieces;
};

TEST(PlyWriter, StreamsALargeMeshInPiecesThatReadBackExactly)
{
    // 80,000 vertices of 32 bytes (positions and two fields) and 160,000 faces of 13: about
    // 4.6 MB of binary body, so several 1 MiB pieces; the ascii one more.
    meshdiff::TriangleMesh in;
    const int n = 400, m = 200;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            in.positions.push_back({i * 0.1, j * 0.3, std::sin(i * 0.7 + j)});
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            const auto a = static_cast<std::uint32_t>(i * m + j);
            const auto b = static_cast<std::uint32_t>(((i + 1) % n) * m + j);
            const auto c = static_cast<std::uint32_t>(i * m + (j + 1) % m);
            const auto d = static_cast<std::uint32_t>(((i + 1) % n) * m + (j + 1) % m);
            in.faces.push_back({a, b, d});
            in.faces.push_back({a, d, c});
        }
    }
    std::vector<double> f(in.n_vertices());
    for (std::size_t v = 0; v < f.size(); ++v) {
        f[v] = 0.5 * static_cast<double>(v);  // exact in float up to 2^24
    }
    in.set_vertex_field("distance", f);
    for (const bool binary : {true, false}) {
        PieceSink sink;
        ply::write_ply(in, binary, sink);
        EXPECT_GT(sink.pieces.size(), 4u) << binary;
        EXPECT_LE(*std::max_element(sink.pieces.begin(), sink.pieces.end()),
                  (std::size_t{1} << 20) + 4096);
        EXPECT_EQ(sink.text, ply::write_ply(in, binary));
        const TriangleMesh out = read(sink.text);
        EXPECT_EQ(out.positions, in.positions);
        EXPECT_EQ(out.faces, in.faces);
        ASSERT_EQ(out.vertex_fields.size(), 1u);
        EXPECT_EQ(out.vertex_fields[0].values, f);
        if (binary) {
            const std::size_t header = sink.text.find("end_header\n") + 11;
            EXPECT_EQ(sink.text.size(), header + in.n_vertices() * 28 + in.n_faces() * 13);
        }
    }
}

}  // namespace
