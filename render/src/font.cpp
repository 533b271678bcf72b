// SPDX-License-Identifier: MIT
#include "meshdiff/render/font.h"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>

#include <stb/stb_truetype.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"

namespace meshdiff::render {

struct Font::Impl
{
    std::string bytes;
    stbtt_fontinfo info{};
};

Font::Font(const std::filesystem::path& ttf) : impl_(std::make_unique<Impl>())
{
    impl_->bytes = read_file(ttf);
    const auto* data = reinterpret_cast<const unsigned char*>(impl_->bytes.data());
    if (impl_->bytes.size() < 12 || stbtt_GetFontOffsetForIndex(data, 0) < 0 ||
        !stbtt_InitFont(&impl_->info, data, stbtt_GetFontOffsetForIndex(data, 0))) {
        throw IOError(ttf.string() + ": not a TrueType font");
    }
}

Font::~Font() = default;

const Font& Font::default_font()
{
    static std::once_flag once;
    static std::unique_ptr<Font> font;
    static std::string error;
    std::call_once(once, [] {
        const char* env = std::getenv("MESHDIFF_FONT");
        const std::filesystem::path path = env && *env ? env : MESHDIFF_DEFAULT_FONT;
        try {
            font = std::make_unique<Font>(path);
        } catch (const IOError& e) {
            error = std::string(e.what()) +
                    " (figure labels need DejaVu Sans: install the Debian package "
                    "fonts-dejavu-core, or set MESHDIFF_FONT to a .ttf file)";
        }
    });
    if (!font) {
        throw IOError(error);
    }
    return *font;
}

std::vector<char32_t> decode_utf8(std::string_view s)
{
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0 || i + len > s.size()) {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        char32_t cp = len == 1 ? c : c & (0x7F >> len);
        bool ok = true;
        for (int k = 1; k < len; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + k]);
            ok = ok && (cc >> 6) == 2;
            cp = (cp << 6) | (cc & 0x3F);
        }
        out.push_back(ok ? cp : 0xFFFD);
        i += ok ? len : 1;
    }
    return out;
}

double Font::ascent(double px) const
{
    int asc = 0, desc = 0, gap = 0;
    stbtt_GetFontVMetrics(&impl_->info, &asc, &desc, &gap);
    return asc * stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(px));
}

double Font::text_width(std::string_view text, double px) const
{
    const float scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(px));
    const auto cps = decode_utf8(text);
    double w = 0;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        int adv = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&impl_->info, static_cast<int>(cps[i]), &adv, &lsb);
        w += adv * scale;
        if (i + 1 < cps.size()) {
            w += scale * stbtt_GetCodepointKernAdvance(&impl_->info, static_cast<int>(cps[i]),
                                                       static_cast<int>(cps[i + 1]));
        }
    }
    return w;
}

void Font::draw(Image& image, std::string_view text, double x, double baseline_y, double px,
                Rgba8 color, Align align) const
{
    const float scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(px));
    if (align != Align::Left) {
        const double w = text_width(text, px);
        x -= align == Align::Centre ? w / 2 : w;
    }
    const auto cps = decode_utf8(text);
    double pen = x;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        const int cp = static_cast<int>(cps[i]);
        // Subpixel horizontal placement keeps letter spacing even at small sizes.
        const float shift_x = static_cast<float>(pen - std::floor(pen));
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        stbtt_GetCodepointBitmapBoxSubpixel(&impl_->info, cp, scale, scale, shift_x, 0, &x0, &y0,
                                            &x1, &y1);
        const int w = x1 - x0, h = y1 - y0;
        if (w > 0 && h > 0) {
            std::vector<unsigned char> glyph(static_cast<std::size_t>(w) * h);
            stbtt_MakeCodepointBitmapSubpixel(&impl_->info, glyph.data(), w, h, w, scale, scale,
                                              shift_x, 0, cp);
            const int ox = static_cast<int>(std::floor(pen)) + x0;
            const int oy = static_cast<int>(std::lround(baseline_y)) + y0;
            for (int j = 0; j < h; ++j) {
                for (int k = 0; k < w; ++k) {
                    const unsigned char a = glyph[static_cast<std::size_t>(j) * w + k];
                    if (a) {
                        image.blend(ox + k, oy + j, color, a / 255.0f);
                    }
                }
            }
        }
        int adv = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&impl_->info, cp, &adv, &lsb);
        pen += adv * scale;
        if (i + 1 < cps.size()) {
            pen += scale *
                   stbtt_GetCodepointKernAdvance(&impl_->info, cp, static_cast<int>(cps[i + 1]));
        }
    }
}

}  // namespace meshdiff::render
