// SPDX-License-Identifier: MIT
// The memory estimate: counts known before reading (checked against the meshes as read), the
// estimate's arithmetic, and the CLI stopping before it loads anything.
#include "meshdiff/engine/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "cli_run.h"
#include "test_support.h"

namespace meshdiff {
namespace {

namespace fs = std::filesystem;

Registry& plugins()
{
    static Registry* reg = [] {
        auto* r = new Registry;  // for the whole test process: plugins stay loaded
        r->load_directory(test::plugin_dir());
        return r;
    }();
    return *reg;
}

//! Peeked counts equal the loaded mesh's (exact ones) or lie within `factor` of them.
void expect_counts_match(const std::string& source, bool exact, double factor = 1.0)
{
    SCOPED_TRACE(source);
    const MeshCounts c = peek_mesh_counts(plugins(), source);
    const TriangleMesh m = load_mesh(plugins(), source);
    EXPECT_EQ(c.exact, exact);
    if (exact) {
        EXPECT_EQ(c.faces, double(m.n_faces()));
        EXPECT_EQ(c.vertices, double(m.n_vertices()));
    } else {
        EXPECT_GT(c.faces, double(m.n_faces()) / factor);
        EXPECT_LT(c.faces, double(m.n_faces()) * factor);
    }
}

TEST(PeekMeshCounts, GeneratorsGiveTheirExactCounts)
{
    for (const char* uri :
         {"gen:sphere", "gen:sphere?slices=7&stacks=5", "gen:icosphere?subdivisions=4", "gen:torus",
          "gen:torus?n_major=9&n_minor=5", "gen:cube?n=7", "gen:plane?n=13",
          "gen:bumpy?frequency=9"}) {
        expect_counts_match(uri, true);
    }
}

TEST(PeekMeshCounts, TheIsosurfaceIsBoundedFromAbove)
{
    const MeshCounts c = peek_mesh_counts(plugins(), "gen:isosurface?resolution=40");
    const TriangleMesh m = load_mesh(plugins(), "gen:isosurface?resolution=40");
    EXPECT_FALSE(c.exact);
    EXPECT_GE(c.faces, double(m.n_faces()));
    EXPECT_LT(c.faces, 1.5 * double(m.n_faces()));
}

TEST(PeekMeshCounts, HeadersGiveExactCountsAndGzipTheSame)
{
    const fs::path dir = test::temp_dir();
    const TriangleMesh torus = load_mesh(plugins(), "gen:torus?n_major=40&n_minor=20");
    for (const char* name : {"t.ply", "t.off", "t.ply.gz", "t.off.gz"}) {
        save_mesh(plugins(), torus, dir / name);
        expect_counts_match((dir / name).string(), true);
    }
    // Binary STL: the header's count, exact when the size agrees with it.
    {
        std::ofstream out(dir / "t.stl", std::ios::binary);
        out << std::string(80, ' ');
        const auto n = static_cast<std::uint32_t>(torus.n_faces());
        out.write(reinterpret_cast<const char*>(&n), 4);
        for (const Face& f : torus.faces) {
            float rec[12] = {};
            for (int k = 0; k < 3; ++k) {
                const Vec3& p = torus.positions[f[k]];
                rec[3 + 3 * k] = float(p.x), rec[4 + 3 * k] = float(p.y),
                            rec[5 + 3 * k] = float(p.z);
            }
            out.write(reinterpret_cast<const char*>(rec), sizeof rec);
            out.write("\0\0", 2);
        }
    }
    const MeshCounts stl = peek_mesh_counts(plugins(), (dir / "t.stl").string());
    EXPECT_TRUE(stl.exact);
    EXPECT_EQ(stl.faces, double(torus.n_faces()));
    EXPECT_EQ(stl.faces, double(load_mesh(plugins(), (dir / "t.stl").string()).n_faces()));
}

TEST(PeekMeshCounts, ObjAndAsciiStlAreEstimatedFromTheirBytes)
{
    const fs::path dir = test::temp_dir();
    const TriangleMesh torus = load_mesh(plugins(), "gen:torus?n_major=200&n_minor=100");
    save_mesh(plugins(), torus, dir / "t.obj");
    expect_counts_match((dir / "t.obj").string(), false, 2.0);
    {
        std::ofstream out(dir / "a.stl");
        out << "solid a\n";
        for (std::size_t f = 0; f < 2000; ++f) {
            out << " facet normal 0 0 1\n  outer loop\n   vertex " << f << " 0 0\n   vertex " << f
                << " 1 0\n   vertex " << f << " 0 1\n  endloop\n endfacet\n";
        }
        out << "endsolid a\n";
    }
    expect_counts_match((dir / "a.stl").string(), false, 2.0);
}

TEST(PeekMeshCounts, RealFilesAgreeWithTheirMeshes)
{
    MESHDIFF_REQUIRE_DATA("bun_zipper.ply");
    expect_counts_match(data_path_.string(), true);
    expect_counts_match((test::shared_data_dir() / "cow.off").string(), true);
    // STL: the faces from the header; the welded vertices are estimated at half of them.
    const std::string spider = (test::shared_data_dir() / "Spider_binary.stl").string();
    EXPECT_EQ(peek_mesh_counts(plugins(), spider).faces,
              double(load_mesh(plugins(), spider).n_faces()));
    expect_counts_match((test::shared_data_dir() / "armadillo.obj").string(), false, 2.0);
}

TEST(PeekMeshCounts, MissingOrHostileFilesGiveNoCountAndNoError)
{
    EXPECT_EQ(peek_mesh_counts(plugins(), "/nonexistent/x.ply").faces, 0);
    const fs::path dir = test::temp_dir();
    std::ofstream(dir / "bad.ply") << "ply\nformat ascii 1.0\nelement face -5\n";
    std::ofstream(dir / "bad.off") << "OFF\n-3 nan 0\n";
    std::ofstream(dir / "bad.off.gz") << "not gzip at all";
    for (const char* name : {"bad.ply", "bad.off", "bad.off.gz"}) {
        const MeshCounts c = peek_mesh_counts(plugins(), (dir / name).string());
        EXPECT_FALSE(c.exact) << name;
        EXPECT_TRUE(std::isfinite(c.faces) && c.faces >= 0) << name;
    }
}

TEST(MemoryEstimate, CompareGrowsWithEachSideAndTheMetrics)
{
    const MeshCounts big{5e6, 1e7, true}, small{5e4, 1e5, true};
    Registry& reg = plugins();
    const auto light = engine::estimate_compare(reg, big, small, {"distance"}, false, false);
    const auto heavy =
        engine::estimate_compare(reg, big, small, {"distance", "msdm2"}, false, false);
    const auto both = engine::estimate_compare(reg, big, small, {"distance"}, true, false);
    const auto kept = engine::estimate_compare(reg, big, small, {"distance"}, false, true);
    // Each term as documented: the engine's share, the largest metric, the kept fields.
    const double engine_share = engine::process_bytes + engine::base_bytes_per_face * 1.01e7 +
                                engine::other_bytes_per_face * 1e5;
    const double distance = reg.find(ComponentKind::Metric, "distance").bytes_per_face;
    const double msdm2 = reg.find(ComponentKind::Metric, "msdm2").bytes_per_face;
    EXPECT_DOUBLE_EQ(light.bytes, engine_share + distance * 1e7);
    EXPECT_DOUBLE_EQ(heavy.bytes, engine_share + msdm2 * 1e7);
    // Both directions: the larger of the two, as the forward's pairs go before the reverse.
    EXPECT_DOUBLE_EQ(both.bytes,
                     light.bytes - engine::other_bytes_per_face * 1e5 - distance * 1e7 +
                         std::max(engine::other_bytes_per_face * 1e5 + distance * 1e7,
                                  engine::reverse_bytes_per_face * 1e7 + distance * 1e5));
    EXPECT_GT(both.bytes, light.bytes);
    EXPECT_DOUBLE_EQ(kept.bytes, light.bytes + engine::kept_field_bytes_per_face * 1e7);
    EXPECT_EQ(light.what, "compare of 10M against 100k triangles");
    EXPECT_EQ(both.what, "compare of 10M against 100k triangles, both directions");
    EXPECT_THROW(engine::estimate_compare(reg, big, small, {"nosuch"}, false, false), Error);
}

TEST(MemoryEstimate, EveryShippedMetricAndSimplifierDeclaresItsNeed)
{
    for (const ComponentKind kind : {ComponentKind::Metric, ComponentKind::Simplifier}) {
        for (const ComponentInfo* info : plugins().components(kind)) {
            EXPECT_GT(info->bytes_per_face, 0) << info->id;
        }
    }
    const auto s = engine::estimate_simplify(plugins(), {5e5, 1e6, true}, "quadric");
    EXPECT_DOUBLE_EQ(s.bytes,
                     engine::process_bytes +
                         (engine::mesh_bytes_per_face +
                          plugins().find(ComponentKind::Simplifier, "quadric").bytes_per_face) *
                             1e6);
    EXPECT_EQ(s.what, "quadric simplification of 1M triangles");
}

TEST(MemoryEstimate, CheckRefusesAboveTheLimitWithTheEstimate)
{
    set_max_memory(std::uint64_t{1} << 30);
    const engine::MemoryEstimate e{.bytes = 2e9, .what = "compare of 10M against 100k triangles"};
    const std::string msg =
        test::error_message<InvalidInputError>([&] { engine::check_memory(e); });
    EXPECT_EQ(msg,
              "compare of 10M against 100k triangles: needs about 2 GB of memory, above the "
              "limit of 1.074 GB (--max-memory)");
    EXPECT_NO_THROW(engine::check_memory({.bytes = 1e9, .what = "x"}));
    // The readers' share follows the run's limit.
    EXPECT_EQ(max_input_bytes(), std::uint64_t{1} << 29);
    set_max_memory(0);
    EXPECT_FALSE(max_memory_is_set());
}

TEST(MemoryEstimateCli, CompareStopsBeforeLoadingAnything)
{
    // OTHER does not exist: the memory error comes first, so nothing was loaded.
    const auto r = test::run_cli({"compare", "gen:torus?n_major=4000&n_minor=4000",
                                  "/nonexistent/other.ply", "--max-memory", "200M"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("compare of 32M against 0 triangles"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("needs about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("above the limit of 209.7 MB (--max-memory)"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // The limit ends with the command.
    EXPECT_FALSE(max_memory_is_set());
}

TEST(MemoryEstimateCli, SimplifyStopsBeforeLoadingAndWritesNothing)
{
    const fs::path out = test::temp_dir() / "s.ply";
    const auto r = test::run_cli({"simplify", "gen:torus?n_major=2000&n_minor=2000", out.string(),
                                  "--method", "quadric", "--ratio", "0.1", "--max-memory", "100M"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("quadric simplification of 8M triangles: needs about"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
    const auto fits =
        test::run_cli({"simplify", "gen:torus?n_major=20&n_minor=20", out.string(), "--method",
                       "quadric", "--ratio", "0.5", "--max-memory", "100M", "-q"});
    EXPECT_EQ(fits.status, 0) << fits.err;
}

TEST(MemoryEstimateCli, ABadLimitIsAUsageError)
{
    const auto r = test::run_cli({"compare", "gen:sphere", "gen:sphere", "--max-memory", "lots"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace meshdiff
