// SPDX-License-Identifier: MIT
#include "meshdiff/comparison.h"

#include <map>
#include <mutex>
#include <utility>

#include "meshdiff/errors.h"
#include "uninitialized_allocator.h"
#include "meshdiff/geometry.h"

namespace meshdiff {

namespace {

// One lazily computed value, which release_base_pairs() can drop (a once_flag cannot be reset).
// Like call_once, a `make` that throws leaves it unmade for the next caller.
template <class T>
struct Lazy
{
    std::mutex mutex;
    bool made = false;
    T value;
    template <class F>
    const T& get(F&& make)
    {
        const std::lock_guard lock(mutex);
        if (!made) {
            value = make();
            made = true;
        }
        return value;
    }
    void reset()
    {
        const std::lock_guard lock(mutex);
        T().swap(value);
        made = false;
    }
};

// Everything about one mesh of the pair.
struct Side
{
    const TriangleMesh* mesh;
    std::once_flag index_once;
    std::unique_ptr<TriangleBvh> index;
    Lazy<std::vector<Vec3>> vertex_normals, face_normals;
    Lazy<std::vector<double>> vertex_areas;
    // Pairs of this side's vertices on the other side, per NormalCheck: filled in parallel, so
    // left uninitialised until then (UninitializedAllocator).
    Lazy<std::vector<ClosestPoint, UninitializedAllocator<ClosestPoint>>> pairs[2];
};

// One entry of Comparison::cached(): its own once_flag, so that a slow `make` blocks only the
// callers of its key.
struct CacheEntry
{
    std::once_flag once;
    std::shared_ptr<const void> value;
};

}  // namespace

struct Comparison::Shared
{
    Side sides[2];           // 0 = base of the unflipped comparison, 1 = other
    std::mutex cache_mutex;  // guards the map, not the entries
    std::map<std::pair<const TriangleMesh*, std::string>, std::shared_ptr<CacheEntry>> cache;
};

Comparison::Comparison(const TriangleMesh& base, const TriangleMesh& other, std::uint64_t seed,
                       int threads, double overflow_threshold)
    : Comparison(std::make_shared<Shared>(), false, seed, threads, overflow_threshold)
{
    shared_->sides[0].mesh = &base;
    shared_->sides[1].mesh = &other;
    base_ = &base;
    other_ = &other;
    diagonal_ = bounding_box(base).diagonal();
}

Comparison::Comparison(std::shared_ptr<Shared> shared, bool flipped, std::uint64_t seed,
                       int threads, double overflow_threshold)
    : shared_(std::move(shared)),
      flipped_(flipped),
      seed_(seed),
      threads_(threads),
      overflow_threshold_(overflow_threshold)
{
    base_ = shared_->sides[flipped ? 1 : 0].mesh;
    other_ = shared_->sides[flipped ? 0 : 1].mesh;
    diagonal_ = base_ ? bounding_box(*base_).diagonal() : 0;
}

Comparison::~Comparison() = default;

const Comparison& Comparison::reversed() const
{
    std::call_once(reversed_once_, [&] {
        reversed_.reset(new Comparison(shared_, !flipped_, seed_, threads_, overflow_threshold_));
    });
    return *reversed_;
}

namespace {

// `queries`: the other mesh, whose vertices are this side's queries. A tree asked more
// queries than it has faces gets leaves of 2 faces (queries about 10% faster, the build about
// 30% slower); otherwise 4 (on a 1M-face mesh asked 50k queries, the build dominates); and one
// asked fewer than 1/16 as many queries as it has faces (the reverse direction of a scan
// against its simplification) leaves of 7, the most a node holds: 14 instead of 21 bytes of
// nodes per face, and a shorter build, where the queries cost little either way.
const TriangleBvh& index_of(Side& s, const TriangleMesh& queries, int threads)
{
    std::call_once(s.index_once, [&] {
        const std::size_t q = queries.n_vertices(), nf = s.mesh->n_faces();
        const int leaf = q >= nf ? 2 : 16 * q >= nf ? 4 : 7;
        s.index = std::make_unique<TriangleBvh>(*s.mesh, threads, leaf);
    });
    return *s.index;
}

}  // namespace

const TriangleBvh& Comparison::other_index() const
{
    return index_of(shared_->sides[flipped_ ? 0 : 1], *base_, threads_);
}
const TriangleBvh& Comparison::base_index() const
{
    return index_of(shared_->sides[flipped_ ? 1 : 0], *other_, threads_);
}

const std::vector<Vec3>& Comparison::base_vertex_normals() const
{
    Side& s = shared_->sides[flipped_ ? 1 : 0];
    return s.vertex_normals.get([&] { return vertex_normals(*s.mesh, threads_); });
}
const std::vector<Vec3>& Comparison::base_face_normals() const
{
    Side& s = shared_->sides[flipped_ ? 1 : 0];
    return s.face_normals.get([&] { return face_normals(*s.mesh); });
}
const std::vector<Vec3>& Comparison::other_vertex_normals() const
{
    Side& s = shared_->sides[flipped_ ? 0 : 1];
    return s.vertex_normals.get([&] { return vertex_normals(*s.mesh, threads_); });
}
const std::vector<Vec3>& Comparison::other_face_normals() const
{
    Side& s = shared_->sides[flipped_ ? 0 : 1];
    return s.face_normals.get([&] { return face_normals(*s.mesh); });
}
const std::vector<double>& Comparison::base_vertex_areas() const
{
    Side& s = shared_->sides[flipped_ ? 1 : 0];
    return s.vertex_areas.get([&] { return vertex_areas(*s.mesh, threads_); });
}

std::span<const ClosestPoint> Comparison::pairs(NormalCheck check, Progress& progress) const
{
    Side& s = shared_->sides[flipped_ ? 1 : 0];
    return s.pairs[check == NormalCheck::Count ? 0 : 1].get([&] {
        std::vector<ClosestPoint, UninitializedAllocator<ClosestPoint>> out(base_->n_vertices());
        // The index build reports nothing itself (seconds at 50M triangles): named here, so a
        // progress display shows what runs.
        const std::string stage =
            "spatial index of " + std::to_string(other_->n_faces()) + " triangles";
        progress.check(0.0, stage);
        (void)other_index();
        progress.check(1.0, stage);
        // Only Reject reads the normals: Count must not pay for them.
        if (check == NormalCheck::Count) {
            other_index().closest_all(base_->positions, out, threads_, progress);
        } else {
            comparison_pairs(*base_, other_index(), base_vertex_normals(), other_face_normals(),
                             check, out, threads_, progress);
        }
        return out;
    });
}

std::shared_ptr<const void> Comparison::cached(
    const TriangleMesh& mesh, const std::string& key,
    const std::function<std::shared_ptr<const void>()>& make) const
{
    if (&mesh != base_ && &mesh != other_) {
        throw InvalidInputError("Comparison::cached: '" + key +
                                "' asked for a mesh that is not in the comparison");
    }
    std::shared_ptr<CacheEntry> entry;
    {
        const std::lock_guard lock(shared_->cache_mutex);
        auto& slot = shared_->cache[{&mesh, key}];
        if (!slot) {
            slot = std::make_shared<CacheEntry>();
        }
        entry = slot;
    }
    // call_once outside the map lock: `make` may ask for other keys.
    std::call_once(entry->once, [&] {
        auto value = make();
        if (!value) {
            throw InvalidInputError("Comparison::cached: '" + key + "' made no value");
        }
        entry->value = std::move(value);
    });
    return entry->value;
}

void Comparison::release_base_pairs() const
{
    Side& s = shared_->sides[flipped_ ? 1 : 0];
    for (auto& p : s.pairs) {
        p.reset();
    }
    s.vertex_areas.reset();
    s.vertex_normals.reset();
}

void Comparison::release(const std::string& key) const
{
    const std::lock_guard lock(shared_->cache_mutex);
    for (const Side& side : shared_->sides) {
        shared_->cache.erase({side.mesh, key});
    }
}

}  // namespace meshdiff
