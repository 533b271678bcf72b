// SPDX-License-Identifier: MIT
#include "meshdiff/engine/study_slurm.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/output_files.h"
#include "meshdiff/warnings.h"
#include "meshdiff/engine/compare.h"
#include "content_hash.h"

extern char** environ;

namespace meshdiff::engine {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// ---- processes ------------------------------------------------------------------------------

struct ProcessResult
{
    bool started = false;  //!< false: the program was not found or could not be run
    int status = -1;       //!< exit status (128 + signal when killed)
    std::string output;    //!< standard output and error together
};

//! Runs `argv` (looked up on PATH) and collects its output; never throws for the program's
//! own failures.
ProcessResult run_process(const std::vector<std::string>& argv)
{
    ProcessResult r;
    int fds[2];
    if (::pipe(fds) != 0) {
        return r;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
        ::close(fds[0]);
        return r;
    }
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n > 0) {
            r.output.append(buf, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
            break;
        }
    }
    ::close(fds[0]);
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    // posix_spawnp reports a missing program through the child's exit status 127.
    r.started = !(WIFEXITED(st) && WEXITSTATUS(st) == 127);
    return r;
}

bool on_path(const std::string& program)
{
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    for (std::string d; std::getline(dirs, d, ':');) {
        if (!d.empty() && ::access((fs::path(d) / program).c_str(), X_OK) == 0) {
            return true;
        }
    }
    return false;
}

//! The last line of a program's output, escaped: sbatch's job id or its error.
std::string last_line(std::string text)
{
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
        text.pop_back();
    }
    const auto nl = text.rfind('\n');
    return escape_control(nl == std::string::npos ? text : text.substr(nl + 1));
}

std::string shell_quote(const std::string& s)
{
    std::string q = "'";
    for (const char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

// ---- the plan on disk -----------------------------------------------------------------------

fs::path slurm_dir(const fs::path& out_dir)
{
    return out_dir / "slurm";
}
fs::path manifest_path(const fs::path& out_dir)
{
    return slurm_dir(out_dir) / "manifest.json";
}
fs::path marker_path(const fs::path& out_dir, std::size_t id)
{
    return slurm_dir(out_dir) / "tasks" / (std::to_string(id) + ".json");
}
fs::path task_log(const fs::path& out_dir, std::size_t id)
{
    return slurm_dir(out_dir) / "logs" / ("task-" + std::to_string(id) + ".log");
}

//! What identifies the plan: the datasets, methods, levels and precomputed meshes in order.
std::string plan_key(const StudySpec& spec)
{
    Hasher h;
    h.text(spec.name);
    for (const StudyTask& t : plan_study(spec)) {
        h.text(t.label() + "|" + t.dataset->source);
    }
    return h.hex();
}

std::optional<json> read_json(const fs::path& p)
{
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
        return std::nullopt;
    }
    try {
        return json::parse(read_file(p));
    } catch (const std::exception&) {
        return std::nullopt;  // a file cut short by a crash counts as absent
    }
}

void write_json(const fs::path& p, const json& j)
{
    fs::create_directories(p.parent_path());
    write_file_atomic(p, j.dump(2) + "\n");
}

// ---- Slurm's view ---------------------------------------------------------------------------

//! The "JOB|STATE" lines of a squeue or sacct run as a map; empty when the program is missing
//! or fails (no controller, no accounting).
std::map<std::string, std::string> job_states(const std::vector<std::string>& argv)
{
    std::map<std::string, std::string> out;
    if (!on_path(argv[0])) {
        return out;
    }
    const ProcessResult r = run_process(argv);
    if (r.status != 0) {
        return out;
    }
    std::stringstream lines(r.output);
    for (std::string line; std::getline(lines, line);) {
        const auto bar = line.find('|');
        if (bar != std::string::npos) {
            out[line.substr(0, bar)] = line.substr(bar + 1);
        }
    }
    return out;
}

//! squeue's state of every array element it knows ("1234_5" -> "RUNNING").
std::map<std::string, std::string> queued_jobs()
{
    return job_states({"squeue", "-h", "-r", "-o", "%i|%T"});
}

//! sacct's final state of the elements of `jobs` ("1234_5" -> "CANCELLED by 0"), where
//! accounting is kept; empty otherwise.
std::map<std::string, std::string> accounted_jobs(const std::vector<std::string>& jobs)
{
    if (jobs.empty()) {
        return {};
    }
    std::string list;
    for (const auto& j : jobs) {
        list += (list.empty() ? "" : ",") + j;
    }
    return job_states({"sacct", "-n", "-P", "-X", "-o", "JobID,State", "-j", list});
}

}  // namespace

std::vector<std::string> split_shell_words(const std::string& text)
{
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    char quote = 0;
    for (const char c : text) {
        if (quote) {
            if (c == quote) {
                quote = 0;
            } else {
                word += c;
            }
        } else if (c == '\'' || c == '"') {
            quote = c;
            in_word = true;
        } else if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) {
                words.push_back(word);
                word.clear();
                in_word = false;
            }
        } else {
            word += c;
            in_word = true;
        }
    }
    if (quote) {
        throw Error(std::string("--slurm-args: unmatched ") + quote + " in '" + text + "'");
    }
    if (in_word) {
        words.push_back(word);
    }
    return words;
}

MemoryEstimate estimate_study_task(Registry& reg, const StudySpec& spec, const StudyTask& t,
                                   const MeshCounts& dataset)
{
    MeshCounts level = dataset;
    if (t.precomputed) {
        level = peek_mesh_counts(reg, t.precomputed->source);
    } else if (t.level->target.kind == SimplifyTarget::Kind::FaceCount) {
        level.faces = std::min(dataset.faces, t.level->target.value);
        level.vertices = level.faces / 2;
    } else if (t.level->target.kind == SimplifyTarget::Kind::Ratio) {
        level.faces = dataset.faces * t.level->target.value;
        level.vertices = level.faces / 2;
    }
    const bool ref_base = spec.base == "reference";
    const std::vector<std::string> metrics =
        spec.metrics.empty() ? default_metrics(reg, spec.metric_params) : spec.metrics;
    const MemoryEstimate compare = estimate_compare(
        reg, ref_base ? dataset : level, ref_base ? level : dataset, metrics, false, true);
    double bytes = compare.bytes;
    if (t.method) {
        bytes = std::max(bytes, estimate_simplify(reg, dataset, t.method->id).bytes +
                                    mesh_bytes_per_face * level.faces);
    }
    return {.bytes = bytes,
            .what = "task " + std::to_string(t.id) + " (" + t.label() + ", " +
                    format_count(dataset.faces) + " triangles)",
            .exact = dataset.exact && level.exact};
}

std::uint64_t task_memory_limit(const MemoryEstimate& e)
{
    const double bytes = 1.25 * e.bytes + 64e6;
    constexpr double mib = 1 << 20;
    return static_cast<std::uint64_t>(std::ceil(bytes / mib)) << 20;
}

std::string_view task_state_name(TaskState s)
{
    switch (s) {
        case TaskState::Done:
            return "done";
        case TaskState::Failed:
            return "failed";
        case TaskState::Running:
            return "running";
        case TaskState::Pending:
            return "pending";
        case TaskState::Missing:
            return "missing";
    }
    return "?";
}

namespace {

//! Every task's state under `manifest` (as on disk, or about to be written).
std::vector<TaskStatus> task_states(const json& manifest, const StudySpec& spec,
                                    const fs::path& out_dir)
{
    const std::string key = plan_key(spec);
    const bool same_plan = manifest.value("plan", "") == key;
    const std::vector<StudyTask> tasks = plan_study(spec);
    std::vector<TaskStatus> out(tasks.size());
    // The latest submission of each task.
    std::vector<std::string> jobs;
    std::map<std::size_t, std::string> job_of;
    for (const json& s : manifest.value("submissions", json::array())) {
        const std::string array = s.value("array_job", "");
        if (array.empty()) {
            continue;
        }
        jobs.push_back(array);
        for (const json& id : s.value("tasks", json::array())) {
            job_of[id.get<std::size_t>()] = array + "_" + std::to_string(id.get<std::size_t>());
        }
    }
    const auto queued = queued_jobs();
    const auto accounted = accounted_jobs(jobs);
    const json& planned = manifest["tasks"];
    for (const StudyTask& t : tasks) {
        TaskStatus& st = out[t.id];
        st.id = t.id;
        st.label = t.label();
        if (same_plan && t.id < planned.size()) {
            st.memory_bytes = planned[t.id].value("memory_bytes", std::uint64_t{0});
        }
        if (!same_plan) {
            continue;  // the spec changed: every task is to be planned again
        }
        const auto j = job_of.find(t.id);
        st.job = j == job_of.end() ? "" : j->second;
        if (!st.job.empty()) {
            if (const auto q = queued.find(st.job); q != queued.end()) {
                st.state = q->second == "RUNNING" || q->second == "COMPLETING" ? TaskState::Running
                                                                               : TaskState::Pending;
                continue;
            }
        }
        const auto marker = read_json(marker_path(out_dir, t.id));
        if (marker && marker->value("plan", "") == key) {
            if (marker->value("state", "") == "done") {
                bool all = true;
                for (const json& f : marker->value("files", json::array())) {
                    all = all && fs::exists(f.get<std::string>());
                }
                // Done while its cache files exist; removed from the cache, it is to run again.
                st.state = all ? TaskState::Done : TaskState::Missing;
            } else {
                st.state = TaskState::Failed;
                st.error = marker->value("error", "failed");
            }
        } else if (!st.job.empty()) {
            // Submitted, no longer queued, and no marker: it ended without a word.
            const auto a = accounted.find(st.job);
            st.state = TaskState::Failed;
            st.error = "ended without a result (" +
                       (a != accounted.end() ? a->second
                                             : std::string("cancelled, killed or out of memory")) +
                       "); see " + task_log(out_dir, t.id).string();
        }
    }
    return out;
}

}  // namespace

std::vector<TaskStatus> study_status(const StudySpec& spec, const fs::path& out_dir)
{
    const auto manifest = read_json(manifest_path(out_dir));
    if (!manifest) {
        throw Error(out_dir.string() + ": no Slurm plan here (" + manifest_path(out_dir).string() +
                    "); submit it with --executor slurm");
    }
    return task_states(*manifest, spec, out_dir);
}

std::string format_study_status(const std::vector<TaskStatus>& status)
{
    std::ostringstream o;
    std::map<TaskState, std::size_t> counts;
    for (const TaskStatus& s : status) {
        ++counts[s.state];
        o << "  " << s.id << "  " << task_state_name(s.state) << "  " << s.label;
        if (s.memory_bytes) {
            o << "  (limit " << format_bytes(double(s.memory_bytes)) << ")";
        }
        if (!s.job.empty()) {
            o << "  job " << s.job;
        }
        o << "\n";
        if (!s.error.empty()) {
            o << "      error: " << s.error << "\n";
        }
    }
    o << status.size() << " tasks:";
    for (const TaskState s : {TaskState::Done, TaskState::Running, TaskState::Pending,
                              TaskState::Failed, TaskState::Missing}) {
        o << " " << counts[s] << " " << task_state_name(s) << (s == TaskState::Missing ? "" : ",");
    }
    o << "\n";
    return o.str();
}

SlurmSubmission submit_study_slurm(Registry& reg, const StudySpec& spec, const fs::path& spec_path,
                                   const fs::path& out_dir, const SlurmOptions& options)
{
    const fs::path dir = fs::absolute(out_dir).lexically_normal();
    const fs::path spec_abs = fs::absolute(spec_path).lexically_normal();
    if (dir.string().rfind("/tmp/", 0) == 0 || dir == "/tmp") {
        warn(dir.string() +
             " is under /tmp, which compute nodes usually do not share with "
             "this machine");
    }
    if (!options.dry_run && !on_path("sbatch")) {
        throw Error(
            "study --executor slurm: sbatch not found on PATH (install Slurm's client "
            "or submit from a login node)");
    }
    const std::vector<std::string> user_args = split_shell_words(options.slurm_args);
    const std::string key = plan_key(spec);
    const std::vector<StudyTask> tasks = plan_study(spec);

    // The plan: kept while the spec's tasks are the same, so the submissions stay known.
    json manifest;
    if (auto old = read_json(manifest_path(dir)); old && old->value("plan", "") == key) {
        manifest = std::move(*old);
    } else {
        manifest = {{"meshdiff_study_plan", 1},
                    {"plan", key},
                    {"spec", spec_abs.string()},
                    {"tasks", json::array()},
                    {"submissions", json::array()}};
        std::vector<MeshCounts> counts;
        for (const auto& d : spec.datasets) counts.push_back(peek_mesh_counts(reg, d.source));
        for (const StudyTask& t : tasks) {
            const auto di = static_cast<std::size_t>(t.dataset - spec.datasets.data());
            const MemoryEstimate e = estimate_study_task(reg, spec, t, counts[di]);
            manifest["tasks"].push_back({{"id", t.id},
                                         {"label", t.label()},
                                         {"memory_bytes", task_memory_limit(e)},
                                         {"estimate_bytes", e.bytes}});
        }
    }
    SlurmSubmission sub;
    if (!options.dry_run) {
        write_json(manifest_path(dir), manifest);
        fs::create_directories(slurm_dir(dir) / "logs");
        fs::create_directories(slurm_dir(dir) / "tasks");
    }
    for (const TaskStatus& s : task_states(manifest, spec, dir)) {
        if (s.state == TaskState::Missing || s.state == TaskState::Failed) {
            sub.submitted.push_back(s.id);
            sub.array_memory = std::max(
                sub.array_memory, manifest["tasks"][s.id]["memory_bytes"].get<std::uint64_t>());
        }
    }
    const std::string exe = options.executable.empty() ? fs::read_symlink("/proc/self/exe").string()
                                                       : options.executable.string();
    // By default each task uses the CPUs Slurm gave it (1 unless --cpus-per-task): without a
    // CPU binding (task/none) a task would otherwise start a thread per core of the node, and
    // the tasks sharing a node would oversubscribe it.
    const std::string threads = options.threads > 0 ? std::to_string(options.threads)
                                                    : std::string("\"${SLURM_CPUS_PER_TASK:-1}\"");
    auto command = [&](const std::string& tail) {
        return "exec " + shell_quote(exe) + " study " + shell_quote(spec_abs.string()) + " --out " +
               shell_quote(dir.string()) + " --threads " + threads + tail + "\n";
    };
    if (!sub.submitted.empty()) {
        std::string ids;
        for (const std::size_t id : sub.submitted)
            ids += (ids.empty() ? "" : ",") + std::to_string(id);
        if (options.max_parallel > 0) {
            ids += "%" + std::to_string(options.max_parallel);
        }
        const std::uint64_t mib = (sub.array_memory + (1 << 20) - 1) >> 20;
        sub.array_script =
            "#!/bin/bash\n"
            "# meshdiff study " +
            spec.name +
            ": one array element per task (dataset x method x level)\n"
            "#SBATCH --job-name=meshdiff-study\n"
            "#SBATCH --array=" +
            ids +
            "\n"
            "#SBATCH --mem=" +
            std::to_string(mib) +
            "M\n"
            "#SBATCH --output=" +
            (slurm_dir(dir) / "logs" / "task-%a.log").string() +
            "\n"
            "#SBATCH --open-mode=append\n" +
            command(" --task \"$SLURM_ARRAY_TASK_ID\"");
    }
    sub.gather_script =
        "#!/bin/bash\n"
        "# meshdiff study " +
        spec.name +
        ": results.csv, tables.md, figures and index.html from the cache\n"
        "#SBATCH --job-name=meshdiff-gather\n"
        "#SBATCH --mem=" +
        std::to_string(std::max<std::uint64_t>(sub.array_memory, 512ull << 20) >> 20) +
        "M\n"
        "#SBATCH --output=" +
        (slurm_dir(dir) / "logs" / "gather.log").string() +
        "\n"
        "#SBATCH --open-mode=append\n" +
        command(" --gather");
    if (options.dry_run) {
        return sub;
    }
    write_file_atomic(slurm_dir(dir) / "array.sh", sub.array_script);
    write_file_atomic(slurm_dir(dir) / "gather.sh", sub.gather_script);
    auto sbatch = [&](std::vector<std::string> extra, const fs::path& script) {
        std::vector<std::string> argv{"sbatch", "--parsable"};
        argv.insert(argv.end(), user_args.begin(), user_args.end());
        argv.insert(argv.end(), extra.begin(), extra.end());
        argv.push_back(script.string());
        const ProcessResult r = run_process(argv);
        if (!r.started) {
            throw Error("study --executor slurm: could not run sbatch");
        }
        if (r.status != 0) {
            throw Error("study --executor slurm: sbatch refused " + script.filename().string() +
                        ": " + last_line(r.output));
        }
        std::string id = last_line(r.output);
        id = id.substr(0, id.find(';'));  // "JOBID;CLUSTER" on federated clusters
        if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
            throw Error("study --executor slurm: sbatch gave no job id: " + id);
        }
        return id;
    };
    std::vector<std::string> gather_extra;
    if (!sub.submitted.empty()) {
        sub.array_job = sbatch({}, slurm_dir(dir) / "array.sh");
        gather_extra.push_back("--dependency=afterany:" + sub.array_job);
    }
    try {
        sub.gather_job = sbatch(gather_extra, slurm_dir(dir) / "gather.sh");
    } catch (const Error&) {
        // Nothing half-submitted: the array goes when its gather job cannot follow it.
        if (!sub.array_job.empty()) {
            (void)run_process({"scancel", sub.array_job});
        }
        throw;
    }
    json record = {{"array_job", sub.array_job},
                   {"gather_job", sub.gather_job},
                   {"tasks", sub.submitted},
                   {"memory_bytes", sub.array_memory}};
    manifest["submissions"].push_back(record);
    write_json(manifest_path(dir), manifest);
    return sub;
}

StudyRow run_study_slurm_task(Registry& reg, const StudySpec& spec, const fs::path& out_dir,
                              std::size_t id, int threads)
{
    const std::vector<StudyTask> tasks = plan_study(spec);
    if (id >= tasks.size()) {
        throw Error("study --task " + std::to_string(id) + ": the plan has tasks 0 to " +
                    std::to_string(tasks.size() - 1));
    }
    const StudyTask& t = tasks[id];
    const std::string key = plan_key(spec);
    const auto manifest = read_json(manifest_path(out_dir));
    const auto start = std::chrono::steady_clock::now();
    try {
        // The plan's limit is the task's own (unless --max-memory gave one): a task whose
        // inputs turn out larger than planned stops here, before loading, with the estimate,
        // also on clusters that do not enforce --mem.
        if (!max_memory_is_set() && manifest && manifest->value("plan", "") == key &&
            id < (*manifest)["tasks"].size()) {
            set_max_memory((*manifest)["tasks"][id].value("memory_bytes", std::uint64_t{0}));
        }
        const MeshCounts counts = peek_mesh_counts(reg, t.dataset->source);
        check_memory(estimate_study_task(reg, spec, t, counts));
        const auto reference =
            std::make_shared<const TriangleMesh>(load_mesh(reg, t.dataset->source));
        if (!counts.exact) {
            // Counted from the file size: again with the dataset's own count, before the work.
            check_memory(estimate_study_task(
                reg, spec, t,
                {double(reference->n_vertices()), double(reference->n_faces()), true}));
        }
        fs::create_directories(out_dir / "cache");
        StudyRow row = run_study_task(reg, spec, t, reference, mesh_content_hash(*reference),
                                      out_dir, threads, false);
        json files = json::array();
        for (const fs::path& f : {row.fields_path, row.report_path}) {
            files.push_back(fs::absolute(f).string());
        }
        if (!t.precomputed) {
            files.push_back(fs::absolute(row.mesh_path).string());
            files.push_back(
                fs::absolute(fs::path(row.mesh_path).replace_extension(".json")).string());
        }
        write_json(
            marker_path(out_dir, id),
            {{"plan", key},
             {"task", id},
             {"label", t.label()},
             {"state", "done"},
             {"files", files},
             {"seconds",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}});
        return row;
    } catch (const std::exception& e) {
        write_json(marker_path(out_dir, id), {{"plan", key},
                                              {"task", id},
                                              {"label", t.label()},
                                              {"state", "failed"},
                                              {"error", escape_control(e.what())}});
        throw;
    }
}

}  // namespace meshdiff::engine
