// SPDX-License-Identifier: MIT
// The peer for bench/run.sh: CGAL 5.5 on the same files. Prints its own phase times so the
// comparison can leave out the soup-to-mesh conversion CGAL needs and meshdiff does not.
//   bench_cgal distance BASE.ply OTHER.ply   exact distance of BASE's vertices to OTHER
//                                            (AABB tree over OTHER's triangle soup)
//   bench_cgal hausdorff A.ply B.ply ERROR   bounded-error symmetric Hausdorff, absolute bound
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

namespace {

struct Soup
{
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
};

double since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Soup read(const char* path)
{
    Soup s;
    if (!CGAL::IO::read_polygon_soup(path, s.points, s.polygons)) {
        std::fprintf(stderr, "cannot read %s\n", path);
        std::exit(1);
    }
    return s;
}

// CGAL's Hausdorff needs a halfedge mesh: orienting the soup duplicates non-manifold vertices,
// so meshoptimizer's doubled triangles load instead of failing.
Mesh to_mesh(Soup s)
{
    CGAL::Polygon_mesh_processing::orient_polygon_soup(s.points, s.polygons);
    Mesh m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.polygons, m);
    return m;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 4) {
        std::fprintf(stderr, "usage: bench_cgal distance|hausdorff A B [ERROR]\n");
        return 2;
    }
    const std::string mode = argv[1];
    auto t0 = std::chrono::steady_clock::now();
    const Soup a = read(argv[2]);
    const Soup b = read(argv[3]);
    const double t_read = since(t0);
    if (mode == "distance") {
        t0 = std::chrono::steady_clock::now();
        Triangles tris;
        tris.reserve(b.polygons.size());
        for (const auto& p : b.polygons) {
            tris.emplace_back(b.points[p[0]], b.points[p[1]], b.points[p[2]]);
        }
        Tree tree(tris.begin(), tris.end());
        tree.accelerate_distance_queries();
        const double t_tree = since(t0);
        t0 = std::chrono::steady_clock::now();
        double sum = 0, mx = 0;
        for (const auto& p : a.points) {
            const double d = std::sqrt(tree.squared_distance(p));
            sum += d;
            mx = std::max(mx, d);
        }
        const double t_query = since(t0);
        std::printf(
            "cgal distance: mean %.9g max %.9g over %zu vertices; read %.3f s, tree %.3f "
            "s, queries %.3f s\n",
            sum / a.points.size(), mx, a.points.size(), t_read, t_tree, t_query);
    } else {
        t0 = std::chrono::steady_clock::now();
        const Mesh ma = to_mesh(a), mb = to_mesh(b);
        const double t_convert = since(t0);
        t0 = std::chrono::steady_clock::now();
        const double err = std::atof(argv[4]);
        const double h = CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<
            CGAL::Parallel_if_available_tag>(ma, mb, err);
        std::printf(
            "cgal bounded symmetric hausdorff: %.9g (error bound %.3g); read %.3f s, "
            "soup to mesh %.3f s, hausdorff %.3f s\n",
            h, err, t_read, t_convert, since(t0));
    }
    return 0;
}
