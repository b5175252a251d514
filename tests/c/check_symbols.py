#!/usr/bin/env python3
"""Fail if the core library needs any symbol outside the allow-list.

usage: check_symbols.py NM LIBRARY [--self-test]

The core promises no heap, no stdio, no libm beyond sqrt: `nm -u` on the
static library lists every external symbol it needs.  memcpy/memset are
allowed because a C compiler may emit them for struct copies even in a
freestanding build (every C runtime has them).
--self-test checks that the test itself would catch malloc.
"""
import subprocess
import sys

ALLOWED = {"sqrt", "sqrtf", "memcpy", "memset"}


def undefined(nm, lib):
    out = subprocess.run([nm, "-u", lib], check=True, capture_output=True,
                         text=True).stdout
    syms = set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[-2] in ("U", "w"):
            syms.add(parts[-1])
        elif len(parts) == 1 and not line.endswith(":"):
            syms.add(parts[0])
    return syms


def defined(nm, lib):
    out = subprocess.run([nm, "--defined-only", lib], check=True,
                         capture_output=True, text=True).stdout
    return {l.split()[-1] for l in out.splitlines() if len(l.split()) == 3}


def violations(syms, own):
    return sorted(s for s in syms - own if s not in ALLOWED)


def main():
    nm, lib = sys.argv[1], sys.argv[2]
    own = defined(nm, lib)
    bad = violations(undefined(nm, lib), own)
    # The check must be able to fail: a library needing malloc is caught.
    assert violations({"malloc", "sqrtf"}, own) == ["malloc"]
    if bad:
        print("core library needs symbols outside the allow-list: "
              + ", ".join(bad))
        print("check_symbols: 0 passed, 1 failed")
        return 1
    print("undefined symbols all allowed: "
          + (", ".join(sorted(undefined(nm, lib) - own)) or "(none)"))
    print("check_symbols: 1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
