// An off-screen OpenGL context, kept behind a small interface so that the
// OSMesa implementation (deprecated upstream) can be replaced by surfaceless
// EGL without touching the scene code. The scene code uses legacy
// fixed-function GL (compatibility profile).
//
// Threads: a context is current on one thread at a time; use one context per
// thread. llvmpipe starts its own rasteriser threads per context; when
// rendering inside a parallel sweep set LP_NUM_THREADS=1 in the environment
// (read when the context is created) so that the renderer does not compete
// with the trial workers.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace ranav {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Makes the context current on the calling thread (GL calls go to it).
  virtual void make_current() = 0;
  /// Finishes the GL commands and returns the colour buffer as BGR, top row first.
  virtual cv::Mat read_bgr() = 0;
  /// The GL_RENDERER string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  virtual std::string renderer() const = 0;
};

/// A width x height off-screen RGBA context with a 24-bit depth buffer,
/// compatibility profile. Needs no display. Throws std::runtime_error when no
/// context can be made.
std::unique_ptr<GlContext> make_offscreen_gl_context(int width, int height);

}  // namespace ranav
