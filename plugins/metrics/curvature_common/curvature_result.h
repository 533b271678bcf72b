// SPDX-License-Identifier: MIT
// The report shape shared by the curvature metrics (DESIGN §3-4): per-vertex values of both
// meshes, compared at the comparison pairs by core's pair_values (paper §3.4), plus the
// classification counts and the flags field.
#pragma once

#include <string>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/metric.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"
#include "mesh_neighbourhood.h"

namespace meshdiff::curvature {

//! How one curvature metric names its fields.
struct FieldNaming
{
    std::string metric;  //!< "gaussian_curvature": fields gaussian_curvature_base, ...
    std::string title;   //!< "Gaussian curvature": the start of every field label
    std::string unit;    //!< "1/length^2", "1/length", "" (dimensionless)
    //! Whether the values can be negative (FieldKind Signed for base and other).
    bool signed_values = true;
    //! Put before every report key: "magnitude_" gives magnitude_base, magnitude_difference.
    std::string key_prefix;
};

//! \brief Compares `base` (per BASE vertex) with `other` (per OTHER vertex) through
//! pair_values (the paper's transfer at the comparison pairs and difference, as the
//! pair_param_specs() in `params` say) and appends three fields:
//! `<metric>_base<suffix>`, `<metric>_other<suffix>`, `<metric>_difference<suffix>` with report
//! keys `<key_prefix>base<suffix>`, `<key_prefix>other<suffix>`, `<key_prefix>difference<suffix>`. NaN values stay NaN (the Stats
//! count them as nonfinite).
//! \pre base.size() == cmp.base().n_vertices(), other.size() == cmp.other().n_vertices();
//!      `params` holds the pair_param_specs() keys.
//! \throw InvalidInputError, ParamError, Cancelled (from pair_values)
void append_paired_fields(MetricResult& result, const Comparison& cmp, const ParamSet& params,
                          Progress& progress, const FieldNaming& naming,
                          const std::vector<double>& base, const std::vector<double>& other,
                          const std::string& suffix = "");

//! \brief Appends the `<metric>_flags` field of BASE (report key "", so no Stats: the bitmask of
//! VertexFlag per vertex), the counts as scalars `flagged.<reason>` (BASE) and
//! `flagged_other.<reason>` (OTHER) for boundary, non_manifold, degenerate, unreferenced and,
//! when `with_no_two_face_edge`, no_two_face_edge, and one warning per mesh with NaN vertices.
//! \pre base.bits.size() == cmp.base().n_vertices()
void append_flags(MetricResult& result, const FieldNaming& naming, const CurvatureFlags& base,
                  const CurvatureFlags& other, bool with_no_two_face_edge = false);

//! \brief What a curvature metric contributes: the Stats line of its difference field in the
//! console summary, its average and maximum difference in the study's quality table and in the
//! GUI (labelled "<short_title> avg" / "<short_title> max", as the paper's Tables 1 and 3), and
//! the shared neighbourhoods as a cached key.
//! `suffix` names the fields of append_paired_fields with that suffix ("_paper").
MetricContributions curvature_contributions(const FieldNaming& naming,
                                            const std::string& short_title,
                                            const std::string& suffix = "");

}  // namespace meshdiff::curvature
