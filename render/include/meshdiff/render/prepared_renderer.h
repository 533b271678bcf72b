// SPDX-License-Identifier: MIT
// A headless renderer made ready on a background thread while the caller computes.
#pragma once

#include <exception>
#include <memory>
#include <thread>

#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/renderer.h"

namespace meshdiff::render {

//! \brief A HeadlessContext and its MeshRenderer, made on a background thread with every shader
//! variant of a run's pictures compiled, for the drawing thread to take once it has something to
//! draw.
//!
//! Why: on llvmpipe the first picture of a process pays for loading Mesa's driver (dlopen and
//! relocation of libLLVM, ~70 ms) and for compiling each shader variant the first time it is
//! used (tens of ms each: the opaque and transparent passes into a 4× multisampled target, and
//! the visibility buffer's). compare --images starts one of these before the comparison, so
//! that work overlaps it instead of preceding the first picture.
class PreparedRenderer
{
public:
    //! Starts the background thread and returns at once.
    PreparedRenderer();
    //! Waits for the thread; destroys the context and renderer (taken or not).
    ~PreparedRenderer();
    PreparedRenderer(const PreparedRenderer&) = delete;
    PreparedRenderer& operator=(const PreparedRenderer&) = delete;

    //! Waits until ready and makes the context current on the calling thread; call it again on
    //! the same thread for the same renderer. \pre the object is destroyed on that thread.
    //! \throw GraphicsError (or the error) the preparation met, e.g. no EGL.
    const MeshRenderer& take();

private:
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<MeshRenderer> renderer_;
    std::exception_ptr error_;
    std::thread thread_;
    bool taken_ = false;
};

}  // namespace meshdiff::render
