// SPDX-License-Identifier: MIT
#include "plugin_preflight.h"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <boost/dll/runtime_symbol_info.hpp>

#include "meshdiff/plugin.h"
#include "meshdiff/registry.h"

namespace meshdiff::detail {

namespace fs = std::filesystem;

namespace {

#if defined(__x86_64__)
constexpr int host_machine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int host_machine = EM_AARCH64;
#else
constexpr int host_machine = -1;  // not checked
#endif

bool read_at(int fd, void* out, std::size_t bytes, std::uint64_t offset)
{
    return ::pread(fd, out, bytes, static_cast<off_t>(offset)) == static_cast<ssize_t>(bytes);
}

std::string elf_problem_of(int fd, std::uint64_t size)
{
    Elf64_Ehdr h{};
    if (size < sizeof h || !read_at(fd, &h, sizeof h, 0) ||
        std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) {
        return "not an ELF file";
    }
    if (h.e_ident[EI_CLASS] != ELFCLASS64 || h.e_ident[EI_DATA] != ELFDATA2LSB) {
        return "an ELF file of another class or byte order than this machine's";
    }
    if (host_machine >= 0 && h.e_machine != host_machine) {
        return "an ELF file for another machine (e_machine " + std::to_string(h.e_machine) + ")";
    }
    if (h.e_type != ET_DYN) {
        return "an ELF file that is not a shared library (e_type " + std::to_string(h.e_type) + ")";
    }
    if (h.e_phentsize != sizeof(Elf64_Phdr) || h.e_phnum == 0 ||
        h.e_phoff + std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr) > size) {
        return "truncated or damaged ELF file: the program headers lie outside its " +
               std::to_string(size) + " bytes";
    }
    if (h.e_shnum != 0 && h.e_shoff + std::uint64_t{h.e_shnum} * h.e_shentsize > size) {
        return "truncated ELF file: the section headers end at byte " +
               std::to_string(h.e_shoff + std::uint64_t{h.e_shnum} * h.e_shentsize) +
               ", the file has " + std::to_string(size);
    }
    for (int i = 0; i < h.e_phnum; ++i) {
        Elf64_Phdr ph{};
        if (!read_at(fd, &ph, sizeof ph, h.e_phoff + std::uint64_t(i) * sizeof ph)) {
            return "truncated ELF file: cannot read program header " + std::to_string(i);
        }
        if (ph.p_type == PT_LOAD && ph.p_offset + ph.p_filesz > size) {
            return "truncated ELF file: segment " + std::to_string(i) + " ends at byte " +
                   std::to_string(ph.p_offset + ph.p_filesz) + ", the file has " +
                   std::to_string(size);
        }
    }
    return "";
}

// ---- the verdict cache ------------------------------------------------------------------------

struct FileKey
{
    std::uint64_t size = 0, mtime_ns = 0, inode = 0;
    bool operator==(const FileKey&) const = default;
};

std::optional<FileKey> key_of(const fs::path& path)
{
    struct stat st
    {
    };
    if (::stat(path.c_str(), &st) != 0) {
        return std::nullopt;
    }
    return FileKey{static_cast<std::uint64_t>(st.st_size),
                   static_cast<std::uint64_t>(st.st_mtim.tv_sec) * 1000000000ull +
                       static_cast<std::uint64_t>(st.st_mtim.tv_nsec),
                   static_cast<std::uint64_t>(st.st_ino)};
}

fs::path cache_file()
{
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        return fs::path(xdg) / "meshdiff" / "plugin-preflight-v1.tsv";
    }
    if (const char* home = std::getenv("HOME"); home && *home) {
        return fs::path(home) / ".cache" / "meshdiff" / "plugin-preflight-v1.tsv";
    }
    return {};
}

struct Verdict
{
    FileKey key;
    std::string problem;  // "" = loads fine
};

// One line per file: size, mtime_ns, inode, path, problem ("-" for none), tab-separated; a
// path with a tab or newline is not cached.
std::map<std::string, Verdict> read_cache(const fs::path& file)
{
    std::map<std::string, Verdict> out;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string part;
        while (std::getline(ss, part, '\t')) {
            f.push_back(part);
        }
        if (f.size() != 5) {
            continue;
        }
        try {
            out[f[3]] = {{std::stoull(f[0]), std::stoull(f[1]), std::stoull(f[2])},
                         f[4] == "-" ? "" : f[4]};
        } catch (const std::exception&) {
        }
    }
    return out;
}

void write_cache(const fs::path& file, const std::map<std::string, Verdict>& entries)
{
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    std::string text;
    for (const auto& [path, v] : entries) {
        text += std::to_string(v.key.size) + "\t" + std::to_string(v.key.mtime_ns) + "\t" +
                std::to_string(v.key.inode) + "\t" + path + "\t" +
                (v.problem.empty() ? "-" : v.problem) + "\n";
    }
    // Temporary file and rename: a concurrent reader sees the old or the new cache, never half.
    std::string tmp = file.string() + ".tmpXXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) {
        return;  // unwritable: the next process pre-flights again
    }
    const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::fchmod(fd, 0644);
    if (::close(fd) != 0 || !ok || ::rename(tmp.c_str(), file.c_str()) != 0) {
        ::unlink(tmp.c_str());
    }
}

// ---- the child --------------------------------------------------------------------------------

constexpr int child_ok = 0;
constexpr int child_no_dlopen = 120;  // the parent's own dlopen then reports dlerror()

[[noreturn]] void run_child(const fs::path& path)
{
    // A crash must end the child by its signal, not run a handler the parent installed (a
    // sanitizer's or a crash reporter's would report it as an exit status, or hang).
    for (const int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTERM, SIGINT}) {
        ::signal(sig, SIG_DFL);
    }
    void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        ::_exit(child_no_dlopen);
    }
    const auto* stamp = static_cast<const AbiStamp*>(::dlsym(h, "meshdiff_abi_v1"));
    auto* const* entry = static_cast<RegisterFunction* const*>(::dlsym(h, "meshdiff_register_v1"));
    const AbiStamp& core = core_abi_stamp();
    if (stamp && entry && *entry && stamp->api_version == core.api_version &&
        stamp->scalar_bytes == core.scalar_bytes &&
        std::strncmp(stamp->compiler, core.compiler, sizeof core.compiler) == 0 &&
        std::strncmp(stamp->build_type, core.build_type, sizeof core.build_type) == 0) {
        try {
            Registrar r;
            (*entry)(r);
        } catch (...) {
            // the parent reports what it throws
        }
    }
    ::_exit(child_ok);
}

double time_limit_s()
{
    if (const char* env = std::getenv("MESHDIFF_PREFLIGHT_TIMEOUT_S")) {
        const double t = std::atof(env);
        if (t > 0) {
            return t;
        }
    }
    return 10;
}

std::string run_preflight(const fs::path& path)
{
    const pid_t pid = ::fork();
    if (pid < 0) {
        return "";  // no child: load in-process, as before the pre-flight existed
    }
    if (pid == 0) {
        run_child(path);
    }
    const auto start = std::chrono::steady_clock::now();
    const double limit = time_limit_s();
    int status = 0;
    while (true) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) {
            break;
        }
        if (r < 0 && errno != EINTR) {
            return "";
        }
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            limit) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            char s[32];
            std::snprintf(s, sizeof s, "%g", limit);
            return std::string("hung while loading in a pre-flight process (stopped after ") + s +
                   " s); skipped";
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char* name = sigabbrev_np(sig);
        return std::string("crashed while loading in a pre-flight process (SIG") +
               (name ? name : std::to_string(sig).c_str()) + ", " + strsignal(sig) + "); skipped";
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) != child_ok &&
        WEXITSTATUS(status) != child_no_dlopen) {
        return "ended the process while loading (exit status " +
               std::to_string(WEXITSTATUS(status)) + ", in a pre-flight process); skipped";
    }
    return "";
}

bool bundled(const fs::path& path)
{
    // The folder next to the executable holds the plugins built and tested with it.
    static const fs::path dir = [] {
        std::error_code ec;
        const fs::path exe = boost::dll::program_location(ec);
        return ec ? fs::path()
                  : fs::weakly_canonical(exe.parent_path() / ".." / "lib" / "meshdiff" / "plugins",
                                         ec);
    }();
    std::error_code ec;
    return !dir.empty() && fs::weakly_canonical(path, ec).parent_path() == dir;
}

std::mutex cache_mutex;

}  // namespace

std::string elf_problem(const fs::path& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        return std::string("cannot open: ") + std::strerror(errno);
    }
    struct stat st
    {
    };
    std::string why;
    if (::fstat(fd, &st) != 0) {
        why = std::string("cannot read: ") + std::strerror(errno);
    } else if (!S_ISREG(st.st_mode)) {
        why = "not a regular file";
    } else {
        why = elf_problem_of(fd, static_cast<std::uint64_t>(st.st_size));
    }
    ::close(fd);
    return why;
}

std::string preflight_problem(const fs::path& path)
{
    if (bundled(path)) {
        return "";
    }
    std::error_code ec;
    const std::string name = fs::weakly_canonical(fs::absolute(path), ec).string();
    const auto key = key_of(path);
    const fs::path file = cache_file();
    const bool cacheable =
        key && !file.empty() && name.find_first_of("\t\n\r") == std::string::npos;
    std::lock_guard lock(cache_mutex);
    std::map<std::string, Verdict> cache;
    if (cacheable) {
        cache = read_cache(file);
        const auto it = cache.find(name);
        if (it != cache.end() && it->second.key == *key) {
            return it->second.problem;
        }
    }
    const std::string problem = run_preflight(path);
    if (cacheable) {
        cache[name] = {*key, problem};
        write_cache(file, cache);
    }
    return problem;
}

}  // namespace meshdiff::detail
