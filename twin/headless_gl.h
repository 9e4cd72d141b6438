// An OpenGL context with no window and no X server: EGL on Mesa's surfaceless platform (a GPU's
// driver where one is present, llvmpipe otherwise). Rendering goes to framebuffer objects.
#pragma once

#include <stdexcept>
#include <string>

namespace busboy {

class TwinError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HeadlessGl {
 public:
  // Throws TwinError saying which EGL step failed when no context can be made.
  HeadlessGl();
  HeadlessGl(const HeadlessGl&) = delete;
  HeadlessGl& operator=(const HeadlessGl&) = delete;
  HeadlessGl(HeadlessGl&&) = delete;
  HeadlessGl& operator=(HeadlessGl&&) = delete;
  ~HeadlessGl();

  // Makes the context current on the calling thread.
  void makeCurrent() const;
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace busboy
