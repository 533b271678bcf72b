// SPDX-License-Identifier: MIT
#include "meshdiff/render/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <zlib.h>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"

namespace meshdiff::render {

static_assert(sizeof(Rgba8) == 4, "pixels are handed to stb as packed RGBA bytes");

Rgba8 to_rgba8(const Rgba& c)
{
    auto q = [](float v) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return {q(c.r), q(c.g), q(c.b), q(c.a)};
}

Image::Image(int width, int height, Rgba8 fill)
{
    if (width < 0 || height < 0 || std::int64_t(width) * height > (std::int64_t(1) << 28)) {
        throw InvalidInputError("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is out of range");
    }
    width_ = width;
    height_ = height;
    pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

void Image::set(int x, int y, Rgba8 c)
{
    if (x >= 0 && y >= 0 && x < width_ && y < height_) {
        pixels_[index(x, y)] = c;
    }
}

void Image::blend(int x, int y, Rgba8 c, float coverage)
{
    if (x < 0 || y < 0 || x >= width_ || y >= height_) {
        return;
    }
    const float a = std::clamp(coverage, 0.0f, 1.0f) * (c.a / 255.0f);
    if (a <= 0) {
        return;
    }
    Rgba8& d = pixels_[index(x, y)];
    // Straight-alpha "over": the result alpha is a + da (1 - a).
    const float da = d.a / 255.0f;
    const float oa = a + da * (1 - a);
    auto mix = [&](std::uint8_t s, std::uint8_t t) {
        const float v = (s * a + t * da * (1 - a)) / std::max(oa, 1e-6f);
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f)));
    };
    d = {mix(c.r, d.r), mix(c.g, d.g), mix(c.b, d.b),
         static_cast<std::uint8_t>(std::lround(oa * 255.0f))};
}

void Image::fill_rect(int x, int y, int w, int h, Rgba8 c)
{
    const int x0 = std::max(x, 0), y0 = std::max(y, 0);
    const int x1 = std::min(x + w, width_), y1 = std::min(y + h, height_);
    for (int j = y0; j < y1; ++j) {
        for (int i = x0; i < x1; ++i) {
            if (c.a == 255) {
                pixels_[index(i, j)] = c;
            } else {
                blend(i, j, c);
            }
        }
    }
}

void Image::stroke_rect(int x, int y, int w, int h, Rgba8 c)
{
    fill_rect(x, y, w, 1, c);
    fill_rect(x, y + h - 1, w, 1, c);
    fill_rect(x, y, 1, h, c);
    fill_rect(x + w - 1, y, 1, h, c);
}

void Image::blit(const Image& src, int x, int y)
{
    for (int j = 0; j < src.height(); ++j) {
        for (int i = 0; i < src.width(); ++i) {
            const Rgba8 c = src.at(i, j);
            if (c.a == 255) {
                set(x + i, y + j, c);
            } else {
                blend(x + i, y + j, c);
            }
        }
    }
}

void Image::line(double x0, double y0, double x1, double y1, Rgba8 c, double width)
{
    // Coverage from the distance of each pixel centre to the segment: a one-pixel falloff at
    // the rim gives antialiased lines without a rasteriser.
    const double half = std::max(width, 0.5) / 2;
    const int i0 = static_cast<int>(std::floor(std::min(x0, x1) - half - 1));
    const int i1 = static_cast<int>(std::ceil(std::max(x0, x1) + half + 1));
    const int j0 = static_cast<int>(std::floor(std::min(y0, y1) - half - 1));
    const int j1 = static_cast<int>(std::ceil(std::max(y0, y1) + half + 1));
    const double dx = x1 - x0, dy = y1 - y0;
    const double len2 = dx * dx + dy * dy;
    for (int j = std::max(j0, 0); j <= std::min(j1, height_ - 1); ++j) {
        for (int i = std::max(i0, 0); i <= std::min(i1, width_ - 1); ++i) {
            const double px = i + 0.5, py = j + 0.5;
            double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double d = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
            const double cov = std::clamp(half + 0.5 - d, 0.0, 1.0);
            if (cov > 0) {
                blend(i, j, c, static_cast<float>(cov));
            }
        }
    }
}

namespace {

void append_bytes(void* context, void* data, int size)
{
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

}  // namespace

namespace {

void put_u32(std::string& out, std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8) {
        out += static_cast<char>((v >> shift) & 0xFF);
    }
}

//! One PNG chunk: length, type, data, CRC-32 of type and data (zlib's crc32).
void put_chunk(std::string& out, const char type[4], const std::string& data)
{
    put_u32(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.append(type, 4);
    out += data;
    const auto crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start),
                           static_cast<uInt>(out.size() - start));
    put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::string Image::encode_png() const
{
    if (empty()) {
        throw IOError("cannot encode an empty image as PNG");
    }
    // PNG written with zlib directly: each row filtered by "Sub" (rendered pictures are flat
    // regions and smooth ramps, which Sub turns into runs of zeros), deflated at zlib's fastest
    // level. stb's own deflate took a quarter of `compare --images` at its default level.
    const std::size_t row = 4 * static_cast<std::size_t>(width_);
    std::string raw((row + 1) * static_cast<std::size_t>(height_), '\0');
    const auto* px = reinterpret_cast<const unsigned char*>(pixels_.data());
    for (int y = 0; y < height_; ++y) {
        unsigned char* dst = reinterpret_cast<unsigned char*>(raw.data()) + (row + 1) * y;
        const unsigned char* src = px + row * y;
        dst[0] = 1;  // Sub
        for (std::size_t i = 0; i < row; ++i) {
            dst[1 + i] = static_cast<unsigned char>(src[i] - (i >= 4 ? src[i - 4] : 0));
        }
    }
    uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
    std::string packed(packed_size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                  reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                  Z_BEST_SPEED) != Z_OK) {
        throw IOError("PNG encoding failed");
    }
    packed.resize(packed_size);
    std::string out("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(width_));
    put_u32(ihdr, static_cast<std::uint32_t>(height_));
    ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA, deflate, no interlace
    put_chunk(out, "IHDR", ihdr);
    put_chunk(out, "IDAT", packed);
    put_chunk(out, "IEND", "");
    return out;
}

Image Image::decode(std::string_view bytes, std::string_view source)
{
    int w = 0, h = 0, n = 0;
    stbi_uc* data = stbi_load_from_memory(
        reinterpret_cast<const stbi_uc*>(bytes.data()),
        static_cast<int>(std::min<std::size_t>(bytes.size(), INT32_MAX)), &w, &h, &n, 4);
    if (!data) {
        throw IOError(std::string(source) + ": not an image: " + stbi_failure_reason());
    }
    Image img;
    img.width_ = w;
    img.height_ = h;
    img.pixels_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::copy_n(data, img.pixels_.size() * 4, reinterpret_cast<std::uint8_t*>(img.pixels_.data()));
    stbi_image_free(data);
    return img;
}

void Image::write_png(const std::filesystem::path& path) const
{
    write_file_atomic(path, encode_png());
}

std::string Image::encode_jpeg(int quality) const
{
    if (empty()) {
        throw IOError("cannot encode an empty image as JPEG");
    }
    // Composited over white: JPEG has no alpha, and stb would drop it as black.
    std::vector<std::uint8_t> rgb(pixels_.size() * 3);
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
        const Rgba8 p = pixels_[i];
        const int a = p.a;
        rgb[3 * i + 0] = static_cast<std::uint8_t>((p.r * a + 255 * (255 - a) + 127) / 255);
        rgb[3 * i + 1] = static_cast<std::uint8_t>((p.g * a + 255 * (255 - a) + 127) / 255);
        rgb[3 * i + 2] = static_cast<std::uint8_t>((p.b * a + 255 * (255 - a) + 127) / 255);
    }
    std::string out;
    if (!stbi_write_jpg_to_func(append_bytes, &out, width_, height_, 3, rgb.data(),
                                std::clamp(quality, 1, 100))) {
        throw IOError("JPEG encoding failed");
    }
    return out;
}

namespace {

std::string lower_extension(const std::filesystem::path& path)
{
    std::string ext = path.extension().string();
    for (auto& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

}  // namespace

bool Image::writable_extension(const std::filesystem::path& path)
{
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

void Image::write(const std::filesystem::path& path) const
{
    const std::string ext = lower_extension(path);
    if (ext == ".png") {
        write_png(path);
    } else if (ext == ".jpg" || ext == ".jpeg") {
        write_file_atomic(path, encode_jpeg());
    } else {
        throw ParamError(path.string() + ": a picture is written as .png, .jpg or .jpeg");
    }
}

}  // namespace meshdiff::render
