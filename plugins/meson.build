# libgstmcvt: the GStreamer elements over libmcvt (docs/plugins.md).
gst_req = '>= 1.22'
gst_dep = dependency('gstreamer-1.0', version : gst_req)
gst_base_dep = dependency('gstreamer-base-1.0', version : gst_req)
gst_video_dep = dependency('gstreamer-video-1.0', version : gst_req)

# The GstAnalytics metas (gst-plugins-bad's library, GStreamer 1.24 on): the
# analytics option; auto builds them where the library is found, and
# without them elsewhere (Debian 12 has GStreamer 1.22).
gst_analytics_req = '>= 1.24'
gst_analytics_opt = get_option('analytics').require(
  gst_dep.version().version_compare(gst_analytics_req),
  error_message : 'the GstAnalytics metas need GStreamer ' + gst_analytics_req
    + ' and its gstreamer-analytics-1.0 (Debian 13: libgstreamer-plugins-bad1.0-dev);'
    + ' this system has GStreamer ' + gst_dep.version())
gst_analytics_dep = dependency('gstreamer-analytics-1.0', version : gst_analytics_req,
  required : gst_analytics_opt)

plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'

# GstMcvtMeta lives in a library of its own: the plugin and every
# application that reads the meta must share one registration of its types.
gstmcvtmeta_lib = library('gstmcvtmeta-1.0', 'gstmcvtmeta.c',
  version : meson.project_version(),
  dependencies : [gst_dep, gst_video_dep, m_dep],
  install : true)
gstmcvtmeta_dep = declare_dependency(link_with : gstmcvtmeta_lib,
  include_directories : include_directories('.'),
  dependencies : [gst_dep, gst_video_dep])
install_headers('gstmcvtmeta.h', subdir : 'mcvt')

gstmcvt_sources = files(
  'gstmcvt.c',
  'gstmcvtbin.c',
  'gstmcvtcftrack.c',
  'gstmcvtfeatures.c',
  'gstmcvtfusion.c',
  'gstmcvtgate.c',
  'gstmcvtoverlay.c',
  'gstmcvtresults.c',
  'gstmcvttrack.c',
  'gstmcvtupdate.c',
  'gstmcvtverify.c',
  'mcvtcontext.c',
  'mcvtdraw.c',
  'mcvtfont.c',
  'mcvtbox.c',
  'mcvtimage.c',
  'mcvtinit.c',
  'mcvtprops.c',
  'mcvtresponse.c',
  'mcvtresultsline.c',
  'mcvtstate.c',
)
gstmcvt_c_args = ['-DPACKAGE="mcvt"', '-DVERSION="' + meson.project_version() + '"']
if gst_analytics_dep.found()
  gstmcvt_sources += files('mcvtanalytics.c')
  gstmcvt_c_args += '-DHAVE_GST_ANALYTICS'
endif

gstmcvt = shared_module('gstmcvt', gstmcvt_sources,
  c_args : gstmcvt_c_args,
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_dep, gst_base_dep, gst_video_dep,
    gst_analytics_dep, m_dep],
  install : true,
  install_dir : plugins_install_dir)

# The folder tests and pipelines/ point GST_PLUGIN_PATH at.
gstmcvt_build_dir = meson.current_build_dir()
