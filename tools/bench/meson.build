# mcvt-bench sources. The executable() itself is in tools/meson.build so that
# it is built as build/tools/mcvt-bench.
bench_sources = files(
  'boxfile.c',     # x,y,w,h box files: ground truth, stored and written results
  'error.c',       # the GError domain
  'frames.cpp',    # decoding frames with cv::imread; OpenCV's thread count
  'json.c',        # a small JSON writer
  'main.c',        # command line and orchestration
  'peers.cpp',     # OpenCV's trackers behind a C API
  'plot.cpp',      # OTB-style precision and success plots
  'progress.c',    # progress on stderr
  'report.c',      # stdout tables and the JSON report
  'results.c',     # the (tracker, sequence) table and its totals
  'run.c',         # one tracker over one sequence, timed
  'score.c',       # OPE scoring: centre error, IoU, curves
  'sequence.c',    # OTB-layout sequences and finding them
  'trackers.c',    # the table of trackers and the harness running them
)

# score.c depends on nothing else, so tests/bench builds its unit test from it.
bench_score_sources = files('score.c')
bench_inc = include_directories('.')

# realpath(), clock_gettime() and getrusage() under -std=c11.
bench_c_args = ['-D_XOPEN_SOURCE=700']
