// SPDX-License-Identifier: MIT
// `meshdiff simplify`: one HMR method on one mesh, as a library for the CLI, the study runner
// and the GUI.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "meshdiff/params.h"
#include "meshdiff/progress.h"
#include "meshdiff/registry.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::engine {

//! \brief A target as the user writes it: exactly one of faces, ratio or max error.
struct TargetSpec
{
    SimplifyTarget::Kind kind = SimplifyTarget::Kind::Ratio;
    double value = 0.5;
    bool percent_of_diagonal = false;  //!< MaxError given as "E%diag"
};

//! Parses a --max-error value: "0.01" (mesh units) or "0.5%diag" (percent of the input's
//! bounding-box diagonal). \throw ParamError naming the text.
TargetSpec parse_max_error(std::string_view text);

//! The target in mesh units for `input`. \throw ParamError for a non-positive face count, a
//! ratio outside (0, 1] or a negative or non-finite error.
SimplifyTarget resolve_target(const TargetSpec& spec, const TriangleMesh& input);

//! Refuses a target of a kind the method does not declare (Simplifier::target_support).
//! \throw ParamError naming the kind and the option to use instead.
void check_target_supported(const TargetSupport& support, const SimplifyTarget& target);

//! \brief One simplification and what it reports.
struct SimplifyRun
{
    SimplifyResult result;
    double seconds = 0;              //!< wall time of the simplifier call alone
    nlohmann::ordered_json summary;  //!< see simplify_summary()
};

//! \brief Runs `method` (id or short name) on `input` with its parameters from `overrides`.
//! The summary holds tool, method, params, input/output vertices and faces, target, the
//! simplifier's reported error, compressed bytes, its scalars, time and warnings.
//! \throw what the registry and the plugin throw (tagged with the plugin id).
SimplifyRun run_simplify(Registry& registry, const TriangleMesh& input, std::string_view input_name,
                         std::string_view method, const TargetSpec& target,
                         const ParamOverrides& overrides, Progress& progress);

//! One line: "simplifier.quadric: 5804 -> 1000 faces in 0.012 s, reported error 0.0031".
std::string format_simplify_line(const nlohmann::ordered_json& summary);

}  // namespace meshdiff::engine
