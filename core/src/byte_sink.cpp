// SPDX-License-Identifier: MIT
#include "meshdiff/byte_sink.h"

#include <algorithm>

#include <zlib.h>

#include "meshdiff/errors.h"

namespace meshdiff {

ByteSink::~ByteSink() = default;

struct GzipSink::State
{
    z_stream zs{};
    std::string buffer = std::string(std::size_t{256} << 10, '\0');
};

GzipSink::GzipSink(ByteSink& out) : state_(std::make_unique<State>()), out_(out)
{
    // 15 + 16: a gzip header and trailer around the deflate stream.
    if (deflateInit2(&state_->zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8,
                     Z_DEFAULT_STRATEGY) != Z_OK) {
        throw IOError("cannot initialise zlib");
    }
}

GzipSink::~GzipSink()
{
    deflateEnd(&state_->zs);
}

void GzipSink::run(std::string_view bytes, int flush)
{
    z_stream& zs = state_->zs;
    // In pieces below 4 GiB: avail_in is a 32-bit count.
    constexpr std::size_t piece = std::size_t{1} << 30;
    do {
        const std::string_view now = bytes.substr(0, piece);
        bytes.remove_prefix(now.size());
        const int mode = bytes.empty() ? flush : Z_NO_FLUSH;
        zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(now.data()));
        zs.avail_in = static_cast<uInt>(now.size());
        int rc;
        do {
            zs.next_out = reinterpret_cast<Bytef*>(state_->buffer.data());
            zs.avail_out = static_cast<uInt>(state_->buffer.size());
            rc = deflate(&zs, mode);
            if (rc == Z_STREAM_ERROR) {
                throw IOError("gzip compression failed");
            }
            const std::size_t have = state_->buffer.size() - zs.avail_out;
            if (have > 0) {
                out_.append(std::string_view(state_->buffer.data(), have));
            }
        } while (zs.avail_out == 0 || (mode == Z_FINISH && rc != Z_STREAM_END));
    } while (!bytes.empty());
}

void GzipSink::append(std::string_view bytes)
{
    if (!bytes.empty()) {
        run(bytes, Z_NO_FLUSH);
    }
}

void GzipSink::finish()
{
    run({}, Z_FINISH);
}

}  // namespace meshdiff
