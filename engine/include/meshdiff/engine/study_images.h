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
};

//! \brief For each dataset and level and each per-vertex difference field of the reports,
//! renders every method's field on the reference mesh with one colour range shared by all
//! methods of the group (the data range of their finite values), plus one colour bar and one
//! histogram per group and field, and a shaded picture of each method's mesh, under
//! `out_dir/figures`. \throw IOError, InvalidInputError (no EGL: the message says so).
std::vector<StudyFigure> write_study_images(Registry& registry, const StudySpec& spec,
                                            const std::vector<StudyRow>& rows,
                                            const std::filesystem::path& out_dir);

}  // namespace meshdiff::engine
