// SPDX-License-Identifier: MIT
// Spatial queries: exact closest points on a triangle mesh (BVH) and point-set kd-trees. One
// header per topic (closest_point.h, triangle_bvh.h, point_kd_tree.h); this one includes them
// all, for code that uses several.
#pragma once

#include "meshdiff/closest_point.h"
#include "meshdiff/point_kd_tree.h"
#include "meshdiff/triangle_bvh.h"
