// SPDX-License-Identifier: MIT
// A small RGBA8 image for CPU compositing: the renderer's readback, panels, colour bars,
// histograms and labels are put together here after the GL work is done (no GL in this file).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/mesh.h"

namespace meshdiff::render {

//! An 8-bit sRGB-encoded colour with straight (not premultiplied) alpha.
struct Rgba8
{
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};

//! Rounds each channel of `c` (clamped to [0, 1]) to 8 bits.
Rgba8 to_rgba8(const Rgba& c);

//! \brief Row-major RGBA8 pixels, row 0 at the top. Every drawing call clips to the image.
class Image
{
public:
    Image() = default;
    //! \throw InvalidInputError when a size is negative or the image would exceed 2^28 pixels.
    Image(int width, int height, Rgba8 fill = {255, 255, 255, 255});

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0 || height_ == 0; }
    //! \pre 0 <= x < width, 0 <= y < height
    Rgba8 at(int x, int y) const { return pixels_[index(x, y)]; }
    void set(int x, int y, Rgba8 c);
    const std::vector<Rgba8>& pixels() const { return pixels_; }
    std::vector<Rgba8>& pixels() { return pixels_; }

    //! Composites `c` over the pixel with its alpha times `coverage` (in [0, 1]).
    void blend(int x, int y, Rgba8 c, float coverage = 1.0f);
    //! Fills the rectangle [x, x+w) × [y, y+h) (opaque colours replace, others blend).
    void fill_rect(int x, int y, int w, int h, Rgba8 c);
    //! One-pixel outline of the rectangle [x, x+w) × [y, y+h).
    void stroke_rect(int x, int y, int w, int h, Rgba8 c);
    //! Copies `src` with its top-left corner at (x, y), blending where src is not opaque.
    void blit(const Image& src, int x, int y);
    //! An antialiased line of `width` pixels between two points in pixel coordinates.
    void line(double x0, double y0, double x1, double y1, Rgba8 c, double width = 1.0);

    //! PNG bytes (stb_image_write). \throw IOError when encoding fails.
    std::string encode_png() const;
    //! Decodes PNG (or any format stb_image reads) bytes to RGBA8.
    //! \throw IOError "SOURCE: not an image: REASON".
    static Image decode(std::string_view bytes, std::string_view source);
    //! Writes the PNG atomically (core write_file_atomic). \throw IOError.
    void write_png(const std::filesystem::path& path) const;
    //! JPEG bytes at `quality` 1..100, on white where the image is transparent (JPEG has no
    //! alpha). \throw IOError when encoding fails.
    std::string encode_jpeg(int quality = 92) const;
    //! PNG for `.png`, JPEG for `.jpg`/`.jpeg` (any case), written atomically.
    //! \throw ParamError for any other extension, IOError.
    void write(const std::filesystem::path& path) const;
    //! Whether write() takes this file name's extension.
    static bool writable_extension(const std::filesystem::path& path);

private:
    std::size_t index(int x, int y) const
    {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(x);
    }

    int width_ = 0, height_ = 0;
    std::vector<Rgba8> pixels_;
};

}  // namespace meshdiff::render
