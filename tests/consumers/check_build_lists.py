#!/usr/bin/env python3
"""Fail when the build descriptions of the C core drift apart.

Meson is the primary build.  The CMake file (CMakeLists.txt) and the
Makefile fragment (aoa3d.mk) must compile the same sources with the same
required flags, and the file list a vendor copies (docs/INTEGRATION.md,
between the ``vendor-files`` markers) must hold every file of csrc/ but
its meson.build, and the public header.

    python3 tests/consumers/check_build_lists.py [REPO_ROOT]
    python3 tests/consumers/check_build_lists.py --self-test

Prints each disagreement and exits 1, or prints one "ok" line.
--self-test plants one drift in each description (in memory) and checks
that every one is caught.
"""
import pathlib
import re
import sys

DESCRIPTIONS = {
    "meson_sources": "csrc/meson.build",
    "meson_flags": "meson.build",
    "cmake": "CMakeLists.txt",
    "make": "aoa3d.mk",
    "doc": "docs/INTEGRATION.md",
}
DOC_BEGIN, DOC_END = "<!-- vendor-files: begin -->", "<!-- vendor-files: end -->"


class ParseError(Exception):
    """A description no longer has the shape this script reads."""


def _one(pattern, text, what):
    found = re.findall(pattern, text, re.S | re.M)
    if len(found) != 1:
        raise ParseError(f"{what}: expected one match of {pattern!r}, found {len(found)}")
    return found[0]


def meson_sources(text):
    body = _one(r"^core_sources\s*=\s*files\(([^)]*)\)", text, "csrc/meson.build core_sources")
    return sorted(re.findall(r"'([^']+)'", body))


def meson_flags(text):
    body = _one(r"^fp_args\s*=\s*cc\.get_supported_arguments\(\[([^\]]*)\]\)", text,
                "meson.build fp_args")
    return sorted(re.findall(r"'([^']+)'", body))


def _cmake_set(text, var):
    body = _one(r"^set\(" + var + r"\s([^)]*)\)", text, f"CMakeLists.txt {var}")
    return body.split()


def cmake_sources(text):
    return sorted(_strip_csrc(s, "CMakeLists.txt") for s in _cmake_set(text, "AOA3D_SOURCES"))


def cmake_flags(text):
    return sorted(_cmake_set(text, "AOA3D_REQUIRED_FLAGS"))


def _make_var(text, var):
    joined = text.replace("\\\n", " ")
    return _one(r"^" + var + r"\s*:?=([^\n]*)$", joined, f"aoa3d.mk {var}").split()


def make_sources(text):
    words = _make_var(text, "AOA3D_SRCS")
    return sorted(_strip_csrc(w.replace("$(AOA3D_DIR)", ""), "aoa3d.mk") for w in words)


def make_flags(text):
    return sorted(_make_var(text, "AOA3D_CFLAGS"))


def _strip_csrc(path, where):
    if not path.startswith("csrc/"):
        raise ParseError(f"{where}: source {path!r} is not under csrc/")
    return path[len("csrc/"):]


def doc_files(text):
    body = _one(re.escape(DOC_BEGIN) + r"(.*?)" + re.escape(DOC_END), text,
                "docs/INTEGRATION.md vendor-files block")
    return sorted(re.findall(r"^\s*(?:[-*]\s+)?`?([\w./-]+\.[ch])`?", body, re.M))


def tree_files(root):
    """The files a vendor needs: csrc/* but meson.build and the generator scripts (*.py), and include/*.h."""
    csrc = [p for p in (root / "csrc").iterdir() if p.is_file() and p.name != "meson.build" and p.suffix != ".py"]
    headers = list((root / "include").glob("*.h"))
    return sorted(p.relative_to(root).as_posix() for p in csrc + headers)


def _compare(problems, label_a, a, label_b, b):
    for item in sorted(set(a) - set(b)):
        problems.append(f"{item!r} is in {label_a} but not in {label_b}")
    for item in sorted(set(b) - set(a)):
        problems.append(f"{item!r} is in {label_b} but not in {label_a}")


def check(texts, files):
    """Every disagreement between the descriptions, as sentences."""
    problems = []
    try:
        sources = meson_sources(texts["meson_sources"])
        flags = meson_flags(texts["meson_flags"])
        others = [
            ("CMakeLists.txt AOA3D_SOURCES", cmake_sources(texts["cmake"]),
             "CMakeLists.txt AOA3D_REQUIRED_FLAGS", cmake_flags(texts["cmake"])),
            ("aoa3d.mk AOA3D_SRCS", make_sources(texts["make"]),
             "aoa3d.mk AOA3D_CFLAGS", make_flags(texts["make"])),
        ]
        listed = doc_files(texts["doc"])
    except ParseError as err:
        return [f"cannot read the build descriptions: {err}"]
    for src_label, srcs, flag_label, fl in others:
        _compare(problems, "csrc/meson.build core_sources", sources, src_label, srcs)
        _compare(problems, "meson.build fp_args", flags, flag_label, fl)
    _compare(problems, "the repository (csrc/, include/)", files,
             "docs/INTEGRATION.md vendor-files", listed)
    return problems


def read_texts(root):
    return {key: (root / rel).read_text(encoding="utf-8") for key, rel in DESCRIPTIONS.items()}


# One planted drift per description; each must produce a problem.
PLANTS = {
    "meson_sources": ("files(", "files('extra.c', "),
    "meson_flags": ("get_supported_arguments([", "get_supported_arguments(['-fno-trapping-math', "),
    "cmake": ("set(AOA3D_SOURCES\n", "set(AOA3D_SOURCES\n  csrc/extra.c\n"),
    "make": ("AOA3D_SRCS := \\\n", "AOA3D_SRCS := \\\n\t$(AOA3D_DIR)csrc/extra.c \\\n"),
    "doc": (DOC_BEGIN + "\n", DOC_BEGIN + "\n- `csrc/extra.c`\n"),
}


def self_test(root):
    texts, files = read_texts(root), tree_files(root)
    failures = []
    if check(texts, files):
        failures.append("the unmodified tree already has problems")
    for key, (old, new) in PLANTS.items():
        planted = dict(texts)
        if old not in planted[key]:
            failures.append(f"{key}: cannot plant a drift (no {old!r})")
            continue
        planted[key] = planted[key].replace(old, new, 1)
        if not check(planted, files):
            failures.append(f"a source or flag added to {DESCRIPTIONS[key]} alone went unnoticed")
    if not check(texts, files + ["csrc/new_file.c"]):
        failures.append("a new file in csrc/ missing from docs/INTEGRATION.md went unnoticed")
    return failures


def main(argv):
    args = [a for a in argv if a != "--self-test"]
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).parents[2]).resolve()
    if "--self-test" in argv:
        problems = self_test(root)
        ok = f"check_build_lists --self-test: ok ({len(PLANTS) + 1} planted drifts caught)"
    else:
        problems = check(read_texts(root), tree_files(root))
        ok = "check_build_lists: ok (meson, CMake, aoa3d.mk and docs/INTEGRATION.md agree)"
    for p in problems:
        print("check_build_lists: " + p)
    print(ok if not problems else f"check_build_lists: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
