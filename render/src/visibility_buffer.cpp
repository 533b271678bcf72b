// SPDX-License-Identifier: MIT
#include "meshdiff/render/visibility_buffer.h"

#include <algorithm>
#include <cmath>
#include <string>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include "meshdiff/errors.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/parallel.h"

namespace meshdiff::render {

namespace {

// A colour channel as an RGBA8 framebuffer stores it (round to nearest; NaN as 0).
int to_unorm8(float v)
{
    return static_cast<int>((v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f) * 255.0f + 0.5f);
}

}  // namespace

bool VisibilityBuffer::affordable(int width, int height)
{
    constexpr std::size_t budget = std::size_t(256) << 20;
    return 4 * static_cast<std::size_t>(std::max(width, 0)) *
               static_cast<std::size_t>(std::max(height, 0)) * sizeof(Sample) <=
           budget;
}

bool VisibilityBuffer::can_shade(const DrawStyle& style, const std::vector<Rgba>& colors)
{
    return (style.shading == Shading::Flat || style.shading == Shading::Smooth) &&
           !any_translucent(colors);
}

VisibilityBuffer::VisibilityBuffer(const MeshRenderer& renderer, const TriangleMesh& mesh,
                                   const GpuMesh& gpu, const Camera& camera, const DrawStyle& style,
                                   int width, int height)
    : mesh_(&mesh), width_(width), height_(height), background_(style.background)
{
    const int sw = 2 * width, sh = 2 * height;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || sw > max_size || sh > max_size) {
        throw InvalidInputError("picture size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1.." +
                                std::to_string(max_size / 2) + " (supersampled 2x)");
    }
    samples_.resize(static_cast<std::size_t>(sw) * sh);  // before any GL object to free
    GLuint fbo = 0, rbs[2] = {0, 0};
    glGenRenderbuffers(2, rbs);
    glBindRenderbuffer(GL_RENDERBUFFER, rbs[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32UI, sw, sh);
    glBindRenderbuffer(GL_RENDERBUFFER, rbs[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, sw, sh);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbs[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbs[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    auto release = [&] {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(2, rbs);
    };
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw GraphicsError("visibility buffer: framebuffer incomplete (status " +
                            std::to_string(status) + ")");
    }
    renderer.draw_visibility(gpu, camera, style, sw, sh);

    // Read straight into the samples (four 32-bit words each, in the target's channel order).
    static_assert(sizeof(Sample) == 4 * sizeof(std::uint32_t));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, sw, sh, GL_RGBA_INTEGER, GL_UNSIGNED_INT, samples_.data());
    release();
    // GL rows go bottom-up; the samples top-down, as the images.
    for (int y = 0; y < sh / 2; ++y) {
        std::swap_ranges(samples_.begin() + static_cast<std::ptrdiff_t>(y) * sw,
                         samples_.begin() + static_cast<std::ptrdiff_t>(y + 1) * sw,
                         samples_.begin() + static_cast<std::ptrdiff_t>(sh - 1 - y) * sw);
    }
    // A face index past the mesh would be a driver fault: background, never read out of bounds.
    const std::uint32_t n_faces = static_cast<std::uint32_t>(mesh.n_faces());
    for (Sample& sample : samples_) {
        if (sample.face > n_faces) {
            sample.face = 0;
        }
    }
}

Image VisibilityBuffer::shade(const std::vector<Rgba>& colors) const
{
    const std::size_t nv = mesh_->n_vertices();
    if (!colors.empty() && colors.size() != nv) {
        throw InvalidInputError("visibility buffer: " + std::to_string(colors.size()) +
                                " colours for " + std::to_string(nv) + " vertices");
    }
    Image img(width_, height_);
    const int sw = 2 * width_;
    const int bg[4] = {to_unorm8(background_.r), to_unorm8(background_.g), to_unorm8(background_.b),
                       to_unorm8(background_.a)};
    std::vector<Rgba8>& pixels = img.pixels();
    parallel_for(
        static_cast<std::size_t>(height_), 0,
        [&](std::size_t y0, std::size_t y1) {
            for (std::size_t y = y0; y < y1; ++y) {
                for (int x = 0; x < width_; ++x) {
                    int sum[4] = {0, 0, 0, 0};
                    for (int k = 0; k < 4; ++k) {
                        const Sample& s =
                            samples_[(2 * y + (k >> 1)) * static_cast<std::size_t>(sw) + 2 * x +
                                     (k & 1)];
                        if (s.face == 0) {
                            for (int c = 0; c < 4; ++c) sum[c] += bg[c];
                            continue;
                        }
                        const Face& f = mesh_->faces[s.face - 1];
                        const float b0 = 1.0f - s.b1 - s.b2;
                        const auto at = [&](std::uint32_t v) -> const Rgba& {
                            return colors.empty() ? neutral_grey : colors[v];
                        };
                        const Rgba &c0 = at(f[0]), &c1 = at(f[1]), &c2 = at(f[2]);
                        sum[0] += to_unorm8((b0 * c0.r + s.b1 * c1.r + s.b2 * c2.r) * s.light);
                        sum[1] += to_unorm8((b0 * c0.g + s.b1 * c1.g + s.b2 * c2.g) * s.light);
                        sum[2] += to_unorm8((b0 * c0.b + s.b1 * c1.b + s.b2 * c2.b) * s.light);
                        sum[3] += to_unorm8(b0 * c0.a + s.b1 * c1.a + s.b2 * c2.a);
                    }
                    pixels[y * static_cast<std::size_t>(width_) + x] = {
                        static_cast<std::uint8_t>((sum[0] + 2) / 4),
                        static_cast<std::uint8_t>((sum[1] + 2) / 4),
                        static_cast<std::uint8_t>((sum[2] + 2) / 4),
                        static_cast<std::uint8_t>((sum[3] + 2) / 4)};
                }
            }
        },
        8);
    return img;
}

}  // namespace meshdiff::render
