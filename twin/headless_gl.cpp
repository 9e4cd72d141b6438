#include "headless_gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <mutex>

namespace busboy {
namespace {

std::string eglFailure(const char* step) {
  return std::string("no OpenGL context: ") + step + " failed (EGL error 0x" + [] {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%04x", static_cast<unsigned>(eglGetError()));
    return std::string(buffer);
  }() + "); headless rendering needs Mesa's EGL (libegl-mesa0, libgl1-mesa-dri)";
}

// The surfaceless display is one per process: EGL hands every caller the same handle, and
// terminating it would pull it from under every other context. It is initialised once and kept.
EGLDisplay sharedDisplay() {
  static std::mutex mutex;
  static EGLDisplay display = EGL_NO_DISPLAY;
  const std::lock_guard lock(mutex);
  if (display != EGL_NO_DISPLAY) return display;
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display)
    throw TwinError(eglFailure("eglGetProcAddress(eglGetPlatformDisplayEXT)"));
  EGLDisplay candidate =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (candidate == EGL_NO_DISPLAY)
    throw TwinError(eglFailure("eglGetPlatformDisplayEXT(SURFACELESS_MESA)"));
  EGLint major = 0;
  EGLint minor = 0;
  if (!eglInitialize(candidate, &major, &minor)) throw TwinError(eglFailure("eglInitialize"));
  display = candidate;
  return display;
}

}  // namespace

HeadlessGl::HeadlessGl() {
  EGLDisplay display = sharedDisplay();
  if (!eglBindAPI(EGL_OPENGL_API)) throw TwinError(eglFailure("eglBindAPI(OPENGL)"));
  // No windows on the surfaceless platform: ask for any surface type, drawing goes to FBOs.
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, attributes, &config, 1, &count) || count == 0) {
    throw TwinError(eglFailure("eglChooseConfig"));
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) throw TwinError(eglFailure("eglCreateContext"));
  display_ = display;
  context_ = context;
  makeCurrent();
}

HeadlessGl::~HeadlessGl() {
  auto* display = static_cast<EGLDisplay>(display_);
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display, static_cast<EGLContext>(context_));
}

void HeadlessGl::makeCurrent() const {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_))) {
    throw TwinError(eglFailure("eglMakeCurrent"));
  }
}

std::string HeadlessGl::renderer() const {
  makeCurrent();
  const auto* text = glGetString(GL_RENDERER);
  return text ? reinterpret_cast<const char*>(text) : "unknown";
}

}  // namespace busboy
