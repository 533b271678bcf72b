// SPDX-License-Identifier: MIT
// VRML reader: real data counts, transform composition, DEF/USE, the generic parser's
// tolerance of unknown syntax, and the bad-input corpus.
#include "vrml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "scene_mesh.h"
#include "scene_parser.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

TriangleMesh read(const std::string& text, bool apply_transforms = true)
{
    vrml::VrmlSettings s;
    s.apply_transforms = apply_transforms;
    return vrml::read_vrml(ReadInput{"test.wrl", text}, s);
}

// The message of the error `text` raises, checking it is of type E.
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

const std::string header = "#VRML V2.0 utf8\n";

// A Shape with one triangle at (1,0,0), (0,1,0), (0,0,1).
const std::string triangle =
    "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 1 0 0, 0 1 0, 0 0 1 ] }\n"
    "  coordIndex [ 0 1 2 -1 ] } }\n";

}  // namespace

TEST(VrmlReader, WusonCounts)
{
    MESHDIFF_REQUIRE_DATA("Wuson.wrl");
    const std::string bytes = test::read_bytes(data_path_);
    const TriangleMesh mesh = vrml::read_vrml(ReadInput{data_path_.string(), bytes});
    EXPECT_EQ(mesh.n_vertices(), 3205u);
    EXPECT_EQ(mesh.n_faces(), 3732u);
    EXPECT_EQ(mesh.source_polygons, 0u);  // all triangles
    // Its one Transform is the identity: the first point is as written.
    expect_near(mesh.positions[0], {0.0, -0.278299987316, -0.498178005219});
    EXPECT_NO_THROW(check_mesh(mesh, "Wuson.wrl"));
}

TEST(VrmlReader, NestedTransformsTranslateAfterRotate)
{
    // The inner rotation (90 degrees about z) acts first, then the outer translation.
    const TriangleMesh mesh = read(header +
                                   "Transform { translation 1 0 0 children [\n"
                                   "  Transform { rotation 0 0 1 1.5707963267948966\n"
                                   "    children [ " +
                                   triangle + " ] } ] }\n");
    ASSERT_EQ(mesh.n_vertices(), 3u);
    expect_near(mesh.positions[0], {1, 1, 0});
    expect_near(mesh.positions[1], {0, 0, 0});
    expect_near(mesh.positions[2], {1, 0, 1});
    EXPECT_EQ(mesh.faces[0], (Face{0, 1, 2}));
}

TEST(VrmlReader, CenterAndScaleOrientation)
{
    // Rotation about center (1,0,0): (1,0,0) stays, (0,1,0) -> (0,-1,0), (0,0,1) -> (1,-1,1).
    TriangleMesh mesh = read(header +
                             "Transform { center 1 0 0 rotation 0 0 1 1.5707963267948966\n"
                             "  children [ " +
                             triangle + " ] }\n");
    expect_near(mesh.positions[0], {1, 0, 0});
    expect_near(mesh.positions[1], {0, -1, 0});
    expect_near(mesh.positions[2], {1, -1, 1});
    // Scale 2 along x turned 90 degrees about z: it stretches y.
    mesh = read(header +
                "Transform { scale 2 1 1 scaleOrientation 0 0 1 1.5707963267948966\n"
                "  children [ " +
                triangle + " ] }\n");
    expect_near(mesh.positions[0], {1, 0, 0});
    expect_near(mesh.positions[1], {0, 2, 0});
    expect_near(mesh.positions[2], {0, 0, 1});
}

TEST(VrmlReader, TransformsCanBeIgnored)
{
    const TriangleMesh mesh = read(header +
                                       "Transform { translation 5 5 5 scale 3 3 3\n"
                                       "  children [ " +
                                       triangle + " ] }\n",
                                   false);
    expect_near(mesh.positions[0], {1, 0, 0});
    expect_near(mesh.positions[2], {0, 0, 1});
}

TEST(VrmlReader, MatrixMatchesVrml97Formula)
{
    // T*C*R*SR*S*-SR*-C applied step by step to one point.
    const Vec3 t{1, 2, 3}, c{0.5, -1, 2}, s{2, 3, 0.5}, p{0.3, -0.7, 1.1};
    const Vec3 ra = normalized(Vec3{1, 1, 0}), sa = normalized(Vec3{0, 1, 1});
    const double r = 0.7, so = -0.4;
    const scene::Matrix4 m = scene::transform_matrix(t, ra, r, s, sa, so, c);
    Vec3 q = p - c;
    q = scene::Matrix4::rotation(sa, -so).apply(q);
    q = Vec3{q.x * s.x, q.y * s.y, q.z * s.z};
    q = scene::Matrix4::rotation(sa, so).apply(q);
    q = scene::Matrix4::rotation(ra, r).apply(q);
    q = q + c + t;
    expect_near(m.apply(p), q);
}

TEST(VrmlReader, SharedCoordinateUnderOneTransformSharesVertices)
{
    const TriangleMesh mesh =
        read(header +
             "Shape { geometry IndexedFaceSet { coord DEF C Coordinate {\n"
             "  point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }\n"
             "Shape { geometry IndexedFaceSet { coord USE C coordIndex [ 0 2 3 -1 ] } }\n");
    EXPECT_EQ(mesh.n_vertices(), 4u);
    ASSERT_EQ(mesh.n_faces(), 2u);
    EXPECT_EQ(mesh.faces[1], (Face{0, 2, 3}));
}

TEST(VrmlReader, UseUnderAnotherTransformIsInstanced)
{
    const TriangleMesh mesh = read(header + "DEF T Transform { children [ " + triangle +
                                   " ] }\n"
                                   "Transform { translation 0 0 10 children USE T }\n");
    ASSERT_EQ(mesh.n_vertices(), 6u);
    ASSERT_EQ(mesh.n_faces(), 2u);
    expect_near(mesh.positions[3], {1, 0, 10});
    EXPECT_EQ(mesh.faces[1], (Face{3, 4, 5}));
}

TEST(VrmlReader, SetsAreAppendedWithOffsets)
{
    const TriangleMesh mesh = read(header + triangle + triangle);
    ASSERT_EQ(mesh.n_vertices(), 6u);
    EXPECT_EQ(mesh.faces[1], (Face{3, 4, 5}));
}

TEST(VrmlReader, PolygonsBecomeFansAndTheLastMayLackItsTerminator)
{
    const TriangleMesh mesh = read(header +
                                   "Shape { geometry IndexedFaceSet { coord Coordinate {\n"
                                   "  point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 2 0 0 ] }\n"
                                   "  coordIndex [ 0, 1, 2, 3, -1, -1, 1, 4, 2 ] } }\n");
    ASSERT_EQ(mesh.n_faces(), 3u);
    EXPECT_EQ(mesh.source_polygons, 2u);  // the empty polygon (-1 -1) is skipped
    EXPECT_EQ(mesh.faces[0], (Face{0, 1, 2}));
    EXPECT_EQ(mesh.faces[1], (Face{0, 2, 3}));
    EXPECT_EQ(mesh.faces[2], (Face{1, 4, 2}));
}

TEST(VrmlReader, ClockwiseAndMirroredSetsAreFlipped)
{
    TriangleMesh mesh = read(header +
                             "Shape { geometry IndexedFaceSet { ccw FALSE\n"
                             "  coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                             "  coordIndex [ 0 1 2 ] } }\n");
    EXPECT_EQ(mesh.faces[0], (Face{0, 2, 1}));
    mesh = read(header + "Transform { scale -1 1 1 children [ " + triangle + " ] }\n");
    EXPECT_EQ(mesh.faces[0], (Face{0, 2, 1}));
    mesh = read(header + "Transform { scale -1 1 1 children [ " + triangle + " ] }\n", false);
    EXPECT_EQ(mesh.faces[0], (Face{0, 1, 2}));
}

TEST(VrmlReader, SkipsUnknownSyntaxAroundGeometry)
{
    const TriangleMesh mesh = read(
        header +
        "PROTO Thing [ field SFVec3f size 1 1 1 eventIn SFBool go ] { Group { children [] } }\n"
        "EXTERNPROTO Far [ field SFInt32 n ] [ \"far.wrl#Far\" \"urn:x\" ]\n"
        "WorldInfo { title \"braces } ] { and # inside\" info [ \"a\", \"b\\\"c\" ] }\n"
        "DEF TS TouchSensor { }\n"
        "DEF S Script { eventIn SFTime touch eventOut SFBool active\n"
        "  field SFNode target USE TS url \"javascript: function touch() {}\" }\n"
        "ROUTE TS.touchTime TO S.touch\n"
        "Thing { size 2 2 2 }\n"
        "Group { children [\n"
        "  Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
        "    geometry IndexedFaceSet { solid FALSE creaseAngle 0.5 colorPerVertex TRUE\n"
        "      coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0, 1, 2, -1 ]\n"
        "      texCoord TextureCoordinate { point [ 0 0, 1 0, 0 1 ] } } }\n"
        "  Shape { geometry Box { size 1 1 1 } }\n"
        "  Switch { whichChoice -1 choice [ " +
        triangle +
        " ] }\n"
        "  Switch { whichChoice 0 choice [ " +
        triangle +
        " ] }\n"
        "  LOD { level [ " +
        triangle + triangle +
        " ] }\n"
        "  Collision { proxy " +
        triangle +
        " children [ ] }\n"
        "] }\n");
    // The first set, the chosen Switch child and the first LOD level.
    EXPECT_EQ(mesh.n_vertices(), 9u);
    EXPECT_EQ(mesh.n_faces(), 3u);
}

TEST(VrmlReader, Vrml1IsReadWithInventorSemantics)
{
    const TriangleMesh mesh = read(
        "#VRML V1.0 ascii\n"
        "Separator { Translation { translation 0 0 2 }\n"
        "  Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
        "  IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } }\n");
    ASSERT_EQ(mesh.n_vertices(), 3u);
    expect_near(mesh.positions[1], {1, 0, 2});
}

TEST(VrmlReader, CrlfAndByteOrderMark)
{
    const TriangleMesh mesh = read("\xEF\xBB\xBF#VRML V2.0 utf8\r\n" + triangle);
    EXPECT_EQ(mesh.n_faces(), 1u);
    const std::string e = error_of<InvalidInputError>(
        "#VRML V2.0 utf8\r\n\r\nShape { geometry IndexedFaceSet {\r\n"
        "coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\r\ncoordIndex [ 0 1 5 ] } }\r\n");
    EXPECT_NE(e.find("test.wrl:5:"), std::string::npos) << e;
}

TEST(VrmlReader, ErrorsNameFileAndLine)
{
    std::string e = error_of<IOError>(header + "Group {\n  children [\n" + triangle);
    EXPECT_NE(e.find("test.wrl:5: unexpected end of file"), std::string::npos) << e;
    e = error_of<IOError>(header +
                          "Shape { geometry IndexedFaceSet { coord Coordinate {\n"
                          " point [ 0 0 0,\n 1 x 0 ] } coordIndex [ 0 1 2 ] } }\n");
    EXPECT_NE(e.find("test.wrl:4: the field 'point' expects numbers, found 'x'"), std::string::npos)
        << e;
    e = error_of<InvalidInputError>(header +
                                    "Shape { geometry IndexedFaceSet { coord Coordinate {\n"
                                    " point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                                    " coordIndex [ 0 1 2 -1\n 0 1 3 ] } }\n");
    EXPECT_NE(e.find("test.wrl:5: coordIndex element 6 is 3, but there are 3 points"),
              std::string::npos)
        << e;
    e = error_of<InvalidInputError>(header +
                                    "Shape { geometry IndexedFaceSet { coord Coordinate {\n"
                                    " point [ 0 0 0, 1 0 0,\n 0 nan 0 ] }\n"
                                    " coordIndex [ 0 1 2 ] } }\n");
    EXPECT_NE(e.find("test.wrl:4: point 2 of Coordinate is not finite"), std::string::npos) << e;
    e = error_of<InvalidInputError>(header +
                                    "Shape { geometry IndexedFaceSet { coord Coordinate {\n"
                                    " point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                                    " coordIndex [ 0 1 2 -1\n 0 1 -1 ] } }\n");
    EXPECT_NE(e.find("test.wrl:5: polygon 1"), std::string::npos) << e;
    EXPECT_NE(e.find("has 2 corners"), std::string::npos) << e;
    e = error_of<IOError>("");
    EXPECT_NE(e.find("test.wrl:1: empty file"), std::string::npos) << e;
    e = error_of<IOError>("#VRML V3.0 utf8\n" + triangle);
    EXPECT_NE(e.find("test.wrl:1: not a VRML 2.0 file"), std::string::npos) << e;
    e = error_of<InvalidInputError>(header + "\nWorldInfo { }\n\n");
    EXPECT_NE(e.find("test.wrl:3: the file has no faces"), std::string::npos) << e;
    e = error_of<IOError>(header + "Group { children [ USE missing ] }\n");
    EXPECT_NE(e.find("test.wrl:2: USE of 'missing'"), std::string::npos) << e;
}

TEST(VrmlReader, DeepNestingFailsCleanly)
{
    std::string e = error_of<IOError>(header + std::string(100000, '{'));
    EXPECT_NE(e.find("test.wrl:2: expected a node, found '{'"), std::string::npos) << e;
    std::string deep = header;
    for (int i = 0; i < 100000; ++i) {
        deep += "Group { children [\n";
    }
    e = error_of<IOError>(deep);
    EXPECT_NE(e.find("test.wrl:258: nodes nested deeper than 256 levels"), std::string::npos) << e;
    e = error_of<IOError>(header + "PROTO P [\n" + std::string(100000, '['));
    EXPECT_NE(e.find("test.wrl:3: brackets nested deeper than 256 levels"), std::string::npos) << e;
    std::string brackets = header + "Group { children ";
    brackets += std::string(100000, '[');
    EXPECT_FALSE(error_of<IOError>(brackets).empty());
}

TEST(VrmlReader, UseChainsCannotExceedTheDepthBound)
{
    // Each DEF is 200 levels deep on its own, but stacked through USE it would be 400.
    std::string text = header + "DEF A ";
    for (int i = 0; i < 199; ++i) {
        text += "Group { children [ ";
    }
    text += triangle;
    for (int i = 0; i < 199; ++i) {
        text += "] } ";
    }
    text += "\nDEF B ";
    for (int i = 0; i < 199; ++i) {
        text += "Group { children [ ";
    }
    text += "USE A ";
    for (int i = 0; i < 199; ++i) {
        text += "] } ";
    }
    const std::string e = error_of<IOError>(text);
    EXPECT_NE(e.find("(counting USE)"), std::string::npos) << e;
}

TEST(VrmlReader, ExponentialUseIsBounded)
{
    std::string text = header + "DEF L0 " + triangle;
    for (int i = 1; i < 40; ++i) {
        const std::string prev = "USE L" + std::to_string(i - 1) + " ";
        text += "DEF L" + std::to_string(i) + " Group { children [ " + prev + prev + prev + "] }\n";
    }
    const std::string e = error_of<InvalidInputError>(text);
    EXPECT_NE(e.find("expands (through USE)"), std::string::npos) << e;
}

TEST(VrmlReader, BadCorpusGivesOneLocatedError)
{
    // Scene-graph errors always name a line, stricter than the corpus-wide rule.
    const auto files = test::bad_files("vrml");
    EXPECT_GE(files.size(), 20u);
    for (const fs::path& path : files) {
        const std::string bytes = test::read_bytes(path);
        test::expect_located_error(
            [&] {
                vrml::read_vrml(ReadInput{path.string(), bytes});
            },
            path.string());
        try {
            vrml::read_vrml(ReadInput{path.string(), bytes});
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":", 0), 0u) << e.what();
            EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(":[0-9]+: ")))
                << e.what();
        }
    }
}
