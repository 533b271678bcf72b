// SPDX-License-Identifier: MIT
// The Simplifier interface: one HMR method. The input is never modified (STYLE §9.3).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! \brief What to reach: a face count, a ratio of the input faces, or an error bound.
//! MaxError is always in mesh units here: the host converts `%diag` before calling.
//! A method that cannot aim at a kind (Draco keeps the face count) warns and does its best.
struct SimplifyTarget
{
    enum class Kind { FaceCount, Ratio, MaxError };
    Kind kind = Kind::Ratio;
    double value = 0.5;  //!< faces (FaceCount), fraction in (0, 1] (Ratio), mesh units (MaxError)

    //! The face count a FaceCount or Ratio target asks for out of `input_faces` (at least 1);
    //! 0 for MaxError (no face target).
    std::size_t faces_for(std::size_t input_faces) const
    {
        if (kind == Kind::FaceCount)
            return value < 1 ? 1 : static_cast<std::size_t>(value + 0.5);
        if (kind == Kind::Ratio) {
            const double f = value * static_cast<double>(input_faces) + 0.5;
            return f < 1 ? 1 : static_cast<std::size_t>(f);
        }
        return 0;
    }
};

struct SimplifyResult
{
    TriangleMesh mesh;
    double reported_error = 0;                 //!< the method's own estimate, mesh units
    std::vector<std::uint32_t> vertex_origin;  //!< input vertex each output vertex came from
    std::vector<std::string> warnings;         //!< "target 1000 not reached: 1210 faces"
    std::uint64_t compressed_bytes = 0;        //!< lossy coders only (0 = not applicable)
    //! Further method-specific numbers for the summary and the study tables, e.g.
    //! {"guaranteed_bound", 0.01} (envelope), {"collapses", 51234}. Keys are snake_case.
    std::vector<std::pair<std::string, double>> scalars;
};

//! \brief How a simplifier meets each kind of target, for these parameters. The engine refuses a
//! target kind the method does not support before calling it, and `meshdiff check-plugin`
//! holds the method to what it declares here.
struct TargetSupport
{
    //! FaceCount and Ratio targets. For a target T the method can reach (the kit asks for
    //! 10 % and 25 % of a 20k-face sphere), the output's face count F meets
    //! |F - T| <= face_tolerance * T. Infinity: the face count is not aimed at (say why in
    //! `note`: Draco keeps every face).
    bool faces = true;
    double face_tolerance = 0.05;
    //! What a MaxError target bounds: nothing (the engine refuses the target), the method's own
    //! error estimate SimplifyResult::reported_error (a quadric error), or the distance of every
    //! input vertex to the output surface and of every output vertex to the input surface (what
    //! a vertex-tracking method proves; check-plugin measures it exactly), in mesh units.
    enum class ErrorBound { Unsupported, Reported, VertexDistance };
    ErrorBound max_error = ErrorBound::Unsupported;
    //! Relative slack on the bound: the error is at most (1 + error_tolerance) * value.
    double error_tolerance = 0.01;
    std::string note;  //!< one sentence shown by check-plugin next to a loose declaration
};

//! \brief A mesh simplifier. Warns rather than fails when it cannot reach the target.
class MESHDIFF_CORE_API Simplifier
{
public:
    virtual ~Simplifier();
    //! What targets the method honours, and how closely, for `params`. The default: face and
    //! ratio targets within 5 %, no max-error target. \throw ParamError
    virtual TargetSupport target_support(const ParamSet& params) const;
    //! \pre check_mesh(input). \throw InvalidInputError, ParamError, Cancelled
    virtual SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                                    const ParamSet& params, Progress& progress) const = 0;
};

}  // namespace meshdiff
