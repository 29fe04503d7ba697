# Command-line tools.
# mcvt-bench (sources in bench/): the one-pass (OPE) benchmark; built here so
# it lands at build/tools/mcvt-bench.
subdir('bench')
mcvt_bench = executable('mcvt-bench', bench_sources,
  c_args : bench_c_args,
  include_directories : bench_inc,
  dependencies : [mcvt_dep, glib_dep, m_dep, opencv['core'], opencv['imgproc'],
                  opencv['imgcodecs'], opencv['video'], opencv['tracking']],
  install : true)

# mcvt-annotate and mcvt-synth-sequence: drawing results onto frames, and
# making a sequence when no real one is at hand (both used by setup.sh).
subdir('annotate')
subdir('synth')
