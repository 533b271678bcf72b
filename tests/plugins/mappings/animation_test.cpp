// SPDX-License-Identifier: MIT
// mapping.animation: reveal times in rank order, blend targets at the comparison pairs.
#include "animation.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::animation;

namespace {

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

// Brute force: the number of vertices that come before i.
std::size_t brute_rank(const std::vector<double>& v, std::size_t i, bool magnitude, bool desc)
{
    std::size_t r = 0;
    const auto valid = [&](std::size_t k) {
        return std::isfinite(v[k]) && std::abs(v[k]) <= 3.4e10;
    };
    const auto key = [&](std::size_t k) { return magnitude ? std::abs(v[k]) : v[k]; };
    for (std::size_t j = 0; j < v.size(); ++j) {
        bool before = false;
        if (valid(j) != valid(i)) {
            before = valid(j);
        } else if (valid(j) && key(j) != key(i)) {
            before = desc ? key(j) > key(i) : key(j) < key(i);
        } else {
            before = j < i;
        }
        r += before;
    }
    return r;
}

}  // namespace

TEST(Animation, RevealOrderIsRankOrder)
{
    std::vector<double> v;
    for (int i = 0; i < 40; ++i) {
        v.push_back(std::sin(i * 1.7) * 3);
        if (i % 7 == 0) {
            v.back() = 1.0;  // ties
        }
    }
    v[5] = std::numeric_limits<double>::quiet_NaN();
    v[9] = 1e12;
    v[11] = -v[12];  // equal magnitudes
    for (bool magnitude : {false, true}) {
        for (bool desc : {false, true}) {
            const std::vector<float> t = reveal_times(v, magnitude, desc, 3.4e10);
            ASSERT_EQ(t.size(), v.size());
            for (std::size_t i = 0; i < v.size(); ++i) {
                EXPECT_EQ(t[i], static_cast<float>(
                                    static_cast<double>(brute_rank(v, i, magnitude, desc)) /
                                    (v.size() - 1)))
                    << i;
            }
        }
    }
    EXPECT_EQ(reveal_times({7.0}, false, false, 3.4e10), std::vector<float>{0.0f});
}

TEST(Animation, RevealModeRanksSignedFieldsByMagnitude)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({-3, 1, 2, 0}, FieldKind::Signed);
    AnimationSettings s;
    s.descending = true;
    const MappingOutput out = animate({.mesh = mesh, .field = f}, s);
    EXPECT_EQ(out.reveal, (std::vector<float>{0.0f, 2.0f / 3, 1.0f / 3, 1.0f}));
    EXPECT_TRUE(out.blend_target.empty());
    EXPECT_EQ(out.colors.size(), 4u);
    s.descending = false;
    const ScalarField m = field({-3, 1, 2, 0});
    EXPECT_EQ(animate({.mesh = mesh, .field = m}, s).reveal,
              (std::vector<float>{0.0f, 2.0f / 3, 1.0f, 1.0f / 3}));
}

TEST(Animation, BlendTargetsAreThePairPoints)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 2);
    const TriangleMesh other = shapes::icosphere(1.2, 1);
    const TriangleBvh bvh(other);
    ClosestPoints pairs;
    for (const Vec3& p : mesh.positions) {
        pairs.push_back(bvh.closest(p));
    }
    pairs[3].face = no_face;  // a vertex without a pair stays put
    const ScalarField f = field(std::vector<double>(mesh.n_vertices(), 1.0));
    AnimationSettings s;
    s.mode = Mode::Blend;
    const MappingOutput out =
        animate({.mesh = mesh, .field = f, .other = &other, .pairs = pairs}, s);
    ASSERT_EQ(out.blend_target.size(), mesh.n_vertices());
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
        if (i == 3) {
            EXPECT_EQ(out.blend_target[i], mesh.positions[i]);
            continue;
        }
        // On OTHER's surface: at the pair's distance from the vertex, on the pair's face.
        EXPECT_NEAR(norm(out.blend_target[i] - mesh.positions[i]), pairs[i].distance, 1e-12);
        EXPECT_EQ(out.blend_target[i], pairs[i].point(other));
    }
    EXPECT_TRUE(out.reveal.empty());
}

TEST(Animation, BlendWithoutPairsIsInvalidInput)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({0, 1, 2, 3});
    AnimationSettings s;
    s.mode = Mode::Blend;
    const std::string msg =
        test::error_message<InvalidInputError>([&] { animate({.mesh = mesh, .field = f}, s); });
    EXPECT_NE(msg.find("MappingInput::pairs"), std::string::npos) << msg;
    const ClosestPoints two(2, ClosestPoint{});
    EXPECT_THROW(animate({.mesh = mesh, .field = f, .other = &mesh, .pairs = two}, s),
                 InvalidInputError);
    // Pairs without the mesh they lie on, or on a face that mesh does not have.
    ClosestPoints four(4, ClosestPoint{});
    EXPECT_THROW(animate({.mesh = mesh, .field = f, .pairs = four}, s), InvalidInputError);
    four[1].face = 7;
    EXPECT_THROW(animate({.mesh = mesh, .field = f, .other = &mesh, .pairs = four}, s),
                 InvalidInputError);
}
