// SPDX-License-Identifier: MIT
// Warnings about input that was read but not wholly used (a PLY header line that is not PLY, an
// STL header count that disagrees with the file): the data is never dropped in silence, and the
// front end decides where the one line goes.
#pragma once

#include <functional>
#include <string>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Reports one warning, a single line naming the file and what was ignored. Readers call
//! it (from any thread); it goes to the handler of set_warning_handler, by default stderr as
//! "meshdiff: warning: MESSAGE". Control characters are escaped.
MESHDIFF_CORE_API void warn(const std::string& message);

//! Sets where warn() goes (the CLI: stderr unless --quiet; a test: a vector). An empty function
//! restores the default. \return the previous handler (empty for the default).
MESHDIFF_CORE_API std::function<void(const std::string&)> set_warning_handler(
    std::function<void(const std::string&)> handler);

}  // namespace meshdiff
