/* Precision and success plots in the style of the OTB toolkit, drawn with
 * OpenCV's imgproc and written as PNG with imgcodecs, behind a C API. Built
 * into mcvt-bench-opencv.so; mcvt-bench fills the structs below and calls
 * bench_plot_write() through the module's table (opencv.h). */
#ifndef BENCH_PLOT_H
#define BENCH_PLOT_H

#include <glib.h>
#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Where the legend goes when the curves leave room there; otherwise it moves
 * to the corner that hides the least of them. */
typedef enum {
  BENCH_LEGEND_LOWER_RIGHT,  /* where precision curves usually leave room */
  BENCH_LEGEND_LOWER_LEFT,   /* where success curves usually leave room */
  BENCH_LEGEND_UPPER_RIGHT,
  BENCH_LEGEND_UPPER_LEFT,
} BenchLegendCorner;

typedef struct {
  const char *label;  /* the tracker's name in the legend */
  double score;       /* shown as "label [0.712]"; the legend is sorted by it, best first */
  const double *y;    /* n_points values in [0, 1] */
  int colour;         /* palette index, so a tracker has one colour in every plot */
} BenchPlotCurve;

typedef struct {
  const char *title;     /* "Precision plots of OPE" */
  const char *subtitle;  /* a smaller line under the title, or NULL */
  const char *x_label;
  const char *y_label;
  const double *x;       /* n_points positions on the x axis */
  int n_points;
  double x_max;          /* the x axis runs from 0 to x_max, the y axis from 0 to 1 */
  double x_tick;         /* distance between x ticks (y ticks are every 0.1) */
  BenchLegendCorner legend;
} BenchPlotAxes;

/* Draws @n_curves curves on @axes and writes the PNG to @path. Curves with
 * a NaN score (nothing scored) are left out. Fails, naming @path, when the
 * file cannot be written. */
bool bench_plot_write (const char *path, const BenchPlotAxes *axes,
    const BenchPlotCurve *curves, int n_curves, GError **error);

#ifdef __cplusplus
}
#endif

#endif
