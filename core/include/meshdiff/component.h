// SPDX-License-Identifier: MIT
// What every component declares about itself: one descriptor, written next to its implementation.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/params.h"

namespace meshdiff {

//! The plugin kinds. Writers come with the reader plugin of their format.
enum class ComponentKind { Reader, Writer, Metric, Mapping, Simplifier };

MESHDIFF_CORE_API std::string_view to_string(ComponentKind kind);
//! The id prefix of a kind: "reader", "writer", "metric", "mapping", "simplifier".
MESHDIFF_CORE_API std::string_view id_prefix(ComponentKind kind);
//! The kind whose prefix starts a dotted name ("simplifier.draco", "metric.distance.mode",
//! a plugin file "mapping.glyph.so"); none for a short name or another prefix.
MESHDIFF_CORE_API std::optional<ComponentKind> kind_of_id(std::string_view id);

//! \brief Self-description of one component.
struct MESHDIFF_CORE_API ComponentInfo
{
    std::string id;  //!< dotted lower case, prefix = kind: "reader.ply", "metric.distance"
    ComponentKind kind = ComponentKind::Reader;
    std::string display_name;  //!< "PLY (Stanford) reader"
    std::string description;   //!< a paragraph; cites the paper or format spec
    std::string version;       //!< "1.0"; echoed in every report for reproducibility
    std::vector<ParamSpec> params;
    //! Readers and writers: lower-case file extensions with the dot (".ply"); ".gz" is implied.
    std::vector<std::string> extensions;
    //! Readers only: URI schemes served instead of files ("gen" for "gen:torus?...").
    std::vector<std::string> schemes;
    //! \brief Metrics and simplifiers: working memory in bytes per triangle of the input (BASE
    //! for a metric, for each direction it runs in; IN for a simplifier), beyond what the engine
    //! holds for every run (the meshes, their indices and the comparison pairs). Read by the
    //! memory estimate (engine/memory_estimate.h) that refuses a run which cannot fit and sizes
    //! a study task's Slurm --mem. 0: not declared (the estimate then assumes 64). Measured peak
    //! over the engine's share, with 10% to spare, on 2M-triangle inputs.
    double bytes_per_face = 0;

    //! The part after the dot: "ply" for "reader.ply".
    std::string_view short_name() const;
};

//! \brief Checks a descriptor: id form and prefix, non-empty name, description and version,
//! extensions of readers and writers, and every ParamSpec (validate_specs).
//! \throw ParamError naming the id and what is wrong.
MESHDIFF_CORE_API void validate_info(const ComponentInfo& info);

}  // namespace meshdiff
