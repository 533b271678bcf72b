// SPDX-License-Identifier: MIT
#include "meshdiff/mesh_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include "meshdiff/errors.h"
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
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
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
            st.st_size % page != 0) {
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

std::string read_file(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        throw IOError(path.string() + ": is a folder, not a mesh file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw IOError(path.string() + ": cannot open: " + std::strerror(errno));
    }
    std::string data;
    const auto size = fs::file_size(path, ec);
    if (!ec) {
        data.resize(static_cast<std::size_t>(size));
        in.read(data.data(), static_cast<std::streamsize>(size));
        data.resize(static_cast<std::size_t>(in.gcount()));
    } else {
        std::ostringstream ss;
        ss << in.rdbuf();
        data = ss.str();
    }
    if (in.bad()) {
        throw IOError(path.string() + ": read error");
    }
    // Two returns, not `gz ? gunzip(data) : data`: the conditional would copy the whole file.
    if (ends_with_gz(path)) {
        return gunzip(data, path.string());
    }
    return data;
}

std::string gunzip(std::string_view data, std::string_view source)
{
    z_stream zs{};
    // 15 + 32: auto-detect gzip or zlib headers.
    if (inflateInit2(&zs, 15 + 32) != Z_OK) {
        throw IOError(std::string(source) + ": cannot initialise zlib");
    }
    // Deflate's best ratio is about 1032:1, so a stream claiming more is corrupt or hostile.
    const std::size_t cap = data.size() * 1032 + (1u << 16);
    std::string out;
    out.resize(std::min<std::size_t>(cap, std::max<std::size_t>(data.size() * 4, 1u << 16)));
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    std::size_t in_left = data.size();
    std::size_t produced = 0;
    int rc = Z_OK;
    while (true) {
        if (produced == out.size()) {
            if (out.size() >= cap) {
                inflateEnd(&zs);
                throw IOError(std::string(source) + ": gzip data inflates beyond 1032:1; corrupt");
            }
            out.resize(std::min(cap, out.size() * 2));
        }
        const auto in_chunk = static_cast<uInt>(std::min<std::size_t>(in_left, 1u << 30));
        const auto out_chunk =
            static_cast<uInt>(std::min<std::size_t>(out.size() - produced, 1u << 30));
        zs.avail_in = in_chunk;
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
        zs.avail_out = out_chunk;
        rc = inflate(&zs, Z_NO_FLUSH);
        in_left -= in_chunk - zs.avail_in;
        produced += out_chunk - zs.avail_out;
        if (rc == Z_STREAM_END) {
            // Concatenated gzip members are valid gzip: continue with the next one.
            if (in_left > 0 && inflateReset(&zs) == Z_OK) {
                continue;
            }
            break;
        }
        if (rc != Z_OK && rc != Z_BUF_ERROR) {
            const std::string why = zs.msg ? zs.msg : "corrupt data";
            inflateEnd(&zs);
            throw IOError(std::string(source) + ": corrupt gzip data at byte " +
                          std::to_string(data.size() - in_left) + " (" + why + ")");
        }
        if (rc == Z_BUF_ERROR && in_left == 0 && zs.avail_out != 0) {
            inflateEnd(&zs);
            throw IOError(std::string(source) + ": truncated gzip data: ends at byte " +
                          std::to_string(data.size()));
        }
    }
    inflateEnd(&zs);
    out.resize(produced);
    return out;
}

std::string gzip(std::string_view data)
{
    z_stream zs{};
    if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK) {
        throw IOError("cannot initialise zlib");
    }
    std::string out(deflateBound(&zs, static_cast<uLong>(data.size())), '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    zs.avail_in = static_cast<uInt>(data.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    if (rc != Z_STREAM_END) {
        throw IOError("gzip compression failed");
    }
    return out;
}

void write_file_atomic(const fs::path& path, std::string_view bytes)
{
    const std::string compressed = ends_with_gz(path) ? gzip(bytes) : std::string();
    const std::string_view payload = ends_with_gz(path) ? std::string_view(compressed) : bytes;
    std::random_device rd;
    fs::path tmp = path;
    tmp += ".tmp" + std::to_string(rd());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw IOError(path.string() + ": cannot write: " + std::strerror(errno));
        }
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw IOError(path.string() + ": write failed (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw IOError(path.string() + ": cannot replace: " + ec.message());
    }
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

TriangleMesh load_mesh(Registry& registry, std::string_view path_or_uri,
                       const ParamOverrides& overrides, Progress& progress, int threads)
{
    const std::string source(path_or_uri);
    const ComponentInfo& info = registry.reader_for(source);
    ParamSet params = Registry::params_for(info, overrides);
    std::string bytes;
    const bool uri = is_uri(source) && !info.schemes.empty();
    if (uri) {
        const auto q = source.find('?');
        if (q != std::string::npos) {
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
        }
    }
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
            bytes = read_file(path);  // compressed, empty or not mappable: read it whole
            view = bytes;
        }
    }
    TriangleMesh mesh = Registry::invoke(info, [&] {
        return registry.reader(info).read(ReadInput{source, view, threads}, params, progress);
    });
    check_mesh(mesh, source);
    return mesh;
}

void save_mesh(Registry& registry, const TriangleMesh& mesh, const fs::path& path,
               const ParamOverrides& overrides)
{
    const ComponentInfo& info = registry.writer_for(path.string());
    const ParamSet params = Registry::params_for(info, overrides);
    check_mesh(mesh, path.string(), false);
    const std::string bytes =
        Registry::invoke(info, [&] { return registry.writer(info).write(mesh, params); });
    write_file_atomic(path, bytes);
}

}  // namespace meshdiff
