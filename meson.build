project('mcvt', ['c', 'cpp'],
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0',
  default_options : ['c_std=c11', 'cpp_std=c++17', 'warning_level=2',
                     'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')

# Frame loops are float-heavy; -ffp-contract=off keeps results identical
# between builds that do and do not fuse multiply-adds. -fcx-limited-range:
# complex products as the textbook formula (spectra hold no inf or NaN), not
# a library call per multiply.
add_project_arguments(cc.get_supported_arguments(['-ffp-contract=off', '-fcx-limited-range', '-Wno-unused-parameter']),
  language : 'c')
add_project_arguments(cxx.get_supported_arguments(['-ffp-contract=off', '-Wno-unused-parameter']),
  language : 'cpp')

m_dep = cc.find_library('m', required : false)
glib_dep = dependency('glib-2.0', version : '>= 2.74')
fftw_dep = dependency('fftw3f', version : '>= 3.3')
thread_dep = dependency('threads')

# OpenCV: link the modules we use, not the whole of opencv4.pc (which drags in
# every contrib module and their memory).
opencv_pc = dependency('opencv4', version : '>= 4.6')
opencv_headers = opencv_pc.partial_dependency(compile_args : true, includes : true)
opencv_libdir = opencv_pc.get_variable(pkgconfig : 'libdir')
opencv = {}
foreach mod : ['core', 'imgproc', 'imgcodecs', 'videoio', 'video', 'calib3d', 'tracking', 'dnn']
  opencv += {mod : declare_dependency(
    dependencies : [opencv_headers, cxx.find_library('opencv_' + mod, dirs : opencv_libdir)])}
endforeach

# The run-time assets (Colour-Names table, Siamese networks), in two places.
# assets_dir is the filled folder this build takes them from: the tests and
# the build-tree pipelines point MCVT_ASSETS_DIR at it, and meson install
# copies the redistributable files from it. The library itself has the
# installed folder compiled in, so that an installed copy never reads the
# checkout; mcvt-fetch-models puts the models there.
assets_dir = get_option('assets_dir')
if assets_dir == ''
  assets_dir = meson.project_source_root() / 'assets'
endif
mcvt_datadir = get_option('datadir') / 'mcvt'
installed_assets_dir = get_option('prefix') / mcvt_datadir

# ../shared beside the checkout holds the real sequences the tests run on.
shared_dir = get_option('shared_dir')
if shared_dir == ''
  shared_dir = meson.project_source_root() / '..' / 'shared'
endif

subdir('lib')
subdir('plugins')
subdir('tools')
subdir('data')
subdir('tests')

# libFuzzer targets (fuzz/run.sh; docs/robustness.md, Fuzzing): only clang
# has -fsanitize=fuzzer.
if get_option('fuzzing')
  if cc.get_id() != 'clang'
    error('-Dfuzzing=true needs clang as the C compiler (libFuzzer, -fsanitize=fuzzer); '
      + 'this build uses ' + cc.get_id() + ': set up a new build directory with '
      + 'CC=clang CXX=clang++ meson setup build-fuzz -Dfuzzing=true')
  endif
  subdir('fuzz')
endif
