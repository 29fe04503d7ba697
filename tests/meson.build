# Unit tests link the static core so they can reach internal functions.
test_env = environment()
test_env.set('MCVT_ASSETS_DIR', assets_dir)
test_env.set('MCVT_SHARED_DIR', shared_dir)

unit_tests = {
  # name : [sources]
  'camera-motion' : ['test-camera-motion.c'],
  'depthwise-conv' : ['test-depthwise-conv.cpp', 'test-network-layers.cpp'],
  'evaluation' : ['test-evaluation.c'],
  'features' : ['test-features.c'],
  'fhog' : ['test-fhog.c'],
  'filter' : ['test-filter.c'],
  'global-pool' : ['test-global-pool.cpp', 'test-network-layers.cpp'],
  'hardswish' : ['test-hardswish.cpp', 'test-network-layers.cpp'],
  'matmul' : ['test-matmul.cpp', 'test-network-layers.cpp'],
  'siamese' : ['test-siamese.c'],
  'tracker' : ['test-tracker.c'],
}

# test-image-io reads real frames (OpenCV imgcodecs) for the tests that
# run on ../shared/data.
foreach name, sources : unit_tests
  exe = executable('test-' + name, sources + ['test-common.c', 'test-image-io.cpp'],
    dependencies : [mcvt_internal_dep, m_dep, opencv['core'], opencv['imgcodecs'], opencv['imgproc'], opencv['dnn']])
  test(name, exe, suite : 'unit', env : test_env, timeout : 300)
endforeach
subdir('bench')
subdir('plugins')
subdir('pipelines')

# meson install --destdir of this build, then the plugin, the libraries, the
# typelib and the data run from the staged copy alone (test-install.sh).
# The install folders as configured, absolute (a relative one is under the
# prefix).
prefix = get_option('prefix')
test('install', find_program('bash'),
  args : [files('test-install.sh'), find_program('meson').full_path(), meson.project_build_root(),
    meson.project_source_root(), prefix / plugins_install_dir, prefix / get_option('libdir'),
    prefix / get_option('bindir'), prefix / get_option('datadir'), installed_assets_dir,
    python_gi.full_path(), gst_dep.get_variable(pkgconfig : 'pluginsdir')],
  suite : 'install', env : test_env, timeout : 600)

# meson test --benchmark: NanoTrack's networks with OpenCV's layers against
# lib/network-layers' (depthwise convolutions, matrix products, HardSwish), alternately
# in one process.
bench_network = executable('bench-network', ['bench-network.cpp', 'test-common.c'],
  dependencies : [mcvt_internal_dep, opencv['core'], opencv['dnn']])
benchmark('network-speed', bench_network, env : test_env, timeout : 300)
