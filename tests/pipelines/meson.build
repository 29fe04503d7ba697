# Pipelines of the plugin's elements against the library run by mcvt-bench,
# over every sequence of the shared data.
test('library-equality', find_program('bash'),
  args : [files('test-library-equality.sh'), mcvt_bench, meson.project_source_root()
      / 'pipelines' / 'track-sequence.sh', shared_dir / 'data'],
  suite : 'pipelines', env : track_sequence_env, depends : [gstmcvt, mcvt_bench],
  timeout : 600)
test('live-scripts', find_program('bash'),
  args : [files('test-live-scripts.sh'), meson.project_source_root() / 'pipelines'],
  suite : 'pipelines', env : track_sequence_env, depends : gstmcvt, timeout : 300)
