# mcvt-synth-sequence: a deterministic synthetic sequence in the OTB layout,
# the default input of setup.sh when no real sequence is at hand.
mcvt_synth_sequence = executable('mcvt-synth-sequence', 'mcvt-synth-sequence.cpp',
  dependencies : [opencv['core'], opencv['imgproc'], opencv['imgcodecs']],
  install : true)

# Both tools end to end on a short sequence: frame and line counts, a rerun
# giving identical files, and the errors for bad input. mcvt_annotate comes
# from ../annotate, which tools/meson.build reads first.
test('tools-synth-annotate', find_program('test-tools.sh'),
  args : [mcvt_synth_sequence, mcvt_annotate, meson.current_build_dir() / 'test-tools-out'],
  suite : 'unit',
  timeout : 120)

# mcvt-occlude-sequence: a real sequence copied with its target fully hidden
# for a stretch of frames (docs/protocol.md, "Occluded copies").
# mcvt-scale-sequence: a real sequence copied at a smaller resolution
# (docs/protocol.md, "Small copies"). Both read the OTB folder with
# otb-sequence.cpp.
otb_sequence = static_library('otb-sequence', 'otb-sequence.cpp',
  dependencies : [opencv['core'], opencv['imgcodecs']])
mcvt_occlude_sequence = executable('mcvt-occlude-sequence', 'mcvt-occlude-sequence.cpp',
  link_with : otb_sequence,
  dependencies : [opencv['core'], opencv['imgcodecs']],
  install : true)
mcvt_scale_sequence = executable('mcvt-scale-sequence', 'mcvt-scale-sequence.cpp',
  link_with : otb_sequence,
  dependencies : [opencv['core'], opencv['imgcodecs'], opencv['imgproc']],
  install : true)

test('tools-copies', find_program('test-copies.sh'),
  args : [mcvt_synth_sequence, mcvt_occlude_sequence, mcvt_scale_sequence, mcvt_bench, shared_dir,
          meson.current_build_dir() / 'test-copies-out'],
  env : {'MCVT_ASSETS_DIR' : assets_dir},
  suite : 'unit',
  timeout : 120)
