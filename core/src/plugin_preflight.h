// SPDX-License-Identifier: MIT
// Checks a plugin file before the registry dlopens it in-process (core-internal).
#pragma once

#include <filesystem>
#include <string>

namespace meshdiff::detail {

//! \brief Why `path` cannot be a complete ELF shared object for this machine, or "" when it can:
//! a regular file, the ELF magic, class, byte order and machine of this build, ET_DYN, and every
//! program header and loadable segment inside the file. A truncated library passed dlopen's own
//! checks and then died of SIGBUS touching the pages past the end of the file.
std::string elf_problem(const std::filesystem::path& path);

//! \brief Why `path` must not be loaded in this process, or "" when it may be.
//!
//! A plugin file not seen before is opened first in a child process (fork, dlopen, the ABI
//! stamp and the entry point, registration into a throwaway Registrar) under a time limit, so
//! that a static constructor that crashes, exits or hangs costs the child, not the run. The
//! verdict is kept by path, size, mtime and inode in a per-user cache
//! ($XDG_CACHE_HOME/meshdiff or ~/.cache/meshdiff, file plugin-preflight-v1.tsv); a missing or
//! unwritable cache means a pre-flight in each process, never a failure. Files in the plugin
//! folder next to the executable were built and tested with it, and are not pre-flighted.
std::string preflight_problem(const std::filesystem::path& path);

}  // namespace meshdiff::detail
