# bench_core: the C core timed directly, without Python (see bench_core.c).
# Included by the top-level meson.build for native, top-level, non-Python
# builds only; never installed.
#
#   meson setup build/native && meson compile -C build/native bench_core
#   build/native/bench/bench_core --synthetic 20 100000
#   python -m pyaoa bench --core-bench build/native/bench/bench_core
#
# (`python -m pyaoa bench` from a source checkout compiles the same file
# itself with the system C compiler, at the -O3 of buildtype=release.)
bench_core = executable('bench_core', 'bench_core.c',
  dependencies: aoa3d_dep,
  c_args: fp_args + strict_args,
  override_options: ['werror=true'],
  install: false,
)
