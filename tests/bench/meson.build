# mcvt-bench's tests. The unit tests check score.c on boxes worked out by
# hand and frames.c against cv::imread; the bench tests run build/tools/mcvt-bench on two short real
# sequences from ../shared and check its output with check-bench.py (result
# files, JSON schema and scores recomputed independently, PNGs), score the
# reference tracker's stored results on all of UAV123@10fps against the
# published numbers, report the peak memory of MCVT alone (which must load
# no OpenCV), check the error when mcvt-bench-opencv.so is missing, and feed
# it broken sequences, expecting a clean error naming the path, and check
# tools/protocol/decodings.py's table and plot of two runs, and lodo.py's
# choice on two sequences of two datasets. None of them
# asserts anything about speed or memory.
test_bench_score = executable('test-bench-score',
  bench_score_sources + ['test-score.c', '../test-common.c'],
  include_directories : [bench_inc, include_directories('..')],
  dependencies : [m_dep])
test('bench-score', test_bench_score, suite : 'unit', env : test_env)

test_bench_confidence = executable('test-bench-confidence',
  bench_confidence_sources + ['test-confidence.c', '../test-common.c'],
  include_directories : [bench_inc, include_directories('..')],
  dependencies : [glib_dep, m_dep])
test('bench-confidence', test_bench_confidence, suite : 'unit', env : test_env)

# frames.c against cv::imread: the same bytes on the shared sequences, one
# buffer per sequence, clean errors for bad files; its I420 planes against
# jpegdec's with either IDCT (gst-launch-1.0).
test_bench_frames = executable('test-bench-frames',
  bench_frames_sources + ['test-frames.cpp', '../test-common.c'],
  c_args : bench_c_args,
  include_directories : [bench_inc, include_directories('..')],
  dependencies : [glib_dep, jpeg_dep, opencv['core'], opencv['imgcodecs'], opencv['imgproc']])
test('bench-frames', test_bench_frames, suite : 'unit', env : test_env, timeout : 120)

python3 = find_program('python3')
check_bench = files('check-bench.py')
foreach mode : ['run', 'peers', 'reference', 'reference-all', 'memory', 'no-module', 'not-a-sequence',
                'short-gt', 'bad-line', 'bad-frame', 'bad-tree', 'pixels', 'decodings', 'lodo', 'start']
  test('bench-' + mode, python3,
    args : [check_bench, mode, mcvt_bench, shared_dir],
    depends : mcvt_bench_opencv,
    suite : 'bench',
    env : test_env,
    timeout : 600)
endforeach
