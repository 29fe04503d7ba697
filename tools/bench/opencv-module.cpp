// The entry of mcvt-bench-opencv.so: the one table mcvt-bench looks up
// (opencv.h). Everything else in the module is hidden
// (gnu_symbol_visibility : 'hidden' in tools/meson.build).
#include "opencv.h"

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

namespace {

int
set_threads (int threads)
{
  cv::setNumThreads (threads);
  return cv::getNumThreads ();
}

} // namespace

const BenchOpencvModule mcvt_bench_opencv_v2 = {
  sizeof (BenchOpencvModule),
  CV_VERSION,
  set_threads,
  bench_peer_new,
  bench_peer_init,
  bench_peer_update,
  bench_peer_free,
  bench_plot_write,
};
