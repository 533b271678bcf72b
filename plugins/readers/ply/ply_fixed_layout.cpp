// SPDX-License-Identifier: MIT
#include "ply_fixed_layout.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <limits>

#include "meshdiff/parallel.h"

namespace meshdiff::ply::detail {
namespace {

//! Records the fixed-layout paths decode between two progress reports, in parallel where
//! ReadInput::threads allows (1/4 of a 1M-face file).
constexpr std::uint64_t decode_block = 1u << 18;

//! \brief Calls step(i) for the records i of [begin, end) on `threads` threads, each thread
//! stopping at its first record whose step returns false. \return the lowest such record (end
//! when there is none): every record before it was stepped, at any split, so it is the one a
//! serial loop would stop at.
template <class Step>
std::uint64_t first_failing(std::uint64_t begin, std::uint64_t end, int threads, const Step& step)
{
    std::atomic<std::uint64_t> first{end};
    parallel_for(
        end - begin, threads,
        [&](std::size_t lo, std::size_t hi) {
            for (std::uint64_t i = begin + lo; i < begin + hi; ++i) {
                if (!step(i)) {
                    std::uint64_t seen = first.load();
                    while (i < seen && !first.compare_exchange_weak(seen, i)) {
                    }
                    return;
                }
            }
        },
        4096);
    return first;
}

//! A value of type T stored in `little` byte order at p.
template <class T>
T load(const char* p, bool little)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (little != (std::endian::native == std::endian::little)) {
        std::reverse(b, b + sizeof(T));
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

}  // namespace

template <class Source>
bool read_vertices_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                         Progress& progress)
{
    if (layout.normals || layout.colors || !layout.fields.empty()) {
        return false;
    }
    std::size_t stride = 0, offset[3] = {0, 0, 0};
    bool is_double[3] = {false, false, false};
    for (const Slot& s : layout.slots) {
        if (s.list) {
            return false;
        }
        if (s.role <= Role::Z) {
            if (s.type != Type::Float32 && s.type != Type::Float64) {
                return false;
            }
            offset[static_cast<int>(s.role)] = stride;
            is_double[static_cast<int>(s.role)] = s.type == Type::Float64;
        }
        stride += size_of(s.type);
    }
    if (stride == 0 || e.count > in.remaining() / stride) {
        return false;
    }
    auto& positions = b.mesh.positions;
    positions.resize(e.count);
    const char* base = in.raw();
    auto decode = [&](std::uint64_t v) {
        const char* rec = base + v * stride;
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            p[k] = is_double[k] ? load<double>(rec + offset[k], Source::little)
                                : static_cast<double>(load<float>(rec + offset[k], Source::little));
        }
        return p;
    };
    std::uint64_t start = 0;  // the first record of the block; `in` stands there
    auto refuse = [&](std::uint64_t v, const Vec3& p) {
        in.advance((v - start) * stride);
        in.start(e, v);
        in.invalid("non-finite coordinate (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                   ", " + std::to_string(p.z) + ")");
    };
    // Blocks of records, progress between them; inside a block each record on its own, on
    // b.threads threads: any split gives the same positions, and the first non-finite vertex
    // (the lowest index any thread saw) is the one reported.
    for (; start < e.count; start += decode_block) {
        progress.check(in.fraction(), "reading PLY");
        const std::uint64_t end = std::min(e.count, start + decode_block);
        const std::uint64_t bad = first_failing(start, end, b.threads, [&](std::uint64_t v) {
            positions[v] = decode(v);
            return is_finite(positions[v]);
        });
        if (bad < end) {
            refuse(bad, positions[bad]);
        }
        in.advance((end - start) * stride);
    }
    return true;
}

template <class Source>
std::uint64_t read_triangles_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                                   Progress& progress)
{
    if (layout.slots.size() != 1 || layout.slots[0].role != Role::Indices) {
        return 0;
    }
    const Slot& s = layout.slots[0];
    if (size_of(s.count_type) != 1 || size_of(s.type) != 4) {
        return 0;
    }
    const bool is_signed = s.type == Type::Int32;
    constexpr std::size_t record = 13;
    auto& faces = b.mesh.faces;
    const std::uint64_t most = std::min<std::uint64_t>(e.count, in.remaining() / record);
    const char* base = in.raw();
    auto is_triangle = [&](std::uint64_t f) {
        return static_cast<unsigned char>(base[f * record]) == 3;
    };
    auto index = [&](std::uint64_t f, int k) {
        const char* q = base + f * record + 1 + 4 * k;
        return is_signed ? static_cast<std::int64_t>(load<std::int32_t>(q, Source::little))
                         : static_cast<std::int64_t>(load<std::uint32_t>(q, Source::little));
    };
    auto valid = [&](std::int64_t i) {
        return i >= 0 && static_cast<std::uint64_t>(i) < b.vertex_count;
    };
    std::uint64_t n = 0;  // records read; `in` stands at record n
    // The first corner of face f that is out of range, reported at its face.
    auto refuse = [&](std::uint64_t f) {
        int k = 0;
        while (k < 2 && valid(index(f, k))) {
            ++k;
        }
        in.advance(static_cast<std::size_t>((f - n) * record));
        in.start(e, f);
        in.invalid("uses vertex " + std::to_string(index(f, k)) + ", but there are " +
                   std::to_string(b.vertex_count) + " vertices");
    };
    const std::size_t first = faces.size();
    // Blocks of records, progress between them; inside a block each face on its own, on
    // b.threads threads. The lowest record that is not a triangle with good indices is where a
    // serial loop stops: a bad index is reported there, another record ends the run (the
    // general loop goes on from it). The same at any split.
    faces.resize(first + most);
    while (n < most) {
        progress.check(in.fraction(), "reading PLY");
        const std::uint64_t start = n, end = std::min(most, start + decode_block);
        const std::uint64_t stop = first_failing(start, end, b.threads, [&](std::uint64_t f) {
            if (!is_triangle(f)) {
                return false;
            }
            Face& t = faces[first + f];
            for (int k = 0; k < 3; ++k) {
                const std::int64_t i = index(f, k);
                if (!valid(i)) {
                    return false;
                }
                t[k] = static_cast<std::uint32_t>(i);
            }
            return true;
        });
        if (stop < end && is_triangle(stop)) {
            refuse(stop);
        }
        in.advance(static_cast<std::size_t>((stop - start) * record));
        n = stop;
        if (stop < end) {
            break;
        }
    }
    faces.resize(first + n);
    b.polygons += n;
    return n;
}

template bool read_vertices_fixed(BinarySource<true>&, const Element&, const Layout&, Builder&,
                                  Progress&);
template bool read_vertices_fixed(BinarySource<false>&, const Element&, const Layout&, Builder&,
                                  Progress&);
template std::uint64_t read_triangles_fixed(BinarySource<true>&, const Element&, const Layout&,
                                            Builder&, Progress&);
template std::uint64_t read_triangles_fixed(BinarySource<false>&, const Element&, const Layout&,
                                            Builder&, Progress&);

}  // namespace meshdiff::ply::detail
