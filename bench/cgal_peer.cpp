// SPDX-License-Identifier: MIT
// The peer for bench/run.sh: CGAL 5.5 on the same files, whole process.
//   bench_cgal distance BASE.ply OTHER.ply     exact distance of BASE's vertices to OTHER (AABB
//   tree) bench_cgal hausdorff A.ply B.ply ERROR     bounded-error symmetric Hausdorff, absolute
//   bound
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

static Mesh read(const char* path)
{
    Mesh m;
    if (!CGAL::IO::read_polygon_mesh(path, m)) {
        std::fprintf(stderr, "cannot read %s\n", path);
        std::exit(1);
    }
    return m;
}

int main(int argc, char** argv)
{
    if (argc < 4) {
        std::fprintf(stderr, "usage: bench_cgal distance|hausdorff A B [ERROR]\n");
        return 2;
    }
    const std::string mode = argv[1];
    const Mesh a = read(argv[2]);
    const Mesh b = read(argv[3]);
    if (mode == "distance") {
        Tree tree(faces(b).first, faces(b).second, b);
        tree.accelerate_distance_queries();
        double sum = 0, mx = 0;
        for (auto v : vertices(a)) {
            const double d = std::sqrt(tree.squared_distance(a.point(v)));
            sum += d;
            mx = std::max(mx, d);
        }
        std::printf("cgal distance: mean %.9g max %.9g over %zu vertices\n", sum / num_vertices(a),
                    mx, num_vertices(a));
    } else {
        const double err = std::atof(argv[4]);
        const double h = CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<
            CGAL::Parallel_if_available_tag>(a, b, err);
        std::printf("cgal bounded symmetric hausdorff: %.9g (error bound %.3g)\n", h, err);
    }
    return 0;
}
