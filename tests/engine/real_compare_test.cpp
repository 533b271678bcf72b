// SPDX-License-Identifier: MIT
// Every real mesh of ../shared/data against a simplified version of itself, through the whole
// comparison engine: no crash, no silent NaN (undefined values are flagged and counted), and the
// numbers stay in range.
#include "meshdiff/engine/compare.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "meshdiff/mesh_io.h"
#include "test_support.h"

using namespace meshdiff;
using json = nlohmann::ordered_json;

namespace {

// Vertex clustering (Rossignac & Borrel 1993) on a grid of `cells` along the longest side: a
// crude but independent simplifier that keeps every kind of defect (it creates non-manifold
// spots and duplicate faces of its own), which is what this test wants.
TriangleMesh cluster(const TriangleMesh& m, int cells)
{
    const Aabb box = bounding_box(m);
    const Vec3 ext = box.max - box.min;
    const double h = std::max({ext.x, ext.y, ext.z}) / cells;
    std::map<std::tuple<long, long, long>, std::uint32_t> cell_of;
    std::vector<Vec3> sum;
    std::vector<int> count;
    std::vector<std::uint32_t> remap(m.n_vertices());
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const Vec3 q = (m.positions[v] - box.min) / h;
        const auto key = std::make_tuple(long(q.x), long(q.y), long(q.z));
        auto [it, fresh] = cell_of.try_emplace(key, static_cast<std::uint32_t>(sum.size()));
        if (fresh) {
            sum.push_back({});
            count.push_back(0);
        }
        sum[it->second] += m.positions[v];
        ++count[it->second];
        remap[v] = it->second;
    }
    TriangleMesh out;
    for (std::size_t c = 0; c < sum.size(); ++c) {
        out.positions.push_back(sum[c] / count[c]);
    }
    for (const Face& f : m.faces) {
        const Face g{remap[f[0]], remap[f[1]], remap[f[2]]};
        if (g[0] != g[1] && g[1] != g[2] && g[2] != g[0]) {
            out.faces.push_back(g);
        }
    }
    return out;
}

class RealCompare : public ::testing::TestWithParam<const char*>
{
};

}  // namespace

TEST_P(RealCompare, AgainstASimplifiedSelf)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const TriangleMesh base = load_mesh(reg, data_path_.string());
    const auto dir = test::temp_dir();
    const std::string simplified = (dir / "simplified.ply").string();
    save_mesh(reg, cluster(base, 24), simplified);

    engine::CompareSettings s;
    s.base = data_path_.string();
    s.other = simplified;
    s.both_directions = true;
    const json r = engine::to_json(engine::run_compare(reg, s).report);
    const double diag = r["inputs"]["base"]["bbox_diagonal"];
    for (const char* side : {"metrics", "reverse"}) {
        const json& m = std::string(side) == "metrics" ? r["metrics"] : r["metrics"]["reverse"];
        EXPECT_EQ(m["distance"]["field"]["nonfinite"], 0);
        // Clustering can delete small pieces whole (Wuson has 179), so far points are fine.
        EXPECT_LT(m["distance"]["field"]["max"].get<double>(), 0.5 * diag);
        const json& h = m["hausdorff"]["symmetric"];
        ASSERT_TRUE(h["upper"].is_number()) << side;
        EXPECT_LE(h["lower"].get<double>(), h["upper"].get<double>());
        EXPECT_GE(h["upper"].get<double>(), m["distance"]["field"]["max"].get<double>());
        for (const char* c : {"gaussian_curvature", "mean_curvature", "edge_curvature"}) {
            // Undefined curvature only where a vertex is flagged as unable to have one.
            const json& flagged = m[c]["flagged"];
            long undefined = 0;
            for (const char* k :
                 {"degenerate", "unreferenced", "no_two_face_edge", "degenerate_neighbour"}) {
                undefined += flagged.contains(k) ? flagged[k].get<long>() : 0;
            }
            EXPECT_LE(m[c]["base"]["nonfinite"].get<long>(), undefined) << side << " " << c;
            EXPECT_GT(m[c]["base"]["count"].get<long>(), 0) << side << " " << c;
        }
        for (const char* k : {"area", "volume", "volume_paper"}) {
            EXPECT_TRUE(m["area_volume"][k]["base"].is_number()) << k;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Sources, RealCompare,
    ::testing::Values("cow.off", "cow.ply", "cow_burkardt.ply", "bun_zipper.ply",
                      "bun_zipper_res2.ply", "bun_zipper_res3.ply", "bun_zipper_res4.ply",
                      "fandisk.off", "armadillo.obj", "fertility.off", "rocker-arm.off",
                      "torus.off", "camelhead.off", "beetle.off", "horse.ply", "igea.ply",
                      "footbones.ply", "Wuson.wrl", "Spider_binary.stl", "indexedFaceSet.iv",
                      "tet.iv", "bird.iv"),
    [](const ::testing::TestParamInfo<const char*>& info) { return test::param_name(info.param); });

// A mesh against itself: every pair is its own vertex (unreferenced vertices aside), and with the
// pseudo-normal at vertices (DESIGN §3) no pair has opposite normals (cow.off had 11 with the
// normal of whichever face the query returned). Consistently oriented manifold meshes only.
TEST(RealCompareSelf, AgainstItselfHasNoOppositeNormals)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    std::size_t checked = 0;
    for (const char* name : {"cow.off", "bun_zipper.ply", "fandisk.off"}) {
        const std::filesystem::path path = test::shared_data_dir() / name;
        if (test::shared_data_dir().empty() || !std::filesystem::exists(path)) {
            continue;
        }
        engine::CompareSettings s;
        s.base = path.string();
        s.other = path.string();
        s.metrics = {"distance"};
        const json r = engine::to_json(engine::run_compare(reg, s).report);
        EXPECT_EQ(r["metrics"]["distance"]["normals_opposite"], 0) << name;
        ++checked;
    }
    if (checked == 0) {
        GTEST_SKIP() << "real meshes not found (set MESHDIFF_DATA)";
    }
}
