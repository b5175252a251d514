# C tests, run by `meson test` (no Python, no third-party C library).
test_inc = include_directories('c')
test_args = fp_args + strict_args + [max_uavs_arg]

test_core = executable('test_core', 'c/test_core.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('core', test_core, suite: 'c')

# A caller compiled with another AOA_MAX_UAVS, and corrupted states: a
# status, never an out-of-bounds access (ASan: tests/sanitize.sh).
test_capacity = executable('test_capacity',
  'c/test_capacity.c', 'c/capacity_caller.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('capacity', test_capacity, suite: 'c')

# The tracker (aoa_track_*): input checks, the gate, the time rules, a
# static and a moving emitter, every covariance SPD.
test_track = executable('test_track', 'c/test_track.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('track', test_track, suite: 'c')

test_sincos = executable('test_sincos', 'c/test_sincos.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('sincos', test_sincos, suite: 'c', timeout: 120)

test_frames = executable('test_frames', 'c/test_frames.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('frames', test_frames, suite: 'c')

# The boot-time self-test passes; and it must be able to fail: two
# variants compile their own csrc/selftest.c with one expected bit pattern
# changed (the last value of FDE's case by one ulp; the sign of MSD-LS's
# first coordinate) and expect AOA_ERR_SELFTEST naming that case (the
# library's selftest.c.o is then not linked: its symbols are defined).
test_selftest = executable('test_selftest', 'c/test_selftest.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('selftest', test_selftest, suite: 'c')
foreach v : [['ulp', ['-DAOA_SELFTEST_FLIP_CASE=5', '-DAOA_SELFTEST_FLIP_VALUE=10',
                      '-DEXPECT_FAIL_CASE=5']],
             ['sign', ['-DAOA_SELFTEST_FLIP_CASE=0', '-DAOA_SELFTEST_FLIP_SIGN',
                       '-DEXPECT_FAIL_CASE=0']]]
  exe = executable('test_selftest_' + v[0], 'c/test_selftest.c',
    '../csrc/selftest.c',
    dependencies: aoa3d_dep, include_directories: test_inc,
    c_args: test_args + v[1], override_options: ['werror=true'])
  test('selftest-detects-' + v[0], exe, suite: 'c')
endforeach

# Callers that pass their own non-const arrays of rows: clean under
# -Wpedantic -Werror (gcc, clang, arm-none-eabi-gcc in every C mode; g++
# and clang++), and wrong-typed arrays still rejected.  Compiles only.
test('pedantic-callers', find_program('python3'),
  args: [files('c/check_pedantic_callers.py'),
         '--include', meson.project_source_root() / 'include'],
  suite: 'c', timeout: 120)

# The core may call nothing outside an allow-list (no malloc, printf, ...),
# and exports exactly the functions include/aoa3d.h declares.
nm = find_program('nm', required: false)
if nm.found()
  py = find_program('python3')
  test('symbols', py,
    args: [files('c/check_symbols.py'), nm.full_path(), aoa3d_lib.full_path()],
    depends: aoa3d_lib, suite: 'c')
endif

# The status table's generated copies (csrc/status.c,
# pyaoa/_status_table.py) and the .pxd enum agree with include/aoa3d.h.
test('status_table', find_program('python3'),
  args: [files('../csrc/gen_status.py'), '--check'], suite: 'c')

# The self-test's known answers (csrc/selftest_vectors.h) are the golden
# vectors' (tests/golden/gen_selftest.py --check).
test('selftest_vectors', find_program('python3'),
  args: [files('golden/gen_selftest.py'), '--check'], suite: 'c')

# Golden vectors (tests/golden/*.txt, from pyaoa.reference): bit-exact
# through the one-shot and the incremental API, run by the one C runner
# (tests/golden/golden_run.c, also the firmware's) on the cases that
# gen_c_header.py embeds at build time.
# The directory is scanned by the script (a golden file added later is
# picked up); the header is rewritten only when its content changes.
golden_h = custom_target('golden_data.h',
  output: 'golden_data.h',
  command: [find_program('python3'), files('golden/gen_c_header.py'),
            '--max-m', get_option('max_uavs').to_string(),
            '--dir', meson.current_source_dir() / 'golden', '-o', '@OUTPUT@'],
  depend_files: files('golden/golden_format.py', '../pyaoa/_estimators.py'),
  build_always_stale: true,
)
test_golden = executable('test_golden', 'c/test_golden.c', golden_h,
  dependencies: aoa3d_dep, include_directories: [test_inc, include_directories('golden')],
  c_args: test_args, override_options: ['werror=true'])
test('golden', test_golden, suite: 'c')

# The CMake file, aoa3d.mk and docs/INTEGRATION.md describe the same core
# as csrc/meson.build (sources, required flags, the vendor's file list);
# the self-test checks that a drift planted in each one is caught.
check_lists = files('consumers/check_build_lists.py')
python3 = find_program('python3')
test('build-lists', python3, args: [check_lists, meson.project_source_root()],
  suite: 'integration')
test('build-lists-self-test', python3,
  args: [check_lists, '--self-test', meson.project_source_root()],
  suite: 'integration')

# The SIMD batch path of the Python extension (pyaoa/simd/).
subdir('simd')
