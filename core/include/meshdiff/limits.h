// SPDX-License-Identifier: MIT
// What the engine supports, in one place: the coordinate range of a mesh, the thread count, the
// bytes a reader may inflate and the memory a generator may ask for. Each bound is checked where
// the input enters (check_mesh, the CLI's options, read_file, the generators), so the algorithms
// behind them never see input they would crash or run out of memory on.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Largest supported |coordinate|. The BVH and the closest-point kernels prune with float
//! boxes and float squared distances: with every |x| <= 1e18 the largest squared distance between
//! two supported meshes, (2·√3·1e18)² ≈ 1.2e37, stays below FLT_MAX (3.4e38), and the float box
//! corners and centroid sums stay finite. Beyond it the boxes overflow to inf and the SAH bin index
//! leaves its range. 1e18 is also far past any physical mesh unit (1e18 m is 100 light years).
inline constexpr double max_coordinate = 1e18;
//! \brief Smallest supported bounding-box diagonal: its square, 1e-36, is still a normal float
//! (FLT_MIN ≈ 1.2e-38), so the squared distances at the scale of the mesh keep their precision in
//! the float pruning, and every tolerance relative to the diagonal stays a normal double. A mesh
//! whose vertices all coincide (diagonal 0) is refused with the same message.
inline constexpr double min_diagonal = 1e-18;

//! \brief Largest `threads` value accepted: 64 threads per core, and never more than 1024. TBB's
//! arena allocator crashed at 100000; more threads than cores only cost stacks and switches, and
//! results are the same at any count, so a larger value is a typo.
MESHDIFF_CORE_API int max_threads();
//! \brief `threads` unless it is negative or above max_threads(). \throw ParamError naming
//! `option` ("--threads 100000 is above the limit of 128 (64 per core on 2 cores, at most 1024)").
MESHDIFF_CORE_API int checked_threads(int threads, std::string_view option = "--threads");

//! Bytes of memory the system says are available now (MemAvailable), or 0 when unknown.
MESHDIFF_CORE_API std::uint64_t available_memory();

//! \brief Memory a run may use, in bytes: set_max_memory's value (`--max-memory`), else the
//! memory available now (MemAvailable; 64 GiB when unknown). The memory estimate
//! (engine/memory_estimate.h) refuses a run that needs more before it loads its inputs.
MESHDIFF_CORE_API std::uint64_t max_memory();
//! Sets max_memory() for this process; 0 restores the default.
MESHDIFF_CORE_API void set_max_memory(std::uint64_t bytes);
//! True when set_max_memory gave a value (the messages then name --max-memory).
MESHDIFF_CORE_API bool max_memory_is_set();

//! \brief Largest decompressed (or read) input, in bytes: set_max_input_bytes's value, or by
//! default half of max_memory() (at least 256 MiB), since a reader's mesh takes about as much
//! memory again as its bytes: the readers' share of the run's memory.
MESHDIFF_CORE_API std::uint64_t max_input_bytes();
//! Sets max_input_bytes() for this process (`--max-input-bytes`); 0 restores the default.
MESHDIFF_CORE_API void set_max_input_bytes(std::uint64_t bytes);

//! \brief Refuses a generator or allocation estimated at `bytes` when that is above
//! max_memory(). \throw InvalidInputError "WHAT: needs about 9.4 GB of memory, above the 3.1 GB
//! available (--max-memory sets the limit ...)" or "... above the limit of 2 GB (--max-memory)".
MESHDIFF_CORE_API void check_memory_estimate(double bytes, std::string_view what);
//! "the 3.1 GB available" or "the limit of 2 GB (--max-memory)": max_memory() for messages.
MESHDIFF_CORE_API std::string memory_limit_text();

//! "1.5 GB", "12 MB", "640 B": a byte count for messages.
MESHDIFF_CORE_API std::string format_bytes(double bytes);

}  // namespace meshdiff
