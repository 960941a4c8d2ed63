// PNG encoding with libpng: the figures need no image codec library but
// this one (OpenCV's imgcodecs pulls in GDAL and some 40 MB of resident
// libraries at load).
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace ranav {

/// The image as PNG bytes: 8-bit grey, BGR or BGRA (stored as RGB / RGBA).
/// Throws std::invalid_argument for another type, std::runtime_error when
/// libpng fails.
std::string encode_png(const cv::Mat& image);

/// The image as the PNG file `path`, written atomically (write_file_atomic).
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace ranav
