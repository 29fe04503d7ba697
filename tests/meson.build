# Unit tests link the static core so they can reach internal functions.
test_env = environment()
test_env.set('MCVT_ASSETS_DIR', assets_dir)
test_env.set('MCVT_SHARED_DIR', shared_dir)

unit_tests = {
  # name : [sources]
  'camera-motion' : ['test-camera-motion.c'],
  'evaluation' : ['test-evaluation.c'],
  'features' : ['test-features.c'],
  'fhog' : ['test-fhog.c'],
  'filter' : ['test-filter.c'],
  'siamese' : ['test-siamese.c'],
  'tracker' : ['test-tracker.c'],
}

# test-image-io reads real frames (OpenCV imgcodecs) for the tests that
# run on ../shared/data.
foreach name, sources : unit_tests
  exe = executable('test-' + name, sources + ['test-common.c', 'test-image-io.cpp'],
    dependencies : [mcvt_internal_dep, m_dep, opencv['core'], opencv['imgcodecs'], opencv['imgproc']])
  test(name, exe, suite : 'unit', env : test_env, timeout : 300)
endforeach
subdir('bench')
subdir('plugins')
subdir('pipelines')
