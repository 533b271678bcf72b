// SPDX-License-Identifier: MIT
// The contract kit's checks of a reader (see plugin_check.h). The bad-input corpus runs in a
// child process, so that a crash or a hang is a failed check naming the input, not the end of
// the kit.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/reader.h"
#include "meshdiff/warnings.h"
#include "plugin_check_detail.h"

namespace meshdiff::engine::check {

namespace {

namespace fs = std::filesystem;

struct Case
{
    std::string name;   // "truncated at 1/2 of writer.ply"
    std::string bytes;  // the file; empty with a uri
    std::string uri;    // a scheme reader's input
};

std::uint64_t splitmix(std::uint64_t& s)
{
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

bool looks_textual(std::string_view s)
{
    const std::size_t n = std::min<std::size_t>(s.size(), 512);
    std::size_t printable = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        printable += std::isprint(c) || std::isspace(c);
    }
    return n > 0 && printable == n;
}

// Positions of the number tokens of a text file (at most the first 100000 bytes scanned).
std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const std::string& s)
{
    std::vector<std::pair<std::size_t, std::size_t>> out;
    const std::size_t n = std::min<std::size_t>(s.size(), 100000);
    std::size_t i = 0;
    while (i < n) {
        const bool start = (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-') &&
                           (i == 0 || std::isspace(static_cast<unsigned char>(s[i - 1])));
        if (!start) {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) {
            ++j;
        }
        out.emplace_back(i, j - i);
        i = j;
    }
    return out;
}

// The hostile variants of one well-formed file.
std::vector<Case> mutations(const std::string& name, const std::string& bytes, std::uint64_t seed)
{
    std::vector<Case> cases;
    cases.push_back({"empty file", "", ""});
    for (const auto& [num, den] : {std::pair{1, 4}, {1, 2}, {3, 4}}) {
        cases.push_back({name + " truncated at " + std::to_string(num) + "/" + std::to_string(den),
                         bytes.substr(0, bytes.size() * num / den), ""});
    }
    cases.push_back({name + " without its last byte", bytes.substr(0, bytes.size() - 1), ""});
    cases.push_back({name + " first 7 bytes", bytes.substr(0, 7), ""});
    cases.push_back({name + " twice", bytes + bytes, ""});
    std::uint64_t s = seed;
    for (int k = 0; k < 24 && !bytes.empty(); ++k) {
        std::string m = bytes;
        const int flips = 1 + static_cast<int>(splitmix(s) % 8);
        for (int f = 0; f < flips; ++f) {
            m[splitmix(s) % m.size()] ^= static_cast<char>(1u << (splitmix(s) % 8));
        }
        cases.push_back(
            {name + " with " + std::to_string(flips) + " flipped bits (" + std::to_string(k) + ")",
             std::move(m), ""});
    }
    if (looks_textual(bytes)) {
        const auto tokens = number_tokens(bytes);
        if (!tokens.empty()) {
            for (std::size_t which : {std::size_t{0}, tokens.size() / 2, tokens.size() - 1}) {
                const auto [at, len] = tokens[which];
                for (const char* repl :
                     {"nan", "inf", "1e999", "-1", "99999999999", "1e39", "0x", "4294967296"}) {
                    std::string m = bytes;
                    m.replace(at, len, repl);
                    cases.push_back({name + " with number " + std::to_string(which) + " as " + repl,
                                     std::move(m), ""});
                }
            }
        }
    }
    return cases;
}

// Runs each case in a child process; returns "" or what went wrong, naming the case.
std::string run_corpus(const Reader& reader, const ParamSet& params, const std::vector<Case>& cases,
                       const std::string& ext)
{
    int fds[2];
    if (::pipe(fds) != 0) {
        return std::string("pipe: ") + std::strerror(errno);
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        return std::string("fork: ") + std::strerror(errno);
    }
    if (pid == 0) {
        ::close(fds[0]);
        // A reader that allocates what a header claims ends in bad_alloc here, not in the OOM
        // killer: 4 GiB of address space is plenty for the kit's files.
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer's shadow memory alone is far larger
        rlimit lim{std::uint64_t{4} << 30, std::uint64_t{4} << 30};
        ::setrlimit(RLIMIT_AS, &lim);
#endif
        // The variants' warnings ("ignored a header line") are expected: not on the terminal.
        set_warning_handler([](const std::string&) {});
        auto say = [&](const std::string& line) {
            const std::string l = line + "\n";
            (void)!::write(fds[1], l.data(), l.size());
        };
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const Case& c = cases[i];
            const std::string source =
                c.uri.empty() ? "kit-case-" + std::to_string(i) + ext : c.uri;
            say("case " + std::to_string(i));
            ::alarm(20);  // a hang is a failure, named by the last "case" line
            try {
                ReadInput in{source, c.bytes, 1};
                TriangleMesh m = reader.read(in, params, Progress::none());
                check_mesh(m, source);
            } catch (const Error& e) {
                const std::string what = e.what();
                if (what.empty() || what.find('\n') != std::string::npos ||
                    what.find(source) == std::string::npos) {
                    say("bad " + std::to_string(i) +
                        " the error does not name the input in one "
                        "line: '" +
                        what.substr(0, 200) + "'");
                }
            } catch (const std::bad_alloc&) {
                say("bad " + std::to_string(i) + " ran out of memory (4 GiB) instead of refusing");
            } catch (const std::exception& e) {
                say("bad " + std::to_string(i) + " threw " + typeid(e).name() +
                    " (not a meshdiff error): " + std::string(e.what()).substr(0, 200));
            }
            ::alarm(0);
        }
        say("done");
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string text;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) {
        text.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::size_t last_case = 0;
    std::string first_bad;
    std::size_t pos = 0;
    bool done = false;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        const std::string line = text.substr(pos, nl - pos);
        pos = nl == std::string::npos ? text.size() : nl + 1;
        if (line.starts_with("case ")) {
            last_case = std::stoul(line.substr(5));
        } else if (line.starts_with("bad ") && first_bad.empty()) {
            const std::size_t sp = line.find(' ', 4);
            first_bad = cases[std::stoul(line.substr(4, sp - 4))].name + ": " + line.substr(sp + 1);
        } else if (line == "done") {
            done = true;
        }
    }
    if (!done) {
        const std::string what =
            WIFSIGNALED(status)
                ? (WTERMSIG(status) == SIGALRM
                       ? std::string("hung (over 20 s)")
                       : "crashed (" + std::string(strsignal(WTERMSIG(status))) + ")")
                : "exited early";
        return cases[last_case].name + ": " + what;
    }
    return first_bad;
}

}  // namespace

void check_reader(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                  Recorder& rec)
{
    const Reader& reader = reg.reader(info);
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh sample = kit_bumpy(32, 16, 0.05);

    // Well-formed files: the plugin's own writer's output, and the data folder's files.
    std::vector<std::tuple<std::string, std::string, std::string>> files;  // name, ext, bytes
    for (const std::string& ext : info.extensions) {
        const ComponentInfo* w = reg.try_find(ComponentKind::Writer, info.short_name());
        if (w &&
            std::find(w->extensions.begin(), w->extensions.end(), ext) != w->extensions.end()) {
            const Writer& writer = reg.writer(*w);
            files.emplace_back("writer" + ext, ext, Registry::invoke(*w, [&] {
                                   return writer.write(sample, Registry::params_for(*w, {}));
                               }));
        }
        if (!options.data_dir.empty()) {
            std::error_code ec;
            std::vector<fs::path> found;
            for (fs::directory_iterator it(options.data_dir, ec), end; !ec && it != end;
                 it.increment(ec)) {
                if (it->path().extension() == ext && fs::is_regular_file(it->path(), ec) &&
                    fs::file_size(it->path(), ec) < (std::uintmax_t{8} << 20)) {
                    found.push_back(it->path());
                }
            }
            std::sort(found.begin(), found.end());
            for (std::size_t i = 0; i < found.size() && i < 3; ++i) {
                files.emplace_back(found[i].filename().string(), ext, read_file(found[i]));
            }
        }
    }

    rec.check("reads well-formed files, the same at every thread count", [&] {
        if (files.empty()) {
            return info.schemes.empty()
                       ? skip("no writer of its extensions and no sample in --data")
                       : skip("serves URI schemes only");
        }
        for (const auto& [name, ext, bytes] : files) {
            TriangleMesh first;
            for (int t : kit_thread_counts()) {
                const ReadInput in{name, bytes, t};
                TriangleMesh m = Registry::invoke(
                    info, [&] { return reader.read(in, params, Progress::none()); });
                check_mesh(m, name);
                if (t == 1) {
                    first = std::move(m);
                } else if (!same_mesh(m, first)) {
                    return bad(name + ": another mesh at " + std::to_string(t) + " threads");
                }
            }
            if (name.starts_with("writer") && (first.n_faces() != sample.n_faces() ||
                                               first.n_vertices() != sample.n_vertices())) {
                return bad(name + ": its own writer's file reads back as " +
                           std::to_string(first.n_vertices()) + " vertices, " +
                           std::to_string(first.n_faces()) + " faces, not " +
                           std::to_string(sample.n_vertices()) + ", " +
                           std::to_string(sample.n_faces()));
            }
        }
        return ok(std::to_string(files.size()) + " files");
    });

    rec.check("bad input gives one clear error, no crash, no hang", [&] {
        std::vector<Case> cases;
        std::string ext = info.extensions.empty() ? "" : info.extensions.front();
        for (const auto& [name, e, bytes] : files) {
            auto m = mutations(name, bytes, options.seed);
            cases.insert(cases.end(), m.begin(), m.end());
            ext = e;
        }
        for (const std::string& scheme : info.schemes) {
            for (const char* rest : {"", "?", "zz_no_such_shape", "sphere?radius=nan",
                                     "sphere?subdivisions=99999", "torus?major=-1&minor=1e400",
                                     "sphere?radius=1&radius=2", "isosurface?resolution=1000000"}) {
                cases.push_back({scheme + ":" + rest, "", scheme + ":" + rest});
            }
        }
        if (cases.empty()) {
            return skip("no sample file to mutate (give --data DIR)");
        }
        const std::string problem = run_corpus(reader, params, cases, ext);
        return problem.empty() ? ok(std::to_string(cases.size()) + " inputs") : bad(problem);
    });

    if (options.large && !files.empty() && std::get<0>(files.front()).starts_with("writer")) {
        const ComponentInfo* w = reg.try_find(ComponentKind::Writer, info.short_name());
        const std::string big = Registry::invoke(*w, [&] {
            return reg.writer(*w).write(kit_bumpy(512, 256, 0.02), Registry::params_for(*w, {}));
        });
        const std::string name = "large" + std::get<1>(files.front());
        check_progress_and_cancel(rec, [&](Progress& p) {
            const ReadInput in{name, big, 0};
            (void)Registry::invoke(info, [&] { return reader.read(in, params, p); });
        });
    }
}

}  // namespace meshdiff::engine::check
