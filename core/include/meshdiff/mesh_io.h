// SPDX-License-Identifier: MIT
// Loading and saving meshes through the registry: files (gzip aware) and generator URIs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "meshdiff/byte_sink.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/registry.h"

namespace meshdiff {

//! \brief Reads a whole regular file; a name ending in `.gz` is inflated. A FIFO, a device or a
//! socket (also behind a symlink) is refused, and so is a file or inflated stream larger than
//! max_input_bytes() (limits.h). \throw IOError "PATH: cannot open: No such file or directory",
//! "PATH: is a FIFO, not a regular file", "PATH: corrupt gzip data".
MESHDIFF_CORE_API std::string read_file(const std::filesystem::path& path);

//! Inflates gzip (or zlib) data. Output is capped at what deflate can reach (1032:1) and at
//! max_input_bytes(), so a corrupt or hostile stream cannot exhaust memory. \throw IOError
//! naming `source`.
MESHDIFF_CORE_API std::string gunzip(std::string_view data, std::string_view source);
//! Deflates into gzip format.
MESHDIFF_CORE_API std::string gzip(std::string_view data);

//! \brief Writes a file whole or not at all: the bytes go to a temporary file in the same folder,
//! which is then renamed over `path`. A `.gz` name is gzipped. A symlink is written through to its
//! target; a character device (/dev/null) is written in place; "-" is standard output; a FIFO,
//! socket, block device or folder is refused. While an OutputBatch (output_files.h) exists the
//! renames wait for its commit(). \throw IOError with the errno text.
MESHDIFF_CORE_API void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
//! \brief The same for bytes made piece by piece: `produce` writes them into the sink, which
//! streams them to the temporary file (through gzip for `.gz`), so they are never whole in
//! memory. Standard output and devices get them at the end, as above. When `produce` throws,
//! nothing is written and its exception propagates.
MESHDIFF_CORE_API void write_file_atomic(const std::filesystem::path& path,
                                         const std::function<void(ByteSink&)>& produce);

//! True for "scheme:..." URIs such as "gen:torus" (a one-letter scheme is a drive, not a URI).
MESHDIFF_CORE_API bool is_uri(std::string_view path_or_uri);

//! \brief Loads a mesh from a file path or URI with the matching reader.
//! URI query values ("gen:torus?minor=0.2") override the reader's parameters after `overrides`.
//! The result passes check_mesh. \throw IOError, InvalidInputError, ParamError, Cancelled; each
//! message names the file and, where there is one, the line or element.
//! \param threads for the reader (ReadInput::threads; 0 = all cores): the same mesh at any count.
MESHDIFF_CORE_API TriangleMesh load_mesh(Registry& registry, std::string_view path_or_uri,
                                         const ParamOverrides& overrides = {},
                                         Progress& progress = Progress::none(), int threads = 1);

//! \brief The size of the mesh at `path_or_uri`, before reading it: what its reader's counts()
//! tells from the first 64 KiB (exact from a PLY, OFF or binary STL header or a generator's
//! parameters), else 20 bytes per triangle of the file. Reads no more than 64 KiB; a file that
//! cannot be opened gives zero counts (load_mesh then reports it).
//! \throw IOError when no reader serves the name; ParamError for a bad URI query.
MESHDIFF_CORE_API MeshCounts peek_mesh_counts(Registry& registry, std::string_view path_or_uri,
                                              const ParamOverrides& overrides = {});

//! Saves a mesh with the writer for the extension of `path`, atomically. \throw IOError.
MESHDIFF_CORE_API void save_mesh(Registry& registry, const TriangleMesh& mesh,
                                 const std::filesystem::path& path,
                                 const ParamOverrides& overrides = {});

}  // namespace meshdiff
