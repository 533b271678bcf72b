// SPDX-License-Identifier: MIT
#include "meshdiff/render/prepared_renderer.h"

#include <EGL/egl.h>

#include "meshdiff/render/camera.h"
#include "meshdiff/render/visibility_buffer.h"

namespace meshdiff::render {

namespace {

// Draws a triangle once in every way a run's pictures draw, so that llvmpipe compiles each
// shader variant now: a variant is keyed on the program, the target's format and samples and the
// blend state, not on the picture's size or contents.
void compile_variants(const MeshRenderer& renderer)
{
    TriangleMesh tri;
    tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri.faces = {{0, 1, 2}};
    GpuMesh gpu(tri);
    const Camera camera = fit_camera(gpu.bounds(), 0, 0, 1);
    const OffscreenTarget target(8, 8);
    DrawStyle style;
    render_to_image(renderer, target, {&gpu}, camera, style);  // opaque, smooth
    gpu.set_colors(std::vector<Rgba>(3, Rgba{1, 0, 0, 0.5f}));
    render_to_image(renderer, target, {&gpu}, camera, style);  // and the transparent pass
    VisibilityBuffer(renderer, tri, gpu, camera, style, 8, 8);
}

}  // namespace

PreparedRenderer::PreparedRenderer()
{
    thread_ = std::thread([this] {
        try {
            context_ = std::make_unique<HeadlessContext>();
            renderer_ = std::make_unique<MeshRenderer>();
            compile_variants(*renderer_);
            context_->release_current();
        } catch (...) {
            error_ = std::current_exception();
            try {
                renderer_.reset();  // its context is still current here
                if (context_) {
                    context_->release_current();
                }
            } catch (const GraphicsError&) {
                // error_ is what is reported.
            }
        }
        eglReleaseThread();
    });
}

PreparedRenderer::~PreparedRenderer()
{
    if (thread_.joinable()) {
        thread_.join();
    }
    if (context_) {
        try {
            context_->make_current();  // GL objects are deleted with their context current
        } catch (const GraphicsError&) {
            // The context goes with its display; nothing more to free here.
        }
        renderer_.reset();
        context_.reset();
    }
}

const MeshRenderer& PreparedRenderer::take()
{
    if (thread_.joinable()) {
        thread_.join();
    }
    if (error_) {
        std::rethrow_exception(error_);
    }
    if (!taken_) {
        context_->make_current();
        taken_ = true;
    }
    return *renderer_;
}

}  // namespace meshdiff::render
