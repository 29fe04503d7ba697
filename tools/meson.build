# Command-line tools.
# mcvt-bench (sources in bench/): the one-pass (OPE) benchmark; built here so
# it lands at build/tools/mcvt-bench.
subdir('bench')

# mcvt-annotate and mcvt-synth-sequence: drawing results onto frames, and
# making a sequence when no real one is at hand (both used by setup.sh).
subdir('annotate')
subdir('synth')
