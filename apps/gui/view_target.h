// SPDX-License-Identifier: MIT
// The GL targets of the three views: an offscreen colour + depth framebuffer that ImGui shows as
// an image, and a read of the window for screenshots. Needs a current OpenGL 3.3 context.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <string>
#include <vector>

#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"

namespace meshdiff::gui {

using render::Image;

//! A plain (single-sample) colour texture + depth framebuffer that ImGui can show as an image.
class ViewTarget
{
public:
    ViewTarget() = default;
    ViewTarget(const ViewTarget&) = delete;
    ViewTarget& operator=(const ViewTarget&) = delete;
    ~ViewTarget() { release(); }

    void resize(int w, int h)
    {
        w = std::max(w, 1);
        h = std::max(h, 1);
        if (w == width_ && h == height_) {
            return;
        }
        release();
        width_ = w;
        height_ = h;
        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            release();
            throw render::GraphicsError("gui: view framebuffer incomplete (status " +
                                        std::to_string(status) + ")");
        }
    }
    void bind() const
    {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, width_, height_);
    }
    render::Image read() const { return render::read_framebuffer(fbo_, width_, height_); }
    unsigned texture() const { return texture_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release()
    {
        if (fbo_) {
            glDeleteFramebuffers(1, &fbo_);
            glDeleteRenderbuffers(1, &depth_);
            glDeleteTextures(1, &texture_);
        }
        fbo_ = depth_ = texture_ = 0;
        width_ = height_ = 0;
    }
    GLuint fbo_ = 0, depth_ = 0, texture_ = 0;
    int width_ = 0, height_ = 0;
};

//! The back buffer of the window (read before swapping), row 0 at the top.
render::Image read_window(int w, int h);

}  // namespace meshdiff::gui
