#include "render/path_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace ranav {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrey(200, 200, 200);
const cv::Scalar kBlue(200, 80, 0);
const cv::Scalar kLightBlue(250, 200, 130);
const cv::Scalar kGreen(40, 170, 40);
const cv::Scalar kRed(30, 30, 220);
const cv::Scalar kArrowRed(0, 0, 255);

// Pixel frame of a unit-cell grid figure with y up.
struct Frame {
  int width, height;  // cells
  GridFigureStyle st;
  cv::Point2d center(double x, double y) const {  // world point (cell units) to pixel
    return {st.margin_px + x * st.cell_px, st.margin_px + (height - y) * st.cell_px};
  }
  cv::Point2d center(const Cell& c) const { return center(c.x + 0.5, c.y + 0.5); }
  cv::Rect rect(const Cell& c) const {
    return {st.margin_px + c.x * st.cell_px, st.margin_px + (height - 1 - c.y) * st.cell_px, st.cell_px, st.cell_px};
  }
  cv::Size image_size() const {
    return {2 * st.margin_px + width * st.cell_px + st.legend_px, 2 * st.margin_px + height * st.cell_px};
  }
};

cv::Point pt(const cv::Point2d& p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

void put_text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, int thick = 1,
              cv::Scalar c = kBlack) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, thick, cv::LINE_AA);
}

// A polyline with a dash pattern that runs on across vertices.
void stroke(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& c, LineStyle style, int thick) {
  if (pts.size() < 2) return;
  if (style == LineStyle::Solid) {
    for (size_t i = 1; i < pts.size(); ++i) cv::line(img, pt(pts[i - 1]), pt(pts[i]), c, thick, cv::LINE_AA);
    return;
  }
  const double on = style == LineStyle::Dashed ? 9.0 : 2.5;
  const double off = style == LineStyle::Dashed ? 6.0 : 5.0;
  double phase = 0.0;  // distance into the current on+off period
  for (size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], d = pts[i] - pts[i - 1];
    const double len = std::hypot(d.x, d.y);
    double s = 0.0;
    while (s < len) {
      const bool drawing = phase < on;
      const double step = std::min(len - s, drawing ? on - phase : on + off - phase);
      if (drawing) cv::line(img, pt(a + d * (s / len)), pt(a + d * ((s + step) / len)), c, thick, cv::LINE_AA);
      s += step;
      phase += step;
      if (phase >= on + off) phase = 0.0;
    }
  }
}

void draw_axes(cv::Mat& img, const Frame& f) {
  const cv::Point lo = pt(f.center(0, 0)), hi = pt(f.center(f.width, f.height));
  cv::rectangle(img, cv::Point(lo.x, hi.y), cv::Point(hi.x, lo.y), kBlack, 1);
  for (int v = 0; v <= std::max(f.width, f.height); v += 10) {
    if (v <= f.width) {
      const cv::Point p = pt(f.center(v, 0));
      cv::line(img, p, p + cv::Point(0, 4), kBlack, 1);
      put_text(img, std::to_string(v), p + cv::Point(-6, 17), 0.4);
    }
    if (v <= f.height) {
      const cv::Point p = pt(f.center(0, v));
      cv::line(img, p, p - cv::Point(4, 0), kBlack, 1);
      put_text(img, std::to_string(v), p + cv::Point(-28, 4), 0.4);
    }
  }
}

void draw_blocks(cv::Mat& img, const Frame& f, const std::vector<FigureBlock>& blocks) {
  for (const FigureBlock& b : blocks) {
    for (const Cell& c : b.final_cells) cv::rectangle(img, f.rect(c), kLightBlue, cv::FILLED);
    for (const Cell& c : b.home) cv::rectangle(img, f.rect(c), kBlue, cv::FILLED);
    if (!b.final_cells.empty() && !b.home.empty()) {
      cv::Point2d h(0, 0), e(0, 0);
      for (const Cell& c : b.home) h += f.center(c);
      for (const Cell& c : b.final_cells) e += f.center(c);
      h *= 1.0 / b.home.size();
      e *= 1.0 / b.final_cells.size();
      cv::arrowedLine(img, pt(h), pt(e), kBlue, 2, cv::LINE_AA, 0, 0.15);
    }
  }
}

void draw_legend(cv::Mat& img, const Frame& f, const std::vector<std::pair<std::string, std::function<void(cv::Point)>>>& items) {
  const int x0 = 2 * f.st.margin_px + f.width * f.st.cell_px - 10;
  int y = f.st.margin_px + 10;
  for (const auto& it : items) {
    it.second(cv::Point(x0, y));
    put_text(img, it.first, cv::Point(x0 + 44, y + 5), 0.45);
    y += 24;
  }
}

// OpenCV's JET colour map as a 256-entry table, built once per figure.
class Jet {
 public:
  Jet() {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
    cv::applyColorMap(ramp, lut_, cv::COLORMAP_JET);
  }
  cv::Vec3b operator()(double t) const {  // t in [0, 1]
    return lut_.at<cv::Vec3b>(0, static_cast<int>(std::lround(255.0 * std::clamp(t, 0.0, 1.0))));
  }

 private:
  cv::Mat lut_;
};

void colour_bar(cv::Mat& img, cv::Point at, int h, double vmax) {
  const Jet jet;
  for (int i = 0; i < h; ++i) {
    const cv::Vec3b c = jet(1.0 - static_cast<double>(i) / (h - 1));
    cv::line(img, at + cv::Point(0, i), at + cv::Point(16, i), cv::Scalar(c[0], c[1], c[2]), 1);
  }
  cv::rectangle(img, at, at + cv::Point(16, h), kBlack, 1);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", vmax);
  put_text(img, buf, at + cv::Point(22, 8), 0.4);
  put_text(img, "0", at + cv::Point(22, h), 0.4);
  put_text(img, "risk R", at + cv::Point(-6, -8), 0.4);
}

}  // namespace

cv::Mat draw_risk_heatmap(const RiskGridMap& risk, const Vec2& lo, const Vec2& hi, int width_px,
                          const std::string& title, double saturate, const Vec2& arrow) {
  const int margin = 40, bar = 90;
  const double span_x = hi.x() - lo.x(), span_y = hi.y() - lo.y();
  const int w = width_px, h = static_cast<int>(std::lround(width_px * span_y / span_x));
  cv::Mat values(h, w, CV_64FC1);
  double vmax = 0.0;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const Vec2 p(lo.x() + (c + 0.5) * span_x / w, hi.y() - (r + 0.5) * span_y / h);
      const double v = risk.risk_at(p);
      values.at<double>(r, c) = v;
      vmax = std::max(vmax, v);
    }
  vmax *= saturate;
  cv::Mat img(h + 2 * margin, w + 2 * margin + bar, CV_8UC3, kWhite);
  const Jet jet;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) img.at<cv::Vec3b>(r + margin, c + margin) = jet(vmax > 0 ? values.at<double>(r, c) / vmax : 0.0);
  cv::rectangle(img, cv::Point(margin, margin), cv::Point(margin + w, margin + h), kBlack, 1);
  // Axis labels at the box corners and centre.
  char buf[32];
  for (int k = 0; k <= 4; ++k) {
    const double fx = lo.x() + k * span_x / 4, fy = lo.y() + k * span_y / 4;
    std::snprintf(buf, sizeof buf, "%g", fx);
    put_text(img, buf, cv::Point(margin + k * w / 4 - 8, margin + h + 17), 0.4);
    std::snprintf(buf, sizeof buf, "%g", fy);
    put_text(img, buf, cv::Point(6, margin + h - k * h / 4 + 4), 0.4);
  }
  if (arrow.norm() > 0) {
    auto to_px = [&](const Vec2& p) {
      return cv::Point2d(margin + (p.x() - lo.x()) / span_x * w, margin + (hi.y() - p.y()) / span_y * h);
    };
    const Vec2 tip = arrow * (0.3 * std::min(span_x, span_y) / arrow.norm());
    cv::arrowedLine(img, pt(to_px(Vec2::Zero())), pt(to_px(tip)), kWhite, 2, cv::LINE_AA, 0, 0.2);
    put_text(img, "v", pt(to_px(tip * 1.12)) + cv::Point(-4, 4), 0.5, 1, kWhite);
  }
  put_text(img, title, cv::Point(margin, 25), 0.5, 1);
  colour_bar(img, cv::Point(margin + w + 25, margin + 20), h - 40, vmax);
  if (saturate < 1.0) put_text(img, "(saturated)", cv::Point(margin + w + 8, margin + h + 17), 0.35);
  return img;
}

cv::Mat draw_risk_gradient_map(const RiskGridMap& risk, const Grid2D<uint8_t>& cells,
                               const std::vector<FigureBlock>& blocks, int arrow_every, const std::string& title,
                               const GridFigureStyle& style) {
  GridFigureStyle st = style;
  st.legend_px = 60;
  const Frame f{cells.width(), cells.height(), st};
  cv::Mat img(f.image_size(), CV_8UC3, kWhite);
  const Jet jet;
  double vmax = 0.0;
  const int wpx = cells.width() * st.cell_px, hpx = cells.height() * st.cell_px;
  for (int r = 0; r < hpx; ++r)
    for (int c = 0; c < wpx; ++c)
      vmax = std::max(vmax, risk.risk_at(Vec2((c + 0.5) / st.cell_px, cells.height() - (r + 0.5) / st.cell_px)));
  for (int r = 0; r < hpx; ++r)
    for (int c = 0; c < wpx; ++c) {
      const double v = risk.risk_at(Vec2((c + 0.5) / st.cell_px, cells.height() - (r + 0.5) / st.cell_px));
      img.at<cv::Vec3b>(st.margin_px + r, st.margin_px + c) = jet(vmax > 0 ? v / vmax : 0.0);
    }
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells.at_index(i)) cv::rectangle(img, f.rect(cells.cell_of(i)), kBlack, 1);
  for (const FigureBlock& b : blocks)
    for (const Cell& c : b.home) cv::rectangle(img, f.rect(c), kWhite, 2);
  double gmax = 0.0;
  for (size_t i = 0; i < cells.size(); ++i) gmax = std::max(gmax, risk.gradient(cells.cell_of(i)).norm());
  const double arrow_len = 0.8 * arrow_every * st.cell_px;
  const int first = arrow_every / 2;  // arrows stay one half-spacing inside the border
  for (int y = first; y < cells.height() - first; y += arrow_every)
    for (int x = first; x < cells.width() - first; x += arrow_every) {
      const Vec2 g = risk.gradient(Cell{x, y});
      const double n = g.norm();
      if (n < 0.02 * gmax || n < 1e-9) continue;  // flat: no meaningful direction
      // Length grows with |grad R| relative to the steepest, with a floor so weak slopes stay visible.
      const double len = arrow_len * std::clamp(0.4 + 0.6 * std::sqrt(n / gmax), 0.4, 1.0);
      const cv::Point2d a = f.center(Cell{x, y});
      const cv::Point2d b = a + cv::Point2d(-g.x() / n * len, g.y() / n * len);  // image y is down
      cv::arrowedLine(img, pt(a), pt(b), kArrowRed, 1, cv::LINE_AA, 0, 0.3);
    }
  draw_axes(img, f);
  put_text(img, title, cv::Point(st.margin_px, 25), 0.5, 1);
  colour_bar(img, cv::Point(st.margin_px + wpx + 25, st.margin_px + 20), hpx - 40, vmax);
  return img;
}

cv::Mat draw_path_comparison(const Grid2D<uint8_t>& cells, const std::vector<FigureBlock>& blocks, Cell start,
                             Cell goal, const std::vector<FigurePath>& paths, const std::string& title,
                             const GridFigureStyle& style) {
  const Frame f{cells.width(), cells.height(), style};
  cv::Mat img(f.image_size(), CV_8UC3, kWhite);
  for (int x = 0; x <= f.width; ++x)
    cv::line(img, pt(f.center(x, 0)), pt(f.center(x, f.height)), cv::Scalar(235, 235, 235), 1);
  for (int y = 0; y <= f.height; ++y)
    cv::line(img, pt(f.center(0, y)), pt(f.center(f.width, y)), cv::Scalar(235, 235, 235), 1);
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells.at_index(i)) cv::rectangle(img, f.rect(cells.cell_of(i)), kBlack, cv::FILLED);
  draw_blocks(img, f, blocks);
  for (const FigurePath& p : paths) {
    std::vector<cv::Point2d> pts;
    for (const Cell& c : p.cells) pts.push_back(f.center(c));
    stroke(img, pts, p.bgr, p.style, p.thickness);
  }
  const int r = std::max(4, style.cell_px / 2);
  cv::circle(img, pt(f.center(start)), r, kGreen, cv::FILLED, cv::LINE_AA);
  cv::circle(img, pt(f.center(goal)), r, kRed, cv::FILLED, cv::LINE_AA);
  draw_axes(img, f);
  put_text(img, title, cv::Point(style.margin_px, 25), 0.5, 1);

  std::vector<std::pair<std::string, std::function<void(cv::Point)>>> items;
  for (const FigurePath& p : paths)
    items.push_back({p.label, [&img, p](cv::Point at) {
                       stroke(img, {cv::Point2d(at.x, at.y), cv::Point2d(at.x + 36, at.y)}, p.bgr, p.style, p.thickness);
                     }});
  items.push_back({"static obstacle", [&img](cv::Point at) { cv::rectangle(img, at + cv::Point(10, -7), at + cv::Point(24, 7), kBlack, cv::FILLED); }});
  items.push_back({"high-risk (movable)", [&img](cv::Point at) { cv::rectangle(img, at + cv::Point(10, -7), at + cv::Point(24, 7), kBlue, cv::FILLED); }});
  bool any_moved = false;
  for (const FigureBlock& b : blocks) any_moved = any_moved || !b.final_cells.empty();
  if (any_moved)
    items.push_back({"... where it ended", [&img](cv::Point at) { cv::rectangle(img, at + cv::Point(10, -7), at + cv::Point(24, 7), kLightBlue, cv::FILLED); }});
  items.push_back({"start", [&img, r](cv::Point at) { cv::circle(img, at + cv::Point(17, 0), r, kGreen, cv::FILLED, cv::LINE_AA); }});
  items.push_back({"goal", [&img, r](cv::Point at) { cv::circle(img, at + cv::Point(17, 0), r, kRed, cv::FILLED, cv::LINE_AA); }});
  draw_legend(img, f, items);
  return img;
}

}  // namespace ranav
