// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.draco.
#include <limits>

#include "draco_coder.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class DracoSimplifier final : public Simplifier
{
public:
    // A coder keeps every face; a max error picks the quantization, whose proven bound moves no
    // vertex, hence no point of a face, farther than the error.
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.faces = true,
                .face_tolerance = std::numeric_limits<double>::infinity(),
                .max_error = TargetSupport::ErrorBound::VertexDistance,
                .note = "compression: every face is kept, whatever the face target"};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        draco_coder::Settings s;
        s.quantization_bits = static_cast<int>(params.get<std::int64_t>("quantization_bits"));
        s.compression_level = static_cast<int>(params.get<std::int64_t>("compression_level"));
        return draco_coder::simplify(input, target, s, progress);
    }
};

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.draco",
         .display_name = "Draco compression",
         .description =
             "Google Draco 1.5 lossy compression as an HMR method (the paper's §2.1 extension): "
             "positions quantized to quantization_bits on the bounding box's largest side, "
             "encoded, decoded. Keeps the faces; reports the compressed size in bytes and, as "
             "its error, the proven quantization bound sqrt(3)/2 times the step (plus float "
             "rounding), in mesh units.",
         .version = "1.0",
         .params = {{.key = "quantization_bits",
                     .label = "Quantization bits",
                     .help = "Bits per position coordinate; the step is the largest bounding box "
                             "side / (2^bits - 1).",
                     .type = ParamType::Int,
                     .default_value = std::int64_t{11},
                     .min = 1.0,
                     .max = 30.0,
                     .unit = Unit::Count},
                    {.key = "compression_level",
                     .label = "Compression level",
                     .help = "0 = fastest, 10 = smallest stream (Draco speed = 10 - level); does "
                             "not change the decoded geometry's error bound.",
                     .type = ParamType::Int,
                     .default_value = std::int64_t{7},
                     .min = 0.0,
                     .max = 10.0}},
         .bytes_per_face = 211},
        [] { return std::unique_ptr<Simplifier>(new DracoSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)
