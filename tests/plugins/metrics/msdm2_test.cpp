// SPDX-License-Identifier: MIT
#include "msdm2.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "mesh_checks.h"
#include "metric_checks.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

namespace fs = std::filesystem;

TriangleMesh load(const fs::path& path)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    return load_mesh(registry, path.string());
}

// ../shared/reference/msdm2 (README.md there), or empty.
fs::path reference_dir()
{
    const fs::path data = test::shared_data_dir();
    if (data.empty()) {
        return {};
    }
    const fs::path dir = data / ".." / "reference" / "msdm2";
    return fs::exists(dir / "reference.csv") ? dir : fs::path();
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path)
{
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) {
            cells.push_back(cell);
        }
        rows.push_back(std::move(cells));
    }
    return rows;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b)
{
    const double n = static_cast<double>(a.size());
    const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
    const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

msdm2::Result run(const TriangleMesh& base, const TriangleMesh& other, int threads = 0,
                  const msdm2::Settings& settings = {})
{
    const Comparison cmp(base, other, 0, threads);
    return msdm2::compute(cmp, settings, true);
}

// Every vertex moved along its normal by a uniform amount in [-a, a] x the diagonal (seed 1).
TriangleMesh normal_noise(TriangleMesh m, double a)
{
    const std::vector<Vec3> n = vertex_normals(m);
    const double diag = bounding_box(m).diagonal();
    std::uint64_t state = 1;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
        m.positions[v] += (2 * u - 1) * a * diag * n[v];
    }
    return m;
}

std::size_t unreferenced(const TriangleMesh& m)
{
    std::vector<char> used(m.n_vertices(), 0);
    for (const Face& f : m.faces) {
        for (std::uint32_t v : f) {
            used[v] = 1;
        }
    }
    return static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
}

std::size_t count_nan(const std::vector<double>& v)
{
    return static_cast<std::size_t>(
        std::count_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }));
}

}  // namespace

// The ten pairs of ../shared/reference/msdm2 against the reference implementation (MEPP2): the
// three global values within 3 %, the local map of the degraded mesh at Pearson r >= 0.95, and
// the ranking of the five degradations of each original by the symmetric value.
TEST(Msdm2, AgreesWithTheReferenceImplementation)
{
    const fs::path ref = reference_dir();
    if (ref.empty()) {
        GTEST_SKIP() << "../shared/reference/msdm2 not found (set MESHDIFF_DATA)";
    }
    const fs::path data = test::shared_data_dir();
    std::map<std::string, TriangleMesh> originals;
    std::map<std::string, std::vector<std::pair<double, std::string>>> ours, theirs;
    for (const auto& row : read_csv(ref / "reference.csv")) {
        ASSERT_EQ(row.size(), 6u);
        const std::string& pair = row[0];
        if (!originals.count(row[1])) {
            originals[row[1]] = load(data / row[1]);
        }
        const TriangleMesh degraded = load(data / row[2]);
        const msdm2::Result r = run(degraded, originals[row[1]]);
        const double d2o = std::stod(row[3]), o2d = std::stod(row[4]), sym = std::stod(row[5]);
        EXPECT_NEAR(r.base_to_other.global / d2o, 1, 0.03) << pair << " degraded_to_original";
        EXPECT_NEAR(r.other_to_base->global / o2d, 1, 0.03) << pair << " original_to_degraded";
        EXPECT_NEAR(r.symmetric / sym, 1, 0.03) << pair << " symmetric";

        std::vector<double> reference_map;
        for (const auto& v : read_csv(ref / (pair + ".csv"))) {
            reference_map.push_back(std::stod(v[1]));
        }
        // The reference appends copies of its split non-manifold vertices: the first N rows.
        ASSERT_GE(reference_map.size(), degraded.n_vertices()) << pair;
        reference_map.resize(degraded.n_vertices());
        const double r_map = pearson(r.base_to_other.local, reference_map);
        EXPECT_GE(r_map, 0.95) << pair;
        std::cout << pair << ": degraded_to_original " << r.base_to_other.global << " (ref " << d2o
                  << "), original_to_degraded " << r.other_to_base->global << " (ref " << o2d
                  << "), symmetric " << r.symmetric << " (ref " << sym << "), map r = " << r_map
                  << "\n";
        ours[row[1]].emplace_back(r.symmetric, pair);
        theirs[row[1]].emplace_back(sym, pair);
    }
    ASSERT_EQ(ours.size(), 2u);
    for (auto& [original, ranked] : ours) {
        std::sort(ranked.begin(), ranked.end());
        std::sort(theirs[original].begin(), theirs[original].end());
        ASSERT_EQ(ranked.size(), 5u);
        for (std::size_t i = 0; i < ranked.size(); ++i) {
            EXPECT_EQ(ranked[i].second, theirs[original][i].second) << original << " rank " << i;
        }
    }
}

TEST(Msdm2, MeshAgainstItselfIsZeroEverywhere)
{
    std::vector<TriangleMesh> meshes = {shapes::icosphere(1.0, 3), shapes::plane_grid(12, 9),
                                        test::pinched_spheres(2)};
    if (!test::shared_data_dir().empty() && fs::exists(test::shared_data_dir() / "cow.off")) {
        meshes.push_back(load(test::shared_data_dir() / "cow.off"));
    }
    for (const TriangleMesh& m : meshes) {
        const msdm2::Result r = run(m, m);
        EXPECT_EQ(r.base_to_other.global, 0.0);
        EXPECT_EQ(r.other_to_base->global, 0.0);
        EXPECT_EQ(r.symmetric, 0.0);
        // Every vertex but the unreferenced ones (pinched_spheres has one), which are NaN.
        EXPECT_EQ(r.base_to_other.undefined, unreferenced(m));
        for (std::size_t v = 0; v < m.n_vertices(); ++v) {
            if (!std::isnan(r.base_to_other.local[v])) {
                ASSERT_EQ(r.base_to_other.local[v], 0.0) << v;
            }
        }
    }
}

TEST(Msdm2, FieldIsIdenticalAtAnyThreadCount)
{
    const TriangleMesh a = shapes::torus(1.0, 0.3, 96, 48);
    const TriangleMesh b = normal_noise(a, 0.003);
    const msdm2::Result one = run(b, a, 1);
    const msdm2::Result two = run(b, a, 2);
    const msdm2::Result four = run(b, a, 4);
    EXPECT_EQ(one.base_to_other.local, two.base_to_other.local);
    EXPECT_EQ(one.base_to_other.local, four.base_to_other.local);
    EXPECT_EQ(one.other_to_base->local, two.other_to_base->local);
    EXPECT_EQ(one.symmetric, two.symmetric);
    EXPECT_GT(one.symmetric, 0.0);
}

TEST(Msdm2, MoreNoiseScoresHigher)
{
    const TriangleMesh a = shapes::icosphere(1.0, 5);
    double previous = 0;
    for (double amplitude : {0.0005, 0.002, 0.008}) {
        const double sym = run(normal_noise(a, amplitude), a).symmetric;
        EXPECT_GT(sym, previous) << amplitude;
        EXPECT_LT(sym, 1.0);
        previous = sym;
    }
}

// Radii are fractions of the pivot's largest side and curvatures are in its units: scaling both
// meshes by a power of two (exact in floating point) gives the same bits, and a rigid motion
// with a scaling changes the values by rounding only, except where rounding moves a closest
// point off a vertex or an edge (which changes the faces read there).
TEST(Msdm2, InvariantUnderRigidMotionAndScaling)
{
    const TriangleMesh a = shapes::torus(1.0, 0.3, 64, 32);
    const TriangleMesh b = normal_noise(a, 0.004);
    const msdm2::Result r = run(b, a);
    auto scaled = [](TriangleMesh m, double s) {
        for (Vec3& p : m.positions) {
            p *= s;
        }
        return m;
    };
    const msdm2::Result exact = run(scaled(b, 8), scaled(a, 8));
    EXPECT_EQ(exact.base_to_other.local, r.base_to_other.local);
    EXPECT_EQ(exact.symmetric, r.symmetric);
    const msdm2::Result moved =
        run(test::rigidly_moved(scaled(b, 7.5)), test::rigidly_moved(scaled(a, 7.5)));
    EXPECT_NEAR(moved.base_to_other.global / r.base_to_other.global, 1, 0.005);
    EXPECT_NEAR(moved.other_to_base->global / r.other_to_base->global, 1, 0.005);
}

// A plane has no curvature at any radius: a plane against a plane moved along its normal (each
// vertex's closest point is the vertex below it) scores 0.
TEST(Msdm2, TranslatedPlaneScoresZero)
{
    const TriangleMesh a = shapes::plane_grid(20, 20);
    TriangleMesh b = a;
    for (Vec3& p : b.positions) {
        p.z += 0.01;
    }
    const msdm2::Result r = run(b, a);
    EXPECT_EQ(r.symmetric, 0.0);
}

// Meshes the reference cannot read: a pinched (non-manifold) vertex, a boundary, a zero-area
// face and an unreferenced vertex. Every referenced vertex gets a finite value; the unreferenced
// one is NaN and left out of the pooling.
TEST(Msdm2, DegenerateInputsGiveNumbersOrNaN)
{
    TriangleMesh a = test::pinched_spheres(3);
    const std::uint32_t n = static_cast<std::uint32_t>(a.n_vertices());
    a.positions.push_back({5, 5, 5});                                  // unreferenced
    a.faces.push_back({a.faces[0][0], a.faces[0][1], a.faces[0][1]});  // collapsed
    a.faces.push_back({a.faces[1][0], a.faces[1][1], a.faces[1][0]});  // collapsed
    a.faces.erase(a.faces.begin() + 10);                               // a hole: boundary edges
    for (double x : {0.0, 1.0, 2.0}) {  // a zero-area face of its own
        a.positions.push_back({4 + x, 4, 4});
    }
    a.faces.push_back({n + 1, n + 2, n + 3});
    const TriangleMesh b = normal_noise(a, 0.002);
    const msdm2::Result r = run(b, a);
    ASSERT_EQ(unreferenced(a), 2u);  // pinched_spheres' own and ours
    EXPECT_EQ(r.base_to_other.undefined, 2u);
    EXPECT_EQ(r.other_to_base->undefined, 2u);
    EXPECT_TRUE(std::isnan(r.base_to_other.local[n]));
    EXPECT_EQ(count_nan(r.base_to_other.local), 2u);
    EXPECT_EQ(count_nan(r.other_to_base->local), 2u);
    EXPECT_TRUE(std::isfinite(r.symmetric));
    EXPECT_GT(r.symmetric, 0.0);
}

TEST(Msdm2, ScanWithUnreferencedVerticesAgainstANoisyCopy)
{
    MESHDIFF_REQUIRE_DATA("bun_zipper.ply");
    const TriangleMesh a = load(data_path_);
    const TriangleMesh b = normal_noise(a, 0.001);
    const msdm2::Result r = run(a, b);
    // bun_zipper.ply: 1113 unreferenced vertices (README), NaN on both sides.
    EXPECT_EQ(r.base_to_other.undefined, 1113u);
    EXPECT_EQ(count_nan(r.base_to_other.local), 1113u);
    EXPECT_EQ(r.other_to_base->undefined, 1113u);
    EXPECT_TRUE(std::isfinite(r.symmetric));
    EXPECT_GT(r.symmetric, 0.0);
    EXPECT_LT(r.symmetric, 1.0);
}

TEST(Msdm2, OneDirectionOnly)
{
    const TriangleMesh a = shapes::icosphere(1.0, 3);
    const TriangleMesh b = normal_noise(a, 0.005);
    const Comparison cmp(b, a);
    const msdm2::Result r = msdm2::compute(cmp, {}, false);
    EXPECT_FALSE(r.other_to_base.has_value());
    EXPECT_TRUE(std::isnan(r.symmetric));
    EXPECT_EQ(r.base_to_other.local, run(b, a).base_to_other.local);
}

TEST(Msdm2, SettingsOutOfRangeAreRejected)
{
    const TriangleMesh a = shapes::icosphere(1.0, 2);
    const Comparison cmp(a, a);
    for (auto bad : {msdm2::Settings{.scales = 0}, msdm2::Settings{.base_radius = 0},
                     msdm2::Settings{.radius_step = -1}, msdm2::Settings{.window_factor = 0},
                     msdm2::Settings{.pooling_exponent = 0}}) {
        EXPECT_THROW(msdm2::compute(cmp, bad, true), InvalidInputError);
    }
}

// A sphere of radius R: the normal-cycle tensor over a ball gives both principal curvatures 1/R,
// so K = L (1/R + 1/R) / 2 = L / R, less what the reference's walk leaves out (the edges that do
// not lead away from the centre: about 8 % here); and K scales as 1/R.
TEST(Msdm2, CurvatureOfASphereIsAboutTheInverseRadiusInUnitsOfTheSide)
{
    auto mean_curvature = [](double radius) {
        const TriangleMesh m = shapes::icosphere(radius, 6);
        const MeshAdjacency adjacency(m);
        const msdm2::EdgeGraph graph(adjacency, 0);
        const std::vector<double> k = msdm2::curvature(graph, 0.15 * radius, 1.0, 0);
        return std::accumulate(k.begin(), k.end(), 0.0) / static_cast<double>(k.size());
    };
    const double k2 = mean_curvature(2.0);
    EXPECT_NEAR(k2, 0.5, 0.5 * 0.12);
    EXPECT_LT(k2, 0.5);
    EXPECT_NEAR(mean_curvature(1.0) / k2, 2.0, 1e-9);
}

// The plugin through the registry: parameters, report scalars and contributions.
TEST(Msdm2, PluginReportsTheThreeValuesAndTheField)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Metric, "msdm2");
    EXPECT_EQ(info.id, "metric.msdm2");
    const Metric& metric = registry.metric(info);
    const TriangleMesh a = shapes::icosphere(1.0, 3);
    const TriangleMesh b = normal_noise(a, 0.005);
    const Comparison cmp(b, a);
    ParamSet params(info.params);
    const MetricResult r = metric.compute(cmp, params, Progress::none());
    const double b2o = test::scalar_of(r, "base_to_other");
    const double o2b = test::scalar_of(r, "other_to_base");
    EXPECT_DOUBLE_EQ(test::scalar_of(r, "symmetric"), (b2o + o2b) / 2);
    const MetricField* f = test::field_of(r, "field");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->field.name, "msdm2");
    EXPECT_EQ(f->field.values.size(), b.n_vertices());
    const MetricContributions c = metric.contributions(params);
    ASSERT_FALSE(c.quality.empty());
    EXPECT_EQ(c.quality[0].path, "symmetric");
    EXPECT_EQ(c.quality[0].better, Better::Lower);

    params.set("direction", std::string("base_to_other"));
    const MetricResult one = metric.compute(cmp, params, Progress::none());
    for (const auto& [key, value] : one.scalars) {
        EXPECT_NE(key, "symmetric");
    }
    EXPECT_EQ(metric.contributions(params).quality[0].path, "base_to_other");
}

// --both-directions: the reverse run (OTHER as BASE, on the Comparison's reversed view) reads the
// forward run's passes: the same numbers swapped and OTHER's map, without computing again (its
// progress sees only the final report).
TEST(Msdm2, TheReverseRunReusesTheForwardPasses)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Metric, "msdm2");
    const Metric& metric = registry.metric(info);
    const TriangleMesh a = shapes::icosphere(1.0, 3);
    const TriangleMesh b = normal_noise(a, 0.005);
    const Comparison cmp(b, a);
    const ParamSet params(info.params);
    const MetricResult forward = metric.compute(cmp, params, Progress::none());
    int reports = 0;
    Progress counting([&](double, std::string_view) { return ++reports > 0; });
    const MetricResult reverse = metric.compute(cmp.reversed(), params, counting);
    EXPECT_EQ(reports, 1);
    EXPECT_EQ(test::scalar_of(reverse, "base_to_other"), test::scalar_of(forward, "other_to_base"));
    EXPECT_EQ(test::scalar_of(reverse, "other_to_base"), test::scalar_of(forward, "base_to_other"));
    EXPECT_EQ(test::scalar_of(reverse, "symmetric"), test::scalar_of(forward, "symmetric"));
    // OTHER's map as a fresh computation with the roles swapped gives it.
    const Comparison swapped(a, b);
    EXPECT_EQ(test::field_of(reverse, "field")->field.values,
              msdm2::compute(swapped, {}, false).base_to_other.local);
    // Taken once: a second reverse run computes again, with the same result.
    const MetricResult again = metric.compute(cmp.reversed(), params, Progress::none());
    EXPECT_EQ(test::field_of(again, "field")->field.values,
              test::field_of(reverse, "field")->field.values);
}
