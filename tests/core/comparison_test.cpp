// SPDX-License-Identifier: MIT
#include "meshdiff/comparison.h"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;

namespace {

// What a metric would cache: a value derived from one mesh.
struct VertexCount
{
    std::size_t n;
};

std::shared_ptr<const VertexCount> count_of(const Comparison& cmp, const TriangleMesh& mesh,
                                            std::atomic<int>& calls)
{
    return cmp.cached<VertexCount>(mesh, "test::VertexCount/1", [&] {
        ++calls;
        return std::make_shared<VertexCount>(VertexCount{mesh.n_vertices()});
    });
}

}  // namespace

TEST(ComparisonCache, ComputesOncePerMeshAndKeyAndSharesWithTheReversedComparison)
{
    const TriangleMesh a = shapes::icosphere(1, 1), b = shapes::icosphere(1, 2);
    const Comparison cmp(a, b);
    std::atomic<int> calls{0};
    const auto first = count_of(cmp, a, calls);
    EXPECT_EQ(first->n, a.n_vertices());
    EXPECT_EQ(count_of(cmp, a, calls), first);
    // The reversed comparison's base is the same mesh: the same value, not a second one.
    EXPECT_EQ(count_of(cmp.reversed(), a, calls), first);
    EXPECT_EQ(calls, 1);
    // The other mesh has its own value.
    EXPECT_EQ(count_of(cmp.reversed(), b, calls)->n, b.n_vertices());
    EXPECT_EQ(count_of(cmp, b, calls)->n, b.n_vertices());
    EXPECT_EQ(calls, 2);
    // Another key is another value.
    int other_calls = 0;
    const auto other = cmp.cached<int>(a, "test::int/1", [&] {
        ++other_calls;
        return std::make_shared<int>(7);
    });
    EXPECT_EQ(*other, 7);
    EXPECT_EQ(other_calls, 1);
}

TEST(ComparisonCache, ReleaseDropsAKeyForBothMeshesAndHoldersKeepTheirValue)
{
    const TriangleMesh a = shapes::icosphere(1, 1), b = shapes::icosphere(1, 2);
    const Comparison cmp(a, b);
    std::atomic<int> calls{0};
    const auto held = count_of(cmp, a, calls);
    count_of(cmp, b, calls);
    int other_calls = 0;
    auto other = [&] {
        return cmp.cached<int>(a, "test::int/1", [&] {
            ++other_calls;
            return std::make_shared<int>(7);
        });
    };
    other();
    EXPECT_EQ(calls, 2);
    cmp.reversed().release("test::VertexCount/1");
    // The holder's value lives on; the next caller of either mesh makes a new one.
    EXPECT_EQ(held->n, a.n_vertices());
    const auto again = count_of(cmp, a, calls);
    EXPECT_NE(again, held);
    count_of(cmp, b, calls);
    EXPECT_EQ(calls, 4);
    // Another key is untouched.
    other();
    EXPECT_EQ(other_calls, 1);
}

TEST(ComparisonCache, ConcurrentCallersShareOneComputation)
{
    const TriangleMesh a = shapes::icosphere(1, 2);
    const Comparison cmp(a, a);
    std::atomic<int> calls{0};
    std::vector<std::shared_ptr<const VertexCount>> got(8);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < got.size(); ++i) {
        threads.emplace_back([&, i] { got[i] = count_of(cmp, a, calls); });
    }
    for (auto& t : threads) {
        t.join();
    }
    EXPECT_EQ(calls, 1);
    for (const auto& g : got) {
        EXPECT_EQ(g, got[0]);
    }
}

TEST(ComparisonCache, MakeMayUseAnotherKeyAndAFailureIsNotStored)
{
    const TriangleMesh a = shapes::icosphere(1, 1), b = shapes::icosphere(1, 1);
    const Comparison cmp(a, b);
    std::atomic<int> calls{0};
    // Nested: the value of one key made from the value of another.
    const auto twice = cmp.cached<std::size_t>(a, "test::twice/1", [&] {
        return std::make_shared<std::size_t>(2 * count_of(cmp, a, calls)->n);
    });
    EXPECT_EQ(*twice, 2 * a.n_vertices());
    int tries = 0;
    auto failing = [&] {
        return cmp.cached<int>(a, "test::flaky/1", [&] {
            if (++tries == 1) {
                throw std::runtime_error("first try fails");
            }
            return std::make_shared<int>(tries);
        });
    };
    EXPECT_THROW(failing(), std::runtime_error);
    EXPECT_EQ(*failing(), 2);
    EXPECT_EQ(*failing(), 2);
    EXPECT_EQ(tries, 2);
}

TEST(ComparisonCache, MeshOutsideTheComparisonIsRejected)
{
    const TriangleMesh a = shapes::icosphere(1, 1), b = shapes::icosphere(1, 1);
    const TriangleMesh stranger = shapes::icosphere(1, 1);
    const Comparison cmp(a, b);
    std::atomic<int> calls{0};
    EXPECT_THROW(count_of(cmp, stranger, calls), InvalidInputError);
    EXPECT_THROW(cmp.cached(a, "test::null/1", [] { return std::shared_ptr<const void>(); }),
                 InvalidInputError);
    EXPECT_EQ(calls, 0);
}

TEST(ComparisonRelease, BasePairsAreMadeAgainTheSameAndTheReverseKeepsItsOwn)
{
    const TriangleMesh base = shapes::torus(1.0, 0.3, 60, 30);
    const TriangleMesh other = shapes::torus(1.05, 0.28, 23, 11);
    const Comparison cmp(base, other, 0, 2);
    const std::vector<ClosestPoint> pairs(cmp.pairs().begin(), cmp.pairs().end());
    const std::vector<double> areas = cmp.base_vertex_areas();
    const std::vector<Vec3> normals = cmp.base_vertex_normals();
    const std::vector<ClosestPoint> reverse(cmp.reversed().pairs().begin(),
                                            cmp.reversed().pairs().end());
    cmp.release_base_pairs();
    // Made again on request, bit for bit; the reverse direction's pairs were never dropped.
    ASSERT_EQ(cmp.pairs().size(), pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        EXPECT_EQ(cmp.pairs()[i].face, pairs[i].face) << i;
        EXPECT_EQ(cmp.pairs()[i].distance, pairs[i].distance) << i;
    }
    EXPECT_EQ(cmp.base_vertex_areas(), areas);
    EXPECT_EQ(cmp.base_vertex_normals().size(), normals.size());
    for (std::size_t i = 0; i < normals.size(); ++i) {
        EXPECT_EQ(cmp.base_vertex_normals()[i].x, normals[i].x) << i;
    }
    ASSERT_EQ(cmp.reversed().pairs().size(), reverse.size());
    for (std::size_t i = 0; i < reverse.size(); ++i) {
        EXPECT_EQ(cmp.reversed().pairs()[i].face, reverse[i].face) << i;
    }
}
