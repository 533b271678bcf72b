// SPDX-License-Identifier: MIT
// The Metric interface: per-vertex fields plus scalars, computed between BASE and OTHER.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/field.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! The pair under comparison (DESIGN §3: BASE is S, OTHER is S'), plus run-wide settings.
struct MetricInput
{
    const TriangleMesh& base;
    const TriangleMesh& other;
    std::uint64_t seed = 0; //!< every sampling draws from this seed: same seed, same numbers
    int threads = 0;        //!< 0 = all cores; results never depend on it
};

//! What a metric returns. Core derives the statistics of each field (one implementation).
struct MetricResult
{
    std::vector<ScalarField> fields;
    std::vector<std::pair<std::string, double>> scalars; //!< e.g. {"normals_opposite", 3}
    std::vector<std::string> warnings;                    //!< non-fatal; plugins never print
};

//! \brief A comparison metric. Stateless and const, so the host may call it from any thread.
class MESHDIFF_CORE_API Metric
{
public:
    virtual ~Metric();
    //! \pre both meshes pass check_mesh. \throw InvalidInputError, ParamError, Cancelled
    virtual MetricResult compute(const MetricInput& input, const ParamSet& params,
                                 Progress& progress) const = 0;
};

} // namespace meshdiff
