// SPDX-License-Identifier: MIT
// Adapter: declares simplifier.vertex_clustering and registers it.
#include <cmath>

#include <meshdiff/plugin.h>

#include "vertex_clustering.h"

namespace {

using namespace meshdiff;

class VertexClustering final : public Simplifier
{
public:
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.faces = true,
                .face_tolerance = 0.1,
                .max_error = TargetSupport::ErrorBound::Reported,
                .error_tolerance = 0,
                .note =
                    "face counts move in grid steps; a max error E sets cells of side "
                    "E/sqrt(3), so no vertex moves farther than E"};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet&, Progress& progress) const override
    {
        if (target.kind == SimplifyTarget::Kind::MaxError) {
            return vertex_clustering::cluster(input, target.value / std::sqrt(3.0), progress);
        }
        return vertex_clustering::simplify_to_faces(input, target.faces_for(input.n_faces()),
                                                    progress);
    }
};

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(VertexClustering,
                          {.id = "simplifier.vertex_clustering",
                           .display_name = "Uniform vertex clustering",
                           .description = "Rossignac & Borrel (1993): the vertices of each cubic "
                                          "grid cell merge into their mean; faces whose corners "
                                          "merged vanish. A face target picks the cell size by "
                                          "bisection; a max error E uses cells of side "
                                          "E/sqrt(3).",
                           .version = "1.0"})
