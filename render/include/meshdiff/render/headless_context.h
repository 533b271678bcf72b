// SPDX-License-Identifier: MIT
// A desktop OpenGL 3.3 core context without a display: EGL on Mesa's surfaceless platform
// (llvmpipe on a machine without a GPU). The drawing code never sees EGL; a GLFW window serves
// the same renderer in the GUI.
#pragma once

#include <string>

#include "meshdiff/errors.h"

namespace meshdiff::render {

//! No usable OpenGL: EGL or the context could not be created (tests skip on it).
class GraphicsError : public Error
{
public:
    using Error::Error;
};

//! \brief Owns an EGL surfaceless display connection and a GL 3.3 core context, current on the
//! creating thread for the object's lifetime. Render into a framebuffer object (OffscreenTarget).
class HeadlessContext
{
public:
    //! \throw GraphicsError "EGL: eglInitialize failed (EGL_NOT_INITIALIZED)" and similar.
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    //! Makes the context current on the calling thread again (after release_current, on any
    //! thread: a context is current on one thread at a time).
    void make_current() const;
    //! Makes no context current on the calling thread, so that another thread can take this one.
    void release_current() const;
    //! GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)".
    std::string description() const;

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace meshdiff::render
