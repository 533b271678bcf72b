// SPDX-License-Identifier: MIT
// Where a writer's bytes go, piece by piece: a file being written (output_files.cpp), a string,
// or a gzip stream in front of either. A large mesh's file is never whole in memory.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Receives bytes in order. \throw IOError from append() when the bytes cannot be stored.
class MESHDIFF_CORE_API ByteSink
{
public:
    virtual ~ByteSink();
    virtual void append(std::string_view bytes) = 0;
};

//! Appends to a string (the whole output in memory: for small outputs and the tests).
class MESHDIFF_CORE_API StringSink final : public ByteSink
{
public:
    void append(std::string_view bytes) override { text.append(bytes); }
    std::string text;
};

//! \brief Deflates what it receives into gzip format and passes it on to `out` in pieces of at
//! most 256 KiB. finish() writes the end of the stream; without it the stream is incomplete.
class MESHDIFF_CORE_API GzipSink final : public ByteSink
{
public:
    //! \throw IOError when zlib cannot start.
    explicit GzipSink(ByteSink& out);
    ~GzipSink() override;
    GzipSink(const GzipSink&) = delete;
    GzipSink& operator=(const GzipSink&) = delete;
    void append(std::string_view bytes) override;
    //! \throw IOError
    void finish();

private:
    void run(std::string_view bytes, int flush);
    struct State;
    std::unique_ptr<State> state_;
    ByteSink& out_;
};

}  // namespace meshdiff
