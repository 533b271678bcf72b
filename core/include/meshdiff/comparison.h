// SPDX-License-Identifier: MIT
// The shared work of one comparison run: indices, normals and comparison pairs of both
// directions, computed once on first use and shared by every metric.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "meshdiff/correspondence.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/spatial.h"

namespace meshdiff {

//! \brief BASE (S) against OTHER (S'), with lazily built shared data. Every getter is
//! thread-safe and computes its value at most once per NormalCheck.
//! \pre both meshes pass check_mesh and outlive this object.
class MESHDIFF_CORE_API Comparison
{
public:
    Comparison(const TriangleMesh& base, const TriangleMesh& other, std::uint64_t seed = 0,
               int threads = 0);
    ~Comparison();

    const TriangleMesh& base() const { return *base_; }
    const TriangleMesh& other() const { return *other_; }
    std::uint64_t seed() const { return seed_; }
    int threads() const { return threads_; }
    //! Bounding-box diagonal of BASE: the unit of relative parameters.
    double diagonal() const { return diagonal_; }

    //! The same pair seen the other way round (OTHER as base), sharing the computed data.
    const Comparison& reversed() const;

    const TriangleBvh& other_index() const;
    const TriangleBvh& base_index() const;
    const std::vector<Vec3>& base_vertex_normals() const;
    const std::vector<Vec3>& base_face_normals() const;
    const std::vector<Vec3>& other_vertex_normals() const;
    const std::vector<Vec3>& other_face_normals() const;
    const std::vector<double>& base_vertex_areas() const;
    //! Comparison pairs of every BASE vertex on OTHER. \throw Cancelled
    const std::vector<ClosestPoint>& pairs(NormalCheck check = NormalCheck::Count,
                                           Progress& progress = Progress::none()) const;

private:
    struct Shared;
    Comparison(std::shared_ptr<Shared> shared, bool flipped, std::uint64_t seed, int threads);
    std::shared_ptr<Shared> shared_;
    bool flipped_;
    const TriangleMesh* base_;
    const TriangleMesh* other_;
    std::uint64_t seed_;
    int threads_;
    double diagonal_;
    mutable std::unique_ptr<Comparison> reversed_;
    mutable std::once_flag reversed_once_;
};

}  // namespace meshdiff
