// SPDX-License-Identifier: MIT
#include "view_target.h"

#include <algorithm>
#include <vector>

namespace meshdiff::gui {

Image read_window(int w, int h)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image img(w, h);
    std::vector<render::Rgba8> rows(img.pixels().size());
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const auto ww = static_cast<std::size_t>(w);
    for (int y = 0; y < h; ++y) {
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * ww), ww,
                    img.pixels().begin() + static_cast<std::ptrdiff_t>(y * ww));
    }
    for (auto& p : img.pixels()) {
        p.a = 255;
    }
    return img;
}

}  // namespace meshdiff::gui
