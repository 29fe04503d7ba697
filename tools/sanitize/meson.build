# Sanitizer runs (docs/robustness.md, tools/sanitize/run.sh): two meson test
# setups, 'asan' and 'tsan', for a build configured with
# -Db_sanitize=address,undefined or -Db_sanitize=thread. A plain
# `meson test` uses neither: they are not the default setup.
#
# The tests also run programs that are not built with the sanitizer
# (gst-launch-1.0, gst-inspect-1.0, python3, bash) and load our plugin into
# them. A sanitizer runtime has to be the first library of a process, so the
# setups LD_PRELOAD it into every process a test starts; in the
# instrumented test programs it is there already and the preload changes
# nothing. GST_REGISTRY_FORK=no scans the plugins in the test process itself
# rather than in gst-plugin-scanner (one process fewer to reason about; the
# plugin's registration code is then checked too).
sanitize_src = meson.current_source_dir()
sanitize_runtime = {}
foreach rt : ['asan', 'tsan']
  sanitize_runtime += {rt : run_command(cc.cmd_array() + ['-print-file-name=lib' + rt + '.so'],
    check : true).stdout().strip()}
endforeach

# ASan + UBSan. UBSan is compiled with -fno-sanitize-recover=all by
# run.sh (a report aborts the program); halt_on_error=1 says the same at
# run time for code built without that flag. detect_leaks: LeakSanitizer
# at exit, with the third-party leaks of lsan.supp ignored.
asan_env = environment({
  'LD_PRELOAD' : sanitize_runtime['asan'],
  'ASAN_OPTIONS' : ':'.join(['detect_leaks=1', 'fast_unwind_on_malloc=0', 'halt_on_error=1', 'abort_on_error=0',
    'detect_stack_use_after_return=0', 'strict_string_checks=0', 'check_initialization_order=1',
    'suppressions=' + sanitize_src / 'asan.supp']),
  'LSAN_OPTIONS' : ':'.join(['suppressions=' + sanitize_src / 'lsan.supp', 'print_suppressions=0']),
  'UBSAN_OPTIONS' : ':'.join(['halt_on_error=1', 'print_stacktrace=1',
    'suppressions=' + sanitize_src / 'ubsan.supp']),
  'GST_REGISTRY_FORK' : 'no',
})
add_test_setup('asan', env : asan_env, timeout_multiplier : 5)

# ThreadSanitizer, with GLib's futex-based GMutex/GCond made visible by
# tsan-glib.so (see tsan-glib.c for why and how). halt_on_error=0: every
# report of a run is printed, and the process still exits with
# TSan's exitcode (66), which fails the test.
tsan_glib_path = meson.current_build_dir() / 'tsan-glib.so'
if get_option('b_sanitize').contains('thread')
  shared_module('tsan-glib', 'tsan-glib.c', 'tsan-gst.c',
    name_prefix : '',
    dependencies : [glib_dep, gst_dep, dl_dep],
    build_by_default : true)
endif
tsan_env = environment({
  'LD_PRELOAD' : sanitize_runtime['tsan'] + ':' + tsan_glib_path,
  'TSAN_OPTIONS' : ':'.join(['halt_on_error=0', 'second_deadlock_stack=1', 'history_size=4',
    'suppressions=' + sanitize_src / 'tsan.supp']),
  'GST_REGISTRY_FORK' : 'no',
  # check forks for each test case by default, from a process that GStreamer
  # has made multi-threaded; TSan does not support threads started after
  # such a fork. The cases of a test program run one after the other in it.
  'CK_FORK' : 'no',
  # GLib 2.74's GSlice recycles its blocks between threads through its own
  # magazines (GMutex inside GLib): TSan would take a GstMeta or GstBuffer
  # freed on one streaming thread and handed out on another for the same
  # memory shared without ordering. always-malloc makes each block a
  # malloc()/free() that TSan follows.
  'G_SLICE' : 'always-malloc',
})
add_test_setup('tsan', env : tsan_env, timeout_multiplier : 10)
