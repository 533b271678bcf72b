// SPDX-License-Identifier: MIT
// The Simplifier interface: one HMR method. The input is never modified (STYLE §9.3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! What to reach: a face count, a ratio of the input faces, or an error bound in mesh units.
struct SimplifyTarget
{
    enum class Kind { FaceCount, Ratio, MaxError };
    Kind kind = Kind::Ratio;
    double value = 0.5;
};

struct SimplifyResult
{
    TriangleMesh mesh;
    double reported_error = 0;                 //!< the method's own estimate, mesh units
    std::vector<std::uint32_t> vertex_origin;  //!< input vertex each output vertex came from
    std::vector<std::string> warnings;         //!< "target 1000 not reached: 1210 faces"
    std::uint64_t compressed_bytes = 0;        //!< lossy coders only (0 = not applicable)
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
