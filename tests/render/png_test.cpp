// The figures' PNG encoder (libpng) against OpenCV's decoder.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "render/png.hpp"

using namespace ranav;

namespace {

cv::Mat pattern(int type) {
  cv::Mat m(37, 53, type);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols * m.channels(); ++x) m.ptr<uchar>(y)[x] = static_cast<uchar>((7 * x + 13 * y + x * y) % 256);
  return m;
}

cv::Mat decode(const std::string& png) {
  const std::vector<uchar> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

}  // namespace

TEST_CASE("PNG encoding keeps every pixel of grey, BGR and BGRA images", "[render][png]") {
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    const cv::Mat image = pattern(type);
    const cv::Mat back = decode(encode_png(image));
    INFO("type " << type);
    REQUIRE(back.type() == image.type());
    REQUIRE(back.size() == image.size());
    CHECK(cv::norm(image, back, cv::NORM_INF) == 0.0);
  }
  // A view into a larger image (rows not contiguous) encodes its own pixels.
  const cv::Mat big = pattern(CV_8UC3);
  const cv::Mat view = big(cv::Rect(5, 3, 20, 11));
  CHECK(cv::norm(view, decode(encode_png(view)), cv::NORM_INF) == 0.0);
}

TEST_CASE("PNG encoding rejects images it cannot store", "[render][png]") {
  CHECK_THROWS_AS(encode_png(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0.5))), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(cv::Mat(4, 4, CV_16UC3)), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(cv::Mat()), std::invalid_argument);
}
