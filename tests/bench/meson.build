# mcvt-bench's tests. The unit test checks score.c on boxes worked out by
# hand; the bench tests run build/tools/mcvt-bench on two short real
# sequences from ../shared and check its output with check-bench.py (result
# files, JSON schema and scores recomputed independently, PNGs), score the
# reference tracker's stored results on all of UAV123@10fps against the
# published numbers, and feed it broken sequences, expecting a clean error
# naming the path. None of them asserts anything about speed.
test_bench_score = executable('test-bench-score',
  bench_score_sources + ['test-score.c', '../test-common.c'],
  include_directories : [bench_inc, include_directories('..')],
  dependencies : [m_dep])
test('bench-score', test_bench_score, suite : 'unit', env : test_env)

python3 = find_program('python3')
check_bench = files('check-bench.py')
foreach mode : ['run', 'reference', 'reference-all', 'not-a-sequence', 'short-gt', 'bad-line', 'bad-frame']
  test('bench-' + mode, python3,
    args : [check_bench, mode, mcvt_bench, shared_dir],
    suite : 'bench',
    env : test_env,
    timeout : 600)
endforeach
