# The GStreamer elements, each through GstHarness on real frames of
# ../shared/data decoded by jpegdec (libmcvt plays no part in decoding),
# plus the documented launch lines and pipelines/track-sequence.sh run for
# real. The uninstalled plugin is found through GST_PLUGIN_PATH, with a
# private registry so the user's is never touched.
gst_check_dep = dependency('gstreamer-check-1.0', version : gst_req)
gst_app_dep = dependency('gstreamer-app-1.0', version : gst_req)

plugins_test_vars = {
  'GST_PLUGIN_PATH' : gstmcvt_build_dir,
  'GST_REGISTRY' : meson.current_build_dir() / 'registry.bin',
  'MCVT_SHARED_DIR' : shared_dir,
  'MCVT_ASSETS_DIR' : assets_dir,
  # check forks per test case (its default): a crash in one stays visible.
  'CK_DEFAULT_TIMEOUT' : '120',
}
plugins_test_env = environment(plugins_test_vars)

plugin_tests = ['mcvttrack', 'mcvtmeta', 'mcvtoverlay', 'mcvtresults', 'mcvtstages']
# The GstAnalytics metas: only where the plugin attaches them (the analytics option).
if gst_analytics_dep.found()
  plugin_tests += 'mcvtanalytics'
endif

foreach name : plugin_tests
  exe = executable('test-' + name, ['test-' + name + '.c', 'test-plugins-common.c'],
    dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep,
      gst_analytics_dep, m_dep])
  test(name, exe, suite : 'plugins', env : plugins_test_env, depends : gstmcvt,
    timeout : 300)
endforeach

# The KLV codec as pure functions (compiled in, like mcvtgpiologic).
exe = executable('test-mcvtklvcodec', ['test-mcvtklvcodec.c', 'test-plugins-common.c',
    mcvt_klv_codec_sources],
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep, m_dep])
test('mcvtklvcodec', exe, suite : 'plugins', env : plugins_test_env, timeout : 120)
# The target-selection protocol (compiled in).
exe = executable('test-mcvtselectproto', ['test-mcvtselectproto.c', 'test-plugins-common.c',
    mcvt_select_proto_sources],
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep, m_dep])
test('mcvtselectproto', exe, suite : 'plugins', env : plugins_test_env, timeout : 120)
# mcvtselect in a pipeline, its commands sent over loopback UDP.
exe = executable('test-mcvtselect', ['test-mcvtselect.c', 'test-plugins-common.c'],
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep, gio_dep,
    m_dep])
test('mcvtselect', exe, suite : 'plugins', env : plugins_test_env, depends : gstmcvt,
  timeout : 120)
# mcvtklvenc and mcvtklvdec as elements; the codec makes the test's KLV.
exe = executable('test-mcvtklv', ['test-mcvtklv.c', 'test-plugins-common.c',
    mcvt_klv_codec_sources],
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep, m_dep])
test('mcvtklv', exe, suite : 'plugins', env : plugins_test_env, depends : gstmcvt,
  timeout : 120)

# mcvtgpio (only where the plugin has it, the gpio option): its logic as
# pure functions (compiled in), the element without GPIO hardware, and the
# libgpiod calls against the kernel's gpio-sim, skipped (exit 77) where the
# machine has none.
if gpiod_dep.found()
  exe = executable('test-mcvtgpiologic', ['test-mcvtgpiologic.c', 'test-plugins-common.c',
      mcvt_gpio_logic_sources, files('../../plugins/mcvtbox.c')],
    dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep, m_dep])
  test('mcvtgpiologic', exe, suite : 'plugins', env : plugins_test_env, depends : gstmcvt,
    timeout : 300)
  # The element's own code over mcvtgpio-fake.c in place of libgpiod. No
  # plugin is loaded: the built one would register the element's types a
  # second time.
  exe = executable('test-mcvtgpio-fake', ['test-mcvtgpio-fake.c', 'mcvtgpio-fake.c',
      mcvt_gpio_element_sources, mcvt_gpio_logic_sources],
    dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_base_dep, gst_video_dep,
      m_dep])
  test('mcvtgpio-fake', exe, suite : 'plugins', timeout : 300,
    env : environment(plugins_test_vars + {
      'GST_PLUGIN_PATH' : '', 'GST_PLUGIN_PATH_1_0' : '',
      'GST_PLUGIN_SYSTEM_PATH' : '', 'GST_PLUGIN_SYSTEM_PATH_1_0' : '',
      'GST_REGISTRY' : meson.current_build_dir() / 'registry-fake.bin'}))
  foreach name : ['mcvtgpio', 'mcvtgpio-sim']
    exe = executable('test-' + name, ['test-' + name + '.c', 'test-plugins-common.c'],
      dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_check_dep, gst_app_dep, gst_video_dep,
        m_dep])
    test(name, exe, suite : 'plugins', env : plugins_test_env, depends : gstmcvt,
      timeout : 300)
  endforeach
endif

bash = find_program('bash')
# mcvtgpio's line runs with on-missing=warn: without its chip (here), a
# warning and the frames pass.
test('launch-lines', bash,
  args : [files('test-launch-lines.sh'), meson.project_source_root() / 'plugins']
    + (gpiod_dep.found() ? ['mcvtgpio'] : []),
  suite : 'plugins', env : plugins_test_env, depends : gstmcvt, timeout : 120)
# The script looks for the plugin in $MCVT_BUILD_DIR/plugins: this build's.
track_sequence_env = environment(plugins_test_vars
  + {'MCVT_BUILD_DIR' : meson.project_build_root()})
test('track-sequence', bash,
  args : [files('test-track-sequence.sh'), meson.project_source_root() / 'pipelines' / 'track-sequence.sh'],
  suite : 'plugins', env : track_sequence_env, depends : gstmcvt, timeout : 300)
# docs/examples/read-meta.py reads GstMcvtMeta through the build tree's
# GstMcvt-1.0.typelib. python3-gi belongs to the system's interpreter; a
# pyenv or venv python3 earlier in PATH usually lacks it, hence the second
# look, at Debian's.
pymod = import('python')
python_gi = pymod.find_installation('python3', modules : ['gi'], required : false)
if not python_gi.found()
  python_gi = pymod.find_installation('/usr/bin/python3', modules : ['gi'])
endif
read_meta_env = environment(plugins_test_vars + {
  'GI_TYPELIB_PATH' : gstmcvt_build_dir,
  'LD_LIBRARY_PATH' : gstmcvt_build_dir,
  'MCVT_BUILD_DIR' : meson.project_build_root(),
})
test('read-meta-python', bash,
  args : [files('test-read-meta.sh'), python_gi.full_path(),
    meson.project_source_root() / 'docs' / 'examples' / 'read-meta.py',
    meson.project_source_root() / 'pipelines' / 'track-sequence.sh'],
  suite : 'plugins', env : read_meta_env, depends : [gstmcvt, gstmcvtmeta_gir],
  timeout : 300)

# mcvtbin mode=sync before queue2 and x264enc, through filesrc ! decodebin,
# with a flushing seek (issue 12): x264enc comes from setup.sh.
test('sync-seek', python_gi,
  args : [files('test-sync-seek.py')],
  suite : 'plugins', env : plugins_test_env, depends : gstmcvt, timeout : 300)
