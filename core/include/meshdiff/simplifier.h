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

//! \brief A mesh simplifier. Warns rather than fails when it cannot reach the target.
class MESHDIFF_CORE_API Simplifier
{
public:
    virtual ~Simplifier();
    //! \pre check_mesh(input). \throw InvalidInputError, ParamError, Cancelled
    virtual SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                                    const ParamSet& params, Progress& progress) const = 0;
};

}  // namespace meshdiff
