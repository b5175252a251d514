# C tests, run by `meson test` (no Python, no third-party C library).
test_inc = include_directories('c')
test_args = fp_args + strict_args + [max_uavs_arg]

test_core = executable('test_core', 'c/test_core.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('core', test_core, suite: 'c')

test_sincos = executable('test_sincos', 'c/test_sincos.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('sincos', test_sincos, suite: 'c', timeout: 120)

# The core may call nothing outside an allow-list (no malloc, printf, ...).
nm = find_program('nm', required: false)
if nm.found()
  py = find_program('python3')
  test('symbols', py,
    args: [files('c/check_symbols.py'), nm.full_path(), aoa3d_lib.full_path()],
    depends: aoa3d_lib, suite: 'c')
endif

# Golden vectors (tests/golden/*.txt, from pyaoa.reference): bit-exact
# through the one-shot and the incremental API.
test_golden = executable('test_golden', 'c/test_golden.c',
  dependencies: aoa3d_dep, include_directories: test_inc,
  c_args: test_args, override_options: ['werror=true'])
test('golden', test_golden, suite: 'c',
  args: [meson.current_source_dir() / 'golden'])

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
