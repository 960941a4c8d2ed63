#include "render/png.hpp"

#include <png.h>

#include <csetjmp>
#include <stdexcept>
#include <vector>

#include "common/file_io.hpp"

namespace ranav {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush(png_structp) {}

/// libpng's part, in a function of its own: a libpng error longjmps back to
/// its setjmp, so nothing here may need a destructor run.
bool write_rows(std::string* out, png_bytepp rows, int width, int height, int color_type) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, out, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (color_type != PNG_COLOR_TYPE_GRAY) png_set_bgr(png);  // OpenCV's channel order
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png(const cv::Mat& image) {
  int color_type;
  switch (image.type()) {
    case CV_8UC1: color_type = PNG_COLOR_TYPE_GRAY; break;
    case CV_8UC3: color_type = PNG_COLOR_TYPE_RGB; break;
    case CV_8UC4: color_type = PNG_COLOR_TYPE_RGB_ALPHA; break;
    default: throw std::invalid_argument("encode_png: only 8-bit grey, BGR and BGRA images, got OpenCV type " +
                                         std::to_string(image.type()));
  }
  if (image.empty()) throw std::invalid_argument("encode_png: the image is empty");
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.ptr<uchar>(y));
  std::string out;
  if (!write_rows(&out, rows.data(), image.cols, image.rows, color_type))
    throw std::runtime_error("encode_png: libpng could not encode the " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + " image");
  return out;
}

void write_png(const std::string& path, const cv::Mat& image) { write_file_atomic(path, encode_png(image)); }

}  // namespace ranav
