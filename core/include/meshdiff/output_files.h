// SPDX-License-Identifier: MIT
// Writing a run's outputs safely: never over an input, a folder, a FIFO or a symlink itself;
// checked before the work starts; committed together at the end; no temporary left behind on
// SIGINT or SIGTERM. write_file_atomic (mesh_io.h) goes through this.
#pragma once

#include <filesystem>
#include <memory>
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

struct PendingOutput;

//! \brief While one is alive on a thread, write_file_atomic on that thread only writes temporary
//! files and keeps the renames; commit() does them all, so a run's outputs appear together or,
//! when it fails first, not at all (the destructor removes the temporary files).
//!
//! A batch belongs to the thread that made it: other threads (the GUI's worker, a Python thread)
//! write at once or into batches of their own. A batch made inside another is its own set, and
//! the outer one is current again when it ends. Worker threads that write a run's outputs in
//! parallel join its batch with OutputBatch::Join.
class MESHDIFF_CORE_API OutputBatch
{
public:
    OutputBatch();
    ~OutputBatch();
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;
    //! Writes the deferred devices and standard output, then renames every temporary file over
    //! its output. \throw IOError with the errno text; the outputs not yet renamed are removed
    //! (a device that fails fails before any file is renamed).
    void commit();

    //! \brief Makes `batch` (may be null: write at once) the current thread's batch while it
    //! lives. `batch` must outlive it.
    class MESHDIFF_CORE_API Join
    {
    public:
        explicit Join(OutputBatch* batch);
        ~Join();
        Join(const Join&) = delete;
        Join& operator=(const Join&) = delete;

    private:
        OutputBatch* outer_;
    };

    //! The calling thread's batch, or null: for a parallel loop to hand to its Join.
    static OutputBatch* current();

    //! Internal (write_file_atomic): keeps one written temporary file or deferred output.
    void add(PendingOutput&& p);

private:
    struct Items;
    std::unique_ptr<Items> items_;
    OutputBatch* outer_;
};

//! \brief Installs SIGINT and SIGTERM handlers that remove every temporary output file, then end
//! the process by the same signal (as the default action would). Only where the signal still has
//! its default action.
MESHDIFF_CORE_API void remove_temporary_outputs_on_signals();

//! `text` with newlines, other control characters and backslashes escaped (`\n`, `\x1b`), so a
//! file name or plugin id cannot forge extra lines on stderr.
MESHDIFF_CORE_API std::string escape_control(std::string_view text);

}  // namespace meshdiff
