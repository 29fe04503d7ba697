# The tracker core. mcvt_internal is the static archive the unit tests link
# (they reach internal functions); libmcvt is the installable shared library.
lib_sources = files(
  'box.c',
  'camera-motion.cpp',
  'colornames.c',
  'depthwise-conv.cpp',
  'error.c',
  'fhog.c',
  'fft.c',
  'fusion.c',
  'gate.c',
  'global-pool.cpp',
  'gray.c',
  'hardswish.cpp',
  'image.c',
  'islr.c',
  'linalg.c',
  'matmul.cpp',
  'network-layers.cpp',
  'params.c',
  'patch.c',
  'response.c',
  'scale-filter.c',
  'siamese.cpp',
  'tracker.c',
  'translation-filter.c',
  'verifier.c',
)

# The assets folder compiled in is the installed one: a run from the build
# tree (tests, pipelines/, meson devenv) sets MCVT_ASSETS_DIR to assets_dir.
lib_c_args = ['-DMCVT_ASSETS_DIR="' + installed_assets_dir + '"']
# Let the compiler vectorise the sums of the feature and filter loops (it may
# reorder additions). NaN and infinity keep their meaning, and one build
# still gives the same result on every run.
lib_c_args += cc.get_supported_arguments(['-fassociative-math', '-fno-signed-zeros',
  '-fno-trapping-math'])
lib_cpp_args = ['-DMCVT_ASSETS_DIR="' + installed_assets_dir + '"']

mcvt_internal = static_library('mcvt-internal', lib_sources,
  c_args : lib_c_args,
  cpp_args : lib_cpp_args,
  dependencies : [fftw_dep, thread_dep, m_dep, opencv['core'], opencv['imgproc'], opencv['video'], opencv['calib3d'], opencv['dnn']],
  pic : true)

mcvt_internal_dep = declare_dependency(link_with : mcvt_internal,
  include_directories : include_directories('.'),
  dependencies : [fftw_dep, thread_dep, m_dep, opencv['core'], opencv['imgproc'], opencv['video'], opencv['calib3d'], opencv['dnn']])

libmcvt = library('mcvt', link_whole : mcvt_internal,
  version : meson.project_version(),
  dependencies : [fftw_dep, thread_dep, m_dep, opencv['core'], opencv['imgproc'], opencv['video'], opencv['calib3d'], opencv['dnn']],
  install : true)

mcvt_dep = declare_dependency(link_with : libmcvt,
  include_directories : include_directories('.'))

install_headers('mcvt.h', subdir : 'mcvt')

pkg = import('pkgconfig')
pkg.generate(libmcvt,
  name : 'mcvt',
  description : 'MCVT multiple-cue correlation-filter tracker for UAV video',
  subdirs : 'mcvt')
