// SPDX-License-Identifier: MIT
#include "meshdiff/output_files.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "meshdiff/byte_sink.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"

namespace meshdiff {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e)
{
    return std::strerror(e);
}

// ---- temporary files a signal handler can remove ------------------------------------------
//
// A fixed table of NUL-terminated paths: the handler may only read memory and call unlink, so
// no allocation, no lock. A slot is claimed by CAS on `state`, filled, then published.

constexpr int slot_count = 1024;
constexpr std::size_t slot_bytes = 4096;
struct TempSlot
{
    std::atomic<int> state{0};  // 0 free, 1 being filled or emptied, 2 holds a path
    char path[slot_bytes]{};
};
// constinit: zero in .bss, never touched until used; a dynamic initialiser wrote all 4 MB at
// every start (about 10 ms of page faults on this project's VM).
constinit TempSlot temp_slots[slot_count]{};

int track_temp(const std::string& path)
{
    if (path.size() >= slot_bytes) {
        return -1;
    }
    for (int i = 0; i < slot_count; ++i) {
        int expected = 0;
        if (temp_slots[i].state.compare_exchange_strong(expected, 1)) {
            std::memcpy(temp_slots[i].path, path.c_str(), path.size() + 1);
            temp_slots[i].state.store(2);
            return i;
        }
    }
    return -1;  // more than 1024 at once: still removed on error, only not on a signal
}

void untrack_temp(int slot)
{
    if (slot >= 0) {
        temp_slots[slot].state.store(0);
    }
}

extern "C" void remove_temps_and_reraise(int sig)
{
    for (auto& s : temp_slots) {
        if (s.state.load() == 2) {
            ::unlink(s.path);
        }
    }
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

// ---- where a path really points ---------------------------------------------------------------

//! The file a write to `path` reaches: symlinks followed to their target, also when the target
//! does not exist yet (a dangling link is written through, as `>` in a shell does).
fs::path resolve_links(const fs::path& path)
{
    fs::path p = path;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        const auto st = fs::symlink_status(p, ec);
        if (ec || st.type() != fs::file_type::symlink) {
            return p;
        }
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) {
            return p;
        }
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    throw IOError(path.string() + ": too many levels of symbolic links");
}

std::string kind_of(mode_t mode)
{
    if (S_ISDIR(mode)) {
        return "a folder";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    return "not a regular file";
}

mode_t new_file_mode()
{
    // The mode a plain open(O_CREAT, 0666) would give; mkstemp makes 0600.
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("Umask:", 0) == 0) {
            return 0666 & ~static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
        }
    }
    return 0644;
}

void write_all(int fd, std::string_view bytes, const std::string& name)
{
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            throw IOError(name + ": cannot write: " + errno_text(errno));
        }
        done += static_cast<std::size_t>(n);
    }
}

//! Writes `bytes` into an existing character device (or standard output) in place.
void write_in_place(const fs::path& target, const std::string& shown, std::string_view bytes)
{
    if (shown == "-") {
        write_all(STDOUT_FILENO, bytes, "standard output");
        return;
    }
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        throw IOError(shown + ": cannot open for writing: " + errno_text(errno));
    }
    try {
        write_all(fd, bytes, shown);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) {
        throw IOError(shown + ": cannot write: " + errno_text(errno));
    }
}

// ---- the active batch -------------------------------------------------------------------------

}  // namespace

struct PendingOutput
{
    std::string shown;  // the name the user gave
    fs::path temp;      // empty: written in place at commit (device, stdout)
    fs::path target;
    std::string bytes;  // for in-place outputs only
    int slot = -1;
};

namespace {

using Pending = PendingOutput;

// The batch this thread writes into (its own, or one it joined): null writes at once.
thread_local OutputBatch* current_batch = nullptr;

void discard(std::vector<Pending>& items)
{
    for (auto& p : items) {
        if (!p.temp.empty()) {
            ::unlink(p.temp.c_str());
            untrack_temp(p.slot);
        }
    }
    items.clear();
}

//! Buffers appends into writes of 1 MiB to a file descriptor.
class FdSink final : public ByteSink
{
public:
    FdSink(int fd, const std::string& shown) : fd_(fd), shown_(shown) { buffer_.reserve(size); }
    void append(std::string_view bytes) override
    {
        if (buffer_.size() + bytes.size() > size) {
            flush();
            if (bytes.size() >= size) {
                write_all(fd_, bytes, shown_);
                return;
            }
        }
        buffer_.append(bytes);
    }
    void flush()
    {
        write_all(fd_, buffer_, shown_);
        buffer_.clear();
    }

private:
    static constexpr std::size_t size = std::size_t{1} << 20;
    int fd_;
    const std::string& shown_;
    std::string buffer_;
};

//! `produce`'s bytes into `out`, through gzip when `gz`.
void produce_into(ByteSink& out, const std::function<void(ByteSink&)>& produce, bool gz)
{
    if (!gz) {
        produce(out);
        return;
    }
    GzipSink zipped(out);
    produce(zipped);
    zipped.finish();
}

//! A temporary file beside `target` with the bytes `produce` makes (gzipped when `gz`), tracked
//! for the signal handler.
Pending write_temporary(const fs::path& target, const std::string& shown,
                        const std::function<void(ByteSink&)>& produce, bool gz)
{
    std::string pattern = target.string() + ".tmpXXXXXX";
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        throw IOError(shown + ": cannot create a file in " +
                      (target.has_parent_path() ? target.parent_path().string() : ".") + ": " +
                      errno_text(errno));
    }
    Pending p{shown, pattern, target, {}, track_temp(pattern)};
    struct stat old
    {
    };
    const mode_t mode = ::stat(target.c_str(), &old) == 0 ? (old.st_mode & 07777) : new_file_mode();
    try {
        if (::fchmod(fd, mode) != 0) {
            throw IOError(shown + ": cannot set the mode: " + errno_text(errno));
        }
        FdSink file(fd, shown);
        produce_into(file, produce, gz);
        file.flush();
    } catch (...) {
        ::close(fd);
        std::vector<Pending> one{p};
        discard(one);
        throw;
    }
    if (::close(fd) != 0) {
        const int e = errno;
        std::vector<Pending> one{p};
        discard(one);
        throw IOError(shown + ": cannot write: " + errno_text(e));
    }
    return p;
}

void rename_into_place(Pending& p)
{
    if (::rename(p.temp.c_str(), p.target.c_str()) != 0) {
        const int e = errno;  // before the cleanup, which may set errno itself
        ::unlink(p.temp.c_str());
        untrack_temp(p.slot);
        p.temp.clear();
        throw IOError(p.shown + ": cannot replace: " + errno_text(e));
    }
    untrack_temp(p.slot);
    p.temp.clear();
}

struct Stat
{
    dev_t dev;
    ino_t ino;
    mode_t mode;
};

std::optional<Stat> stat_of(const fs::path& p)
{
    struct stat st
    {
    };
    if (::stat(p.c_str(), &st) != 0) {
        return std::nullopt;
    }
    return Stat{st.st_dev, st.st_ino, st.st_mode};
}

fs::path folder_of(const fs::path& p)
{
    return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

}  // namespace

std::string escape_control(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (u < 0x20 || u == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else {
            out += c;
        }
    }
    return out;
}

void write_file_atomic(const fs::path& path, std::string_view bytes)
{
    write_file_atomic(path, [bytes](ByteSink& out) { out.append(bytes); });
}

void write_file_atomic(const fs::path& path, const std::function<void(ByteSink&)>& produce)
{
    const std::string shown = path.string();
    if (shown.empty()) {
        throw IOError("an output has an empty file name");
    }
    std::string ext = path.extension().string();
    for (auto& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    const bool gz = shown != "-" && ext == ".gz";
    const fs::path target = shown == "-" ? path : resolve_links(path);
    const auto st = shown == "-" ? std::nullopt : stat_of(target);
    const bool in_place = shown == "-" || (st && S_ISCHR(st->mode));
    if (st && !in_place && !S_ISREG(st->mode)) {
        throw IOError(shown + ": is " + kind_of(st->mode) + ", not a regular file; not replaced");
    }
    if (in_place) {
        // Standard output and devices get the bytes whole, at the end (or at the batch's
        // commit): what a failed run wrote there could not be taken back.
        StringSink bytes;
        produce_into(bytes, produce, gz);
        if (current_batch) {
            current_batch->add({shown, {}, target, std::move(bytes.text), -1});
            return;
        }
        write_in_place(target, shown, bytes.text);
        return;
    }
    // The write itself runs outside the batch's lock: threads that joined it write at once.
    Pending p = write_temporary(target, shown, produce, gz);
    if (current_batch) {
        try {
            current_batch->add(std::move(p));
        } catch (...) {
            std::vector<Pending> one{p};
            discard(one);
            throw;
        }
        return;
    }
    rename_into_place(p);
}

struct OutputBatch::Items
{
    std::mutex mutex;
    std::vector<Pending> pending;
};

OutputBatch::OutputBatch() : items_(std::make_unique<Items>()), outer_(current_batch)
{
    current_batch = this;
}

OutputBatch::~OutputBatch()
{
    std::lock_guard lock(items_->mutex);
    discard(items_->pending);
    current_batch = outer_;
}

void OutputBatch::add(PendingOutput&& p)
{
    std::lock_guard lock(items_->mutex);
    items_->pending.push_back(std::move(p));
}

void OutputBatch::commit()
{
    std::lock_guard lock(items_->mutex);
    std::vector<Pending> items = std::move(items_->pending);
    items_->pending.clear();
    // Standard output and devices first: they are what fails in practice (/dev/full, a closed
    // pipe), and what they were given cannot be taken back; when one fails, no file has been
    // renamed yet and the temporary files go. Then the renames, which fail only when a folder
    // went away under the run.
    for (auto& p : items) {
        if (p.temp.empty() && !p.bytes.empty()) {
            try {
                write_in_place(p.target, p.shown, p.bytes);
            } catch (...) {
                discard(items);
                throw;
            }
        }
    }
    for (auto& p : items) {
        if (!p.temp.empty()) {
            try {
                rename_into_place(p);
            } catch (...) {
                discard(items);
                throw;
            }
        }
    }
}

OutputBatch::Join::Join(OutputBatch* batch) : outer_(current_batch)
{
    current_batch = batch;
}

OutputBatch::Join::~Join()
{
    current_batch = outer_;
}

OutputBatch* OutputBatch::current()
{
    return current_batch;
}

void remove_temporary_outputs_on_signals()
{
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old
        {
        };
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
            struct sigaction sa
            {
            };
            sa.sa_handler = remove_temps_and_reraise;
            sigemptyset(&sa.sa_mask);
            ::sigaction(sig, &sa, nullptr);
        }
    }
}

void check_outputs(const std::vector<InputSource>& inputs, const std::vector<OutputTarget>& outputs)
{
    struct Seen
    {
        const OutputTarget* out;
        fs::path resolved;
        std::optional<Stat> st;
    };
    std::vector<Seen> seen;
    for (const OutputTarget& o : outputs) {
        const std::string name = o.option + " " + escape_control(o.path);
        if (o.path.empty()) {
            throw ParamError(o.option + ": the file name is empty");
        }
        if (o.path == "-") {
            if (!o.allow_stdout) {
                throw ParamError(o.option + " cannot be '-' (standard output)");
            }
            for (const Seen& s : seen) {
                if (s.out->path == "-") {
                    throw ParamError(o.option + " and " + s.out->option +
                                     " both write to standard output");
                }
            }
            seen.push_back({&o, {}, std::nullopt});
            continue;
        }
        const fs::path target = resolve_links(o.path);
        const auto st = stat_of(target);
        const fs::path folder = o.folder && st ? target : folder_of(target);
        if (o.folder) {
            if (st && !S_ISDIR(st->mode)) {
                throw ParamError(name + ": is " + kind_of(st->mode) + ", not a folder");
            }
        } else if (st && S_ISDIR(st->mode)) {
            throw ParamError(name + ": is a folder; give a file name");
        } else if (st && !S_ISREG(st->mode) && !S_ISCHR(st->mode)) {
            throw ParamError(name + ": is " + kind_of(st->mode) +
                             "; outputs are regular files "
                             "or character devices");
        }
        const bool device = st && S_ISCHR(st->mode);
        if (!device) {
            const auto fst = stat_of(folder);
            if (!fst) {
                throw ParamError(name + ": the folder " + escape_control(folder.string()) +
                                 " does not exist");
            }
            if (!S_ISDIR(fst->mode)) {
                throw ParamError(name + ": " + escape_control(folder.string()) +
                                 " is not a folder");
            }
            if (::access(folder.c_str(), W_OK | X_OK) != 0) {
                throw ParamError(name + ": cannot write in " + escape_control(folder.string()) +
                                 ": " + errno_text(errno));
            }
        } else if (::access(target.c_str(), W_OK) != 0) {
            throw ParamError(name + ": cannot write: " + errno_text(errno));
        }
        for (const InputSource& in : inputs) {
            if (is_uri(in.path)) {
                continue;
            }
            const auto ist = stat_of(in.path);
            if (st && ist && ist->dev == st->dev && ist->ino == st->ino) {
                throw ParamError(name + " is the input " + in.role + " (" +
                                 escape_control(in.path) + "); an output never replaces an input");
            }
        }
        std::error_code ec;
        const fs::path canonical = fs::weakly_canonical(fs::absolute(target), ec);
        for (const Seen& s : seen) {
            const bool same_inode =
                st && s.st && st->dev == s.st->dev && st->ino == s.st->ino && !device;
            if (same_inode || (!ec && !device && canonical == s.resolved)) {
                throw ParamError(name + " and " + s.out->option + " " +
                                 escape_control(s.out->path) + " are the same file");
            }
        }
        seen.push_back({&o, ec ? fs::path() : canonical, st});
    }
}

}  // namespace meshdiff
