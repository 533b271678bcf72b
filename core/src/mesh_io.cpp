// SPDX-License-Identifier: MIT
#include "meshdiff/mesh_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <optional>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include "meshdiff/byte_sink.h"
#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff {

namespace fs = std::filesystem;

namespace {

//! \brief A regular file mapped read-only, or nothing (then the caller reads it).
//!
//! Loading a 1M-face PLY into a std::string wrote 25 MB of fresh anonymous memory, and every
//! fresh MB costs ~2 ms of page clearing on the VMs this runs on; the mapping reads the page
//! cache in place (populated in one call).
class MappedFile
{
public:
    explicit MappedFile(const fs::path& path)
    {
        // O_NONBLOCK: opening a FIFO must not wait for a writer (read_file then refuses it).
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
        if (fd < 0) {
            return;
        }
        struct stat st
        {
        };
        // A size that is a whole number of pages is read instead: then the mapping ends exactly
        // at the data, while otherwise the kernel zero-fills the last page past the end, as the
        // NUL after a std::string's data (no reader relies on it, but nothing can fault there).
        const long page = ::sysconf(_SC_PAGESIZE);
        if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0 && page > 0 &&
            st.st_size % page != 0 && std::uint64_t(st.st_size) <= max_input_bytes()) {
            void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                             MAP_PRIVATE | MAP_POPULATE, fd, 0);
            if (p != MAP_FAILED) {
                data_ = p;
                size_ = static_cast<std::size_t>(st.st_size);
            }
        }
        ::close(fd);
    }
    ~MappedFile()
    {
        if (data_) {
            ::munmap(data_, size_);
        }
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    bool mapped() const { return data_ != nullptr; }
    std::string_view view() const { return {static_cast<const char*>(data_), size_}; }

private:
    void* data_ = nullptr;
    std::size_t size_ = 0;
};

bool ends_with_gz(const fs::path& p)
{
    std::string ext = p.extension().string();
    for (auto& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext == ".gz";
}

// "%41" -> "A" in URI query values.
std::string percent_decode(std::string_view s)
{
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() &&
            std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += s[i] == '+' ? ' ' : s[i];
        }
    }
    return out;
}

}  // namespace

namespace {

std::string file_kind(mode_t mode)
{
    if (S_ISFIFO(mode)) {
        return "a FIFO";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a regular file";
}

std::string limit_text()
{
    return std::to_string(max_input_bytes()) + " bytes (--max-input-bytes)";
}

}  // namespace

namespace {

constexpr std::size_t head_bytes = std::size_t{1} << 16;  // what Reader::check_head is shown

//! The gzip trailer's ISIZE (the inflated size mod 2^32) of a gzip stream ending in `tail`.
std::optional<std::uint32_t> gzip_isize(std::string_view start, std::string_view tail)
{
    if (start.size() < 2 || tail.size() < 4 || static_cast<unsigned char>(start[0]) != 0x1f ||
        static_cast<unsigned char>(start[1]) != 0x8b) {
        return std::nullopt;
    }
    const auto* t = reinterpret_cast<const unsigned char*>(tail.data() + tail.size() - 4);
    return t[0] | (t[1] << 8) | (t[2] << 16) | (std::uint32_t{t[3]} << 24);
}

//! \brief Inflates gzip (or zlib) data arriving in pieces (`next_piece` gives an empty view at
//! the end), so a compressed file is never whole in memory. Once the first 64 KiB are out and
//! more follows, `on_head` sees them (the reader's check_head) before anything else is inflated
//! or allocated. `compressed` is the input's size, `isize` its trailer's size hint.
std::string inflate_pieces(std::string_view source, std::uint64_t compressed,
                           std::optional<std::uint32_t> isize,
                           const std::function<std::string_view()>& next_piece,
                           const std::function<void(std::string_view, std::uint64_t)>& on_head)
{
    z_stream zs{};
    // 15 + 32: auto-detect gzip or zlib headers.
    if (inflateInit2(&zs, 15 + 32) != Z_OK) {
        throw IOError(std::string(source) + ": cannot initialise zlib");
    }
    struct End
    {
        z_stream* zs;
        ~End() { inflateEnd(zs); }
    } end{&zs};
    // Deflate's best ratio is about 1032:1, so a stream claiming more is corrupt or hostile; and
    // whatever the ratio, no input inflates past max_input_bytes() (a 2 MB file of zeros reached
    // 2 GiB under the ratio cap alone).
    const std::uint64_t ratio_cap = compressed * 1032 + head_bytes;
    const std::size_t cap = std::min<std::uint64_t>(ratio_cap, max_input_bytes());
    // A gzip member ends with its size mod 2^32 (ISIZE): grow to that size (+1, so the call that
    // reads the trailer still has room) once the head has passed, so a single-member file under
    // 4 GiB is inflated without the doubling copies (a 2 GiB stream peaked at 4.6 GB with them).
    // Only a hint: a wrong or multi-member value just means growing as before.
    std::size_t full = std::max<std::uint64_t>(compressed * 4, head_bytes);
    if (isize) {
        // The true size is ISIZE + k·2^32 (and a concatenated file's last member is part of
        // the whole), so an ISIZE above the limit means the whole is: refused before inflating.
        if (*isize > max_input_bytes()) {
            throw IOError(std::string(source) + ": gzip data inflates to " +
                          std::to_string(*isize) + " bytes or more, above the limit of " +
                          limit_text());
        }
        full = std::max<std::size_t>(full, std::size_t{*isize} + 1);
    }
    bool head_seen = !on_head;
    std::string out;
    auto grow = [&](std::size_t size, std::size_t produced) {
        try {
            out.resize(std::min(cap, size));
        } catch (const std::bad_alloc&) {
            throw IOError(std::string(source) + ": out of memory inflating gzip data at byte " +
                          std::to_string(produced));
        }
    };
    // Until the head has passed, only the head: a bomb is refused before its size is allocated.
    grow(head_seen ? full : head_bytes, 0);
    std::uint64_t consumed = 0;
    std::size_t produced = 0;
    bool input_done = false;
    auto refill = [&] {
        if (zs.avail_in == 0 && !input_done) {
            const std::string_view piece = next_piece();
            input_done = piece.empty();
            zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(piece.data()));
            zs.avail_in = static_cast<uInt>(piece.size());
        }
    };
    while (true) {
        refill();
        if (produced == out.size()) {
            if (out.size() >= cap) {
                throw IOError(std::string(source) +
                              (cap == ratio_cap
                                   ? ": gzip data inflates beyond 1032:1; corrupt"
                                   : ": gzip data inflates beyond byte " + std::to_string(cap) +
                                         ", the limit of " + limit_text()));
            }
            grow(head_seen ? std::max(full, out.size() * 2) : head_bytes, produced);
        }
        const std::size_t room = out.size() - produced;
        const auto out_chunk = static_cast<uInt>(std::min<std::size_t>(room, 1u << 30));
        const uInt in_before = zs.avail_in;
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
        zs.avail_out = out_chunk;
        const int rc = inflate(&zs, Z_NO_FLUSH);
        consumed += in_before - zs.avail_in;
        produced += out_chunk - zs.avail_out;
        if (rc == Z_STREAM_END) {
            // Concatenated gzip members are valid gzip: continue with the next one.
            refill();
            if (zs.avail_in > 0 && inflateReset(&zs) == Z_OK) {
                continue;
            }
            break;
        }
        if (rc != Z_OK && rc != Z_BUF_ERROR) {
            const std::string why = zs.msg ? zs.msg : "corrupt data";
            throw IOError(std::string(source) + ": corrupt gzip data at byte " +
                          std::to_string(consumed) + " (" + why + ")");
        }
        if (rc == Z_BUF_ERROR && zs.avail_in == 0 && input_done && zs.avail_out != 0) {
            throw IOError(std::string(source) + ": truncated gzip data: ends at byte " +
                          std::to_string(consumed));
        }
        if (!head_seen && produced == head_bytes) {
            head_seen = true;
            on_head(std::string_view(out.data(), produced), isize ? *isize : compressed * 4);
        }
    }
    out.resize(produced);
    return out;
}

//! read_file, with `on_head` for a `.gz` file's first 64 KiB (see inflate_pieces).
std::string read_file_checked(const fs::path& path,
                              const std::function<void(std::string_view, std::uint64_t)>& on_head)
{
    const std::string name = path.string();
    // O_NONBLOCK: a FIFO with no writer would otherwise block here forever. Only regular files
    // are read: /dev/zero (or a link to it) has no end, and a FIFO no size to check.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        throw IOError(name + ": cannot open: " + std::strerror(errno));
    }
    struct Closer
    {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st
    {
    };
    if (::fstat(fd, &st) != 0) {
        throw IOError(name + ": cannot read: " + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) {
        throw IOError(name + ": is a folder, not a mesh file");
    }
    if (!S_ISREG(st.st_mode)) {
        throw IOError(name + ": is " + file_kind(st.st_mode) + ", not a regular file");
    }
    if (std::uint64_t(st.st_size) > max_input_bytes()) {
        throw IOError(name + ": " + std::to_string(st.st_size) + " bytes, above the limit of " +
                      limit_text());
    }
    // Up to `n` bytes at the current offset (fewer only at the end: the file shrank).
    auto read_some = [&](char* into, std::size_t n) {
        std::size_t got = 0;
        while (got < n) {
            const ssize_t r = ::read(fd, into + got, n - got);
            if (r < 0 && errno == EINTR) {
                continue;
            }
            if (r < 0) {
                throw IOError(name + ": read error: " + std::strerror(errno));
            }
            if (r == 0) {
                break;
            }
            got += static_cast<std::size_t>(r);
        }
        return got;
    };
    if (ends_with_gz(path)) {
        // Streamed from the file into zlib in 1 MiB pieces: the compressed bytes are never
        // whole in memory, and the head is checked before the rest is read.
        char start[2] = {0, 0}, tail[4] = {0, 0, 0, 0};
        std::optional<std::uint32_t> isize;
        if (st.st_size >= 18 && ::pread(fd, start, 2, 0) == 2 &&
            ::pread(fd, tail, 4, st.st_size - 4) == 4) {
            isize = gzip_isize(std::string_view(start, 2), std::string_view(tail, 4));
        }
        std::string piece(std::min<std::uint64_t>(st.st_size, std::uint64_t{1} << 20) + 1, '\0');
        return inflate_pieces(
            name, static_cast<std::uint64_t>(st.st_size), isize,
            [&] { return std::string_view(piece.data(), read_some(piece.data(), piece.size())); },
            on_head);
    }
    std::string data;
    try {
        data.resize(static_cast<std::size_t>(st.st_size));
    } catch (const std::bad_alloc&) {
        throw IOError(name + ": out of memory reading " + std::to_string(st.st_size) + " bytes");
    }
    // The file may have shrunk while being read: parse what is there.
    data.resize(read_some(data.data(), data.size()));
    return data;
}

}  // namespace

std::string read_file(const fs::path& path)
{
    return read_file_checked(path, {});
}

std::string gunzip(std::string_view data, std::string_view source)
{
    std::size_t at = 0;
    return inflate_pieces(source, data.size(),
                          data.size() >= 18 ? gzip_isize(data, data) : std::nullopt,
                          [&] {
                              // Pieces of at most 1 GiB: zlib counts its input in 32 bits.
                              const std::string_view piece = data.substr(at, std::size_t{1} << 30);
                              at += piece.size();
                              return piece;
                          },
                          {});
}

std::string gzip(std::string_view data)
{
    StringSink out;
    GzipSink gz(out);
    gz.append(data);
    gz.finish();
    return std::move(out.text);
}

bool is_uri(std::string_view s)
{
    const auto colon = s.find(':');
    if (colon == std::string_view::npos || colon < 2) {
        return false;
    }
    for (std::size_t i = 0; i < colon; ++i) {
        if (!std::isalpha(static_cast<unsigned char>(s[i]))) {
            return false;
        }
    }
    return true;
}

namespace {

//! The reader's parameters for `source`: `overrides`, then the query of a URI
//! ("gen:torus?minor=0.2").
ParamSet reader_params(const ComponentInfo& info, const std::string& source,
                       const ParamOverrides& overrides, bool uri)
{
    ParamSet params = Registry::params_for(info, overrides);
    const auto q = source.find('?');
    if (!uri || q == std::string::npos) {
        return params;
    }
    std::string_view rest = std::string_view(source).substr(q + 1);
    while (!rest.empty()) {
        const auto amp = rest.find('&');
        const auto kv = rest.substr(0, amp);
        const auto eq = kv.find('=');
        if (eq == std::string_view::npos || eq == 0) {
            throw ParamError(source + ": expected key=value in the query, found '" +
                             std::string(kv) + "'");
        }
        try {
            params.set_text(kv.substr(0, eq), percent_decode(kv.substr(eq + 1)));
        } catch (const ParamError& e) {
            throw ParamError(source + ": " + e.what());
        }
        rest = amp == std::string_view::npos ? std::string_view{} : rest.substr(amp + 1);
    }
    return params;
}

//! Up to `limit` bytes from the start of a regular file (inflated for `.gz`) and the file's
//! whole size (for `.gz` the inflated size its trailer gives, mod 2^32, but at least the
//! compressed size). Nothing when the file cannot be opened: load_mesh reports that.
std::optional<std::pair<std::string, std::uint64_t>> file_head(const fs::path& path,
                                                               std::size_t limit)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        return std::nullopt;
    }
    struct Closer
    {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st
    {
    };
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        return std::nullopt;
    }
    const bool gz = ends_with_gz(path);
    std::string raw(std::min<std::uint64_t>(st.st_size, gz ? limit / 4 + 4096 : limit), '\0');
    const ssize_t n = ::pread(fd, raw.data(), raw.size(), 0);
    if (n < 0) {
        return std::nullopt;
    }
    raw.resize(static_cast<std::size_t>(n));
    std::uint64_t total = static_cast<std::uint64_t>(st.st_size);
    if (!gz) {
        return std::pair{std::move(raw), total};
    }
    unsigned char trailer[4];
    if (st.st_size >= 18 && ::pread(fd, trailer, 4, st.st_size - 4) == 4) {
        const std::uint64_t isize =
            trailer[0] | (trailer[1] << 8) | (trailer[2] << 16) | (std::uint64_t{trailer[3]} << 24);
        total = std::max(total, isize);
    }
    // As much of the start as the first bytes inflate to; a corrupt stream gives what it gave.
    std::string head(limit, '\0');
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) {
        return std::nullopt;
    }
    zs.next_in = reinterpret_cast<Bytef*>(raw.data());
    zs.avail_in = static_cast<uInt>(raw.size());
    zs.next_out = reinterpret_cast<Bytef*>(head.data());
    zs.avail_out = static_cast<uInt>(head.size());
    (void)inflate(&zs, Z_SYNC_FLUSH);
    head.resize(head.size() - zs.avail_out);
    inflateEnd(&zs);
    return std::pair{std::move(head), total};
}

}  // namespace

MeshCounts peek_mesh_counts(Registry& registry, std::string_view path_or_uri,
                            const ParamOverrides& overrides)
{
    const std::string source(path_or_uri);
    const ComponentInfo& info = registry.reader_for(source);
    const bool uri = is_uri(source) && !info.schemes.empty();
    const ParamSet params = reader_params(info, source, overrides, uri);
    std::string head;
    std::uint64_t total = 0;
    if (!uri) {
        auto h = file_head(fs::path(source), std::size_t{64} << 10);
        if (!h) {
            return {};
        }
        head = std::move(h->first);
        total = h->second;
    }
    std::optional<MeshCounts> counts;
    try {
        counts = registry.reader(info).counts(ReadInput{source, head, 1}, total, params);
    } catch (...) {
        // counts() must not throw; one that does gives no count, and read() says what is wrong.
    }
    if (counts && std::isfinite(counts->faces) && counts->faces >= 0 &&
        std::isfinite(counts->vertices) && counts->vertices >= 0) {
        return *counts;
    }
    // 20 bytes per triangle: about the densest a mesh file gets (binary PLY has 19: 13 for an
    // index triple, 6 for half a vertex), so the count is rather too high than too low.
    const double faces = static_cast<double>(total) / 20;
    return {.vertices = faces / 2, .faces = faces, .exact = false};
}

TriangleMesh load_mesh(Registry& registry, std::string_view path_or_uri,
                       const ParamOverrides& overrides, Progress& progress, int threads)
{
    const std::string source(path_or_uri);
    const ComponentInfo& info = registry.reader_for(source);
    // The reader's stages nest inside this one (the inflating and the index checks report
    // nothing of their own).
    const std::string stage =
        "loading " + (is_uri(source) ? source : fs::path(source).filename().string());
    progress.check(0.0, stage);
    std::string bytes;
    const bool uri = is_uri(source) && !info.schemes.empty();
    const ParamSet params = reader_params(info, source, overrides, uri);
    std::unique_ptr<MappedFile> mapped;
    std::string_view view;
    if (!uri) {
        const fs::path path(source);
        if (!ends_with_gz(path)) {
            mapped = std::make_unique<MappedFile>(path);
        }
        if (mapped && mapped->mapped()) {
            view = mapped->view();
        } else {
            // Compressed, empty or not mappable: read whole; a `.gz` file's reader sees its head
            // first, so a bomb or a file of another format stops there.
            bytes = read_file_checked(path, [&](std::string_view head, std::uint64_t total) {
                Registry::invoke(info, [&] {
                    registry.reader(info).check_head(ReadInput{source, head, threads}, total,
                                                     params);
                });
            });
            view = bytes;
        }
    }
    TriangleMesh mesh = Registry::invoke(info, [&] {
        try {
            return registry.reader(info).read(ReadInput{source, view, threads}, params, progress);
        } catch (const std::bad_alloc&) {
            // Named here: the registry's tag alone would say "reader.off: out of memory".
            throw IOError(source + ": out of memory while " + (uri ? "generating" : "parsing") +
                          " the mesh (" + std::to_string(view.size()) + " bytes of input)");
        }
    });
    check_mesh(mesh, source);
    progress.check(1.0, stage);
    return mesh;
}

void save_mesh(Registry& registry, const TriangleMesh& mesh, const fs::path& path,
               const ParamOverrides& overrides)
{
    const ComponentInfo& info = registry.writer_for(path.string());
    const ParamSet params = Registry::params_for(info, overrides);
    check_mesh(mesh, path.string(), false);
    // Streamed: the writer's pieces go to the temporary file as they come.
    write_file_atomic(path, [&](ByteSink& out) {
        Registry::invoke(info, [&] { registry.writer(info).write_to(mesh, params, out); });
    });
}

}  // namespace meshdiff
