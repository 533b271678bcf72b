// SPDX-License-Identifier: MIT
// Inventor reader: real data counts, traversal state (Separator, Group, transform order,
// shared Coordinate3), VertexProperty, and the bad-input corpus.
#include "inventor_reader.h"

#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

TriangleMesh read(const std::string& text, bool apply_transforms = true)
{
    inventor::InventorSettings s;
    s.apply_transforms = apply_transforms;
    return inventor::read_inventor(ReadInput{"test.iv", text}, s);
}

template <class E>
std::string error_of(const std::string& text)
{
    return test::error_message<E>([&] { read(text); });
}

void expect_near(const Vec3& a, const Vec3& b)
{
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
}

TriangleMesh read_data(const fs::path& path, bool apply_transforms = true)
{
    inventor::InventorSettings s;
    s.apply_transforms = apply_transforms;
    const std::string bytes = test::read_bytes(path);
    return inventor::read_inventor(ReadInput{path.string(), bytes}, s);
}

const std::string header = "#Inventor V2.1 ascii\n";
const std::string coords = "Coordinate3 { point [ 1 0 0, 0 1 0, 0 0 1 ] }\n";
const std::string face = "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] }\n";

}  // namespace

TEST(InventorReader, BirdCounts)
{
    MESHDIFF_REQUIRE_DATA("bird.iv");
    const TriangleMesh mesh = read_data(data_path_);
    EXPECT_EQ(mesh.n_vertices(), 47u);
    EXPECT_EQ(mesh.n_faces(), 66u);  // 10 triangles + 28 quads
    EXPECT_EQ(mesh.source_polygons, 38u);
    // The root Transform scales by 0.08; the tail is translated by 1.8 first: its first point
    // (0, 0, 0.3) becomes 0.08 * (1.8, 0, 0.3). Body (6) and head (4) come before it.
    expect_near(mesh.positions[10], {0.144, 0, 0.024});
    const TriangleMesh raw = read_data(data_path_, false);
    EXPECT_EQ(raw.n_vertices(), 47u);
    expect_near(raw.positions[10], {0, 0, 0.3});
}

TEST(InventorReader, TetCounts)
{
    MESHDIFF_REQUIRE_DATA("tet.iv");
    const TriangleMesh mesh = read_data(data_path_);
    EXPECT_EQ(mesh.n_vertices(), 4u);
    EXPECT_EQ(mesh.n_faces(), 4u);  // the last face lacks its -1
    EXPECT_EQ(mesh.source_polygons, 0u);
    EXPECT_EQ(mesh.faces[3], (Face{0, 3, 2}));
}

TEST(InventorReader, VertexPropertyCounts)
{
    MESHDIFF_REQUIRE_DATA("indexedFaceSet.iv");
    const TriangleMesh mesh = read_data(data_path_);
    EXPECT_EQ(mesh.n_vertices(), 16u);
    EXPECT_EQ(mesh.n_faces(), 24u);
    EXPECT_EQ(mesh.source_polygons, 12u);
    // The second cube comes after a Translation of 3 along x.
    expect_near(mesh.positions[8], {2, 1, 1});
    EXPECT_EQ(mesh.faces[12][0], 8u);
}

TEST(InventorReader, SeparatorIsolatesState)
{
    const TriangleMesh mesh = read(header + "Separator {\n" + coords +
                                   "  Separator { Translation { translation 10 0 0 }\n"
                                   "    Coordinate3 { point [ 5 5 5, 6 5 5, 5 6 5 ] }\n" +
                                   face + "  }\n" + face + "}\n");
    ASSERT_EQ(mesh.n_vertices(), 6u);
    expect_near(mesh.positions[0], {15, 5, 5});
    expect_near(mesh.positions[3], {1, 0, 0});  // the outer coordinates, not translated
    EXPECT_EQ(mesh.faces[1], (Face{3, 4, 5}));
}

TEST(InventorReader, GroupDoesNotIsolateState)
{
    const TriangleMesh mesh =
        read(header + "Separator { Group { Translation { translation 0 0 4 } " + coords + "}\n" +
             face + "}\n");
    ASSERT_EQ(mesh.n_vertices(), 3u);
    expect_near(mesh.positions[0], {1, 0, 4});
}

TEST(InventorReader, TransformsApplyInOrder)
{
    // Translation then Rotation: points are rotated first, then translated (T * R).
    const TriangleMesh mesh = read(header +
                                   "Separator { Translation { translation 1 0 0 }\n"
                                   "  Rotation { rotation 0 0 1 1.5707963267948966 }\n" +
                                   coords + face + "}\n");
    expect_near(mesh.positions[0], {1, 1, 0});
    expect_near(mesh.positions[1], {0, 0, 0});
    expect_near(mesh.positions[2], {1, 0, 1});
}

TEST(InventorReader, MatrixTransformUsesRowVectors)
{
    const TriangleMesh mesh = read(
        header + "Separator { MatrixTransform { matrix 2 0 0 0  0 2 0 0  0 0 2 0  1 2 3 1 }\n" +
        coords + face + "}\n");
    expect_near(mesh.positions[0], {3, 2, 3});
    expect_near(mesh.positions[2], {1, 2, 5});
}

TEST(InventorReader, TransformSeparatorRestoresOnlyTheTransform)
{
    const TriangleMesh mesh =
        read(header + "Separator { TransformSeparator { Scale { scaleFactor 3 3 3 } " + coords +
             "}\n" + face + "}\n");
    expect_near(mesh.positions[0], {1, 0, 0});
}

TEST(InventorReader, SharedCoordinatesAreEmittedOncePerTransform)
{
    const TriangleMesh mesh = read(header + "Separator {\n" + coords + face + face +
                                   "  Translation { translation 0 5 0 }\n" + face + "}\n");
    ASSERT_EQ(mesh.n_vertices(), 6u);  // untranslated once, translated once
    ASSERT_EQ(mesh.n_faces(), 3u);
    EXPECT_EQ(mesh.faces[0], mesh.faces[1]);
    EXPECT_EQ(mesh.faces[2], (Face{3, 4, 5}));
    expect_near(mesh.positions[3], {1, 5, 0});
}

TEST(InventorReader, DefUseAndSwitch)
{
    const TriangleMesh mesh =
        read(header + "Separator { DEF C " + coords +
             "  Switch { whichChild -1 Translation { translation 9 9 9 } }\n"
             "  Switch { whichChild 1 Cube { } Translation { translation 0 0 1 } }\n"
             "  Separator { USE C " +
             face + "} }\n");
    ASSERT_EQ(mesh.n_vertices(), 3u);
    expect_near(mesh.positions[0], {1, 0, 1});
}

TEST(InventorReader, ShapeHintsClockwiseFlips)
{
    const TriangleMesh mesh =
        read(header + "Separator { ShapeHints { vertexOrdering CLOCKWISE shapeType SOLID }\n" +
             coords + face + "}\n");
    EXPECT_EQ(mesh.faces[0], (Face{0, 2, 1}));
}

TEST(InventorReader, Inventor1AndUnknownFields)
{
    const TriangleMesh mesh = read(
        "#Inventor V1.0 ascii\n"
        "Separator { renderCaching AUTO\n"
        "  DrawStyle { style LINES }\n"
        "  Cylinder { parts (SIDES | TOP) }\n"
        "  MyNode { fields [ SFFloat size, SFNode child ] size 2 child Cube { } }\n"
        "  Material { diffuseColor [ 1 0 0, 0 1 0 ] ~ transparency ~ }\n"
        "  BaseColor { rgb 1 0 0 } PackedColor { orderedRGBA [ 0xff0000ff ] }\n" +
        coords + face + "}\n");
    EXPECT_EQ(mesh.n_faces(), 1u);
}

TEST(InventorReader, ErrorsNameFileAndLine)
{
    std::string e = error_of<IOError>("#Inventor V2.1 binary\n\x01\x02");
    EXPECT_NE(e.find("test.iv:1: binary Inventor is not supported"), std::string::npos) << e;
    e = error_of<IOError>("#VRML V2.0 utf8\n" + coords + face);
    EXPECT_NE(e.find("test.iv:1: not an Open Inventor ascii file"), std::string::npos) << e;
    e = error_of<IOError>(header + "Separator {\n" + coords + face);
    EXPECT_NE(e.find("test.iv:4: unexpected end of file: the '{' of Separator on line 2"),
              std::string::npos)
        << e;
    e = error_of<InvalidInputError>(header + "Separator {\n  " + face + "}\n");
    EXPECT_NE(e.find("test.iv:3: IndexedFaceSet has a coordIndex but no Coordinate3"),
              std::string::npos)
        << e;
    e = error_of<InvalidInputError>(
        header + "Separator {\n" + coords +
        "IndexedFaceSet { coordIndex [ 0, 1, 2, -1,\n 2, 1, -1 ] }\n}\n");
    EXPECT_NE(e.find("test.iv:5: polygon 1"), std::string::npos) << e;
    e = error_of<InvalidInputError>(
        header + "Separator {\n" + coords +
        "IndexedFaceSet { coordIndex [ 0, 1, 2, -1,\n 2, 1, 3 ] }\n}\n");
    EXPECT_NE(e.find("test.iv:5: coordIndex element 6 is 3, but there are 3 points"),
              std::string::npos)
        << e;
    e = error_of<IOError>(header + "Separator {\n" + coords + "]\n" + face + "}\n");
    EXPECT_NE(e.find("test.iv:4: expected a field name or a node in Separator, found ']'"),
              std::string::npos)
        << e;
}

TEST(InventorReader, DeepNestingFailsCleanly)
{
    std::string deep = header;
    for (int i = 0; i < 100000; ++i) {
        deep += "Separator {\n";
    }
    std::string e = error_of<IOError>(deep);
    EXPECT_NE(e.find("test.iv:258: nodes nested deeper than 256 levels"), std::string::npos) << e;
    e = error_of<IOError>(header + "Separator " + std::string(100000, '{'));
    EXPECT_NE(e.find("test.iv:2: expected a field name or a node in Separator, found '{'"),
              std::string::npos)
        << e;
}

TEST(InventorReader, BadCorpusGivesOneLocatedError)
{
    // Scene-graph errors always name a line, stricter than the corpus-wide rule.
    const auto files = test::bad_files("inventor");
    EXPECT_GE(files.size(), 20u);
    for (const fs::path& path : files) {
        const std::string bytes = test::read_bytes(path);
        test::expect_located_error(
            [&] {
                inventor::read_inventor(ReadInput{path.string(), bytes});
            },
            path.string());
        try {
            inventor::read_inventor(ReadInput{path.string(), bytes});
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":", 0), 0u) << e.what();
            EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(":[0-9]+: ")))
                << e.what();
        }
    }
}
