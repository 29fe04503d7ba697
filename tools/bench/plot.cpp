// OTB-style precision and success plots: a framed plot area with ticks and
// a dotted grid, one anti-aliased curve per tracker, and a legend of
// "name [score]" sorted by score. Everything is drawn at twice the output
// size and shrunk with area averaging, which smooths the Hershey fonts.
#include "plot.h"

#include "error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr int kScale = 2;                    // supersampling factor
constexpr int kWidth = 800, kHeight = 620;   // output size
constexpr int kLeft = 82, kRight = 24, kTop = 72, kBottom = 66;  // plot area margins
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar kBlack (0, 0, 0);
const cv::Scalar kGrey (110, 110, 110);
const cv::Scalar kGrid (205, 205, 205);
const cv::Scalar kWhite (255, 255, 255);

// Thirteen colours (BGR) that stay apart on screen and on paper; beyond
// them the colours repeat with dashed lines.
const cv::Scalar kPalette[] = {
  { 40, 39, 214 }, { 180, 119, 31 }, { 44, 160, 44 }, { 14, 127, 255 },
  { 189, 103, 148 }, { 75, 86, 140 }, { 194, 119, 227 }, { 0, 0, 0 },
  { 34, 189, 188 }, { 207, 190, 23 }, { 112, 25, 25 }, { 128, 128, 0 },
  { 180, 0, 180 },
};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

int
s (double v)
{
  return (int) std::lround (v * kScale);
}

struct Frame
{
  double x0, x1, y0, y1;  // plot area, output pixels
  double x_max;

  cv::Point2d at (double x, double y) const
  {
    return { x0 + x / x_max * (x1 - x0), y1 - y * (y1 - y0) };
  }
};

cv::Point
to_canvas (cv::Point2d p)
{
  // Sub-pixel positions: 4 fractional bits for the anti-aliased drawing.
  return cv::Point ((int) std::lround (p.x * kScale * 16), (int) std::lround (p.y * kScale * 16));
}

void
draw_line (cv::Mat &img, cv::Point2d a, cv::Point2d b, const cv::Scalar &colour, double width)
{
  cv::line (img, to_canvas (a), to_canvas (b), colour, std::max (1, s (width)), cv::LINE_AA, 4);
}

// Along a-b, @on pixels drawn then @off skipped; @phase carries the pattern
// over from the previous segment of a polyline.
void
draw_dashed (cv::Mat &img, cv::Point2d a, cv::Point2d b, const cv::Scalar &colour,
    double width, double on, double off, double &phase)
{
  double length = cv::norm (b - a);
  double period = on + off;
  double t = 0;
  while (t < length) {
    double in_period = std::fmod (phase + t, period);
    double step = in_period < on ? on - in_period : period - in_period;
    double t_end = std::min (length, t + step);
    if (in_period < on)
      draw_line (img, a + (b - a) * (t / length), a + (b - a) * (t_end / length), colour, width);
    t = t_end;
  }
  phase = std::fmod (phase + length, period);
}

void
draw_text (cv::Mat &img, const std::string &str, double x, double y, double size,
    const cv::Scalar &colour, int thickness, double align)
{
  int baseline;
  cv::Size sz = cv::getTextSize (str, kFont, size * kScale, thickness * kScale, &baseline);
  cv::putText (img, str, cv::Point (s (x) - (int) (sz.width * align), s (y)), kFont,
      size * kScale, colour, thickness * kScale, cv::LINE_AA);
}

double
text_width (const std::string &str, double size, int thickness)
{
  int baseline;
  return cv::getTextSize (str, kFont, size * kScale, thickness * kScale, &baseline).width
      / (double) kScale;
}

// Text turned 90 degrees anticlockwise, centred on (x, y).
void
vertical_text (cv::Mat &img, const std::string &str, double x, double y, double size)
{
  int baseline;
  cv::Size sz = cv::getTextSize (str, kFont, size * kScale, kScale, &baseline);
  cv::Mat strip (sz.height + baseline + 4 * kScale, sz.width + 4 * kScale, CV_8UC3, kWhite);
  cv::putText (strip, str, cv::Point (2 * kScale, sz.height + 2 * kScale), kFont,
      size * kScale, kBlack, kScale, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate (strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect where (s (x) - turned.cols / 2, s (y) - turned.rows / 2, turned.cols, turned.rows);
  where &= cv::Rect (0, 0, img.cols, img.rows);
  turned (cv::Rect (0, 0, where.width, where.height)).copyTo (img (where));
}

std::string
tick_label (double v)
{
  char buf[32];
  std::snprintf (buf, sizeof buf, "%g", std::fabs (v) < 1e-9 ? 0.0 : v);
  return buf;
}

void
draw_axes (cv::Mat &img, const Frame &f, const BenchPlotAxes *axes)
{
  double phase;
  int n_x = (int) std::lround (axes->x_max / axes->x_tick);

  // The dotted grid first, so the frame and the curves lie over it.
  for (int i = 1; i < n_x; i++) {
    phase = 0;
    draw_dashed (img, f.at (i * axes->x_tick, 0), f.at (i * axes->x_tick, 1), kGrid, 1, 2, 4, phase);
  }
  for (int i = 1; i < 10; i++) {
    phase = 0;
    draw_dashed (img, f.at (0, i / 10.0), f.at (axes->x_max, i / 10.0), kGrid, 1, 2, 4, phase);
  }

  for (int i = 0; i <= n_x; i++) {
    double x = i * axes->x_tick;
    cv::Point2d p = f.at (x, 0);
    draw_line (img, p, p + cv::Point2d (0, -6), kBlack, 1);
    draw_line (img, f.at (x, 1), f.at (x, 1) + cv::Point2d (0, 6), kBlack, 1);
    draw_text (img, tick_label (x), p.x, p.y + 22, 0.5, kBlack, 1, 0.5);
  }
  for (int i = 0; i <= 10; i++) {
    cv::Point2d p = f.at (0, i / 10.0);
    draw_line (img, p, p + cv::Point2d (6, 0), kBlack, 1);
    draw_line (img, f.at (axes->x_max, i / 10.0), f.at (axes->x_max, i / 10.0) + cv::Point2d (-6, 0), kBlack, 1);
    draw_text (img, tick_label (i / 10.0), p.x - 9, p.y + 6, 0.5, kBlack, 1, 1.0);
  }
  cv::rectangle (img, cv::Point (s (f.x0), s (f.y0)), cv::Point (s (f.x1), s (f.y1)), kBlack,
      kScale, cv::LINE_AA);

  draw_text (img, axes->x_label, (f.x0 + f.x1) / 2, f.y1 + 52, 0.6, kBlack, 1, 0.5);
  vertical_text (img, axes->y_label, f.x0 - 60, (f.y0 + f.y1) / 2, 0.6);
  draw_text (img, axes->title, kWidth / 2.0, axes->subtitle ? 32 : 44, 0.75, kBlack, 2, 0.5);
  if (axes->subtitle)
    draw_text (img, axes->subtitle, kWidth / 2.0, 56, 0.45, kGrey, 1, 0.5);
}

void
draw_curve (cv::Mat &img, const Frame &f, const BenchPlotAxes *axes,
    const BenchPlotCurve &curve)
{
  const cv::Scalar &colour = kPalette[curve.colour % kPaletteSize];
  bool dash = curve.colour >= kPaletteSize;
  double phase = 0;

  for (int i = 1; i < axes->n_points; i++) {
    if (!std::isfinite (curve.y[i - 1]) || !std::isfinite (curve.y[i]))
      continue;
    cv::Point2d a = f.at (axes->x[i - 1], curve.y[i - 1]);
    cv::Point2d b = f.at (axes->x[i], curve.y[i]);
    if (dash)
      draw_dashed (img, a, b, colour, 2, 9, 5, phase);
    else
      draw_line (img, a, b, colour, 2);
  }
}

std::string
legend_entry (const BenchPlotCurve &curve)
{
  char score[32];
  std::snprintf (score, sizeof score, " [%.3f]", curve.score);
  return std::string (curve.label) + score;
}

struct Legend
{
  double width, height;
  const double size = 0.5, row = 22, pad = 10, sample = 32;
};

cv::Rect2d
legend_box (const Frame &f, const Legend &l, BenchLegendCorner corner)
{
  const double margin = 12;
  bool right = corner == BENCH_LEGEND_LOWER_RIGHT || corner == BENCH_LEGEND_UPPER_RIGHT;
  bool lower = corner == BENCH_LEGEND_LOWER_RIGHT || corner == BENCH_LEGEND_LOWER_LEFT;
  double x = right ? f.x1 - margin - l.width : f.x0 + margin;
  double y = lower ? f.y1 - margin - l.height : f.y0 + margin;
  return { x, y, l.width, l.height };
}

// How much of the curves @box would hide: curve points sampled every pixel
// or so along each segment that fall inside it.
int
hidden_by (const cv::Rect2d &box, const Frame &f, const BenchPlotAxes *axes,
    const std::vector<const BenchPlotCurve *> &ranked)
{
  int hidden = 0;
  for (const BenchPlotCurve *c : ranked) {
    for (int i = 1; i < axes->n_points; i++) {
      if (!std::isfinite (c->y[i - 1]) || !std::isfinite (c->y[i]))
        continue;
      cv::Point2d a = f.at (axes->x[i - 1], c->y[i - 1]), b = f.at (axes->x[i], c->y[i]);
      int steps = std::max (1, (int) cv::norm (b - a));
      for (int k = 0; k < steps; k++)
        hidden += box.contains (a + (b - a) * (k / (double) steps));
    }
  }
  return hidden;
}

// The preferred corner unless another hides fewer curve points.
BenchLegendCorner
place_legend (const Frame &f, const Legend &l, const BenchPlotAxes *axes,
    const std::vector<const BenchPlotCurve *> &ranked)
{
  const BenchLegendCorner corners[] = { axes->legend, BENCH_LEGEND_LOWER_RIGHT,
      BENCH_LEGEND_LOWER_LEFT, BENCH_LEGEND_UPPER_LEFT, BENCH_LEGEND_UPPER_RIGHT };
  BenchLegendCorner best = axes->legend;
  int best_hidden = -1;
  for (BenchLegendCorner c : corners) {
    int hidden = hidden_by (legend_box (f, l, c), f, axes, ranked);
    if (best_hidden < 0 || hidden < best_hidden) {
      best = c;
      best_hidden = hidden;
    }
  }
  return best;
}

void
draw_legend (cv::Mat &img, const Frame &f, const BenchPlotAxes *axes,
    const std::vector<const BenchPlotCurve *> &ranked)
{
  Legend l {};
  double text_w = 0;
  for (const BenchPlotCurve *c : ranked)
    text_w = std::max (text_w, text_width (legend_entry (*c), l.size, 1));
  l.width = text_w + 3 * l.pad + l.sample;
  l.height = ranked.size () * l.row + l.pad;

  cv::Rect2d box = legend_box (f, l, place_legend (f, l, axes, ranked));
  cv::Point top_left (s (box.x), s (box.y)), bottom_right (s (box.x + box.width), s (box.y + box.height));
  cv::rectangle (img, top_left, bottom_right, kWhite, cv::FILLED);
  cv::rectangle (img, top_left, bottom_right, kBlack, kScale / 2 + 1, cv::LINE_AA);

  for (size_t i = 0; i < ranked.size (); i++) {
    const BenchPlotCurve &c = *ranked[i];
    double cy = box.y + l.pad / 2 + l.row * (i + 0.5);
    cv::Point2d a (box.x + l.pad, cy), b (box.x + l.pad + l.sample, cy);
    double phase = 0;
    if (c.colour >= kPaletteSize)
      draw_dashed (img, a, b, kPalette[c.colour % kPaletteSize], 2, 9, 5, phase);
    else
      draw_line (img, a, b, kPalette[c.colour % kPaletteSize], 2);
    draw_text (img, legend_entry (c), box.x + 2 * l.pad + l.sample, cy + 6, l.size, kBlack, 1, 0);
  }
}

} // namespace

bool
bench_plot_write (const char *path, const BenchPlotAxes *axes,
    const BenchPlotCurve *curves, int n_curves, GError **error)
{
  std::vector<const BenchPlotCurve *> ranked;
  for (int i = 0; i < n_curves; i++)
    if (std::isfinite (curves[i].score))
      ranked.push_back (&curves[i]);
  // Best first in the legend; ties keep the command-line order.
  std::stable_sort (ranked.begin (), ranked.end (),
      [] (const BenchPlotCurve *a, const BenchPlotCurve *b) { return a->score > b->score; });

  cv::Mat img (kHeight * kScale, kWidth * kScale, CV_8UC3, kWhite);
  Frame f { (double) kLeft, (double) (kWidth - kRight), (double) kTop,
      (double) (kHeight - kBottom), axes->x_max };

  draw_axes (img, f, axes);
  // Worst first, so the best curve is drawn on top.
  for (auto it = ranked.rbegin (); it != ranked.rend (); ++it)
    draw_curve (img, f, axes, **it);
  if (!ranked.empty ())
    draw_legend (img, f, axes, ranked);

  cv::Mat out;
  cv::resize (img, out, cv::Size (kWidth, kHeight), 0, 0, cv::INTER_AREA);
  try {
    if (cv::imwrite (path, out))
      return true;
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot write the plot", path);
  } catch (const cv::Exception &e) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot write the plot: %s",
        path, e.what ());
  }
  return false;
}
