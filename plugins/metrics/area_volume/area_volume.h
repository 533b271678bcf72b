// SPDX-License-Identifier: MIT
// metric.area_volume: surface area and interior volume (paper §3.3, eq. 6; DESIGN §3).
#pragma once

#include "meshdiff/mesh.h"

namespace meshdiff::area_volume {

struct Measures
{
    double area = 0;    //!< Σ triangle areas
    double volume = 0;  //!< Σ v0·(v1×v2)/6: exact for a closed mesh, origin-dependent if open
    double volume_paper = 0;  //!< eq. 6: Σ (n_f·(X_f − C)) A_f / 3, C = mean of all vertices
};

Measures measure(const TriangleMesh& mesh);

//! (other − base) / |base| · 100; 0 when both are 0, ±inf never (NaN when base is 0 alone).
double change_pct(double base, double other);

}  // namespace meshdiff::area_volume
