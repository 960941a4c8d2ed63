#include "render/charts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "common/format.hpp"
#include "render/palette.hpp"

namespace ranav {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kAxis(60, 60, 60), kGrid(225, 225, 225);
/// Plot area insets (px): left for the y labels, bottom for the x labels.
constexpr int kLeft = 70, kRight = 20, kTop = 45, kBottom = 110;

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45, const cv::Scalar& c = kBlack) {
  cv::putText(img, s, p, kFont, scale, c, 1, cv::LINE_AA);
}

/// Text centred on x.
void text_c(cv::Mat& img, const std::string& s, int x, int y, double scale = 0.45) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  text(img, s, cv::Point(x - sz.width / 2, y), scale);
}

/// A label under the x axis, rotated by 90 degrees when it does not fit the slot.
void x_label(cv::Mat& img, const std::string& s, int x, int y, int slot) {
  int base = 0;
  const double scale = 0.42;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (sz.width <= slot) {
    text_c(img, s, x, y + 16, scale);
    return;
  }
  cv::Mat tmp(sz.height + base + 4, sz.width + 4, CV_8UC3, kWhite);
  text(tmp, s, cv::Point(2, sz.height + 2), scale);
  cv::Mat rot;
  cv::rotate(tmp, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = std::clamp(x - rot.cols / 2, 0, img.cols - rot.cols);
  const int h = std::min(rot.rows, img.rows - y - 4);
  if (h > 0) rot(cv::Rect(0, rot.rows - h, rot.cols, h)).copyTo(img(cv::Rect(x0, y + 4, rot.cols, h)));
}

/// The bottom margin for x labels: it grows with the longest (rotated)
/// label, up to half the chart's height.
int label_margin(const std::vector<std::string>& labels, const RenderParams& params) {
  int longest = 0;
  for (const auto& s : labels) {
    int base = 0;
    longest = std::max(longest, cv::getTextSize(s, kFont, 0.42, 1, &base).width);
  }
  return std::clamp(longest + 16, kBottom, params.chart_height / 2);
}

/// The axes of a chart of rates from 0 to 1: grid lines every 0.1, labels
/// every 0.2, in the box x0..x1, y0 (top)..y1 (bottom).
void rate_axes(cv::Mat& img, int x0, int x1, int y0, int y1) {
  for (int k = 0; k <= 10; ++k) {
    const int y = y1 - (y1 - y0) * k / 10;
    cv::line(img, cv::Point(x0, y), cv::Point(x1, y), k % 5 == 0 ? cv::Scalar(200, 200, 200) : kGrid, 1);
    if (k % 2 == 0) text(img, fmt("%.1f", k / 10.0), cv::Point(x0 - 35, y + 5));
  }
  cv::line(img, cv::Point(x0, y0), cv::Point(x0, y1), kAxis, 1);
  cv::line(img, cv::Point(x0, y1), cv::Point(x1, y1), kAxis, 1);
}

std::string row_label(const SummaryRow& r) {
  std::string s = r.scenario + "/" + r.planner;
  for (auto it = r.params.begin(); it != r.params.end(); ++it) s += " " + it.key() + "=" + it.value().dump();
  return s;
}

}  // namespace

cv::Mat chart_success_rates(const std::vector<SummaryRow>& rows, const RenderParams& params) {
  std::vector<std::string> labels;
  for (const auto& r : rows) labels.push_back(row_label(r) + " n=" + std::to_string(r.trials));
  const int bottom = label_margin(labels, params);
  cv::Mat img(params.chart_height + bottom - kBottom, params.chart_width, CV_8UC3, kWhite);
  const int x0 = kLeft, x1 = img.cols - kRight, y0 = kTop, y1 = img.rows - bottom;
  text(img, "Success rate with Wilson 95 % interval", cv::Point(kLeft, 25), 0.6);
  rate_axes(img, x0, x1, y0, y1);
  if (rows.empty()) return img;
  std::map<std::string, size_t> planner_index;
  for (const auto& r : rows) planner_index.emplace(r.planner, planner_index.size());
  const double slot = static_cast<double>(x1 - x0) / rows.size();
  auto y_of = [&](double v) { return static_cast<int>(std::lround(y1 - (y1 - y0) * std::clamp(v, 0.0, 1.0))); };
  for (size_t i = 0; i < rows.size(); ++i) {
    const SummaryRow& r = rows[i];
    const int cx = static_cast<int>(std::lround(x0 + slot * (i + 0.5)));
    const int half = std::max(2, static_cast<int>(slot * 0.3));
    cv::rectangle(img, cv::Point(cx - half, y_of(r.success_rate)), cv::Point(cx + half, y1),
                  planner_bgr(planner_index[r.planner]), cv::FILLED);
    const int lo = y_of(r.success_ci_low), hi = y_of(r.success_ci_high), cap = std::max(2, half / 2);
    cv::line(img, cv::Point(cx, lo), cv::Point(cx, hi), kBlack, 2, cv::LINE_AA);
    cv::line(img, cv::Point(cx - cap, lo), cv::Point(cx + cap, lo), kBlack, 2, cv::LINE_AA);
    cv::line(img, cv::Point(cx - cap, hi), cv::Point(cx + cap, hi), kBlack, 2, cv::LINE_AA);
    text_c(img, fmt("%.2f", r.success_rate), cx, std::max(y0 - 4, hi - 6), 0.38);
    x_label(img, row_label(r) + " n=" + std::to_string(r.trials), cx, y1, static_cast<int>(slot));
  }
  return img;
}

cv::Mat chart_plan_times(const std::vector<TrialRecord>& records, const RenderParams& params) {
  cv::Mat img(params.chart_height, params.chart_width, CV_8UC3, kWhite);
  const int x0 = kLeft, x1 = img.cols - kRight, y0 = kTop, y1 = img.rows - kBottom;
  text(img, "Planning time per call (thread CPU, ms, log scale): box p25-p75, whiskers p5-p95",
       cv::Point(kLeft, 25), 0.5);
  std::map<std::string, std::vector<double>> by_planner;
  for (const auto& r : records)
    for (double v : r.plan_ms_samples)
      if (std::isfinite(v)) by_planner[r.planner].push_back(std::max(v, 1e-4));
  double lo = 1e300, hi = 0.0;
  for (const auto& [p, v] : by_planner)
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  if (by_planner.empty()) lo = 0.01, hi = 100.0;
  const double d0 = std::floor(std::log10(lo)), d1 = std::max(d0 + 1.0, std::ceil(std::log10(hi)));
  auto y_of = [&](double v) {
    return static_cast<int>(std::lround(y1 - (y1 - y0) * (std::log10(std::max(v, 1e-300)) - d0) / (d1 - d0)));
  };
  for (double d = d0; d <= d1; d += 1.0) {
    const int y = y_of(std::pow(10.0, d));
    cv::line(img, cv::Point(x0, y), cv::Point(x1, y), kGrid, 1);
    text(img, fmt("%g", std::pow(10.0, d)), cv::Point(8, y + 5));
  }
  cv::line(img, cv::Point(x0, y0), cv::Point(x0, y1), kAxis, 1);
  cv::line(img, cv::Point(x0, y1), cv::Point(x1, y1), kAxis, 1);
  const double slot = static_cast<double>(x1 - x0) / std::max<size_t>(1, by_planner.size());
  size_t i = 0;
  for (const auto& [name, v] : by_planner) {
    const int cx = static_cast<int>(std::lround(x0 + slot * (i + 0.5)));
    const int half = std::max(3, static_cast<int>(slot * 0.25));
    const cv::Scalar col = planner_bgr(i);
    const int p5 = y_of(percentile(v, 5)), p25 = y_of(percentile(v, 25)), p50 = y_of(percentile(v, 50)),
              p75 = y_of(percentile(v, 75)), p95 = y_of(percentile(v, 95));
    cv::line(img, cv::Point(cx, p5), cv::Point(cx, p95), kBlack, 1, cv::LINE_AA);
    cv::line(img, cv::Point(cx - half / 2, p5), cv::Point(cx + half / 2, p5), kBlack, 1);
    cv::line(img, cv::Point(cx - half / 2, p95), cv::Point(cx + half / 2, p95), kBlack, 1);
    cv::rectangle(img, cv::Point(cx - half, p75), cv::Point(cx + half, p25), col, cv::FILLED);
    cv::rectangle(img, cv::Point(cx - half, p75), cv::Point(cx + half, p25), kBlack, 1);
    cv::line(img, cv::Point(cx - half, p50), cv::Point(cx + half, p50), kWhite, 2);
    cv::circle(img, cv::Point(cx, y_of(*std::max_element(v.begin(), v.end()))), 3, kBlack, cv::FILLED, cv::LINE_AA);
    text_c(img, "p50 " + fmt("%.3g", percentile(v, 50)) + " ms", cx, p95 - 8, 0.38);
    x_label(img, name + " (" + std::to_string(v.size()) + " calls)", cx, y1, static_cast<int>(slot));
    ++i;
  }
  return img;
}

std::vector<std::string> swept_keys(const std::vector<SummaryRow>& rows) {
  std::set<std::string> keys;
  for (const auto& r : rows)
    for (auto it = r.params.begin(); it != r.params.end(); ++it) keys.insert(it.key());
  return {keys.begin(), keys.end()};
}

cv::Mat chart_sweep_heatmap(const std::vector<SummaryRow>& rows, const std::string& scenario,
                            const std::string& planner, const std::string& key_x, const std::string& key_y,
                            const RenderParams& params) {
  // Values sorted as JSON (numbers numerically); trials pooled over other keys.
  std::set<nlohmann::json> xs, ys;
  std::map<std::pair<nlohmann::json, nlohmann::json>, std::pair<int, int>> cells;  // success, trials
  for (const auto& r : rows) {
    if (r.scenario != scenario || r.planner != planner) continue;
    if (!r.params.contains(key_x) || !r.params.contains(key_y)) continue;
    xs.insert(r.params[key_x]);
    ys.insert(r.params[key_y]);
    auto& c = cells[{r.params[key_x], r.params[key_y]}];
    c.first += r.success;
    c.second += r.trials;
  }
  cv::Mat img(params.chart_height, params.chart_width, CV_8UC3, kWhite);
  text(img, "Success rate: " + scenario + " / " + planner, cv::Point(kLeft, 25), 0.6);
  if (xs.empty() || ys.empty()) return img;
  const int legend = 80;
  const int x0 = kLeft + 40, x1 = img.cols - kRight - legend, y0 = kTop, y1 = img.rows - 70;
  const double cw = static_cast<double>(x1 - x0) / xs.size(), ch = static_cast<double>(y1 - y0) / ys.size();
  // A red (0) to green (1) ramp, readable in print.
  auto ramp = [](double q) {
    q = std::clamp(q, 0.0, 1.0);
    return cv::Scalar(60, 60 + 160 * q, 220 - 160 * q);
  };
  size_t ix = 0;
  for (const auto& x : xs) {
    size_t iy = 0;
    for (const auto& y : ys) {
      const cv::Point a(static_cast<int>(x0 + cw * ix), static_cast<int>(y1 - ch * (iy + 1)));
      const cv::Point b(static_cast<int>(x0 + cw * (ix + 1)), static_cast<int>(y1 - ch * iy));
      auto it = cells.find({x, y});
      if (it != cells.end() && it->second.second > 0) {
        const double q = static_cast<double>(it->second.first) / it->second.second;
        cv::rectangle(img, a, b, ramp(q), cv::FILLED);
        text_c(img, fmt("%.2f", q), (a.x + b.x) / 2, (a.y + b.y) / 2, 0.5);
        text_c(img, "n=" + std::to_string(it->second.second), (a.x + b.x) / 2, (a.y + b.y) / 2 + 16, 0.38);
      } else {
        cv::rectangle(img, a, b, cv::Scalar(235, 235, 235), cv::FILLED);
      }
      cv::rectangle(img, a, b, kWhite, 1);
      if (ix == 0) text(img, y.dump(), cv::Point(8, (a.y + b.y) / 2 + 5));
      ++iy;
    }
    text_c(img, x.dump(), static_cast<int>(x0 + cw * (ix + 0.5)), y1 + 18);
    ++ix;
  }
  text_c(img, key_x, (x0 + x1) / 2, y1 + 45, 0.5);
  text(img, key_y, cv::Point(8, y0 - 8), 0.5);
  for (int k = 0; k <= 100; ++k) {  // colour bar
    const int y = y1 - (y1 - y0) * k / 100;
    cv::line(img, cv::Point(x1 + 20, y), cv::Point(x1 + 40, y), ramp(k / 100.0), 2);
  }
  text(img, "1.0", cv::Point(x1 + 44, y0 + 5));
  text(img, "0.0", cv::Point(x1 + 44, y1));
  return img;
}

cv::Mat chart_leaderboard(const Leaderboard& board, const RenderParams& params) {
  // Groups of bars: overall, each family, each blind-flight band; one bar a planner.
  std::vector<std::string> labels{"overall"};
  for (const auto& f : board.families) labels.push_back(f);
  for (const auto& b : board.bands) labels.push_back("band " + b);
  const size_t n_planners = board.planners.size();
  const size_t families = board.families.size();
  auto stats = [&](const PlannerBoard& pb, size_t g) -> const GroupStats& {
    if (g == 0) return pb.overall;
    return g <= families ? pb.family.at(board.families[g - 1]) : pb.band.at(board.bands[g - 1 - families]);
  };
  if (n_planners > 0)
    for (size_t g = 0; g < labels.size(); ++g) labels[g] += " n=" + std::to_string(stats(board.planners[0], g).trials);
  const int bottom = label_margin(labels, params);
  cv::Mat img(params.chart_height + bottom - kBottom,
              std::max(params.chart_width, static_cast<int>(labels.size() * (n_planners * 14 + 20)) + kLeft + kRight),
              CV_8UC3, kWhite);
  const int x0 = kLeft, x1 = img.cols - kRight, y0 = kTop + 20, y1 = img.rows - bottom;
  text(img, "Success per planner with Wilson 95 % interval: overall, per family, per blind-flight band",
       cv::Point(kLeft, 22), 0.55);
  for (size_t i = 0; i < n_planners; ++i) {
    const int lx = kLeft + static_cast<int>(i) * 130;
    cv::rectangle(img, cv::Point(lx, 34), cv::Point(lx + 12, 46), planner_bgr(i), cv::FILLED);
    text(img, board.planners[i].planner, cv::Point(lx + 16, 45), 0.42);
  }
  rate_axes(img, x0, x1, y0, y1);
  if (n_planners == 0) return img;
  auto y_of = [&](double v) { return static_cast<int>(std::lround(y1 - (y1 - y0) * std::clamp(v, 0.0, 1.0))); };
  const double slot = static_cast<double>(x1 - x0) / labels.size();
  for (size_t g = 0; g < labels.size(); ++g) {
    const double bar = slot * 0.8 / n_planners;
    for (size_t i = 0; i < n_planners; ++i) {
      const PlannerBoard& pb = board.planners[i];
      const GroupStats& s = stats(pb, g);
      if (s.trials == 0) continue;
      const int left = static_cast<int>(std::lround(x0 + slot * g + slot * 0.1 + bar * i));
      const int right = static_cast<int>(std::lround(left + bar * 0.85));
      const int cx = (left + right) / 2;
      cv::rectangle(img, cv::Point(left, y_of(static_cast<double>(s.success) / s.trials)), cv::Point(right, y1),
                    planner_bgr(i), cv::FILLED);
      const int lo = y_of(s.ci.low), hi = y_of(s.ci.high);
      cv::line(img, cv::Point(cx, lo), cv::Point(cx, hi), kBlack, 1, cv::LINE_AA);
      cv::line(img, cv::Point(cx - 2, lo), cv::Point(cx + 2, lo), kBlack, 1, cv::LINE_AA);
      cv::line(img, cv::Point(cx - 2, hi), cv::Point(cx + 2, hi), kBlack, 1, cv::LINE_AA);
    }
    const int cx = static_cast<int>(std::lround(x0 + slot * (g + 0.5)));
    x_label(img, labels[g], cx, y1, static_cast<int>(slot));
  }
  return img;
}

}  // namespace ranav
