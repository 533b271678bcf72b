// SPDX-License-Identifier: MIT
#include "meshdiff/render/headless_context.h"

#include <mutex>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace meshdiff::render {
namespace {

std::string egl_error_name(EGLint e)
{
    switch (e) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        default:
            return "EGL error " + std::to_string(e);
    }
}

[[noreturn]] void fail(const std::string& what, EGLint error = eglGetError())
{
    throw GraphicsError("EGL: " + what + " failed (" + egl_error_name(error) +
                        "); headless rendering needs Mesa's EGL (Debian libegl-mesa0, "
                        "libgl1-mesa-dri)");
}

// The display is never terminated: EGL displays are per-process singletons (a second
// eglInitialize is a no-op), and eglTerminate unloads Mesa's driver, whose few allocations that
// it never frees LeakSanitizer then reports as leaks of an unknown module.
std::mutex display_mutex;

}  // namespace

HeadlessContext::HeadlessContext()
{
    std::lock_guard lock(display_mutex);
    EGLDisplay dpy =
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) {
        fail("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)");
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        fail("eglInitialize");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        fail("eglBindAPI(EGL_OPENGL_API)");
    }
    // The default surface type is EGL_WINDOW_BIT, which the surfaceless platform never offers; the
    // pixels go to framebuffer objects, so any pbuffer-capable desktop GL config will do.
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) {
        fail("eglChooseConfig (desktop OpenGL)");
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT) {
        fail("eglCreateContext (OpenGL 3.3 core)");
    }
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        eglDestroyContext(dpy, ctx);
        fail("eglMakeCurrent (surfaceless)");
    }
    display_ = dpy;
    context_ = ctx;
}

HeadlessContext::~HeadlessContext()
{
    std::lock_guard lock(display_mutex);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglReleaseThread();
}

void HeadlessContext::make_current() const
{
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
        fail("eglMakeCurrent");
    }
}

void HeadlessContext::release_current() const
{
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT)) {
        fail("eglMakeCurrent (release)");
    }
}

std::string HeadlessContext::description() const
{
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + ", " + (v ? v : "?");
}

}  // namespace meshdiff::render
