// SPDX-License-Identifier: MIT
#include "quadric.h"

#include <cmath>
#include <limits>
#include <string>

#include "meshdiff/errors.h"
#include "schedules.h"

namespace meshdiff::quadric {
namespace {

void check_settings(const Settings& s)
{
    if (!(s.boundary_weight >= 0) || !std::isfinite(s.boundary_weight)) {
        throw ParamError("boundary_weight must be finite and >= 0");
    }
    if (!(s.max_normal_change_deg > 0 && s.max_normal_change_deg <= 180)) {
        throw ParamError("max_normal_change_deg must be in (0, 180]");
    }
    if (!(s.min_triangle_quality >= 0 && s.min_triangle_quality < 1)) {
        throw ParamError("min_triangle_quality must be in [0, 1)");
    }
}

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress)
{
    check_mesh(input, "simplify input");
    check_settings(settings);
    if (target.kind == SimplifyTarget::Kind::Ratio && !(target.value > 0 && target.value <= 1)) {
        throw ParamError("ratio target must be in (0, 1]");
    }
    if (target.kind == SimplifyTarget::Kind::MaxError &&
        !(target.value >= 0 && std::isfinite(target.value))) {
        throw ParamError("max-error target must be finite and >= 0");
    }
    const bool by_error = target.kind == SimplifyTarget::Kind::MaxError;
    const std::size_t face_target = by_error ? 0 : target.faces_for(input.n_faces());
    const double max_cost =
        by_error ? target.value * target.value : std::numeric_limits<double>::infinity();
    SimplifyResult r = settings.schedule == Schedule::Heap
                           ? run_heap_schedule(input, settings, face_target, max_cost, progress)
                           : run_pass_schedule(input, settings, face_target, max_cost, progress);
    if (!by_error && r.mesh.n_faces() > face_target) {
        r.warnings.push_back("target " + std::to_string(face_target) +
                             " faces not reached: " + std::to_string(r.mesh.n_faces()) +
                             " faces (no collapse left that passes the checks)");
    }
    if (r.mesh.faces.empty()) {
        throw InvalidInputError("simplify input: no triangle with three distinct vertices");
    }
    return r;
}

}  // namespace meshdiff::quadric
