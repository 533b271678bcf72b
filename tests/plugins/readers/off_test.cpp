// SPDX-License-Identifier: MIT
#include "off_reader.h"

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;

namespace {
TriangleMesh read(const std::string& text)
{
    return off::read_off({"t.off", text});
}
}  // namespace

TEST(OffReader, HeaderWithEdgeCountAndCrlf)
{
    const auto m = read(
        "OFF\r\n# comment\r\n4 2 5\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n3 0 1 2\r\n3 0 2 3\r\n");
    EXPECT_EQ(m.n_vertices(), 4u);
    EXPECT_EQ(m.n_faces(), 2u);
    EXPECT_EQ(m.source_polygons, 0u);
}

TEST(OffReader, PolygonsBecomeFansAndColoursAreKept)
{
    const auto m = read(
        "COFF\n5 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
        "0.5 1.5 0 0 0 0 255\n0 1 0 1 1 1 255\n5 0 1 2 3 4\n");
    EXPECT_EQ(m.n_faces(), 3u);
    EXPECT_EQ(m.source_polygons, 1u);
    ASSERT_EQ(m.colors.size(), 5u);
    EXPECT_FLOAT_EQ(m.colors[0].r, 1.0f);
    EXPECT_FLOAT_EQ(m.colors[1].g, 1.0f);
    EXPECT_EQ(m.faces[2], (Face{0, 3, 4}));
}

TEST(OffReader, HeaderlessAndCountsOnTheKeywordLine)
{
    EXPECT_EQ(read("3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").n_faces(), 1u);
    EXPECT_EQ(read("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").n_faces(), 1u);
}

TEST(OffReader, ErrorsNameFileAndLine)
{
    try {
        read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_STREQ(e.what(), "t.off:6: face 0 uses vertex 7, but there are 3 vertices");
    }
    try {
        read("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_STREQ(e.what(), "t.off:4: vertex 1 has a non-finite coordinate");
    }
    EXPECT_THROW(read("OFF\n3 1 0\n0 0 0\n1 0 0\n"), IOError);
    EXPECT_THROW(read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), InvalidInputError);
    EXPECT_THROW(read(""), IOError);
    EXPECT_THROW(read("OFF\n3 1099511627776 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), IOError);
}

TEST(OffWriter, RoundTripIsExact)
{
    TriangleMesh m = shapes::icosphere(1.0 / 3.0, 2);
    const auto back = read(off::write_off(m));
    EXPECT_EQ(back.positions, m.positions);
    EXPECT_EQ(back.faces, m.faces);
}

TEST(OffReader, RealFilesHaveTheCountsOfSources)
{
    MESHDIFF_REQUIRE_DATA("torus.off");
    const auto m = off::read_off({data_path_.string(), test::read_bytes(data_path_)});
    EXPECT_EQ(m.n_vertices(), 1000u);
    EXPECT_EQ(m.n_faces(), 2000u);
}

TEST(OffReader, MoreFacesThanDeclaredOrTrailingGarbageIsAnError)
{
    // Both were accepted in silence: the declared faces were read and the rest dropped.
    auto error = [](const std::string& text) {
        try {
            read(text);
        } catch (const IOError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string one = "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n";
    EXPECT_EQ(error(one + "3 1 3 2\n"),
              "t.off:8: data after the 1 faces the header declares: '3 1 3 2' (is the face count "
              "wrong, or the file damaged?)");
    EXPECT_EQ(error(one + "\n# a comment\n  \nGARBAGE\x01\r\n"),
              "t.off:11: data after the 1 faces the header declares: 'GARBAGE?' (is the face "
              "count wrong, or the file damaged?)");
    // Comments and blank lines after the faces are fine.
    EXPECT_EQ(read(one + "\n# end\n\n").n_faces(), 1u);
}
