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
