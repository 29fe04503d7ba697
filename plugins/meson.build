# libgstmcvt: the GStreamer elements over libmcvt (docs/plugins.md).
gst_req = '>= 1.22'
gst_dep = dependency('gstreamer-1.0', version : gst_req)
gst_base_dep = dependency('gstreamer-base-1.0', version : gst_req)
gst_video_dep = dependency('gstreamer-video-1.0', version : gst_req)
# mcvtselect's UDP listener (GSocket).
gio_dep = dependency('gio-2.0')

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

# Where the system's GStreamer looks for plugins (on Debian 12
# /usr/lib/<triplet>/gstreamer-1.0), whatever the prefix: under
# <prefix>/<libdir> it would be found only through GST_PLUGIN_PATH.
plugins_install_dir = get_option('plugindir')
if plugins_install_dir == ''
  plugins_install_dir = gst_dep.get_variable(pkgconfig : 'pluginsdir')
endif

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

# For C applications: pkg-config --cflags --libs gstmcvtmeta-1.0, then
# #include <mcvt/gstmcvtmeta.h>.
import('pkgconfig').generate(gstmcvtmeta_lib,
  name : 'gstmcvtmeta-1.0',
  filebase : 'gstmcvtmeta-1.0',
  description : 'GstMcvtMeta, the per-frame state the mcvt GStreamer elements attach to buffers',
  requires : ['gstreamer-1.0', 'gstreamer-video-1.0'])

# For everything else (Python through PyGObject): GstMcvt-1.0.gir and its
# typelib, installed where gobject-introspection looks under the prefix.
gstmcvtmeta_gir = import('gnome').generate_gir(gstmcvtmeta_lib,
  sources : files('gstmcvtmeta.h', 'gstmcvtmeta.c'),
  namespace : 'GstMcvt',
  nsversion : '1.0',
  identifier_prefix : 'GstMcvt',
  # gst: gst_buffer_add_mcvt_meta() and the like are ours
  # (GstMcvt.buffer_add_mcvt_meta), not left to GstVideo's prefix.
  symbol_prefix : ['gst_mcvt', 'gst'],
  includes : ['Gst-1.0', 'GstVideo-1.0'],
  # The scanner calls every *_get_type(): the meta API types need GStreamer
  # initialised, with no registry and no plugins to load.
  extra_args : ['--add-init-section=extern void gst_init (gint *, gchar ***);'
    + 'g_setenv ("GST_REGISTRY_1.0", "/nonexistent/registry.bin", TRUE);'
    + 'g_setenv ("GST_PLUGIN_PATH_1_0", "", TRUE);'
    + 'g_setenv ("GST_PLUGIN_SYSTEM_PATH_1_0", "", TRUE);'
    + 'gst_init (NULL, NULL);'],
  header : 'mcvt/gstmcvtmeta.h',
  export_packages : 'gstmcvtmeta-1.0',
  fatal_warnings : true,
  install : true)

gstmcvt_sources = files(
  'gstmcvt.c',
  'gstmcvtbin.c',
  'gstmcvtcftrack.c',
  'gstmcvtfeatures.c',
  'gstmcvtfusion.c',
  'gstmcvtgate.c',
  'gstmcvtklvdec.c',
  'gstmcvtklvenc.c',
  'gstmcvtoverlay.c',
  'gstmcvtresults.c',
  'gstmcvtselect.c',
  'gstmcvttrack.c',
  'gstmcvtupdate.c',
  'gstmcvtverify.c',
  'mcvtcontext.c',
  'mcvtdraw.c',
  'mcvtframeclock.c',
  'mcvtfont.c',
  'mcvtbox.c',
  'mcvtcapturetime.c',
  'mcvtimage.c',
  'mcvtinit.c',
  'mcvtklvcodec.c',
  'mcvtprops.c',
  'mcvtresponse.c',
  'mcvtresultsline.c',
  'mcvtselectproto.c',
  'mcvtstate.c',
  'mcvttrackerref.c',
  'mcvtwarnings.c',
)
gstmcvt_c_args = ['-DPACKAGE="mcvt"', '-DVERSION="' + meson.project_version() + '"']
if gst_analytics_dep.found()
  gstmcvt_sources += files('mcvtanalytics.c')
  gstmcvt_c_args += '-DHAVE_GST_ANALYTICS'
endif

# The KLV codec and the selection protocol (pure functions), compiled into
# their own tests too.
mcvt_klv_codec_sources = files('mcvtklvcodec.c')
mcvt_select_proto_sources = files('mcvtselectproto.c')

# mcvtgpio over libgpiod: its 1.x and 2.x APIs differ (2.x requests lines
# through line settings, line config and request config), so one backend
# file per API behind mcvtgpio-lines.h, chosen here. 1.5 is the first 1.x
# with the bias flags trigger-bias needs.
gpiod_dep = dependency('libgpiod', version : '>= 1.5', required : get_option('gpio'))
mcvt_gpio_sources = []
# Also compiled into the tests: the logic into its own, the element with
# what it takes from the plugin into the one over a fake chip.
mcvt_gpio_logic_sources = files('mcvtgpiologic.c')
mcvt_gpio_element_sources = files('gstmcvtgpio.c', 'mcvtprops.c', 'mcvtinit.c', 'mcvtbox.c',
  'mcvttrackerref.c')
if gpiod_dep.found()
  if gpiod_dep.version().version_compare('>= 2.0')
    mcvt_gpio_backend = files('mcvtgpio-v2.c')
  else
    mcvt_gpio_backend = files('mcvtgpio-v1.c')
  endif
  mcvt_gpio_sources = files('gstmcvtgpio.c') + mcvt_gpio_logic_sources + mcvt_gpio_backend
  gstmcvt_sources += mcvt_gpio_sources
  gstmcvt_c_args += '-DHAVE_MCVT_GPIO'
endif

gstmcvt = shared_module('gstmcvt', gstmcvt_sources,
  c_args : gstmcvt_c_args,
  dependencies : [mcvt_dep, gstmcvtmeta_dep, gst_dep, gst_base_dep, gst_video_dep,
    gio_dep, gst_analytics_dep, gpiod_dep, m_dep],
  install : true,
  install_dir : plugins_install_dir)

# The folder tests and pipelines/ point GST_PLUGIN_PATH at; the meta
# library and its typelib are built there too.
gstmcvt_build_dir = meson.current_build_dir()

# meson devenv -C build: the build tree as the tests see it (meson adds the
# typelib's folder to GI_TYPELIB_PATH and the libraries' to LD_LIBRARY_PATH).
devenv = environment()
devenv.prepend('GST_PLUGIN_PATH', gstmcvt_build_dir)
devenv.set('MCVT_ASSETS_DIR', assets_dir)
meson.add_devenv(devenv)
