/* mcvt-bench-opencv.so: the parts of mcvt-bench that need OpenCV (its
 * trackers, peers.h, and the PNG plots, plot.h) in a module that mcvt-bench
 * dlopen()s only when a run asks for one of them. Linking these OpenCV
 * modules maps some 140 libraries (imgcodecs alone brings GDAL; tracking
 * brings dnn and more) and costs more memory than the tracker being
 * measured; a run of MCVT alone now maps none of what the module links.
 *
 * The module exports one symbol, BENCH_OPENCV_SYMBOL: a BenchOpencvModule
 * table. A change to the table, or to the types it passes (BenchFrame,
 * BenchBox, the plot structs), renames the symbol, so that a stale module is
 * refused at load time instead of being called wrongly. */
#ifndef BENCH_OPENCV_H
#define BENCH_OPENCV_H

#include "box.h"
#include "frames.h"
#include "peers.h"
#include "plot.h"

#include <glib.h>
#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BENCH_OPENCV_SYMBOL "mcvt_bench_opencv_v2"
#define BENCH_OPENCV_MODULE_NAME "mcvt-bench-opencv.so"
#define BENCH_OPENCV_MODULE_ENV "MCVT_BENCH_MODULE"

typedef struct {
  size_t size;          /* sizeof (BenchOpencvModule) in the module's build */
  const char *version;  /* CV_VERSION of the OpenCV it was built with */

  /* cv::setNumThreads (@threads), then what cv::getNumThreads () says. */
  int (*set_threads) (int threads);

  /* peers.h, function for function. */
  BenchPeer *(*peer_new) (const char *name, GError **error);
  bool (*peer_init) (BenchPeer *peer, const BenchFrame *frame,
      const BenchBox *box, GError **error);
  bool (*peer_update) (BenchPeer *peer, const BenchFrame *frame,
      BenchBox *box, GError **error);
  void (*peer_free) (BenchPeer *peer);

  /* plot.h's bench_plot_write(). */
  bool (*plot_write) (const char *path, const BenchPlotAxes *axes,
      const BenchPlotCurve *curves, int n_curves, GError **error);
} BenchOpencvModule;

/* Defined by the module (opencv-module.cpp), found by the loader with
 * dlsym (BENCH_OPENCV_SYMBOL); mcvt-bench never links against it. The one
 * symbol the module exports, though it is built with hidden visibility. */
__attribute__ ((visibility ("default")))
extern const BenchOpencvModule mcvt_bench_opencv_v2;

/* Loads the module the first time and returns its table; later calls
 * return the same table (it is never unloaded). Looks in turn at
 * $MCVT_BENCH_MODULE when it is set (and only there), else
 * mcvt-bench-opencv.so in the folder of the running executable
 * (/proc/self/exe), else the installed one, BENCH_OPENCV_MODULE_PATH: the
 * first that exists is loaded. Fails with a message listing every path
 * tried and why it failed (dlerror ()). */
const BenchOpencvModule *bench_opencv_load (GError **error);

/* The installed module's path, compiled in, for --help. */
const char *bench_opencv_installed_path (void);

#ifdef __cplusplus
}
#endif

#endif
