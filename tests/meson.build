# Unit tests link the static core so they can reach internal functions.
test_env = environment()
test_env.set('MCVT_ASSETS_DIR', assets_dir)
test_env.set('MCVT_SHARED_DIR', shared_dir)

unit_tests = {
  # name : [sources]
}

foreach name, sources : unit_tests
  exe = executable('test-' + name, sources + ['test-common.c'],
    dependencies : [mcvt_internal_dep, m_dep])
  test(name, exe, suite : 'unit', env : test_env, timeout : 300)
endforeach
