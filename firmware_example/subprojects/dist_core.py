#!/usr/bin/env python3
"""`meson dist` script: give the firmware example a real copy of the core.

In a checkout, `firmware_example/subprojects/aoa3d` is a symlink to the
repository root, so the example always builds the core of the same
checkout.  Source distributions cannot carry it: meson-python drops every
symbolic link to a directory from the sdist.  This script runs in the
staged dist tree (MESON_PROJECT_DIST_ROOT, the committed files) after
`git archive`-like staging and before the tarball is written, and replaces
the link with a copy of exactly what the core's meson project reads when
the example uses it as a subproject (tests=false, python=false): the top
meson.build and meson.options, include/, csrc/ and the licence.  The copy
is taken from the same staged tree, so it is the same core, byte for byte.

tests/sdist_check.sh builds the firmware example from the unpacked sdist:
if the core's meson project starts to read a file outside CORE_ENTRIES,
that check fails.
"""

import os
import shutil
import sys

# What `subproject('aoa3d', default_options: ['tests=false'])` reads.
CORE_ENTRIES = ("meson.build", "meson.options", "LICENSE", "include", "csrc")
LINK = os.path.join("firmware_example", "subprojects", "aoa3d")


def dist_root():
    """The staged tree of this project (not of a parent project)."""
    root = os.environ.get("MESON_PROJECT_DIST_ROOT") or os.environ.get("MESON_DIST_ROOT")
    if not root or not os.path.isdir(root):
        sys.exit("dist_core.py: run me from `meson dist` (MESON_PROJECT_DIST_ROOT unset)")
    return root


def materialise(root):
    """Replace the symlink at LINK with a copy of CORE_ENTRIES of `root`."""
    target = os.path.join(root, LINK)
    if os.path.islink(target):
        os.unlink(target)
    elif os.path.exists(target):
        shutil.rmtree(target)
    os.makedirs(target)
    for name in CORE_ENTRIES:
        src = os.path.join(root, name)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(target, name), symlinks=False)
        elif os.path.isfile(src):
            shutil.copy2(src, os.path.join(target, name))
        else:
            sys.exit(f"dist_core.py: {name} missing from the dist tree")
    return target


if __name__ == "__main__":
    print(f"dist_core.py: {materialise(dist_root())} is now a copy of the core")
