# libFuzzer targets (-Dfuzzing=true, clang only; fuzz/run.sh builds the seed
# corpora and runs them; docs/robustness.md, Fuzzing). Each target compiles
# the sources it fuzzes itself, so that they are instrumented (coverage,
# AddressSanitizer, UndefinedBehaviorSanitizer) without the rest of the
# build being so. UBSan aborts on its first report, so that libFuzzer
# counts it as a crash and keeps the input.
fuzz_args = ['-fsanitize=fuzzer,address,undefined', '-fno-sanitize-recover=all',
  '-fno-omit-frame-pointer', '-g', '-O1', '-D_XOPEN_SOURCE=700']
fuzz_link_args = ['-fsanitize=fuzzer,address,undefined']

lib_inc = include_directories('../lib')
plugins_inc = include_directories('../plugins')
bench_dir_inc = include_directories('../tools/bench')

fuzz_targets = {
  # the init-box text (plugins/mcvtbox.c) and mcvt_box_clip() (lib/box.c)
  'fuzz-init-box' : {
    'sources' : files('fuzz-init-box.c', '../plugins/mcvtbox.c', '../lib/box.c',
      '../lib/error.c'),
    'inc' : [lib_inc, plugins_inc],
    'deps' : [gst_dep, m_dep],
  },
  # mcvt-bench's box files (tools/bench/boxfile.c)
  'fuzz-boxfile' : {
    'sources' : files('fuzz-boxfile.c', '../tools/bench/boxfile.c',
      '../tools/bench/error.c'),
    'inc' : [bench_dir_inc],
    'deps' : [glib_dep, m_dep],
  },
  # the Colour-Names table loader (lib/colornames.c)
  'fuzz-colornames' : {
    'sources' : files('fuzz-colornames.c', '../lib/colornames.c', '../lib/error.c'),
    'inc' : [lib_inc],
    'deps' : [m_dep],
  },
  # mcvt_sample_patch() (lib/patch.c) behind mcvt_image_check() (lib/image.c)
  'fuzz-patch' : {
    'sources' : files('fuzz-patch.c', '../lib/patch.c', '../lib/image.c',
      '../lib/error.c'),
    'inc' : [lib_inc],
    'deps' : [m_dep],
  },
  # the mcvt-init event and region-of-interest metas (plugins/mcvtinit.c)
  'fuzz-init-routes' : {
    'sources' : files('fuzz-init-routes.c', '../plugins/mcvtinit.c', '../plugins/mcvtbox.c',
      '../lib/box.c', '../lib/error.c'),
    'inc' : [lib_inc, plugins_inc],
    'deps' : [gst_dep, gst_video_dep, gstmcvtmeta_dep, m_dep],
  },
  # mcvtgpio's and mcvtselect's "a,b" properties (plugins/mcvtbox.c)
  'fuzz-gpio-pair' : {
    'sources' : files('fuzz-gpio-pair.c', '../plugins/mcvtbox.c'),
    'inc' : [plugins_inc],
    'deps' : [gst_dep, gstmcvtmeta_dep, m_dep],
  },
  # mcvt-bench's sequence folders: frame names, ground truth, attributes.txt
  'fuzz-sequence' : {
    'sources' : files('fuzz-sequence.c', '../tools/bench/sequence.c',
      '../tools/bench/boxfile.c', '../tools/bench/score.c', '../tools/bench/frames.c',
      '../tools/bench/error.c'),
    'inc' : [bench_dir_inc],
    'deps' : [glib_dep, jpeg_dep, m_dep],
  },
  # mcvt-bench's JPEG frame decoder (tools/bench/frames.c)
  'fuzz-jpeg' : {
    'sources' : files('fuzz-jpeg.c', '../tools/bench/frames.c', '../tools/bench/error.c'),
    'inc' : [bench_dir_inc],
    'deps' : [glib_dep, jpeg_dep, m_dep],
  },
  # loading the Siamese ONNX files (lib/siamese.cpp; OpenCV's parser itself
  # is not instrumented)
  'fuzz-siamese-load' : {
    'sources' : files('fuzz-siamese-load.c', '../lib/siamese.cpp', '../lib/patch.c',
      '../lib/image.c', '../lib/error.c'),
    'inc' : [lib_inc],
    'deps' : [opencv['core'], opencv['dnn'], m_dep],
  },
}

foreach name, t : fuzz_targets
  executable(name, t['sources'],
    c_args : fuzz_args,
    cpp_args : fuzz_args,
    link_args : fuzz_link_args,
    include_directories : t['inc'],
    dependencies : t['deps'],
    install : false)
endforeach
