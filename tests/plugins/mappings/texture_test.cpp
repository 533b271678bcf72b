// SPDX-License-Identifier: MIT
// mapping.texture: contour segments exactly on their level, the expected levels, shared
// endpoints, ribbon width and lift, alternating bands and the legend's spacing.
#include "texture.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;
using namespace meshdiff::texture;

namespace {

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

// The field f = coordinate k (0 x, 1 y, 2 z) of every vertex.
std::vector<double> coordinate(const TriangleMesh& m, int k)
{
    std::vector<double> v;
    for (const Vec3& p : m.positions) {
        v.push_back(p[k]);
    }
    return v;
}

mapping::RangeSpec fixed(double lo, double hi)
{
    return {.mode = mapping::RangeSpec::Mode::Fixed, .lo = lo, .hi = hi};
}

}  // namespace

TEST(Texture, LevelsAreEvenlySpacedInsideTheRange)
{
    const std::vector<double> l = contour_levels({0, 1.1}, 10);
    ASSERT_EQ(l.size(), 10u);
    for (int k = 0; k < 10; ++k) {
        EXPECT_NEAR(l[k], 0.1 * (k + 1), 1e-15);
    }
    EXPECT_NEAR(contour_spacing({-1, 1}, 3), 0.5, 1e-15);
    EXPECT_TRUE(contour_levels({2, 2}, 10).empty());  // one value: no range to cut
    EXPECT_EQ(band_of(0.0, {0, 1.1}, 10), 0);
    EXPECT_EQ(band_of(0.15, {0, 1.1}, 10), 1);
    EXPECT_EQ(band_of(1.05, {0, 1.1}, 10), 10);
    EXPECT_EQ(band_of(-5.0, {0, 1.1}, 10), 0);  // outside the range: clamps
    EXPECT_EQ(band_of(5.0, {0, 1.1}, 10), 10);
}

TEST(Texture, LinearFieldOnAPlaneGivesStraightContoursOfFullLength)
{
    // f = x on the unit square, 7 x 5 quads (no level falls on a vertex), range [0, 1], 9
    // levels: lines at x = 0.1, ..., 0.9, each crossing the whole square.
    const TriangleMesh mesh = shapes::plane_grid(7, 5);
    const std::vector<double> v = coordinate(mesh, 0);
    const std::vector<double> levels = contour_levels({0, 1}, 9);
    const std::vector<Segment> segs = contour_segments(mesh, v, levels, 3.4e10);
    std::map<int, double> length;
    for (const Segment& s : segs) {
        ASSERT_GE(s.level, 0);
        ASSERT_LT(s.level, 9);
        const double x = levels[s.level];
        EXPECT_NEAR(s.a.x, x, 1e-12);
        EXPECT_NEAR(s.b.x, x, 1e-12);
        EXPECT_EQ(s.a.z, 0.0);
        length[s.level] += norm(s.b - s.a);
    }
    ASSERT_EQ(length.size(), 9u);
    for (const auto& [k, len] : length) {
        EXPECT_NEAR(len, 1.0, 1e-12) << "level " << k;
    }
    // Each line crosses both triangles of the 5 quads of its column.
    EXPECT_EQ(segs.size(), 9u * 5 * 2);
}

TEST(Texture, LinearFieldOnASphereGivesClosedContoursOnTheLevels)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 4);
    const std::vector<double> z = coordinate(mesh, 2);
    double zmin = 1e300, zmax = -1e300;
    for (double x : z) {
        zmin = std::min(zmin, x);
        zmax = std::max(zmax, x);
    }
    for (auto [range, expected] :
         {std::pair<MapRange, std::size_t>{{zmin, zmax}, 10}, {{-2, 2}, 0}, {{-1.2, 1.2}, 0}}) {
        const std::vector<double> levels = contour_levels(range, 10);
        // Expected: the levels strictly inside the sphere's z extent.
        if (expected == 0) {
            for (double l : levels) {
                expected += l > zmin && l < zmax;
            }
        }
        const std::vector<Segment> segs = contour_segments(mesh, z, levels, 3.4e10);
        std::set<int> crossing;
        std::map<std::tuple<double, double, double>, int> ends;
        for (const Segment& s : segs) {
            crossing.insert(s.level);
            EXPECT_NEAR(s.a.z, levels[s.level], 1e-9);
            EXPECT_NEAR(s.b.z, levels[s.level], 1e-9);
            ++ends[{s.a.x, s.a.y, s.a.z}];
            ++ends[{s.b.x, s.b.y, s.b.z}];
        }
        EXPECT_EQ(crossing.size(), expected) << range.lo << " " << range.hi;
        // Closed curves: every endpoint is shared, bit for bit, by exactly two segments.
        for (const auto& [p, count] : ends) {
            EXPECT_EQ(count, 2);
        }
    }
    // range [-2, 2] with 10 levels: -2 + 4k/11, k = 3..8 lie inside (-0.95, 0.95).
    const std::vector<double> wide = contour_levels({-2, 2}, 10);
    std::size_t inside = 0;
    for (double l : wide) {
        inside += std::abs(l) < 0.95;
    }
    EXPECT_EQ(inside, 6u);
}

TEST(Texture, RibbonsHaveTheRequestedWidthAndLieOnTheirFaces)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 3);
    const ScalarField f = field(coordinate(mesh, 2));
    TextureSettings s;
    s.line_width = 0.004;
    s.lift = 0.001;
    const MappingOutput out = contour_texture({.mesh = mesh, .field = f}, s);
    const double diag = bounding_box(mesh).diagonal();
    const MapRange range = out.range;
    const std::vector<Segment> segs =
        contour_segments(mesh, f.values, contour_levels(range, 10), 3.4e10);
    ASSERT_FALSE(segs.empty());
    const TriangleMesh& g = out.geometry;
    ASSERT_EQ(g.n_vertices(), 4 * segs.size());
    ASSERT_EQ(g.n_faces(), 2 * segs.size());
    ASSERT_EQ(g.colors.size(), g.n_vertices());
    const std::vector<Vec3> fn = face_normals(mesh);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const Vec3* c = &g.positions[4 * i];
        EXPECT_NEAR(norm(c[1] - c[0]), 0.004 * diag, 1e-12);
        EXPECT_NEAR(norm(c[2] - c[3]), 0.004 * diag, 1e-12);
        const Vec3 n = fn[segs[i].face];
        const Vec3 corner = mesh.positions[mesh.faces[segs[i].face][0]];
        for (int k = 0; k < 4; ++k) {
            // In the plane of the face, lifted by lift·diag.
            EXPECT_NEAR(dot(c[k] - corner, n), 0.001 * diag, 1e-12);
            EXPECT_EQ(g.colors[4 * i + k], line_color);
        }
        // The segment is the ribbon's centre line; the ribbon is across it.
        EXPECT_NEAR(norm((c[0] + c[1]) / 2 - 0.001 * diag * n - segs[i].a), 0, 1e-12);
        EXPECT_NEAR(norm((c[2] + c[3]) / 2 - 0.001 * diag * n - segs[i].b), 0, 1e-12);
        EXPECT_NEAR(dot(c[1] - c[0], segs[i].b - segs[i].a), 0, 1e-12);
        // Both triangles face the way the face does.
        for (int t = 0; t < 2; ++t) {
            const Face& q = g.faces[2 * i + t];
            const Vec3 qn =
                cross(g.positions[q[1]] - g.positions[q[0]], g.positions[q[2]] - g.positions[q[0]]);
            EXPECT_GT(dot(qn, n), 0);
        }
    }
}

TEST(Texture, BandsAlternateBetweenContours)
{
    // f = x on a 21-column grid, range [0, 1], 10 levels: bands of width 1/11, and no vertex on
    // a band boundary (21k/11 is no integer for 0 < k < 11), so vertex column i lies in band
    // floor(11 i / 21).
    const TriangleMesh mesh = shapes::plane_grid(21, 2);
    const ScalarField f = field(coordinate(mesh, 0));
    TextureSettings s;
    s.colors.range = fixed(0, 1);
    const MappingOutput out = contour_texture({.mesh = mesh, .field = f}, s);
    ASSERT_EQ(out.colors.size(), mesh.n_vertices());
    std::set<int> bands;
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
        const int column = static_cast<int>(std::lround(mesh.positions[i].x * 21));
        const int band = std::min(11 * column / 21, 10);
        bands.insert(band);
        EXPECT_EQ(out.colors[i], band % 2 == 0 ? light_band : dark_band) << i << " " << column;
    }
    EXPECT_EQ(bands.size(), 11u);  // every band is there, so the colours really alternate
    EXPECT_NE(light_band, dark_band);
    s.bands = false;
    const MappingOutput plain = contour_texture({.mesh = mesh, .field = f}, s);
    for (const Rgba& c : plain.colors) {
        EXPECT_EQ(c, plain_color);
    }
    EXPECT_EQ(plain.geometry.n_faces(), out.geometry.n_faces());  // the lines stay
}

TEST(Texture, RangeSettingsPlaceTheLevelsAndTheLegendGivesTheSpacing)
{
    const TriangleMesh mesh = shapes::plane_grid(7, 3);
    const ScalarField f = {.name = "distance", .values = coordinate(mesh, 0)};
    TextureSettings s;
    s.colors.range = fixed(0, 0.5);
    s.levels = 4;  // every 0.1: 0.1, 0.2, 0.3, 0.4
    const MappingOutput out = contour_texture({.mesh = mesh, .field = f}, s);
    EXPECT_EQ(out.range.lo, 0);
    EXPECT_EQ(out.range.hi, 0.5);
    ASSERT_FALSE(out.legend.empty());
    EXPECT_EQ(out.legend[0].label, "contours every 0.1 (units of distance)");
    EXPECT_EQ(out.legend[0].color, line_color);
    // 4 lines across 3 quad rows, 2 triangles each.
    EXPECT_EQ(out.geometry.n_faces(), 2u * 4 * 3 * 2);
    // The colour bar: bands, with each level dark.
    ASSERT_EQ(out.ramp.size(), 256u);
    std::size_t dark_entries = 0;
    for (const Rgba& c : out.ramp) {
        dark_entries += c == line_color;
    }
    EXPECT_EQ(dark_entries, 4u);
    EXPECT_EQ(out.ramp.front(), light_band);
    EXPECT_EQ(out.ramp.back(), light_band);  // band 4 of 0..4
    // percentile:P clips: levels inside the 10th..90th percentile range.
    s.colors.range = {.mode = mapping::RangeSpec::Mode::Percentile, .percent = 10};
    const MappingOutput clipped = contour_texture({.mesh = mesh, .field = f}, s);
    EXPECT_GT(clipped.range.lo, 0);
    EXPECT_LT(clipped.range.hi, 1);
}

TEST(Texture, SpecialValuesGetTheirColoursAndNoContours)
{
    // 4 vertices, faces (0, 1, 3) and (0, 3, 2): only the second touches vertex 2, the NaN.
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    std::vector<double> v = {0, 1, std::numeric_limits<double>::quiet_NaN(), 1};
    const MappingOutput out = contour_texture({.mesh = mesh, .field = field(v)}, TextureSettings{});
    EXPECT_EQ(out.colors[2], mapping::nonfinite_color);
    // Face 0 has all 10 contours (its values span the whole range [0, 1]); face 1 none.
    const std::vector<Segment> segs =
        contour_segments(mesh, v, contour_levels(out.range, 10), 3.4e10);
    EXPECT_EQ(segs.size(), 10u);
    for (const Segment& s : segs) {
        EXPECT_EQ(s.face, 0u);
    }
    ASSERT_EQ(out.legend.size(), 2u);
    EXPECT_EQ(out.legend[1].label, "undefined (NaN or infinite): 1 vertex, no contours");
    TextureSettings bad;
    bad.levels = 0;
    EXPECT_THROW(contour_texture({.mesh = mesh, .field = field(v)}, bad), ParamError);
}
