// SPDX-License-Identifier: MIT
// `meshdiff compare --images DIR`: the paper's figures (§4, Figure 7) from one comparison, and
// the pieces `meshdiff render` shares with it (choosing and applying a mapping, its colour bar).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "meshdiff/mapping.h"
#include "meshdiff/registry.h"
#include "meshdiff/render/figures.h"
#include "meshdiff/render/prepared_renderer.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/stats.h"
#include "meshdiff/engine/compare.h"

namespace meshdiff::engine {

struct ImageSettings
{
    std::filesystem::path dir;  //!< created when missing
    //! Mapping id or short name for every field; empty: rainbow for magnitudes, coolwarm
    //! (diverging, zero in the middle) for signed fields.
    std::string mapping;
    ParamOverrides overrides;  //!< `--set mapping.key=value`
    double azimuth = 30, elevation = 20;
    int panel_width = 560, panel_height = 480;  //!< one 3-D view, pixels
    render::Shading shading = render::Shading::Smooth;
    int bins = 64;                      //!< histogram bins: the report's, so the counts agree
    std::string base_name, other_name;  //!< as given on the command line
    //! The fields to draw (`--image-fields`): empty, the main fields the run's metrics declare
    //! (MetricContributions::figures: distance, signed distance, the curvature differences);
    //! "all" draws every per-vertex field. \throw ParamError for a name the run does not have.
    std::vector<std::string> fields;
    //! The ranked animation of the first field drawn (`--animation`): its strip and frames.
    bool animation = false;
};

//! \brief Writes, into settings.dir, for every per-vertex field F of `result` that
//! settings.fields selects:
//! `F_triptych.png` (OTHER | BASE | F on BASE, labelled, with colour bar and legend),
//! `F_colorbar.png`, `F_colorbar.svg`, `F_histogram.png`, `F_histogram.csv`; and once
//! `side_by_side.png` (OTHER | BASE, one camera: the paper's order, as the triptych),
//! `overlay.png` (mapping.overlay) and, with settings.animation, for the first field
//! `F_animation.png` (five frames of mapping.animation's ranked reveal) and its numbered frames,
//! each when that mapping is loaded. The PNGs are encoded on worker threads while the next
//! picture renders, and join the caller's OutputBatch.
//! \return the files written, in that order.
//! \throw IOError, InvalidInputError, ParamError, Error (no such mapping), GraphicsError.
//! `progress` gets one report per field ("figures", i of n) and can cancel between fields.
//! `prepared`, when given, is the renderer to draw with (made while the compare ran, see
//! render::PreparedRenderer); otherwise a context is made here.
std::vector<std::filesystem::path> write_images(Registry& registry, const CompareOutput& result,
                                                const ImageSettings& settings,
                                                Progress& progress = Progress::none(),
                                                render::PreparedRenderer* prepared = nullptr);

//! \brief A bitmask field (FieldKind::Flags) by category: each vertex in the colour of its
//! rarest flag (so a few non-manifold vertices on a long boundary still show), unflagged ones
//! light grey, one legend line per flag with its count (Okabe-Ito colours, told apart with
//! colour blindness too). No ramp: a flag field has no scale.
MappingOutput flag_colors(const ScalarField& field);

//! \brief OTHER's own values of a curvature difference's quantity, on OTHER's vertices (the
//! left panel of the paper's Figures 8-10): for a field `KEY_difference` with `KEY_base` among
//! the run's fields and a metric of short name KEY, that metric run on OTHER against itself with
//! the run's parameters; `key` gets KEY. Empty when `field` is not such a difference.
std::vector<double> own_field_of_other(Registry& registry, const CompareOutput& result,
                                       const std::string& field, std::string& key);

//! The mapping for a field: `requested` when not empty, else rainbow or (signed) coolwarm.
//! \throw Error naming the known mappings when there is no such one.
const ComponentInfo& choose_mapping(const Registry& registry, const std::string& requested,
                                    FieldKind kind);

//! Runs a mapping with the overrides for it; checks that colours are one per vertex.
//! \throw the mapping's errors tagged with its id, Error for a malformed output.
MappingOutput apply_mapping(Registry& registry, const ComponentInfo& mapping,
                            const ParamOverrides& overrides, const MappingInput& input);

//! \brief The colour bar of a mapped field: ramp, range and legend of the mapping, titled with
//! the field's name and unit; `stats` adds the overflow and undefined counts when the mapping's
//! legend does not already name them.
render::ColorBar field_color_bar(const ScalarField& field, const MappingOutput& mapped,
                                 const Stats& stats);

//! A picture with one label line (text of `px` pixels) above it, on white.
render::Image labelled(const render::Font& font, const render::Image& picture,
                       const std::string& label, double px);

//! Panels side by side with a gap, a title line above and caption lines below, on white.
render::Image compose(const render::Font& font, const std::vector<render::Image>& panels,
                      const std::string& title, const std::vector<std::string>& captions,
                      double px);

//! A file-name-safe form of a field, dataset or method name: a name of letters, digits, `_` and
//! `-` stays as it is ("mean_curvature_difference"); any other is sanitised and gets a short hash
//! of the original ("a/b" -> "a_b-1c2d3e"), so two names never meet in one file name.
std::string file_stem(const std::string& field_name);

}  // namespace meshdiff::engine
