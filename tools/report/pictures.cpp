// Pictures of `bevsim report`, drawn with OpenCV: scenario maps with trajectories, and
// metric-versus-horizon plots. Text in pictures is ASCII only (OpenCV's Hershey fonts).
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/world/error.hpp"
#include "tools/report/report.hpp"

namespace bevsim::tools {
namespace {

// Polygons and lines are drawn with 3 fractional bits, so that thin lanes far from the origin
// keep their shape at small scales.
constexpr int kShift = 3;
constexpr double kSubpixel = 1 << kShift;

const cv::Scalar kCollisionColour(30, 30, 220);
const cv::Scalar kReferenceColour(20, 20, 20);
const cv::Scalar kText(40, 40, 40);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Network coordinates can be kilometres outside the picture; clamping keeps the fixed-point
// coordinates inside int without changing what is visible.
cv::Point fixed_point(const cv::Point2d& p) {
  const double lim = 1e6;
  return {static_cast<int>(std::lround(std::clamp(p.x, -lim, lim) * kSubpixel)),
          static_cast<int>(std::lround(std::clamp(p.y, -lim, lim) * kSubpixel))};
}

std::vector<cv::Point> fixed_points(const TopDownView& view, const std::vector<Vec2>& world) {
  std::vector<cv::Point> out;
  out.reserve(world.size());
  for (const Vec2& p : world) out.push_back(fixed_point(view.pixel_from_world(p)));
  return out;
}

void fill_polygon(cv::Mat& img, const TopDownView& view, const Polygon& polygon, const cv::Scalar& colour) {
  if (polygon.size() < 3) return;
  const std::vector<std::vector<cv::Point>> contours{fixed_points(view, polygon)};
  cv::fillPoly(img, contours, colour, cv::LINE_AA, kShift);
}

void draw_polyline(cv::Mat& img, const TopDownView& view, const std::vector<Vec2>& line, const cv::Scalar& colour,
                   int thickness) {
  if (line.size() < 2) return;
  const std::vector<std::vector<cv::Point>> lines{fixed_points(view, line)};
  cv::polylines(img, lines, false, colour, thickness, cv::LINE_AA, kShift);
}

// A dashed polyline in pixel space: `dash_px` on, `dash_px` off, continuing across vertices.
void draw_dashed(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, int thickness,
                 double dash_px) {
  double phase = 0.0;  // distance into the current on/off period
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], d = pts[i] - pts[i - 1];
    const double len = std::hypot(d.x, d.y);
    double s = 0.0;
    while (s < len) {
      const double in_period = std::fmod(phase, 2 * dash_px);
      const double step = std::min(len - s, (in_period < dash_px ? dash_px : 2 * dash_px) - in_period);
      if (in_period < dash_px && step > 0)
        cv::line(img, fixed_point(a + d * (s / len)), fixed_point(a + d * ((s + step) / len)), colour, thickness,
                 cv::LINE_AA, kShift);
      s += step;
      phase += step;
    }
  }
}

void put_text(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour,
              int thickness = 1) {
  cv::putText(img, text, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

// Text on a pale box, readable over the map.
void put_label(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::rectangle(img, at + cv::Point(-3, baseline + 3), at + cv::Point(size.width + 3, -size.height - 4),
                cv::Scalar(250, 250, 250), cv::FILLED);
  put_text(img, text, at, scale, colour);
}

void draw_collision_marker(cv::Mat& img, const cv::Point2d& p) {
  const int r = 9;
  cv::circle(img, fixed_point(p), r * static_cast<int>(kSubpixel), kCollisionColour, 2, cv::LINE_AA, kShift);
  const cv::Point2d a(r * 0.65, r * 0.65), b(r * 0.65, -r * 0.65);
  cv::line(img, fixed_point(p - a), fixed_point(p + a), kCollisionColour, 2, cv::LINE_AA, kShift);
  cv::line(img, fixed_point(p - b), fixed_point(p + b), kCollisionColour, 2, cv::LINE_AA, kShift);
}

// 1, 2 or 5 times a power of ten, the largest not above `x`.
double nice_floor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

// A round number (1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten), the smallest not below
// `x`: an axis top whose fifths are readable.
double nice_ceil(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * p >= x * (1 - 1e-12)) return m * p;
  return 10 * p;
}

void draw_road_map(cv::Mat& img, const TopDownView& view, const RoadMap& map) {
  const cv::Scalar sidewalk(196, 208, 214), road(150, 150, 150), junction(140, 140, 140), boundary(205, 205, 205),
      crosswalk(232, 232, 232);
  for (const Lane& lane : map.lanes)
    if (!lane.drivable) fill_polygon(img, view, lane.polygon, sidewalk);
  for (const Lane& lane : map.lanes)
    if (lane.drivable) fill_polygon(img, view, lane.polygon, road);
  for (const Junction& j : map.junctions) fill_polygon(img, view, j.polygon, junction);
  for (const Crosswalk& c : map.crosswalks) fill_polygon(img, view, c.polygon, crosswalk);
  // Boundaries of the normal lanes only: inside junctions the connector lanes overlap and their
  // boundaries would be a tangle.
  for (const Lane& lane : map.lanes)
    if (lane.drivable && !lane.internal) {
      draw_polyline(img, view, lane.left_boundary, boundary, 1);
      draw_polyline(img, view, lane.right_boundary, boundary, 1);
    }
}

// A scale bar (bottom left) and a north arrow (top right) over the map area.
void draw_scale_and_north(cv::Mat& img, const TopDownView& view) {
  const double bar_m = nice_floor(0.2 * view.width / view.px_per_m);
  const int bar_px = static_cast<int>(std::lround(bar_m * view.px_per_m));
  const cv::Point origin(14, view.height - 14);
  char text[32];
  std::snprintf(text, sizeof text, "%g m", bar_m);
  cv::rectangle(img, origin + cv::Point(-6, 8), origin + cv::Point(bar_px + 50, -20), cv::Scalar(250, 250, 250),
                cv::FILLED);
  cv::rectangle(img, origin, origin + cv::Point(bar_px, -5), kText, cv::FILLED);
  put_text(img, text, origin + cv::Point(bar_px + 6, 0), 0.45, kText);

  const cv::Point tip(view.width - 24, 14), base(view.width - 24, 44);
  cv::arrowedLine(img, base, tip, kText, 2, cv::LINE_AA, 0, 0.35);
  put_text(img, "N", base + cv::Point(-6, 18), 0.5, kText, 1);
}

}  // namespace

cv::Scalar policy_colour(std::size_t i) {
  // Tableau 10 in BGR, red left out (it marks collisions).
  static const cv::Scalar palette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},   {189, 103, 148},
                                       {75, 86, 140},  {194, 119, 227}, {34, 189, 188}, {207, 190, 23},
                                       {127, 127, 127}};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

TopDownView fit_top_down_view(const std::vector<Vec2>& points, int longest_side_px, double margin_m) {
  if (longest_side_px < 16) throw Error("picture size: " + std::to_string(longest_side_px) + " px is too small");
  Vec2 lo(0.0, 0.0), hi(0.0, 0.0);
  bool any = false;
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    if (!any) {
      lo = hi = p;
      any = true;
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double min_extent_m = 20.0;
  for (int k = 0; k < 2; ++k) {
    const double grow = std::max(0.0, min_extent_m - (hi[k] - lo[k])) / 2;
    lo[k] -= grow + margin_m;
    hi[k] += grow + margin_m;
  }
  // A long straight run (a highway) would give a picture a few pixels tall with no map to see:
  // the shorter side is grown to at least kMinAspect of the longer one.
  constexpr double kMinAspect = 0.45;
  for (int k = 0; k < 2; ++k) {
    const double other = hi[1 - k] - lo[1 - k], side = hi[k] - lo[k];
    const double grow = std::max(0.0, kMinAspect * other - side) / 2;
    lo[k] -= grow;
    hi[k] += grow;
  }
  const double w_m = hi.x() - lo.x(), h_m = hi.y() - lo.y();
  TopDownView view;
  view.px_per_m = longest_side_px / std::max(w_m, h_m);
  view.width = std::max(1, static_cast<int>(std::lround(w_m * view.px_per_m)));
  view.height = std::max(1, static_cast<int>(std::lround(h_m * view.px_per_m)));
  view.min_x = lo.x();
  view.max_y = hi.y();
  return view;
}

ScenarioPicture scenario_picture(const std::string& title, const std::vector<PictureTrace>& traces,
                                 const RoadMap* map, const std::string& map_note, int longest_side_px) {
  const TrajectoryTrace* reference = nullptr;
  for (const PictureTrace& t : traces)
    if (t.trace && !t.trace->reference_path.empty()) {
      reference = t.trace;
      break;
    }
  std::vector<Vec2> extent;
  if (reference) extent = reference->reference_path;
  for (const PictureTrace& t : traces) {
    if (!t.trace) continue;
    extent.insert(extent.end(), t.trace->ego_path.begin(), t.trace->ego_path.end());
    for (const RunEvent& e : t.trace->events)
      if (e.type == "collision") extent.emplace_back(e.x, e.y);
  }
  ScenarioPicture out;
  out.view = fit_top_down_view(extent, longest_side_px, 12.0);
  const TopDownView& view = out.view;

  // Map area.
  cv::Mat area(view.height, view.width, CV_8UC3, map ? cv::Scalar(222, 232, 226) : cv::Scalar(250, 250, 250));
  if (map) {
    draw_road_map(area, view, *map);
  } else {
    // Without a map, a 10 m grid keeps distances readable.
    const double step_m = std::max(10.0, nice_ceil(40.0 / view.px_per_m));
    const double x1 = view.min_x + view.width / view.px_per_m, y0 = view.max_y - view.height / view.px_per_m;
    for (double x = std::ceil(view.min_x / step_m) * step_m; x <= x1; x += step_m)
      cv::line(area, fixed_point(view.pixel_from_world({x, view.max_y})), fixed_point(view.pixel_from_world({x, y0})),
               cv::Scalar(225, 225, 225), 1, cv::LINE_8, kShift);
    for (double y = std::ceil(y0 / step_m) * step_m; y <= view.max_y; y += step_m)
      cv::line(area, fixed_point(view.pixel_from_world({view.min_x, y})), fixed_point(view.pixel_from_world({x1, y})),
               cv::Scalar(225, 225, 225), 1, cv::LINE_8, kShift);
  }
  // Paths that coincide (an expert replay follows the reference exactly) would hide each other:
  // earlier policies are drawn wider, so each shows as a band around the next, and the thin
  // dashed reference goes on top.
  std::size_t drawn = 0, n_paths = 0;
  for (const PictureTrace& t : traces) n_paths += t.trace && !t.trace->ego_path.empty();
  for (const PictureTrace& t : traces) {
    if (!t.trace || t.trace->ego_path.empty()) continue;
    const int thickness = 2 + 2 * static_cast<int>(std::min<std::size_t>(n_paths - 1 - drawn++, 3));
    draw_polyline(area, view, t.trace->ego_path, t.colour, thickness);
    cv::circle(area, fixed_point(view.pixel_from_world(t.trace->ego_path.back())),
               (thickness / 2 + 3) * static_cast<int>(kSubpixel), t.colour, cv::FILLED, cv::LINE_AA, kShift);
  }
  if (reference) {
    std::vector<cv::Point2d> px;
    for (const Vec2& p : reference->reference_path) px.push_back(view.pixel_from_world(p));
    draw_dashed(area, px, kReferenceColour, 1, 6.0);
    cv::circle(area, fixed_point(px.front()), 5 * static_cast<int>(kSubpixel), kReferenceColour, 2, cv::LINE_AA,
               kShift);
  }
  // Collisions last, so that no path hides them.
  for (const PictureTrace& t : traces) {
    if (!t.trace) continue;
    for (const RunEvent& e : t.trace->events)
      if (e.type == "collision") draw_collision_marker(area, view.pixel_from_world({e.x, e.y}));
  }
  draw_scale_and_north(area, view);
  if (!map && !map_note.empty()) put_label(area, map_note, {10, 22}, 0.5, cv::Scalar(20, 20, 160));

  // Legend strip: the title, then one sample per item, wrapped to the width.
  struct Item {
    std::string text;
    cv::Scalar colour;
    int kind;  // 0 dashed reference, 1 solid path, 2 collision
  };
  std::vector<Item> items;
  if (reference) items.push_back({"reference (expert pass)", kReferenceColour, 0});
  for (const PictureTrace& t : traces)
    if (t.trace && !t.trace->ego_path.empty()) items.push_back({t.label, t.colour, 1});
  items.push_back({"collision", kCollisionColour, 2});
  const int line_h = 24, width = std::max(view.width, 360);
  std::vector<std::pair<cv::Point, const Item*>> placed;
  cv::Point cursor(10, 2 * line_h);
  for (const Item& item : items) {
    const int w = 40 + cv::getTextSize(item.text, kFont, 0.45, 1, nullptr).width + 20;
    if (cursor.x + w > width && cursor.x > 10) cursor = {10, cursor.y + line_h};
    placed.push_back({cursor, &item});
    cursor.x += w;
  }
  const int strip_h = cursor.y + line_h / 2;
  cv::Mat image(view.height + strip_h, width, CV_8UC3, cv::Scalar(255, 255, 255));
  area.copyTo(image(cv::Rect(0, 0, view.width, view.height)));
  const int y0 = view.height;
  put_text(image, title, {10, y0 + line_h - 4}, 0.55, kText, 1);
  for (const auto& [at, item] : placed) {
    const cv::Point p = at + cv::Point(0, y0);
    const cv::Point2d a(p.x, p.y - 5), b(p.x + 30, p.y - 5);
    if (item->kind == 0) draw_dashed(image, {a, b}, item->colour, 1, 6.0);
    if (item->kind == 1) cv::line(image, a, b, item->colour, 2, cv::LINE_AA);
    if (item->kind == 2) draw_collision_marker(image, (a + b) * 0.5);
    put_text(image, item->text, p + cv::Point(38, 0), 0.45, kText);
  }
  out.image = image;
  return out;
}

namespace {

// The frame of a line plot: plot area, y grid with its values, title. `px` maps (x, y) to pixels.
struct PlotFrame {
  static constexpr int W = 640, H = 380, left = 70, right = 160, top = 40, bottom = 50;
  static constexpr int pw = W - left - right, ph = H - top - bottom;
  double xmax = 1.0, ymax = 1.0;
  cv::Point2d px(double x, double y) const {
    return {left + x / xmax * pw, top + ph - std::clamp(y / ymax, 0.0, 1.0) * ph};
  }
};

double axis_top(double vmax, std::optional<double> y_max) {
  return y_max && *y_max >= vmax ? *y_max : vmax > 0 ? nice_ceil(vmax * 1.05) : 1.0;
}

cv::Mat plot_canvas(const PlotFrame& f, const std::string& title, const std::string& x_label) {
  cv::Mat img(PlotFrame::H, PlotFrame::W, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int k = 0; k <= 5; ++k) {
    const double v = f.ymax * k / 5;
    const cv::Point2d p = f.px(0, v);
    cv::line(img, p, p + cv::Point2d(PlotFrame::pw, 0), k == 0 ? kText : cv::Scalar(225, 225, 225), 1);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    const int w = cv::getTextSize(text, kFont, 0.42, 1, nullptr).width;
    put_text(img, text, cv::Point(static_cast<int>(p.x) - w - 8, static_cast<int>(p.y) + 5), 0.42, kText);
  }
  cv::line(img, f.px(0, 0), f.px(0, f.ymax), kText, 1);
  const int label_w = cv::getTextSize(x_label, kFont, 0.45, 1, nullptr).width;
  put_text(img, x_label, {PlotFrame::left + PlotFrame::pw / 2 - label_w / 2, PlotFrame::H - 10}, 0.45, kText);
  put_text(img, title, {PlotFrame::left, 26}, 0.6, kText, 1);
  return img;
}

void x_tick(cv::Mat& img, const PlotFrame& f, double x, const std::string& text) {
  const cv::Point2d p = f.px(x, 0);
  cv::line(img, p, p + cv::Point2d(0, 5), kText, 1);
  const int w = cv::getTextSize(text, kFont, 0.42, 1, nullptr).width;
  put_text(img, text, cv::Point(static_cast<int>(p.x) - w / 2, static_cast<int>(p.y) + 20), 0.42, kText);
}

// A line through `points` (broken where one is missing), markers when asked, and its legend entry
// (the i-th). Earlier series are drawn wider, so that equal series (every policy at CR = 0) do not
// hide each other.
void plot_series(cv::Mat& img, const std::vector<std::optional<cv::Point2d>>& points,
                 const cv::Scalar& colour, const std::string& label, std::size_t i, std::size_t count, bool markers) {
  const int thickness = 2 + 2 * static_cast<int>(std::min<std::size_t>(count - 1 - i, 3));
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k]) continue;
    if (k > 0 && points[k - 1])
      cv::line(img, fixed_point(*points[k - 1]), fixed_point(*points[k]), colour, thickness, cv::LINE_AA, kShift);
    if (markers)
      cv::circle(img, fixed_point(*points[k]), (thickness / 2 + 3) * static_cast<int>(kSubpixel), colour, cv::FILLED,
                 cv::LINE_AA, kShift);
  }
  const cv::Point at(PlotFrame::left + PlotFrame::pw + 16, PlotFrame::top + 12 + static_cast<int>(i) * 22);
  cv::line(img, at + cv::Point(0, -5), at + cv::Point(24, -5), colour, 2, cv::LINE_AA);
  cv::circle(img, at + cv::Point(12, -5), 4, colour, cv::FILLED, cv::LINE_AA);
  const std::string shown = label.size() > 16 ? label.substr(0, 15) + "~" : label;
  put_text(img, shown, at + cv::Point(30, 0), 0.45, kText);
}

}  // namespace

cv::Mat horizon_plot(const std::string& title, const std::vector<double>& horizons_s,
                     const std::vector<HorizonSeries>& series, std::optional<double> y_max) {
  PlotFrame f;
  double vmax = 0.0;
  for (const HorizonSeries& s : series)
    for (const auto& v : s.values)
      if (v) vmax = std::max(vmax, *v);
  f.ymax = axis_top(vmax, y_max);
  f.xmax = (horizons_s.empty() ? 4.0 : *std::max_element(horizons_s.begin(), horizons_s.end())) * 1.0625;
  cv::Mat img = plot_canvas(f, title, "horizon");
  for (double t : horizons_s) {
    char text[16];
    std::snprintf(text, sizeof text, "%gs", t);
    x_tick(img, f, t, text);
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::vector<std::optional<cv::Point2d>> points;
    for (std::size_t k = 0; k < series[i].values.size() && k < horizons_s.size(); ++k)
      points.push_back(series[i].values[k] ? std::optional<cv::Point2d>(f.px(horizons_s[k], *series[i].values[k]))
                                           : std::nullopt);
    plot_series(img, points, series[i].colour, series[i].label, i, series.size(), true);
  }
  return img;
}

cv::Mat curve_plot(const std::string& title, const std::string& x_label, const std::vector<CurveSeries>& series,
                   std::optional<double> y_max) {
  PlotFrame f;
  double vmax = 0.0, xmax = 0.0;
  for (const CurveSeries& s : series)
    for (const auto& [x, y] : s.points) {
      vmax = std::max(vmax, y);
      xmax = std::max(xmax, x);
    }
  f.ymax = axis_top(vmax, y_max);
  f.xmax = xmax > 0 ? xmax * 1.0625 : 1.0;
  cv::Mat img = plot_canvas(f, title, x_label);
  const double tick = xmax > 0 ? nice_floor(xmax / 4) : 1.0;
  for (double x = 0; x <= xmax * (1 + 1e-9); x += tick) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    x_tick(img, f, x, text);
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::vector<std::optional<cv::Point2d>> points;
    for (const auto& [x, y] : series[i].points) points.emplace_back(f.px(x, y));
    plot_series(img, points, series[i].colour, series[i].label, i, series.size(), series[i].points.size() <= 60);
  }
  return img;
}

std::string encode_png(const cv::Mat& image, const std::string& what) {
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw Error(what + ": cannot encode PNG: " + e.what());
  }
  if (!ok) throw Error(what + ": cannot encode PNG");
  return std::string(bytes.begin(), bytes.end());
}

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace bevsim::tools
