// The OSMesa implementation of GlContext (Mesa's software rasteriser,
// llvmpipe). libOSMesa exports the GL entry points itself: do not also link
// the GLVND libGL, whose dispatch would not see the OSMesa context.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "render/gl_context.hpp"

namespace ranav {

namespace {

class OsMesaContext : public GlContext {
 public:
  OsMesaContext(int width, int height) : w_(width), h_(height), buffer_(static_cast<size_t>(width) * height * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create a compatibility-profile context");
    make_current();
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

  int width() const override { return w_; }
  int height() const override { return h_; }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }
  cv::Mat read_bgr() override {
    glFinish();  // the image reaches the buffer only now
    // OSMesa rows run bottom-up (OSMESA_Y_UP) and the format is RGBA.
    const cv::Mat rgba(h_, w_, CV_8UC4, buffer_.data());
    cv::Mat flipped, bgr;
    cv::flip(rgba, flipped, 0);
    cv::cvtColor(flipped, bgr, cv::COLOR_RGBA2BGR);
    return bgr;
  }
  std::string renderer() const override {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "unknown";
  }

 private:
  int w_, h_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_offscreen_gl_context(int width, int height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("GL context: size must be positive");
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace ranav
