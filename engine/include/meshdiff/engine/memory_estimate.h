// SPDX-License-Identifier: MIT
// One estimate of the memory a run needs, from the face counts of its inputs (known before they
// are read: peek_mesh_counts) and what its metrics and simplifier declare
// (ComponentInfo::bytes_per_face). compare, simplify and the study refuse a run that cannot fit
// before they load anything; a study's Slurm executor asks for it as each task's --mem.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/reader.h"
#include "meshdiff/registry.h"

namespace meshdiff::engine {

//! \brief Bytes of a run, with the sizes they were estimated from, for messages.
struct MemoryEstimate
{
    double bytes = 0;
    std::string what;   //!< "compare of 50.5M against 505k triangles, both directions"
    bool exact = true;  //!< every count came from a header or a generator's parameters
};

//! \brief The engine's own memory per triangle, measured (peak RSS, 2 cores, Release, tori of
//! 2M and 8M triangles): a mesh with its comparison pairs and summaries, as BASE (62 B); the
//! spatial index and normals of a mesh as OTHER (82 B); the process itself (16 MB); the fields a
//! run keeps for --csv, --fields and --images (about 17 of 8 bytes per vertex, 70 B per face).
inline constexpr double base_bytes_per_face = 62;
inline constexpr double other_bytes_per_face = 82;
//! The reverse direction of --both-directions per face of BASE: BASE's index as OTHER and what
//! the reverse metrics hold of it (measured 55 B at 50M triangles). The forward direction's
//! pairs and normals are released before it (Comparison::release_base_pairs), so the run needs
//! the larger of the two directions, not their sum.
inline constexpr double reverse_bytes_per_face = 60;
inline constexpr double process_bytes = 16e6;
inline constexpr double kept_field_bytes_per_face = 70;
//! A metric or simplifier that declares no bytes_per_face is taken at this.
inline constexpr double undeclared_bytes_per_face = 64;
//! A mesh's own storage per face (positions 24 B per vertex at half a vertex per face, 12 B of
//! indices), for a simplifier's input and a study's level.
inline constexpr double mesh_bytes_per_face = 24;

//! \brief A compare of BASE against OTHER with `metric_ids` (ids as the registry knows them):
//! each mesh as BASE and, for both directions, as OTHER too; the largest metric working set on
//! the larger BASE (metrics run one after another). Errs on the high side: measured peaks are 3-21
//! % below it (2M, 8M and 50M triangles). \throw Error for an unknown metric id.
MemoryEstimate estimate_compare(Registry& registry, const MeshCounts& base, const MeshCounts& other,
                                const std::vector<std::string>& metric_ids, bool both_directions,
                                bool keep_fields);

//! \brief A simplification of IN by `method_id` (a simplifier id or short name): the input mesh
//! and the method's declared working set. \throw Error for an unknown simplifier.
MemoryEstimate estimate_simplify(Registry& registry, const MeshCounts& input,
                                 std::string_view method_id);

//! \brief Refuses a run whose estimate is above max_memory() (limits.h): `--max-memory`, else the
//! memory available now. \throw InvalidInputError "compare of 50.5M against 505k triangles, both
//! directions: needs about 9.4 GB of memory, above the 8.2 GB available (give --max-memory to
//! raise the limit where swap or a larger node allows)".
void check_memory(const MemoryEstimate& estimate);

//! "50.5M", "505k", "840": a triangle count for messages.
std::string format_count(double count);

}  // namespace meshdiff::engine
