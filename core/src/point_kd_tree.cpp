// SPDX-License-Identifier: MIT
#include "meshdiff/point_kd_tree.h"

#include <nanoflann.hpp>

#include "meshdiff/errors.h"

namespace meshdiff {

namespace {

struct PointAdaptor
{
    const std::vector<Vec3>* pts;
    std::size_t kdtree_get_point_count() const { return pts->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const
    {
        return (*pts)[i][static_cast<int>(dim)];
    }
    template <class B>
    bool kdtree_get_bbox(B&) const
    {
        return false;
    }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointAdaptor>,
                                        PointAdaptor, 3, std::uint32_t>;

}  // namespace

struct PointKdTree::Impl
{
    explicit Impl(const std::vector<Vec3>& p)
        : adaptor{&p}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10))
    {
        tree.buildIndex();
    }
    PointAdaptor adaptor;
    KdTree tree;
};

PointKdTree::PointKdTree(const std::vector<Vec3>& points)
{
    if (points.empty()) {
        throw InvalidInputError("kd-tree: no points");
    }
    impl_ = std::make_unique<Impl>(points);
}

PointKdTree::~PointKdTree() = default;
PointKdTree::PointKdTree(PointKdTree&&) noexcept = default;

std::uint32_t PointKdTree::nearest(const Vec3& p) const
{
    std::uint32_t index = 0;
    double d2 = 0;
    const double q[3] = {p.x, p.y, p.z};
    impl_->tree.knnSearch(q, 1, &index, &d2);
    return index;
}

}  // namespace meshdiff
