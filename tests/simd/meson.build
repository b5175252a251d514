# The host extension's SIMD batch path (pyaoa/simd/, issue 27) against the
# scalar core, in C (tests/simd/simd_diff.c): part of `meson test`, so the
# ASan+UBSan and valgrind runs of tests/sanitize.sh cover the kernels too.
# 20,000 cases per form and precision (~1 s; ~1 min under valgrind);
# tests/simd/run_cross.sh runs it on AArch64 under qemu-user.
simd_src = meson.project_source_root() / 'pyaoa' / 'simd'
simd_test_inc = include_directories('../../pyaoa/simd', '../../csrc')
simd_test_libs = []
simd_test_args = []
if cc.get_id() in ['gcc', 'clang']
  if host_machine.cpu_family() == 'x86_64' and cc.has_argument('-mavx2')
    simd_test_libs += static_library('simd_test_avx2',
      '../../pyaoa/simd/kernels.c',
      c_args: fp_args + [max_uavs_arg, '-mavx2', '-mno-fma',
        '-DKERNEL_ISA=avx2'],
      include_directories: [simd_test_inc, aoa3d_inc])
    simd_test_args += '-DAOA_SIMD_HAVE_AVX2'
  elif host_machine.cpu_family() == 'aarch64'
    simd_test_libs += static_library('simd_test_neon',
      '../../pyaoa/simd/kernels.c',
      c_args: fp_args + [max_uavs_arg, '-DKERNEL_ISA=neon'],
      include_directories: [simd_test_inc, aoa3d_inc])
    simd_test_args += '-DAOA_SIMD_HAVE_NEON'
  endif
  simd_diff = executable('simd_diff', 'simd_diff.c',
    '../../pyaoa/simd/dispatch.c',
    link_with: simd_test_libs,
    dependencies: [aoa3d_dep, cc.find_library('m', required: false)],
    include_directories: simd_test_inc,
    c_args: fp_args + simd_test_args)
  test('simd_diff', simd_diff, args: ['20000'], suite: 'c', timeout: 600)
endif
