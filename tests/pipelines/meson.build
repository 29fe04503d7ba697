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
# The ground link over 127.0.0.1 (issue 14): stream-ground.sh to
# ground-station.sh, UDP then SRT; the ground's results are the board's.
test('ground-loopback', find_program('bash'),
  args : [files('test-ground-loopback.sh'), meson.project_source_root() / 'pipelines'],
  suite : 'pipelines', env : track_sequence_env, depends : gstmcvt, timeout : 120)
# Target selection from the ground (issue 14, item 3): a box for a frame the
# ground saw starts the board's track on that frame; cancel; a point.
test('ground-select', find_program('bash'),
  args : [files('test-ground-select.sh'), meson.project_source_root() / 'pipelines'],
  suite : 'pipelines', env : track_sequence_env, depends : gstmcvt, timeout : 120)
