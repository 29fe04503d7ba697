# mcvt-annotate: draws result and ground-truth boxes onto a sequence's frames
# (JPEG frames, an optional MJPEG video and a contact sheet).
mcvt_annotate = executable('mcvt-annotate', 'mcvt-annotate.cpp',
  dependencies : [opencv['core'], opencv['imgproc'], opencv['imgcodecs'], opencv['videoio']],
  install : true)
