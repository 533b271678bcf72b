// SPDX-License-Identifier: MIT
// The Reader and Writer interfaces (one reader plugin per format; its writer comes with it).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "meshdiff/byte_sink.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! What a reader parses. Core has already read the file and inflated `.gz`.
struct ReadInput
{
    std::string source;      //!< the path or URI as the user gave it: name it in every message
    std::string_view bytes;  //!< the whole (decompressed) file; empty for URI schemes
    //! Threads a reader may use (0 = all cores). The mesh, and any error it reports, must be
    //! the same at every count.
    int threads = 1;
};

//! \brief A mesh's size known before reading it (Reader::counts), for the memory estimate.
struct MeshCounts
{
    double vertices = 0;
    double faces = 0;
    bool exact = false;  //!< from a header or a generator's parameters; false: from the byte count
};

//! \brief Parses one file format into a TriangleMesh.
//!
//! Contract for every reader (tested for each one by the bad-input corpus and fuzzers):
//! - polygons are triangulated as fans; `source_polygons` counts the polygons of the file;
//! - vertex order and unreferenced vertices are kept;
//! - a syntax error throws IOError "SOURCE:LINE: what" (binary: "SOURCE: element N: what");
//! - a semantic error (index out of range, non-finite coordinate, face with < 3 corners, no
//!   triangles) throws InvalidInputError with the same kind of position;
//! - nothing is allocated beyond what the bytes can hold, whatever a header claims;
//! - a reader is stateless and const: it may run on several threads at once.
class MESHDIFF_CORE_API Reader
{
public:
    virtual ~Reader();
    //! \throw IOError, InvalidInputError, ParamError, Cancelled
    virtual TriangleMesh read(const ReadInput& input, const ParamSet& params,
                              Progress& progress) const = 0;
    //! \brief The mesh's size from the start of its file, before it is read: `head.bytes` holds
    //! at most the first 64 KiB (inflated for `.gz`; empty for a URI, named by `head.source`) of
    //! `total_bytes` (for `.gz` the compressed size times 4). Nothing when the format does not
    //! tell; the estimate then assumes 20 bytes per triangle. Must not throw: a header it cannot
    //! read gives nothing, and read() reports the error.
    virtual std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t total_bytes,
                                             const ParamSet& params) const;
    //! \brief Checks the start of a `.gz` file before core inflates the rest, so a file of
    //! another format, or a decompression bomb, stops at its first bad token instead of after
    //! gigabytes. `head.bytes` holds the first 64 KiB, cut anywhere; `total_bytes` is the
    //! inflated size the gzip trailer gives (mod 2^32). Throws the error read() gives for a bad
    //! token inside the head; must never throw for the start of a valid file. The default checks
    //! nothing; text formats can call check_head_by_parsing.
    //! \throw IOError, InvalidInputError, Cancelled
    virtual void check_head(const ReadInput& head, std::uint64_t total_bytes,
                            const ParamSet& params) const;
};

//! \brief check_head for a reader whose errors follow the contract above ("SOURCE:LINE: what").
//! It parses the head up to its last line end with `reader.read`, and rethrows an error
//! positioned before the last line parsed: errors at the cut are what any cut file gives (the
//! file ends after N of M vertices), and errors without a line (binary elements) tell nothing.
//! One more case is decided: 4 KiB of control bytes in a row (NUL, ...), which no text holds and
//! which a bomb of zeros is; then the whole head is parsed and a positioned error rethrown.
MESHDIFF_CORE_API void check_head_by_parsing(const Reader& reader, const ReadInput& head,
                                             const ParamSet& params);

//! \brief Serialises a TriangleMesh into the bytes of one file format.
//! Core writes the bytes atomically (temporary file, then rename) and gzips for `.gz`.
class MESHDIFF_CORE_API Writer
{
public:
    virtual ~Writer();
    //! \pre check_mesh(mesh) passes. \throw InvalidInputError when the format cannot hold the mesh.
    virtual std::string write(const TriangleMesh& mesh, const ParamSet& params) const = 0;
    //! \brief The same bytes as write(), passed to `out` in pieces, so that a large mesh's file
    //! is never whole in memory (save_mesh writes through this). The default appends write().
    //! \throw as write(); IOError from `out`.
    virtual void write_to(const TriangleMesh& mesh, const ParamSet& params, ByteSink& out) const;
};

}  // namespace meshdiff
