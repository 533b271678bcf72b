// SPDX-License-Identifier: MIT
// Writing a run's outputs safely: never over an input, a folder, a FIFO or a symlink itself;
// checked before the work starts; committed together at the end; no temporary left behind on
// SIGINT or SIGTERM. write_file_atomic (mesh_io.h) goes through this.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/export.h"

namespace meshdiff {

//! One output a command will write, for check_outputs.
struct OutputTarget
{
    std::string option;  //!< "--report", "OUT": how the message names it
    std::string path;
    bool folder = false;        //!< a folder the run fills (`--images DIR`), made if missing
    bool allow_stdout = false;  //!< "-" means standard output
};

//! One input of the run ("BASE", "c.off"); generator URIs are skipped.
struct InputSource
{
    std::string role;  //!< "BASE", "IN"
    std::string path;
};

//! \brief Checks a run's outputs before the work starts: no empty name, the folder exists and is
//! writable, a file output is not a folder, FIFO, socket or block device (a character device such
//! as /dev/null is written in place), no output is an input (same device and inode, after links)
//! and no two outputs are the same file. \throw ParamError naming the option and the path.
MESHDIFF_CORE_API void check_outputs(const std::vector<InputSource>& inputs,
                                     const std::vector<OutputTarget>& outputs);

//! \brief While one exists, write_file_atomic only writes temporary files and keeps the renames;
//! commit() does them all, so a run's outputs appear together or, when it fails first, not at all
//! (the destructor removes the temporary files). One at a time per process.
class MESHDIFF_CORE_API OutputBatch
{
public:
    OutputBatch();
    ~OutputBatch();
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;
    //! Renames every temporary file over its output and writes deferred devices and stdout.
    //! \throw IOError with the errno text; the outputs not yet renamed are removed.
    void commit();
};

//! \brief Installs SIGINT and SIGTERM handlers that remove every temporary output file, then end
//! the process by the same signal (as the default action would). Only where the signal still has
//! its default action.
MESHDIFF_CORE_API void remove_temporary_outputs_on_signals();

//! `text` with newlines, other control characters and backslashes escaped (`\n`, `\x1b`), so a
//! file name or plugin id cannot forge extra lines on stderr.
MESHDIFF_CORE_API std::string escape_control(std::string_view text);

}  // namespace meshdiff
