// SPDX-License-Identifier: MIT
// Nearest-point queries on a point set: a k-d tree (nanoflann).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/vec3.h"

namespace meshdiff {

//! \brief k-d tree over a point set (nanoflann) for nearest-point queries.
//! \pre the points outlive the tree.
class MESHDIFF_CORE_API PointKdTree
{
public:
    explicit PointKdTree(const std::vector<Vec3>& points);
    ~PointKdTree();
    PointKdTree(PointKdTree&&) noexcept;
    //! Index of the nearest point (deterministic for a given point set). \pre at least one point.
    std::uint32_t nearest(const Vec3& p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace meshdiff
