// SPDX-License-Identifier: MIT
// Internal to the engine: the pieces of the study's text outputs (study_tables.cpp) that its
// run (study.cpp) uses.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "meshdiff/engine/study.h"
#include "meshdiff/engine/study_images.h"

namespace meshdiff::engine {

//! A number through printf's `format`.
std::string fmt_num(double v, const char* format = "%.4g");

//! The error a study plots for a row: the declared plot column of the lowest plot_rank with a
//! value (NaN and an empty `name` when no metric of the row declares one).
double plotted_error(const StudyRow& r, std::string& name);

//! index.html: the tables, the figures and the plots, written atomically. \throw IOError.
void write_index_html(const StudySpec& spec, const std::vector<StudyRow>& rows,
                      const std::vector<StudyFigure>& figures,
                      const std::vector<StudyFigure>& plots, const std::filesystem::path& out);

}  // namespace meshdiff::engine
