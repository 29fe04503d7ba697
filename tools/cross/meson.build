# The arm64 cross build's tests (tools/cross/arm64.sh, docs/design.md
# "Building for arm64"): the meson test setup 'qemu', in a cross build for
# aarch64 only. The built test programs run through the cross file's
# exe_wrapper (qemu-aarch64 -L SYSROOT) with or without it; the setup adds
# what the other tests need:
# - bin/ first in PATH: a test script's gst-launch-1.0 and gst-inspect-1.0
#   become the sysroot's, through qemu (the build machine's cannot load an
#   arm64 plugin); QEMU_LD_PREFIX tells them, and qemu, the sysroot;
# - GST_REGISTRY_FORK=no: GStreamer scans the plugins in the process itself,
#   since the gst-plugin-scanner it would start is an arm64 program that the
#   kernel cannot run without binfmt_misc;
# - longer timeouts, meson's and check's (CK_TIMEOUT_MULTIPLIER: the plugin
#   tests' cases have 120 s each): qemu runs the code 5 to 40 times
#   slower (docs/design.md, "Building for arm64").
if meson.is_cross_build() and host_machine.cpu_family() == 'aarch64'
  cross_sysroot = meson.get_external_property('sys_root', '')
  if cross_sysroot == ''
    error('the aarch64 cross file sets no sys_root property: use tools/cross/aarch64-debian12.ini')
  endif
  qemu_env = environment({
    'QEMU_LD_PREFIX' : cross_sysroot,
    'GST_REGISTRY_FORK' : 'no',
    'CK_TIMEOUT_MULTIPLIER' : '10',
  })
  qemu_env.prepend('PATH', meson.current_source_dir() / 'bin')
  add_test_setup('qemu', env : qemu_env, timeout_multiplier : 10)
endif
