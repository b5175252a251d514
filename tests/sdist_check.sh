#!/usr/bin/env bash
# The source distribution works as the repository does:
#
#   1. builds the sdist (python -m build --sdist, meson-python's backend:
#      `meson dist` of the COMMITTED tree, plus PKG-INFO);
#   2. checks its metadata: name aoa3d, the licence file, the README as
#      long description, no symbolic link left in the tarball;
#   3. builds the firmware example from the unpacked sdist: the host build
#      (and runs its example and golden programs), and the Cortex-M4F cross
#      build when arm-none-eabi-gcc is installed (else SKIPPED; a failure
#      under CI=true);
#   4. pip-installs the sdist into a fresh virtual environment, imports
#      pyaoa from there, and runs the golden-vector tests against it.
#
#   bash tests/sdist_check.sh          (tests/run_all.sh runs it)
#
# Environment: PYTHON (default python3), SDIST_WORK (default
# <repo>/build/sdist-check, emptied first), CI=true (missing tools fail).
# Step 4 builds with --no-build-isolation: the build tools come from the
# environment of PYTHON (the venv sees its packages), so no network is used.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PY=${PYTHON:-python3}
WORK=${SDIST_WORK:-$ROOT/build/sdist-check}

say() { printf -- '--- sdist: %s\n' "$*"; }
fail() { echo "sdist check FAILED: $*"; exit 1; }

if ! git -C "$ROOT" rev-parse --git-dir >/dev/null 2>&1; then
  # meson dist packs a git tree; an unpacked sdist is not one.
  if [ "${CI:-}" = "true" ]; then fail "not a git checkout (CI=true)"; fi
  echo "SKIPPED: sdist check needs a git checkout (meson dist packs the committed tree)"
  exit 0
fi
if [ -n "$(git -C "$ROOT" status --porcelain --untracked-files=no)" ]; then
  say "note: uncommitted changes are not in the sdist (meson dist packs HEAD)"
fi

rm -rf "$WORK"
mkdir -p "$WORK"

say "build"
"$PY" -m build --sdist --no-isolation --outdir "$WORK/dist" "$ROOT" >"$WORK/build.log" 2>&1 \
  || { tail -20 "$WORK/build.log"; fail "python -m build --sdist"; }
sdists=("$WORK"/dist/aoa3d-*.tar.gz)
[ "${#sdists[@]}" -eq 1 ] && [ -f "${sdists[0]}" ] || fail "expected one aoa3d-*.tar.gz in $WORK/dist"
sdist=${sdists[0]}
say "$(basename "$sdist")"

say "metadata"
"$PY" - "$sdist" <<'PYEOF' || fail "sdist contents"
import sys, tarfile
path = sys.argv[1]
with tarfile.open(path) as tar:
    members = tar.getmembers()
    top = members[0].name.split("/")[0]
    names = {m.name for m in members}
    links = [m.name for m in members if m.issym() or m.islnk()]
    pkg_info = tar.extractfile(f"{top}/PKG-INFO").read().decode()
head = pkg_info.split("\n\n", 1)[0].splitlines()
fields = [tuple(line.split(": ", 1)) for line in head if ": " in line]
problems = []
for want in [("Name", "aoa3d"), ("License-Expression", "MIT"),
             ("License-File", "LICENSE"),
             ("Description-Content-Type", "text/markdown")]:
    if want not in fields:
        problems.append(f"PKG-INFO lacks {want[0]}: {want[1]}")
if "# aoa3d" not in pkg_info.split("\n\n", 1)[-1]:
    problems.append("PKG-INFO has no README as long description")
for need in ("LICENSE", "README.md", "CHANGELOG.md", "CITATION.cff",
             "firmware_example/subprojects/aoa3d/meson.build",
             "firmware_example/subprojects/aoa3d/csrc/meson.build"):
    if f"{top}/{need}" not in names:
        problems.append(f"{need} missing from the sdist")
if links:
    problems.append(f"symbolic links in the sdist: {links}")
for p in problems:
    print("  " + p)
sys.exit(1 if problems else 0)
PYEOF

say "unpack"
mkdir -p "$WORK/src"
tar -xzf "$sdist" -C "$WORK/src"
src=$(echo "$WORK"/src/aoa3d-*)
[ -d "$src" ] || fail "unpacked tree not found"

say "firmware example, host build, from the sdist"
meson setup "$WORK/fw-host" "$src/firmware_example" >"$WORK/fw-host.log" 2>&1 \
  || { tail -20 "$WORK/fw-host.log"; fail "meson setup of the firmware example (host)"; }
meson compile -C "$WORK/fw-host" >>"$WORK/fw-host.log" 2>&1 \
  || { tail -20 "$WORK/fw-host.log"; fail "firmware example host build"; }
meson test -C "$WORK/fw-host" --print-errorlogs >>"$WORK/fw-host.log" 2>&1 \
  || { tail -20 "$WORK/fw-host.log"; fail "firmware example host programs"; }
say "host build: example and golden programs pass"

say "firmware example, Cortex-M4F cross build, from the sdist"
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
  meson setup --cross-file "$src/firmware_example/cross/cortex-m4f.ini" \
      "$WORK/fw-m4f" "$src/firmware_example" >"$WORK/fw-m4f.log" 2>&1 \
    && meson compile -C "$WORK/fw-m4f" >>"$WORK/fw-m4f.log" 2>&1 \
    || { tail -20 "$WORK/fw-m4f.log"; fail "firmware example cross build"; }
  [ -f "$WORK/fw-m4f/aoa3d_golden.elf" ] || fail "aoa3d_golden.elf not built"
  say "cross build: aoa3d_golden.elf built"
elif [ "${CI:-}" = "true" ]; then
  fail "arm-none-eabi-gcc missing (CI=true)"
else
  echo "SKIPPED: firmware cross build from the sdist needs arm-none-eabi-gcc (not installed)"
fi

say "pip install from the sdist into a fresh venv"
"$PY" -m venv "$WORK/venv"
VPY=$WORK/venv/bin/python
# Let the venv see the packages of PYTHON's environment (numpy, the build
# tools, pytest) after its own: the venv's pyaoa is the sdist's.
"$PY" -c 'import site, sys; print("\n".join(p for p in sys.path if p.endswith("-packages")))' \
  >"$("$VPY" -c 'import sysconfig; print(sysconfig.get_path("purelib"))')/outer-env.pth"
"$VPY" -m pip install --quiet --no-build-isolation --no-deps "$sdist" >"$WORK/pip.log" 2>&1 \
  || { tail -20 "$WORK/pip.log"; fail "pip install of the sdist"; }
cd "$(mktemp -d)"
"$VPY" - "$WORK/venv" <<'PYEOF' || fail "the installed sdist"
import importlib.metadata as md, sys
from pathlib import Path
import pyaoa, pyaoa._core  # noqa: F401
where = Path(pyaoa.__file__).resolve()
assert Path(sys.argv[1]).resolve() in where.parents, f"pyaoa imported from {where}"
meta = md.metadata("aoa3d")
assert meta["Name"] == "aoa3d" and meta["License-Expression"] == "MIT", dict(meta)
assert any(f.name == "LICENSE" for f in md.files("aoa3d")), "LICENSE not installed"
print(f"--- sdist: installed aoa3d {md.version('aoa3d')}, pyaoa from {where.parent}")
PYEOF
AOA3D_CHECKOUT=$src "$VPY" -m pytest "$src/tests/python/test_golden.py" -q -p no:cacheprovider \
  || fail "golden tests against the sdist install"
say "passed"
