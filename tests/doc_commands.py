#!/usr/bin/env python3
"""Every command the docs tell a user to type, run as the user types it.

    python3 tests/doc_commands.py           # run them (about 10 minutes; a step of tests/run_all.sh)
    python3 tests/doc_commands.py --list    # only check that each one is classified (seconds)
    python3 tests/doc_commands.py --keep    # keep the scratch folder (printed) to look at

The fenced blocks of every tracked ``*.md`` file are read: ``sh`` blocks
are commands, ``c`` blocks are compiled with ``-Wall -Wextra -Werror``,
``python`` blocks are executed; any other block must name its language
(``text`` for a layout or a file format), so a command block cannot hide
untagged.  Each shell command (a line, with its ``\\`` continuations;
comments dropped) must have an entry in :data:`PLAN`, keyed by its exact
text, saying how it is tested:

* ``RUN``: run as written, in a copy of the checkout (``git ls-files``,
  symlinks kept) at ``<scratch>/<doc>/aoa3d``, with a fresh virtual
  environment first on ``PATH`` (``python``, ``pip``), placeholders
  replaced (:data:`SUBSTITUTIONS`);
* ``Variant(cmd, why)``: a shorter form that exercises the same code run
  instead (the full benchmark takes minutes);
* ``Covered(path, text, why)``: run elsewhere in the test command: ``path``
  must hold ``text`` verbatim;
* ``NotRun(why)``: documented, not run here (it needs what this machine
  has not: a Slurm or Kubernetes cluster).  A ``python`` block is run
  unless its first line (a comment) has a ``NotRun`` entry in
  :data:`PLAN`.

A command with no entry, an entry no document uses, a command that fails
or a block that does not compile is a failure (exit 1), named in one line.
The blocks of one document run in order, as one ``bash -e`` script, in
that document's own copy (so ``export`` and ``cd`` carry over as they
would for the user, and a build folder one document makes does not clash
with another's).
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Dict, List, NamedTuple, Optional, Tuple, Union

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT_S = 1200  # per document's script


class Variant(NamedTuple):
    cmd: str
    why: str


class Covered(NamedTuple):
    path: str
    text: str
    why: str


class NotRun(NamedTuple):
    why: str


RUN = "run"
Plan = Union[str, Variant, Covered, NotRun]

#: commands that need a tool outside Python: without it they are SKIPPED
#: with a message, except under CI=true, where they run (and fail)
NEEDS_TOOLS: Dict[str, Tuple[str, ...]] = {
    "python -m sphinx -W -n --keep-going -b html docs build/docs": ("doxygen",),
}

#: placeholders of the docs and what stands for them ({prefix} is a scratch
#: folder standing for an install prefix)
SUBSTITUTIONS = {
    "/opt/aoa3d": "{prefix}",
    "/path/to/checkout": "{root}",
}
#: the file a CLI example reads when the docs say FILE
_FILE = "pyaoa/data/example.csv"

#: how each documented command is tested (key: its exact text)
PLAN: Dict[str, Plan] = {
    # README.md: the two commands
    "pip install '.[plot]' && python -m pyaoa reproduce": RUN,
    "bash tests/run_all.sh": Covered(
        ".ci/run", "bash tests/run_all.sh", "CI's entry point is this command"),
    # README.md: tools
    "python -m pyaoa locate pyaoa/data/example.csv": RUN,
    "pip install pymap3d": RUN,  # README, frames: the geodetic example's extra
    # docs/guide/tracking.md: the tracker against Stone Soup (the peers extra)
    "pip install stonesoup": RUN,
    "python -m pyaoa reproduce peers --cases cv --runs 100 --out build/track-peers-cv":
        Variant("python -m pyaoa reproduce peers --quick --cases cv "
                "--out build/track-peers-cv",
                "the full form takes 20-40 minutes (Stone Soup is pure "
                "Python); the quick one runs the same code on 4 short runs"),
    "python -m pyaoa reproduce peers --cases static --runs 30 --out build/track-peers-static":
        Variant("python -m pyaoa reproduce peers --quick --cases static "
                "--out build/track-peers-static",
                "the full form takes about 20 minutes; the quick one runs "
                "the same code on 4 short runs"),
    "python -m pyaoa reproduce peers --cases cv_outliers --runs 10 --repeats 2 "
    "--out build/track-peers-outliers":
        Variant("python -m pyaoa reproduce peers --quick --cases cv_outliers "
                "--out build/track-peers-outliers",
                "the full form takes about 10 minutes; the quick one runs "
                "the same code on 4 short runs"),
    "python -m pyaoa reproduce peers --cases cv --runs 10 --sigma 0.005 --repeats 2 "
    "--out build/track-peers-cv-s005":
        Variant("python -m pyaoa reproduce peers --quick --cases cv --sigma 0.005 "
                "--out build/track-peers-cv-s005",
                "the full form takes about 5 minutes; the quick one runs "
                "the same code on 4 short runs"),
    "python3 firmware_example/report.py --readme": RUN,
    "python3 firmware_example/run_matrix.py --readme": RUN,
    "python3 firmware_example/profile.py cis_oneshot": RUN,
    # docs/INTEGRATION.md: the flight-controller flag sets on their CPUs
    "python3 tests/consumers/fc_flags.py --quick": Covered(
        "tests/consumers/run_consumers.sh", "$C/fc_flags.py --quick; }",
        "the consumers step runs the bounded form (consumer fc_flags)"),
    "python3 tests/consumers/fc_flags.py --doc": Variant(
        "python3 tests/consumers/fc_flags.py --ftz --doc",
        "the long form builds 49 rows (about 4 minutes); the consumers step "
        "runs their code on four of the sets (--quick), this the writer of "
        "docs/FLAG_MATRIX.md on the flush-to-zero run"),
    "bash tests/consumers/flag_matrix.sh": Covered(
        "tests/consumers/run_consumers.sh", "bash $C/flag_matrix.sh; }",
        "the consumers step runs the whole flag matrix"),
    "python -m pyaoa bench": Variant(
        "python -m pyaoa bench --quick",
        "the full run takes about 4 minutes; --quick runs every row with "
        "fewer repetitions"),
    "python tests/golden/generate.py": RUN,
    # docs/guide/scaling.md: the study on a process pool and on Dask
    "python -m pyaoa reproduce --quick --out build/scaling-serial": Covered(
        "tests/python/test_engine.py", 'def serial_run(tmp_path_factory):',
        "the byte-identity test runs reproduce serially (--trials 100)"),
    "python -m pyaoa reproduce --quick --out build/scaling-pool --scheduler "
    "processes --workers 2": Covered(
        "tests/python/test_engine.py",
        '["--scheduler", "processes", "--workers", "2"]',
        "the byte-identity test runs reproduce on a pool of 2 (--trials 100)"),
    "pip install 'dask[distributed]'": Covered(
        ".ci/requirements.txt", "dask[distributed]",
        "CI installs it from .ci/requirements.txt"),
    "python -m pyaoa reproduce --quick --out build/scaling-dask --scheduler "
    "local-dask:2": Covered(
        "tests/python/test_engine.py", '["--scheduler", "local-dask:3"]',
        "the byte-identity test runs reproduce on a LocalCluster of 3 "
        "(--trials 100)"),
    "python -m pyaoa reproduce --figure rare --trials 800000 --scheduler "
    "tcp://scheduler.example.org:8786 --out build/rare-long": NotRun(
        "the long form: 3 x 10^9 trials, hours on a cluster this machine "
        "does not have"),
    "python -m pyaoa reproduce --figure rare --trials 800000 --scheduler "
    "tcp://10.0.0.5:8786 --out build/rare-long": NotRun(
        "needs the Slurm cluster's scheduler"),
    "# not run here: needs a Slurm cluster and dask-jobqueue": NotRun(
        "a Python block: a Slurm cluster and dask-jobqueue"),
    "# not run here: needs a Kubernetes cluster with the Dask operator": NotRun(
        "a Python block: a Kubernetes cluster and dask-kubernetes"),
    # docs/BENCHMARKS.md
    "python -m pyaoa bench --quick": RUN,
    "python -m pyaoa bench --json out.json --markdown out.md": Variant(
        "python -m pyaoa bench --quick --json out.json --markdown out.md",
        "the same outputs from the quick run"),
    # docs/CLI.md
    "python -m pyaoa locate --format json pyaoa/data/example.csv": RUN,
    "python -m pyaoa locate --format csv --method msd_wls --sigma 0.0035 FILE":
        Variant("python -m pyaoa locate --format csv --method msd_wls "
                f"--sigma 0.0035 {_FILE}", "FILE stands for the user's file"),
    "python -m pyaoa locate --method msd_ls,fde --sigma 0.0035 --pfa 0.01 FILE": Variant(
        f"python -m pyaoa locate --method msd_ls,fde --sigma 0.0035 --pfa 0.01 {_FILE}",
        "FILE stands for the user's file"),
    "python -m pyaoa locate --degrees --sigma 0.2 DEGREES.csv": RUN,
    "python -m pyaoa selftest": RUN,
    # docs/getting_started.md
    "python -m pip install .": RUN,
    "python -m pip install '.[docs]'": RUN,
    "python -m sphinx -W -n --keep-going -b html docs build/docs": RUN,
    "cat FILE | python -m pyaoa locate -": Variant(
        f"cat {_FILE} | python -m pyaoa locate -",
        "FILE stands for the user's file"),
    # docs/DEVELOPING.md
    "python -m pip install -r .ci/requirements.txt": RUN,
    "python -m pip install --no-build-isolation .": RUN,
    "python -m pytest": Covered(
        "tests/run_all.sh", '-m pytest "$ROOT/tests/python" -q -p no:cacheprovider',
        "the Python step of the test command runs the whole suite; the "
        "quick tier below runs from the root as written"),
    'python -m pytest -m "not slow"': RUN,
    "python -m pip install --no-build-isolation -e .": RUN,
    # docs/INTEGRATION.md (run from the folder that holds the checkout as aoa3d/)
    "cmake -S aoa3d -B build -DAOA_MAX_UAVS=32 -DCMAKE_INSTALL_PREFIX=/opt/aoa3d": RUN,
    "cmake --build build && cmake --install build": RUN,
    'CFLAGS="-O2" cmake -S aoa3d -B build/m4f '
    '-DCMAKE_TOOLCHAIN_FILE="$PWD/aoa3d/cmake/arm-none-eabi-cortex-m4f.cmake"': RUN,
    "cmake --build build/m4f": RUN,
    "cmake -S aoa3d/tests/consumers/cmake_m4f_image -B build/m4f-image "
    "-DCMAKE_BUILD_TYPE=Release "
    '-DCMAKE_TOOLCHAIN_FILE="$PWD/aoa3d/cmake/arm-none-eabi-cortex-m4f.cmake"': RUN,
    "cmake --build build/m4f-image": RUN,
    "ctest --test-dir build/m4f-image --output-on-failure": RUN,
    "meson setup build/core --prefix=/opt/aoa3d -Dtests=false && meson install -C build/core": RUN,
    'export PKG_CONFIG_PATH=$(dirname "$(find /opt/aoa3d -name aoa3d.pc)")': RUN,
    "cc $(pkg-config --cflags aoa3d) -c app.c": RUN,
    "cc app.o $(pkg-config --libs aoa3d) -o app": RUN,
    "python3 tests/c/check_pedantic_callers.py": RUN,
    "bash tests/consumers/run_consumers.sh rtos_cmake rtos_make": Covered(
        "tests/consumers/run_consumers.sh", "for RTOS_BUILD in cmake make; do",
        "the consumers step of the test command builds and runs both"),
    "make -C tests/consumers/betaflight CPU=m4f check error-check": RUN,
    "make -C tests/consumers/betaflight CPU=m7 check": RUN,
    # firmware_example/README.md
    "bash firmware_example/run_qemu.sh": Covered(
        "tests/run_all.sh", "bash firmware_example/run_qemu.sh",
        "the firmware step of the test command"),
    "python3 firmware_example/report.py": RUN,
    "python3 firmware_example/run_matrix.py": Covered(
        "tests/doc_commands.py", '"python3 firmware_example/run_matrix.py --readme": RUN',
        "the README's --readme form runs the same matrix (and renders it)"),
    "python3 firmware_example/run_matrix.py --clang-arm": Covered(
        "tests/doc_commands.py", '"python3 firmware_example/run_matrix.py --readme": RUN',
        "the README's --readme form runs the clang-for-Arm sets too"),
    "python3 firmware_example/profile.py cis_oneshot --k 3 [--asm cis_pass_f32]": Variant(
        "python3 firmware_example/profile.py cis_oneshot --k 3 && "
        "python3 firmware_example/profile.py cis_oneshot --k 3 --asm cis_pass_f32",
        "the brackets mark an option: both forms"),
    "meson setup --cross-file firmware_example/cross/cortex-m4f.ini build/firmware "
    "firmware_example": RUN,
    "ninja -C build/firmware && meson test -C build/firmware": RUN,
    "meson setup build/firmware-host firmware_example && ninja -C build/firmware-host": RUN,
    "./build/firmware-host/aoa3d_example ; ./build/firmware-host/aoa3d_golden": RUN,
    "gcc -std=c99 -O0 -g -ffp-contract=off -DAOA_MAX_UAVS=32 -Iinclude "
    "firmware_example/{main,print,platform_host}.c "
    "csrc/{aoa_f32,aoa_f64,sincos,status,selftest}.c -lm": RUN,
    "meson setup --cross-file firmware_example/cross/cortex-m4f.ini "
    "--cross-file firmware_example/cross/cortex-m33.ini build/matrix/cortex-m33 "
    "firmware_example": RUN,
    "ninja -C build/matrix/cortex-m33 && meson test -C build/matrix/cortex-m33": RUN,
    # tests/golden/README.md
    "python tests/golden/generate.py --check": RUN,
    "python tests/golden/gen_selftest.py": RUN,
}

#: commands run from the folder that holds the checkout as ``aoa3d/``
#: (the docs' ``cmake -S aoa3d``); every other command runs from the root
FROM_PARENT = ("cmake -S aoa3d", "cmake --build build", 'CFLAGS="-O2" cmake -S aoa3d',
               "ctest --test-dir build")

def _degrees_csv() -> str:
    """The example file with its angles in degrees (``DEGREES.csv`` of
    docs/CLI.md)."""
    import math
    out = []
    for line in (ROOT / _FILE).read_text().splitlines():
        cells = line.split(",")
        if line.startswith("#") or not line or not cells[-1][:1] in "-0123456789":
            out.append(line)
        else:
            cells[-2:] = [repr(math.degrees(float(c))) for c in cells[-2:]]
            out.append(",".join(cells))
    return "\n".join(out) + "\n"


def user_files() -> Dict[str, str]:
    """Written into the copy before its commands run: the files the docs
    assume the user has (``app.c`` of the pkg-config example, a CSV in
    degrees)."""
    return {
        "app.c": '#include "aoa3d.h"\n#include <stdio.h>\n'
                 "int main(void) { printf(\"%s\\n\", aoa_status_name(AOA_OK)); "
                 "return 0; }\n",
        "DEGREES.csv": _degrees_csv(),
    }

#: what a C block of the docs may use without defining it (the README's
#: examples call the user's own functions and name the user's arrays)
C_PRELUDE = """\
#include <stddef.h>
void log_error(const char *msg);
void kalman_update(const float position[3], const float covariance[6]);
"""
#: a C block that is a fragment of a function body (no top-level
#: declaration of its own) is compiled inside this, with the arrays it names
C_FRAGMENT = """\
#include "aoa3d.h"
void fragment(const float pos[][3], const float az[], const float el[],
              const float dir[][3], size_t m, aoa_state_f32 *est_p);
void fragment(const float pos[][3], const float az[], const float el[],
              const float dir[][3], size_t m, aoa_state_f32 *est_p)
{{
#define est (*est_p)
{body}
#undef est
(void)st;
}}
"""

_FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```[ \t]*$", re.S | re.M)


class Block(NamedTuple):
    doc: str
    line: int
    lang: str
    text: str


def tracked_docs() -> List[str]:
    out = subprocess.run(["git", "ls-files", "*.md"], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    return [p for p in out.split() if p]


def blocks(doc: str) -> List[Block]:
    text = (ROOT / doc).read_text(encoding="utf-8")
    found = []
    for m in _FENCE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        found.append(Block(doc, line, m.group(1).strip(), m.group(2)))
    return found


def _strip_comment(line: str) -> str:
    """A line without its shell comment (``#`` at a word start, outside
    quotes; the docs put no ``#`` in a quoted word)."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i].rstrip()
    return line.rstrip()


def commands(block: Block) -> List[str]:
    """The commands of a ``sh`` block: continuation lines joined, comments
    and blank lines dropped."""
    cmds, pending = [], ""
    for raw in block.text.splitlines():
        stripped = raw.strip()
        if stripped.endswith("\\"):
            pending += stripped[:-1].rstrip() + " "
            continue
        whole = pending + stripped
        pending = ""
        cmd = _strip_comment(whole)
        if cmd:
            cmds.append(cmd)
    return cmds


def classify(docs: List[str]) -> Tuple[List[Tuple[Block, str, Plan]], List[str]]:
    """Every documented command with its plan, and the problems found."""
    rows, problems, used = [], [], set()
    for doc in docs:
        for b in blocks(doc):
            where = f"{b.doc}:{b.line}"
            if not b.lang:
                problems.append(f"{where}: a fenced block with no language "
                                "(tag it sh, c, python or text)")
            if b.lang in ("python", "py"):
                first = (b.text.splitlines() or [""])[0].strip()
                if isinstance(PLAN.get(first), NotRun):
                    used.add(first)
                    rows.append((b, first, PLAN[first]))
                continue
            if b.lang != "sh":
                continue
            for cmd in commands(b):
                key = cmd
                plan = PLAN.get(key)
                if plan is None:
                    problems.append(f"{where}: not classified in tests/doc_commands.py "
                                    f"PLAN: {cmd}")
                    continue
                used.add(key)
                if isinstance(plan, Covered):
                    held = (ROOT / plan.path).read_text(encoding="utf-8")
                    if plan.text not in held:
                        problems.append(f"{where}: said to be run by {plan.path}, "
                                        f"which no longer holds {plan.text!r}: {cmd}")
                rows.append((b, cmd, plan))
    for key in sorted(set(PLAN) - used):
        problems.append(f"tests/doc_commands.py PLAN: no document has {key!r} any more")
    return rows, problems


# --- running ---------------------------------------------------------------

def copy_checkout(dest: Path) -> None:
    """The tracked files of the working tree (symlinks as symlinks)."""
    dest.mkdir(parents=True)
    names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout
    present = b"\0".join(n for n in names.split(b"\0")
                         if n and os.path.lexists(ROOT / os.fsdecode(n)))
    tar = subprocess.run(["tar", "--null", "-T", "-", "-cf", "-"], cwd=ROOT,
                         input=present, check=True, capture_output=True).stdout
    subprocess.run(["tar", "-xf", "-"], cwd=dest, input=tar, check=True)


def script_for(doc: str, rows, root: Path, prefix: Path) -> str:
    parent = root.parent
    lines = ["set -eo pipefail"]
    for name, text in user_files().items():
        lines.append(f"printf '%s' {shlex.quote(text)} > {shlex.quote(str(root / name))}")
    for b, cmd, plan in rows:
        if b.doc != doc or isinstance(plan, (Covered, NotRun)):
            continue
        run = plan.cmd if isinstance(plan, Variant) else cmd
        lacking = [t for t in NEEDS_TOOLS.get(cmd, ()) if shutil.which(t) is None]
        if lacking and os.environ.get("CI") != "true":
            why = f"SKIPPED {b.doc}:{b.line}: needs {' '.join(lacking)}: {cmd}"
            lines.append(f"echo {shlex.quote(why)}")
            continue
        for old, new in SUBSTITUTIONS.items():
            run = run.replace(old, new.format(prefix=prefix, root=root))
        here = parent if run.startswith(FROM_PARENT) else root
        lines.append(f"echo {shlex.quote(f'+ {b.doc}:{b.line}: {run}')}")
        lines.append(f"cd {shlex.quote(str(here))}")
        lines.append(run)
    return "\n".join(lines) + "\n"


def make_venv(where: Path) -> Path:
    """A virtual environment that sees the machine's packages (as a user's
    fresh venv would after ``pip install -r .ci/requirements.txt``): the
    docs' ``pip install`` commands put pyaoa in it."""
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(where)],
                   check=True)
    return where / "bin"


def run_docs(rows, scratch: Path) -> List[str]:
    failures = []
    bindir = make_venv(scratch / "venv")
    env = dict(os.environ, PATH=f"{bindir}{os.pathsep}{os.environ['PATH']}",
               VIRTUAL_ENV=str(bindir.parent))
    env.pop("PYTHONPATH", None)
    docs = list(dict.fromkeys(b.doc for b, _, _ in rows))
    for doc in docs:
        if all(isinstance(p, Covered) for b, _, p in rows if b.doc == doc):
            continue
        slug = doc.replace("/", "_")
        root = scratch / slug / "aoa3d"
        prefix = scratch / slug / "prefix"
        copy_checkout(root)
        script = scratch / f"{slug}.sh"
        script.write_text(script_for(doc, rows, root, prefix))
        log = scratch / f"{slug}.log"
        print(f"doc_commands: {doc} ...", flush=True)
        with open(log, "w") as out:
            try:
                rc = subprocess.run(["bash", str(script)], env=env, stdout=out,
                                    stderr=subprocess.STDOUT, timeout=TIMEOUT_S).returncode
            except subprocess.TimeoutExpired:
                rc = "timeout"
        if rc != 0:
            tail = log.read_text(errors="replace").splitlines()[-25:]
            failures.append(f"{doc}: exit {rc} (log {log}):\n    " + "\n    ".join(tail))
        else:
            print(f"doc_commands: {doc}: ok", flush=True)
    failures += compile_c_blocks(scratch)
    failures += run_python_blocks(scratch, env)
    return failures


def _blocks_in(langs) -> List[Block]:
    return [b for doc in tracked_docs() for b in blocks(doc) if b.lang in langs]


def _verdict(b: Block, proc, what: str, path: Path) -> List[str]:
    """A failure line for the block if ``proc`` failed, else a progress line."""
    if proc.returncode != 0:
        return [f"{b.doc}:{b.line}: the {what} fails ({path}):\n"
                f"{proc.stderr.strip()[-2000:]}"]
    print(f"doc_commands: {b.doc}:{b.line}: {what} passes", flush=True)
    return []


def compile_c_blocks(scratch: Path) -> List[str]:
    """Each C block compiles with -Wall -Wextra -Werror: a whole file as it
    stands, a fragment inside :data:`C_FRAGMENT`; both after
    :data:`C_PRELUDE`."""
    cc = shutil.which("cc") or shutil.which("gcc")
    failures = []
    for b in _blocks_in(("c",)):
        top_level = re.search(r"^(static |void |int |aoa_\w+ \w+\s*\()", b.text, re.M)
        src = C_PRELUDE + (b.text if top_level and "#include" in b.text
                           else C_FRAGMENT.format(body=b.text))
        path = scratch / f"c_{b.doc.replace('/', '_')}_{b.line}.c"
        path.write_text(src)
        proc = subprocess.run(
            [cc, "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{ROOT / 'include'}",
             "-c", str(path), "-o", os.devnull], capture_output=True, text=True)
        failures += _verdict(b, proc, "C block (compile)", path)
    return failures


def run_python_blocks(scratch: Path, env) -> List[str]:
    """Each Python block runs to completion in the docs' venv."""
    failures = []
    for b in _blocks_in(("python", "py")):
        if isinstance(PLAN.get((b.text.splitlines() or [""])[0].strip()),
                      NotRun):
            continue
        path = scratch / f"py_{b.doc.replace('/', '_')}_{b.line}.py"
        path.write_text(b.text)
        proc = subprocess.run(["python", str(path)], cwd=scratch, env=env,
                              capture_output=True, text=True, timeout=300)
        failures += _verdict(b, proc, "Python block", path)
    return failures


def main(argv: Optional[List[str]] = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if any(a not in ("--list", "--keep") for a in args):
        print("usage: tests/doc_commands.py [--list] [--keep]", file=sys.stderr)
        return 2
    rows, problems = classify(tracked_docs())
    if "--list" in args or problems:
        for b, cmd, plan in rows:
            kind = plan if isinstance(plan, str) else type(plan).__name__.lower()
            print(f"{kind:8s} {b.doc}:{b.line}: {cmd}")
        for p in problems:
            print(f"doc_commands: {p}", file=sys.stderr)
        print(f"doc_commands: {len(rows)} documented commands, {len(problems)} problem(s)")
        return 1 if problems else 0
    scratch = Path(tempfile.mkdtemp(prefix="aoa3d-doc-commands-"))
    try:
        failures = run_docs(rows, scratch)
    except BaseException:
        print(f"doc_commands: interrupted; scratch left in {scratch}", file=sys.stderr)
        raise
    if failures or "--keep" in args:
        print(f"doc_commands: scratch kept in {scratch}")
    else:
        shutil.rmtree(scratch, ignore_errors=True)
    for f in failures:
        print(f"doc_commands: FAILED {f}", file=sys.stderr)
    ran = sum(1 for _, _, p in rows if not isinstance(p, Covered))
    print(f"doc_commands: {ran} commands run, {len(rows) - ran} covered elsewhere, "
          f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
