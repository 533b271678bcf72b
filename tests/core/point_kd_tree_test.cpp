// SPDX-License-Identifier: MIT
#include "meshdiff/point_kd_tree.h"

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using namespace meshdiff;

TEST(PointKdTree, NearestMatchesBruteForce)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> pts(5000);
    for (auto& p : pts) {
        p = {u(rng), u(rng), u(rng)};
    }
    const PointKdTree tree(pts);
    for (int i = 0; i < 200; ++i) {
        const Vec3 q{u(rng), u(rng), u(rng)};
        std::uint32_t best = 0;
        for (std::uint32_t k = 0; k < pts.size(); ++k) {
            if (norm(pts[k] - q) < norm(pts[best] - q)) {
                best = k;
            }
        }
        EXPECT_EQ(tree.nearest(q), best);
    }
}
