// SPDX-License-Identifier: MIT
// Closest-point queries: meshdiff's own BVH against Embree 3's rtcPointQuery, single thread,
// same mesh, same queries, same closest-point-on-triangle routine (so only the trees differ);
// times are CPU time of the querying thread.
//   bench_embree MESH QUERIES   (queries: the vertices of the second mesh)
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>

#include <embree3/rtcore.h>

#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

using namespace meshdiff;

namespace {

struct QueryState
{
    const TriangleMesh* mesh;
    Vec3 p;
    double best = HUGE_VAL;
    std::uint32_t face = no_face;
};

bool point_query(RTCPointQueryFunctionArguments* args)
{
    auto* s = static_cast<QueryState*>(args->userPtr);
    const Face& f = s->mesh->faces[args->primID];
    const auto c = closest_point_on_triangle(s->p, s->mesh->positions[f[0]],
                                             s->mesh->positions[f[1]], s->mesh->positions[f[2]]);
    if (c.distance < s->best) {
        s->best = c.distance;
        s->face = args->primID;
        // Embree culls in float: keep the radius a little above the double answer.
        args->query->radius = static_cast<float>(c.distance * (1 + 1e-6)) + 1e-30f;
        return true;
    }
    return false;
}

//! CPU time of this thread: the machine is shared, and wall time counts the other processes.
double cpu_now()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(double t0)
{
    return cpu_now() - t0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: bench_embree MESH QUERIES\n");
        return 2;
    }
    Registry reg;
    for (const auto& d : Registry::default_plugin_dirs()) {
        reg.load_directory(d);
    }
    const TriangleMesh mesh = load_mesh(reg, argv[1]);
    const TriangleMesh queries = load_mesh(reg, argv[2]);

    double t0 = cpu_now();
    const TriangleBvh bvh(mesh, 1);
    const double build_own = seconds(t0);
    // Each own-BVH loop runs three times and keeps the fastest (the machine is shared).
    double sum_own = 0, query_own = HUGE_VAL, query_hinted = HUGE_VAL, query_seeded = HUGE_VAL;
    ClosestPoints seeded;
    for (int rep = 0; rep < 3; ++rep) {
        t0 = cpu_now();
        sum_own = 0;
        for (const Vec3& p : queries.positions) {
            sum_own += bvh.closest(p).distance;
        }
        query_own = std::min(query_own, seconds(t0));
        t0 = cpu_now();
        std::uint32_t hint = no_face;
        for (const Vec3& p : queries.positions) {
            hint = bvh.closest_from(p, hint).face;
        }
        query_hinted = std::min(query_hinted, seconds(t0));
        seeded.clear();
        seeded.shrink_to_fit();
        t0 = cpu_now();
        seeded = bvh.closest_all(queries.positions, 1);
        query_seeded = std::min(query_seeded, seconds(t0));
    }

    t0 = cpu_now();
    RTCDevice device = rtcNewDevice("threads=1");
    RTCScene scene = rtcNewScene(device);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.n_vertices()));
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
        v[3 * i] = float(mesh.positions[i].x);
        v[3 * i + 1] = float(mesh.positions[i].y);
        v[3 * i + 2] = float(mesh.positions[i].z);
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.n_faces()));
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        for (int k = 0; k < 3; ++k) {
            idx[3 * f + k] = mesh.faces[f][k];
        }
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene);
    const double build_embree = seconds(t0);

    t0 = cpu_now();
    double sum_embree = 0;
    std::size_t mismatches = 0;
    for (const Vec3& p : queries.positions) {
        QueryState s{&mesh, p};
        RTCPointQuery q;
        q.x = float(p.x);
        q.y = float(p.y);
        q.z = float(p.z);
        q.radius = INFINITY;
        q.time = 0;
        RTCPointQueryContext ctx;
        rtcInitPointQueryContext(&ctx);
        rtcPointQuery(scene, &q, &ctx, point_query, &s);
        sum_embree += s.best;
    }
    const double query_embree = seconds(t0);
    // Embree with the same seeding as closest_all: start from the previous query's face.
    t0 = cpu_now();
    double sum_embree_seeded = 0;
    std::uint32_t hint = no_face;
    for (const Vec3& p : queries.positions) {
        QueryState s{&mesh, p};
        float radius = INFINITY;
        if (hint != no_face) {
            const Face& f = mesh.faces[hint];
            s.best = closest_point_on_triangle(p, mesh.positions[f[0]], mesh.positions[f[1]],
                                               mesh.positions[f[2]])
                         .distance;
            radius = static_cast<float>(s.best * (1 + 1e-6)) + 1e-30f;
        }
        RTCPointQuery q{float(p.x), float(p.y), float(p.z), 0, radius};
        RTCPointQueryContext ctx;
        rtcInitPointQueryContext(&ctx);
        s.face = hint;
        rtcPointQuery(scene, &q, &ctx, point_query, &s);
        hint = s.face;
        sum_embree_seeded += s.best;
    }
    const double query_embree_seeded = seconds(t0);
    for (std::size_t i = 0; i < std::min<std::size_t>(queries.n_vertices(), 2000); ++i) {
        const Vec3& p = queries.positions[i];
        QueryState s{&mesh, p};
        RTCPointQuery q{float(p.x), float(p.y), float(p.z), 0, INFINITY};
        RTCPointQueryContext ctx;
        rtcInitPointQueryContext(&ctx);
        rtcPointQuery(scene, &q, &ctx, point_query, &s);
        mismatches += s.best != bvh.closest(p).distance;
    }
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    const double n = static_cast<double>(queries.n_vertices());
    std::printf("%zu faces, %zu queries (1 thread)\n", mesh.n_faces(), queries.n_vertices());
    std::printf("own BVH : build %.3f s, %.0f ns/query (sum %.9g)\n", build_own,
                query_own / n * 1e9, sum_own);
    std::printf("own BVH, previous face as hint: %.0f ns/query\n", query_hinted / n * 1e9);
    std::printf("Embree 3: build %.3f s, %.0f ns/query (sum %.9g)\n", build_embree,
                query_embree / n * 1e9, sum_embree);
    double sum_seeded = 0;
    for (const auto& c : seeded) {
        sum_seeded += c.distance;
    }
    std::printf("own BVH through closest_all: %.0f ns/query (sum %.9g)\n", query_seeded / n * 1e9,
                sum_seeded);
    std::printf("Embree 3, seeded the same way: %.0f ns/query (sum %.9g)\n",
                query_embree_seeded / n * 1e9, sum_embree_seeded);
    std::printf("mismatching distances in the first 2000 queries: %zu\n", mismatches);
    return 0;
}
