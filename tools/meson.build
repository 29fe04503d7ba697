# Command-line tools.
# mcvt-bench (sources in bench/): the one-pass (OPE) benchmark; built here so
# that it lands at build/tools/mcvt-bench, with mcvt-bench-opencv.so beside
# it. mcvt-bench itself links no OpenCV (frames are decoded with libjpeg):
# the module holds OpenCV's trackers and the plots, and is dlopen()ed only
# when a run asks for them, so a run of MCVT alone costs what libmcvt and
# the harness need, not OpenCV's trackers and codecs (see bench/opencv.h).
subdir('bench')

bench_module_dir = get_option('libdir') / 'mcvt'
bench_module_installed = get_option('prefix') / bench_module_dir / 'mcvt-bench-opencv.so'

mcvt_bench = executable('mcvt-bench', bench_sources,
  c_args : bench_c_args + ['-DBENCH_OPENCV_MODULE_PATH="' + bench_module_installed + '"'],
  include_directories : bench_inc,
  dependencies : [mcvt_dep, glib_dep, jpeg_dep, m_dep, dl_dep],
  install : true)

# name_prefix '': mcvt-bench-opencv.so, not libmcvt-bench-opencv.so. Only
# the table (opencv-module.cpp) is exported.
mcvt_bench_opencv = shared_module('mcvt-bench-opencv', bench_opencv_sources,
  name_prefix : '',
  c_args : bench_c_args,
  include_directories : bench_inc,
  dependencies : [glib_dep, opencv['core'], opencv['imgproc'], opencv['imgcodecs'],
                  opencv['video'], opencv['tracking']],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : bench_module_dir)

# mcvt-annotate and mcvt-synth-sequence: drawing results onto frames, and
# making a sequence when no real one is at hand (both used by setup.sh).
subdir('annotate')
subdir('synth')

# Sanitizer runs: meson test setups 'asan' and 'tsan' (tools/sanitize/run.sh).
subdir('sanitize')

# The arm64 cross build's test setup 'qemu' (tools/cross/arm64.sh).
subdir('cross')
