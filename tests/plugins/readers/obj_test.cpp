// SPDX-License-Identifier: MIT
#include "obj_reader.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

TriangleMesh read(std::string_view text, const std::string& source = "test.obj")
{
    return obj::read_obj(ReadInput{source, text});
}

//! The message of the error `text` throws, checked to be of type E.
template <class E>
std::string error_of(std::string_view text, const std::string& source = "test.obj")
{
    return test::error_message<E>([&] { read(text, source); });
}

std::vector<Face> faces(std::initializer_list<Face> list)
{
    return list;
}

}  // namespace

TEST(ObjReader, ArmadilloHasTheDocumentedCounts)
{
    MESHDIFF_REQUIRE_DATA("armadillo.obj");
    const std::string bytes = test::read_bytes(data_path_);
    const TriangleMesh mesh = obj::read_obj(ReadInput{data_path_.string(), bytes});
    EXPECT_EQ(mesh.n_vertices(), 43243u);
    EXPECT_EQ(mesh.n_faces(), 86482u);
    EXPECT_EQ(mesh.source_polygons, 0u);
    EXPECT_TRUE(mesh.colors.empty());
    EXPECT_NO_THROW(check_mesh(mesh, data_path_.string()));
    // First line of the file: "v -0.35444599999999998 0.351858 0.21984200000000001".
    EXPECT_EQ(mesh.positions[0].x, -0.35444599999999998);
    EXPECT_EQ(mesh.positions[0].z, 0.21984200000000001);
}

TEST(ObjReader, CancelledProgressStopsALargeFile)
{
    MESHDIFF_REQUIRE_DATA("armadillo.obj");
    const std::string bytes = test::read_bytes(data_path_);
    Progress progress;
    progress.cancel();
    EXPECT_THROW(obj::read_obj(ReadInput{data_path_.string(), bytes}, progress), Cancelled);
}

TEST(ObjReader, TriangleKeepsExactCoordinates)
{
    const TriangleMesh m = read("v 0.1 -2 3e-5\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    ASSERT_EQ(m.n_vertices(), 3u);
    EXPECT_EQ(m.positions[0].x, 0.1);
    EXPECT_EQ(m.positions[0].y, -2.0);
    EXPECT_EQ(m.positions[0].z, 3e-5);
    EXPECT_EQ(m.faces, faces({{0, 1, 2}}));
    EXPECT_EQ(m.source_polygons, 0u);
    EXPECT_TRUE(m.normals.empty());
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertexSoFar)
{
    const TriangleMesh m = read(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "f -3 -2 -1\n"
        "v 1 1 0\n"
        "f -3 -1 -2\n"
        "f 1 -1 3\n");
    EXPECT_EQ(m.faces, faces({{0, 1, 2}, {1, 3, 2}, {0, 3, 2}}));
}

TEST(ObjReader, AllCornerFormsGiveTheSameFaces)
{
    const std::string head =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 1\n";
    const TriangleMesh plain = read(head + "f 1 2 3\nf 2 4 3\n");
    const TriangleMesh vt = read(head + "f 1/1 2/2 3/3\nf 2/2 4/1 3/3\n");
    const TriangleMesh vtn = read(head + "f 1/1/1 2/2/1 3/3/1\nf 2/2/1 4/1/1 3/3/1\n");
    const TriangleMesh vn = read(head + "f 1//2 2//2 3//2\nf 2//2 4//2 3//2\n");
    const TriangleMesh rel = read(head + "f -4/-3/-2 -3/-2/-2 -2/-1/-1\nf 2/2/1 4/1/1 3/3/1\n");
    EXPECT_EQ(plain.faces, faces({{0, 1, 2}, {1, 3, 2}}));
    EXPECT_EQ(vt.faces, plain.faces);
    EXPECT_EQ(vtn.faces, plain.faces);
    EXPECT_EQ(vn.faces, plain.faces);
    EXPECT_EQ(rel.faces, plain.faces);
}

TEST(ObjReader, ConsistentPerVertexNormalsAreKept)
{
    const TriangleMesh m = read(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "vn 0 0 1\nvn 0 0.5 0.5\nvn 1 0 0\n"
        "f 1//3 2//1 3//2\n");
    ASSERT_EQ(m.normals.size(), 3u);
    EXPECT_EQ(m.normals[0], (Vec3{1, 0, 0}));
    EXPECT_EQ(m.normals[1], (Vec3{0, 0, 1}));
    EXPECT_EQ(m.normals[2], (Vec3{0, 0.5, 0.5}));  // as read, not renormalised
}

TEST(ObjReader, NormalsAreNotInventedWhenTheyDisagreeOrAreMissing)
{
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 1 0 0\n";
    // vertex 2 gets two different normals
    EXPECT_TRUE(read(head + "f 1//1 2//1 3//1\nf 2//1 4//1 3//2\n").normals.empty());
    // one corner without a normal
    EXPECT_TRUE(read(head + "f 1//1 2//1 3//1\nf 2//1 4 3//1\n").normals.empty());
    // vertex 4 is never referenced, so it has no normal
    EXPECT_TRUE(read(head + "f 1//1 2//1 3//1\n").normals.empty());
}

TEST(ObjReader, QuadAndPentagonBecomeFans)
{
    const TriangleMesh m = read(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
        "f 1 2 3 4\n"
        "f 1 2 3 4 5\n"
        "f 1 2 3\n");
    EXPECT_EQ(m.faces, faces({{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 1, 2}}));
    EXPECT_EQ(m.source_polygons, 3u);
}

TEST(ObjReader, CommentsCrlfAndContinuationLines)
{
    const std::string text =
        "# a comment\r\n"
        "\r\n"
        "v 0 0 0 # trailing comment\r\n"
        "v 1 \\\r\n"
        "  0 0\r\n"
        "v 0 1 0\r\n"
        "f 1 \\\n"
        "2 3\r\n";
    const TriangleMesh m = read(text);
    ASSERT_EQ(m.n_vertices(), 3u);
    EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
    EXPECT_EQ(m.faces, faces({{0, 1, 2}}));
    // Line numbers count physical lines: the bad face below is on line 9.
    const std::string msg = error_of<InvalidInputError>(text + "f 1 2 0\r\n");
    EXPECT_NE(msg.find("test.obj:9:"), std::string::npos) << msg;
}

TEST(ObjReader, ByteOrderMarkAndLoneCrAreAccepted)
{
    const TriangleMesh m = read("\xEF\xBB\xBFv 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r");
    EXPECT_EQ(m.n_faces(), 1u);
}

TEST(ObjReader, GroupsMaterialsLinesAndPointsAreIgnored)
{
    const TriangleMesh m = read(
        "mtllib scene.mtl\n"
        "o thing\n"
        "g part one\n"
        "s off\n"
        "usemtl red\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\n"
        "l 1 2 3\n"
        "p 4\n"
        "s 1\n"
        "f 1 2 3\n");
    EXPECT_EQ(m.n_vertices(), 4u);  // the point vertex is kept, unreferenced
    EXPECT_EQ(m.faces, faces({{0, 1, 2}}));
}

TEST(ObjReader, ForwardReferencesAndUnreferencedVerticesAreKept)
{
    const TriangleMesh m = read("v 9 9 9\nf 2 3 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 7 7 7\n");
    EXPECT_EQ(m.n_vertices(), 5u);
    EXPECT_EQ(m.positions[0], (Vec3{9, 9, 9}));
    EXPECT_EQ(m.positions[4], (Vec3{7, 7, 7}));
    EXPECT_EQ(m.faces, faces({{1, 2, 3}}));
}

TEST(ObjReader, HomogeneousWeightIsIgnoredAndColoursAreRead)
{
    const TriangleMesh w = read("v 0 0 0 1\nv 1 0 0 0.5\nv 0 1 0 2\nf 1 2 3\n");
    EXPECT_EQ(w.positions[1], (Vec3{1, 0, 0}));
    EXPECT_TRUE(w.colors.empty());

    const TriangleMesh c = read("v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0 1 0 0.25 0.75\nf 1 2 3\n");
    ASSERT_EQ(c.colors.size(), 3u);
    EXPECT_EQ(c.colors[0], (Rgba{1, 0, 0, 1}));
    EXPECT_EQ(c.colors[1], (Rgba{0, 0.5f, 0, 1}));
    EXPECT_EQ(c.colors[2], (Rgba{0, 0.25f, 0.75f, 1}));  // x y z w r g b
    EXPECT_EQ(c.positions[2], (Vec3{0, 1, 0}));

    const TriangleMesh bytes = read("v 0 0 0 255 0 0\nv 1 0 0 0 51 0\nv 0 1 0 0 0 255\nf 1 2 3\n");
    ASSERT_EQ(bytes.colors.size(), 3u);
    EXPECT_FLOAT_EQ(bytes.colors[0].r, 1.f);
    EXPECT_FLOAT_EQ(bytes.colors[1].g, 0.2f);

    // Colours only on some vertices are dropped rather than padded with an invented colour.
    EXPECT_TRUE(read("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 1 1 1\nf 1 2 3\n").colors.empty());
}

TEST(ObjReader, IndexZeroNamesTheLine)
{
    const std::string msg = error_of<InvalidInputError>("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n");
    EXPECT_NE(msg.find("test.obj:4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("index 0"), std::string::npos) << msg;
}

TEST(ObjReader, IndexBeyondTheFileNamesTheLineOfTheFace)
{
    const std::string msg =
        error_of<InvalidInputError>("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf 1 2 9\n# end\n");
    EXPECT_NE(msg.find("test.obj:5:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("vertex 9"), std::string::npos) << msg;
}

TEST(ObjReader, RelativeIndexBeforeTheFirstVertexIsAnError)
{
    const std::string msg = error_of<InvalidInputError>("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
    EXPECT_NE(msg.find("test.obj:4:"), std::string::npos) << msg;
}

TEST(ObjReader, HugeIndexIsInvalidNotASyntaxError)
{
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_NE(error_of<InvalidInputError>(head + "f 1 2 99999999999999999999\n").find("too large"),
              std::string::npos);
    EXPECT_NE(error_of<InvalidInputError>(head + "f 1 2 4294967296\n").find("test.obj:4:"),
              std::string::npos);
}

TEST(ObjReader, TextureAndNormalReferencesAreChecked)
{
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    EXPECT_NE(error_of<InvalidInputError>(head + "f 1/1 2/1 3/2\n").find("test.obj:6:"),
              std::string::npos);
    EXPECT_NE(error_of<InvalidInputError>(head + "f 1//1 2//1 3//2\n").find("normal 2"),
              std::string::npos);
}

TEST(ObjReader, FaceWithTwoCornersIsInvalid)
{
    const std::string msg = error_of<InvalidInputError>("v 0 0 0\nv 1 0 0\nf 1 2\n");
    EXPECT_NE(msg.find("test.obj:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 corners"), std::string::npos) << msg;
}

TEST(ObjReader, SyntaxErrorsAreIOErrorsWithTheLine)
{
    EXPECT_NE(error_of<IOError>("v 0 0 0\nv 1 x 0\n")
                  .find("test.obj:2: expected a vertex "
                        "coordinate, found 'x'"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>("v 0 0\n").find("test.obj:1:"), std::string::npos);
    EXPECT_NE(error_of<IOError>("v 0 0 0\nvertex 1 2 3\n").find("unknown statement 'vertex'"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n").find("test.obj:4:"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n").find("malformed"),
              std::string::npos);
    EXPECT_NE(error_of<IOError>("").find("test.obj:1: empty file"), std::string::npos);
}

TEST(ObjReader, NonFiniteCoordinatesAreInvalid)
{
    EXPECT_NE(error_of<InvalidInputError>("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
                  .find("test.obj:2: non-finite"),
              std::string::npos);
    EXPECT_NE(
        error_of<InvalidInputError>("v 0 0 0\nv 0 0 0\nv 0 inf 0\nf 1 2 3\n").find("test.obj:3:"),
        std::string::npos);
    EXPECT_NE(
        error_of<InvalidInputError>("v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n").find("test.obj:2:"),
        std::string::npos);
}

TEST(ObjReader, FileWithoutFacesIsInvalid)
{
    EXPECT_NE(error_of<InvalidInputError>("v 0 0 0\nv 1 0 0\nl 1 2\n").find("no faces"),
              std::string::npos);
}

TEST(ObjReader, MessagesNameTheSource)
{
    const std::string msg = error_of<InvalidInputError>("v 0 0 0\nf 1 1 0\n", "dir/My Mesh.obj");
    EXPECT_EQ(msg.rfind("dir/My Mesh.obj:2: ", 0), 0u) << msg;
}

TEST(ObjWriter, WritesOneBasedTrianglesAndFullPrecision)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {0.1, 1.0 / 3.0, -2.5}, {1e-300, 0, 1}};
    m.faces = {{0, 1, 2}};
    const std::string text = obj::write_obj(m);
    EXPECT_NE(text.find("\nv 0 0 0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nv 0.10000000000000001 0.33333333333333331 -2.5\n"), std::string::npos)
        << text;
    EXPECT_NE(text.find("\nf 1 2 3\n"), std::string::npos) << text;
}

TEST(ObjWriter, RoundTripIsExact)
{
    TriangleMesh m;
    m.positions = {{0.1, 0.2, 0.30000000000000004},
                   {1.0 / 3.0, -1e-310, 123456789.123456789},
                   {-0.0, 2.5e300, 6.02214076e23},
                   {1, 1, 1}};
    m.faces = {{0, 1, 2}, {0, 2, 3}, {3, 2, 1}};
    m.colors = {{1, 0, 0, 1}, {0.1f, 0.2f, 0.3f, 1}, {0, 0, 1, 1}, {0.5f, 0.25f, 1.f / 3.f, 1}};
    const std::string text = obj::write_obj(m);
    const TriangleMesh back = read(text);
    ASSERT_EQ(back.n_vertices(), m.n_vertices());
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(back.positions[v][k]),
                      std::bit_cast<std::uint64_t>(m.positions[v][k]))
                << "vertex " << v << " coordinate " << k;
        }
    }
    EXPECT_EQ(back.faces, m.faces);
    EXPECT_EQ(back.colors, m.colors);
    EXPECT_TRUE(back.normals.empty());
}

TEST(ObjWriter, NormalsRoundTrip)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.faces = {{0, 1, 2}};
    m.normals = {{0, 0, 1}, {0.6, 0, 0.8}, {0.1, 0.2, 0.3}};
    const TriangleMesh back = read(obj::write_obj(m));
    EXPECT_EQ(back.normals, m.normals);
    EXPECT_EQ(back.faces, m.faces);
}

TEST(ObjBadInput, EveryCorpusFileGivesOneClearError)
{
    const auto files = test::bad_files("obj");
    ASSERT_FALSE(files.empty());
    for (const fs::path& path : files) {
        const std::string bytes = test::read_bytes(path);
        test::expect_located_error(
            [&] {
                // As load_mesh: the reader, then core's common validation.
                check_mesh(obj::read_obj(ReadInput{path.string(), bytes}), path.string());
            },
            path.string());
    }
}

TEST(ObjPlugin, ReaderAndWriterRoundTripThroughTheRegistry)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    ASSERT_NE(reg.try_find(ComponentKind::Writer, "obj"), nullptr);
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    const fs::path path = test::temp_dir() / "tet.obj";
    save_mesh(reg, m, path);
    const TriangleMesh back = load_mesh(reg, path.string());
    EXPECT_EQ(back.positions, m.positions);
    EXPECT_EQ(back.faces, m.faces);
}
