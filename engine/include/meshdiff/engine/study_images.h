// SPDX-License-Identifier: MIT
// The study's figures: difference images per metric and method on one shared colour range per
// dataset and level, with their colour bars and histograms, and a picture of each result mesh.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "meshdiff/registry.h"
#include "meshdiff/engine/study.h"

namespace meshdiff::engine {

//! One picture of the study page.
struct StudyFigure
{
    std::string dataset, level, field, method;
    std::string path;     //!< relative to the study's out dir
    std::string caption;  //!< what it shows, with the range
    //! "mesh" (a method's mesh), "panel" (a method's field on the reference), "bar" (the
    //! field's colour bar), "histogram" (every method's distribution of the field on one
    //! x-axis), "strip" (panels and bar in one picture, for a paper)
    std::string kind;
};

//! \brief File-name parts for the study's datasets, levels, methods and fields: readable
//! (`15% of the faces` -> `15pct-of-the-faces`, letters, digits, `_` and `-` kept, one `-` for
//! any run of the rest), and apart: a name whose part another name already took gets
//! `-` and 6 hex digits of its own hash (`a/b` and `a-b`).
class StemNames
{
public:
    std::string operator()(const std::string& name);

private:
    std::vector<std::pair<std::string, std::string>> taken_;  // name, part
};

//! \brief For each dataset and level and each per-vertex difference field of the reports,
//! renders every method's field on the reference mesh with one colour range shared by all
//! methods of the group (spec.images.range), plus the field's colour bar, one histogram with
//! every method on one x-axis and the strip of them all, and a shaded picture of each method's
//! mesh, under `out_dir/figures/DATASET/LEVEL/` (FIELD/METHOD.png, FIELD_bar.png/.svg,
//! FIELD_histogram.png/.svg, FIELD.png, meshes/METHOD.png; the parts named by `names`). \throw
//! IOError, InvalidInputError (no EGL: the message says so).
std::vector<StudyFigure> write_study_images(Registry& registry, const StudySpec& spec,
                                            const std::vector<StudyRow>& rows,
                                            const std::filesystem::path& out_dir, StemNames& names);

}  // namespace meshdiff::engine
