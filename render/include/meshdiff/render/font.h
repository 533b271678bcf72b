// SPDX-License-Identifier: MIT
// Labels for figures: TrueType text rasterised with stb_truetype into an Image.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/render/image.h"

namespace meshdiff::render {

enum class Align { Left, Centre, Right };

//! \brief A TrueType font. Text is UTF-8; a code point the font lacks draws as its missing glyph.
//!
//! There is no bitmap fallback: figures whose labels silently change look are worse than a clear
//! error, and the font is one Debian package (fonts-dejavu-core).
class Font
{
public:
    //! \throw IOError "PATH: cannot open ..." or "PATH: not a TrueType font".
    explicit Font(const std::filesystem::path& ttf);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    //! The figure font: `MESHDIFF_FONT` when set, else DejaVu Sans
    //! (/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf). Loaded once per process.
    //! \throw IOError naming the file and the package that provides it.
    static const Font& default_font();

    //! Advance width of `text` in pixels at pixel height `px` (ascent to descent).
    double text_width(std::string_view text, double px) const;
    //! \brief Draws `text` with its baseline at `baseline_y`, anchored at `x` per `align`.
    void draw(Image& image, std::string_view text, double x, double baseline_y, double px,
              Rgba8 color, Align align = Align::Left) const;
    //! Distance from the baseline up to the tallest glyph, in pixels at height `px`.
    double ascent(double px) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

//! The code points of a UTF-8 string; invalid bytes become U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view text);

}  // namespace meshdiff::render
