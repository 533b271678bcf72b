// SPDX-License-Identifier: MIT
// `meshdiff study SPEC --out DIR --executor slurm`: the study's tasks as one Slurm job array
// and a dependent gather job, on the same content-addressed cache as a local run.
//
// DIR/slurm/ holds the plan and its state, all written whole under temporary names:
//   manifest.json  the tasks (id, label, memory limit), the spec's path and hash, submissions
//   tasks/ID.json  written by task ID when it ends: done (with its cache files) or failed (error)
//   logs/          the jobs' standard output and error
//   array.sh, gather.sh  the last scripts submitted (or printed by --dry-run)
// A task is done when its marker says so and its cache files exist: deleting them makes it run
// again. A rerun submits the tasks that are neither done nor queued nor running.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "meshdiff/engine/memory_estimate.h"
#include "meshdiff/engine/study.h"

namespace meshdiff::engine {

//! \brief The memory one task needs: the larger of its simplification and its comparison (with
//! its fields kept for the cache) with the level's mesh held, from `dataset` (the dataset's
//! counts, peek_mesh_counts) and the level's target (an error bound is taken at the dataset's
//! size). \throw Error for an unknown component.
MemoryEstimate estimate_study_task(Registry& registry, const StudySpec& spec, const StudyTask& task,
                                   const MeshCounts& dataset);

//! A task's --mem and --max-memory: its estimate with a quarter and 64 MB to spare, in whole MiB.
std::uint64_t task_memory_limit(const MemoryEstimate& estimate);

enum class TaskState {
    Done,     //!< marker says done and every cache file it names exists
    Failed,   //!< marker says failed, or its job ended without one (cancelled, killed)
    Running,  //!< squeue says running
    Pending,  //!< squeue says pending (or another waiting state)
    Missing   //!< never submitted, or its cache files were removed
};
//! "done", "failed", "running", "pending", "missing"
std::string_view task_state_name(TaskState state);

struct TaskStatus
{
    std::size_t id = 0;
    std::string label;
    TaskState state = TaskState::Missing;
    std::uint64_t memory_bytes = 0;  //!< the task's limit from the manifest
    std::string job;                 //!< "1234_5" when submitted
    std::string error;               //!< the failed task's error line
};

struct SlurmOptions
{
    //! Passed to both sbatch calls before the script (partition, time, account); split at
    //! white space, with '...' and "..." quoting as in a shell.
    std::string slurm_args;
    int max_parallel = 0;  //!< the array's %N; 0 = no limit
    bool dry_run = false;  //!< print the scripts, submit nothing
    //! meshdiff as the nodes run it (the running binary's absolute path by default).
    std::filesystem::path executable;
    int threads = 0;  //!< each task's --threads (0: $SLURM_CPUS_PER_TASK, else 1)
};

//! What a submission did.
struct SlurmSubmission
{
    std::vector<std::size_t> submitted;  //!< task ids in the array (empty: all done)
    std::string array_job, gather_job;   //!< Slurm job ids ("" for a dry run)
    std::string array_script, gather_script;
    std::uint64_t array_memory = 0;  //!< the array's --mem: its largest task's limit
};

//! \brief Plans the study into DIR/slurm/manifest.json (kept when the spec is unchanged), then
//! submits the tasks that are neither done nor queued nor running as one array
//! (`sbatch --parsable --array=IDS%N`) and the gather job after it
//! (`--dependency=afterany:ARRAY`); when every task is done, only the gather job. Warns
//! (warnings.h) when DIR is under /tmp (compute nodes rarely see it).
//! \throw Error one line: sbatch missing, a refused submission (its message; the array is
//!        cancelled when the gather job is refused, so nothing is left half-submitted).
SlurmSubmission submit_study_slurm(Registry& registry, const StudySpec& spec,
                                   const std::filesystem::path& spec_path,
                                   const std::filesystem::path& out_dir,
                                   const SlurmOptions& options);

//! \brief Every task's state from the manifest, the markers and, where they exist, squeue and
//! sacct. \throw Error when DIR has no manifest (nothing was submitted).
std::vector<TaskStatus> study_status(const StudySpec& spec, const std::filesystem::path& out_dir);
//! The table --status prints: one line per task, failed tasks with their error, and a total.
std::string format_study_status(const std::vector<TaskStatus>& status);

//! \brief Runs task `id` (a Slurm array element), under the memory limit the manifest gives it
//! (unless --max-memory set one), and writes its marker: done with its cache files, or failed
//! with the error, which is rethrown. \throw Error for an id outside the plan.
StudyRow run_study_slurm_task(Registry& registry, const StudySpec& spec,
                              const std::filesystem::path& out_dir, std::size_t id, int threads);

//! Splits `text` at white space, with '...' and "..." quoting. \throw Error for an open quote.
std::vector<std::string> split_shell_words(const std::string& text);

}  // namespace meshdiff::engine
