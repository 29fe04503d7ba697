# mcvt-bench sources. The executable() and the shared_module() are in
# tools/meson.build so that both are built in build/tools/, where mcvt-bench
# looks for the module first.
bench_sources = files(
  'boxfile.c',     # x,y,w,h box files: ground truth, stored and written results
  'confidence.c',  # how well a tracker's confidence predicts its failures
  'cpu.c',         # the processor of the run: its model, AVX-512, OPENCV_CPU_DISABLE
  'error.c',       # the GError domain
  'frames.c',      # decoding JPEG frames with libjpeg into BGR
  'json.c',        # a small JSON writer
  'overrides.c',   # --param NAME=VALUE on McvtParams
  'main.c',        # command line and orchestration
  'opencv.c',      # finding and loading mcvt-bench-opencv.so
  'progress.c',    # progress on stderr
  'report.c',      # stdout tables and the JSON report
  'results.c',     # the (tracker, sequence) table and its totals
  'run.c',         # one tracker over one sequence, timed
  'score.c',       # OPE scoring: centre error, IoU, curves
  'sequence.c',    # OTB-layout sequences and finding them
  'trackers.c',    # the table of trackers and the harness running them
)

# mcvt-bench-opencv.so: everything that needs OpenCV, loaded only when a run
# asks for an OpenCV tracker or --plots (opencv.h says why).
bench_opencv_sources = files(
  'error.c',              # the GError domain (a copy; the module hides its symbols)
  'opencv-module.cpp',    # the table the module exports; OpenCV's threads and version
  'peers.cpp',            # OpenCV's trackers behind a C API
  'plot.cpp',             # OTB-style precision and success plots
)

# score.c depends on nothing else, so tests/bench builds its unit test from
# it (and confidence.c's from the two); frames.c needs only error.c and libjpeg, and its test compares it with
# cv::imread.
bench_score_sources = files('score.c')
bench_confidence_sources = files('confidence.c', 'score.c')
bench_frames_sources = files('frames.c', 'error.c')
bench_inc = include_directories('.')

# realpath(), clock_gettime() and getrusage() under -std=c11.
bench_c_args = ['-D_XOPEN_SOURCE=700']

jpeg_dep = dependency('libjpeg')
dl_dep = dependency('dl')
