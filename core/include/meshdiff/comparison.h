// SPDX-License-Identifier: MIT
// The shared work of one comparison run: indices, normals and comparison pairs of both
// directions, computed once on first use and shared by every metric.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "meshdiff/correspondence.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/stats.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff {

//! \brief BASE (S) against OTHER (S'), with lazily built shared data. Every getter is
//! thread-safe and computes its value at most once per NormalCheck.
//! \pre both meshes pass check_mesh and outlive this object.
class MESHDIFF_CORE_API Comparison
{
public:
    //! \param overflow_threshold the run's MAX (DESIGN §3: the paper's 3.4e10): values of larger
    //!        magnitude are overflowed, in the statistics and in the differences of pair_values.
    Comparison(const TriangleMesh& base, const TriangleMesh& other, std::uint64_t seed = 0,
               int threads = 0, double overflow_threshold = default_overflow_threshold);
    ~Comparison();

    const TriangleMesh& base() const { return *base_; }
    const TriangleMesh& other() const { return *other_; }
    std::uint64_t seed() const { return seed_; }
    int threads() const { return threads_; }
    double overflow_threshold() const { return overflow_threshold_; }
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
    std::span<const ClosestPoint> pairs(NormalCheck check = NormalCheck::Count,
                                        Progress& progress = Progress::none()) const;

    //! \brief A value derived from one mesh of the pair, computed at most once per comparison
    //! and shared by every metric and by reversed() (the key is `key` and the mesh, not the
    //! direction).
    //!
    //! The value is stored type-erased and handed to any later caller with the same key, which
    //! may be code in another plugin library: `key` must therefore name the type (and the
    //! version of its layout) that `make` returns, e.g. "curvature::MeshNeighbourhood/2", and
    //! every caller must cast to exactly that type. Plugins stay loaded for the life of the
    //! process, so a value (and its deleter) made in one plugin's library is safe to hold here.
    //!
    //! Thread-safe: callers with the same key wait for the first `make` and share its value;
    //! other keys are computed concurrently, and `make` may itself call cached() with another key
    //! (with its own key it would deadlock).
    //! When `make` throws, nothing is stored, the exception propagates and the next caller runs
    //! its own `make`.
    //! \pre `mesh` is base() or other(); `make` returns a non-null pointer.
    //! \throw InvalidInputError when `mesh` is neither; whatever `make` throws.
    std::shared_ptr<const void> cached(
        const TriangleMesh& mesh, const std::string& key,
        const std::function<std::shared_ptr<const void>()>& make) const;

    //! \brief Frees what only this direction reads: the comparison pairs of BASE's vertices (both
    //! NormalChecks, 40 bytes per vertex), BASE's vertex areas and vertex normals; the getters
    //! compute them again if asked. compare --both-directions calls it between the directions:
    //! the reverse reads BASE's index, not these (its mean curvature makes the normals again,
    //! once the index is built), and a 50M-triangle BASE gives back 1.8 GB before its index is
    //! built, the run's peak otherwise.
    //! \pre no span or reference from those getters is held, and none of them runs.
    void release_base_pairs() const;

    //! Drops the cached values of `key` for both meshes; a later cached() with that key makes
    //! its value again, and holders of the old value keep it. Thread-safe; not while a `make`
    //! of that key runs.
    void release(const std::string& key) const;

    //! The typed form of cached(): `make` returns std::shared_ptr<const T> (or convertible).
    template <class T, class F>
    std::shared_ptr<const T> cached(const TriangleMesh& mesh, const std::string& key,
                                    F&& make) const
    {
        return std::static_pointer_cast<const T>(cached(
            mesh, key,
            [&]() -> std::shared_ptr<const void> { return std::shared_ptr<const T>(make()); }));
    }

private:
    struct Shared;
    Comparison(std::shared_ptr<Shared> shared, bool flipped, std::uint64_t seed, int threads,
               double overflow_threshold);
    std::shared_ptr<Shared> shared_;
    bool flipped_;
    const TriangleMesh* base_;
    const TriangleMesh* other_;
    std::uint64_t seed_;
    int threads_;
    double overflow_threshold_;
    double diagonal_;
    mutable std::unique_ptr<Comparison> reversed_;
    mutable std::once_flag reversed_once_;
};

}  // namespace meshdiff
