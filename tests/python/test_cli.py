"""Tests of ``python -m pyaoa`` (the installed package)."""

import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import pyaoa
from pyaoa import cli

SOURCE = (120.0, -45.0, 10.0)  # documented in data/example.csv


def run_module(args, cwd):
    """Run ``python -m pyaoa ARGS`` in a fresh interpreter, outside the repo."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    return subprocess.run([sys.executable, "-m", "pyaoa", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=120)


def run_main(args, capsys):
    code = cli.main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def estimates(text):
    """{'MSD-LS': (x, y, z), 'CIS': (x, y, z)} from the locate table."""
    got = {}
    for line in text.splitlines():
        m = re.match(r"^(MSD-LS|CIS \(K=\d+\))\s+(\S+)\s+(\S+)\s+(\S+)\s*$", line)
        if m:
            got[m.group(1).split()[0]] = tuple(float(v) for v in m.groups()[1:])
    return got


def assert_one_line_error(code, err, want_code, pattern=""):
    assert code == want_code, err
    assert "Traceback" not in err
    lines = err.strip("\n").split("\n")
    assert len(lines) == 1, err
    assert lines[0].startswith("pyaoa: error: "), err
    if pattern:
        assert re.search(pattern, lines[0]), lines[0]


def write(tmp_path, text, name="m.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def example_rows():
    """Exact (noiseless) rows for the example geometry, in radians."""
    pos = np.array([[519.2, -19.1, 150.0], [280.6, 266.0, 220.0],
                    [-176.1, 357.9, 180.0], [-297.1, 4.4, 300.0],
                    [-102.4, -353.1, 120.0], [390.2, -404.9, 260.0]])
    d = pos - np.array(SOURCE)
    az = np.arctan2(d[:, 1], d[:, 0])
    el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    return pos, az, el


def csv_text(pos, az, el, order=("x", "y", "z", "azimuth", "elevation"), extra=False):
    cols = {"x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2], "azimuth": az,
            "elevation": el}
    head = list(order) + (["note"] if extra else [])
    lines = [",".join(head)]
    for i in range(len(az)):
        vals = [repr(float(cols[c][i])) for c in order] + (["uav%d" % i] if extra else [])
        lines.append(",".join(vals))
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------ success

def test_locate_example_subprocess(example_csv, tmp_path):
    r = run_module(["locate", example_csv], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "Traceback" not in r.stdout
    est = estimates(r.stdout)
    assert set(est) == {"MSD-LS", "CIS"}
    for p in est.values():
        assert math.dist(p, SOURCE) < 5.0  # 0.2 deg of noise at ~400 m
    for word in ("radius", "sigma2 (consistent)", "sigma2_paper", "sigma (deg)",
                 "6 UAVs", "float64"):
        assert word in r.stdout
    # the consistent sigma is close to the 0.2 degrees of the file
    m = re.search(r"sigma2 \(consistent\)\s+(\S+)\s+(\S+)", r.stdout)
    assert 0.05 < float(m.group(2)) < 0.6
    assert abs(math.degrees(math.sqrt(float(m.group(1)))) - float(m.group(2))) < 1e-3


def test_example_comment_documents_source(example_csv):
    text = example_csv.read_text()
    assert re.search(r"^#.*x=120\.0, y=-45\.0, z=10\.0", text, re.M)
    assert cli.read_measurements(str(example_csv))[0].shape == (6, 3)


def test_locate_matches_api(example_csv, capsys):
    code, out, err = run_main(["locate", example_csv, "--iterations", "4"], capsys)
    assert code == 0 and err == ""
    pos, az, el = cli.read_measurements(str(example_csv))
    est = estimates(out)
    np.testing.assert_allclose(est["MSD-LS"], pyaoa.msd_ls(pos, az, el).position, atol=1e-6)
    np.testing.assert_allclose(est["CIS"], pyaoa.cis(pos, az, el, 4).position, atol=1e-6)
    assert "CIS (K=4)" in out


def test_locate_float32(example_csv, capsys):
    code, out, err = run_main(["locate", example_csv, "--dtype", "float32"], capsys)
    assert code == 0, err
    assert "float32" in out
    for p in estimates(out).values():
        assert math.dist(p, SOURCE) < 5.0


def test_degrees_columns_order_extra_comments(tmp_path, capsys):
    pos, az, el = example_rows()
    rad = write(tmp_path, csv_text(pos, az, el), "rad.csv")
    deg = write(tmp_path, "# in degrees\n\n" + csv_text(
        pos, np.rad2deg(az), np.rad2deg(el),
        order=("elevation", "z", "azimuth", "x", "y"), extra=True), "deg.csv")
    c1, out1, _ = run_main(["locate", rad], capsys)
    c2, out2, _ = run_main(["locate", deg, "--degrees"], capsys)
    assert c1 == c2 == 0
    e1, e2 = estimates(out1), estimates(out2)
    for k in ("MSD-LS", "CIS"):
        assert math.dist(e1[k], SOURCE) < 1e-4
        assert math.dist(e1[k], e2[k]) < 1e-4
    assert "degrees" in out2


def test_header_case_and_aliases(tmp_path, capsys):
    pos, az, el = example_rows()
    text = csv_text(pos, az, el).replace("x,y,z,azimuth,elevation", " X , Y, Z ,AZ,El")
    code, out, err = run_main(["locate", write(tmp_path, text)], capsys)
    assert code == 0, err


# ------------------------------------------------------------------ bad files (exit 2)

GOOD_HEAD = "x,y,z,azimuth,elevation\n"
GOOD_ROWS = "100,0,50,0,0.46\n0,100,50,1.5707963,0.46\n-100,0,80,3.14159,0.67\n"


@pytest.mark.parametrize("name,content,pattern", [
    ("empty", "", "empty"),
    ("only comments", "# nothing here\n\n", "empty"),
    ("missing column", "x,y,azimuth,elevation\n1,2,3,4\n5,6,7,8\n", "missing column.*z"),
    ("two missing", "x,y,z\n1,2,3\n", "azimuth, elevation"),
    ("duplicate column", "x,y,z,azimuth,az,elevation\n" + "1,2,3,0,0,0\n" * 3, "duplicate"),
    ("not a number", GOOD_HEAD + GOOD_ROWS + "1,2,abc,0,0\n", r":5: column z: not a number"),
    ("empty field", GOOD_HEAD + "1,2,,0,0\n" + GOOD_ROWS, "not a number"),
    ("short row", GOOD_HEAD + GOOD_ROWS + "1,2,3\n", "expected 5 fields"),
    ("long row", GOOD_HEAD + "1,2,3,4,5,6\n" + GOOD_ROWS, "expected 5 fields"),
    ("no rows", GOOD_HEAD, "too few rows"),
    ("one row", GOOD_HEAD + "100,0,50,0,0.46\n", "too few rows"),
])
def test_bad_file(tmp_path, capsys, name, content, pattern):
    p = write(tmp_path, content)
    code, out, err = run_main(["locate", p], capsys)
    assert_one_line_error(code, err, 2, pattern)
    assert out == ""


def test_missing_file(tmp_path, capsys):
    code, out, err = run_main(["locate", tmp_path / "nope.csv"], capsys)
    assert_one_line_error(code, err, 2, "no such file")


def test_directory(tmp_path, capsys):
    code, out, err = run_main(["locate", tmp_path], capsys)
    assert_one_line_error(code, err, 2, "directory")


def test_binary_file(tmp_path, capsys):
    p = tmp_path / "bin.csv"
    p.write_bytes(b"\xff\xfe\x00\x81\x82 garbage \x00")
    code, out, err = run_main(["locate", p], capsys)
    assert_one_line_error(code, err, 2)


def test_bad_files_subprocess(tmp_path):
    """The same through ``python -m pyaoa``: one line, no traceback."""
    cases = [tmp_path / "nope.csv",
             write(tmp_path, "a,b\n1,2\n", "cols.csv"),
             write(tmp_path, GOOD_HEAD + "1,2,x,0,0\n" + GOOD_ROWS, "nan.csv")]
    for p in cases:
        r = run_module(["locate", p], cwd=tmp_path)
        assert_one_line_error(r.returncode, r.stderr, 2)
        assert r.stdout == ""


# ------------------------------------------------------------------ estimation errors (exit 1)

@pytest.mark.parametrize("rows,pattern", [
    # collinear with the source: the planes do not fix a point
    ("60,0,80,0,0.927295218\n120,0,160,0,0.927295218\n180,0,240,0,0.927295218\n",
     "AOA_ERR_ILL_CONDITIONED"),
    ("100,0,50,7.5,0.46\n0,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n", "AOA_ERR_RANGE"),
    ("100,0,50,nan,0.46\n0,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n", "AOA_ERR_NONFINITE"),
    ("inf,0,50,0,0.46\n0,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n", "AOA_ERR_NONFINITE"),
])
def test_estimation_error(tmp_path, capsys, rows, pattern):
    code, out, err = run_main(["locate", write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert_one_line_error(code, err, 1, pattern)


def test_too_many_uavs(tmp_path, capsys):
    n = pyaoa.MAX_UAVS + 1
    rows = "".join(f"{100 + i},{i % 7},{50 + i % 5},0.1,0.3\n" for i in range(n))
    code, out, err = run_main(["locate", write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert_one_line_error(code, err, 1, "AOA_ERR_TOO_MANY")


def test_too_many_iterations(example_csv, tmp_path):
    r = run_module(["locate", example_csv, "--iterations", pyaoa.MAX_ITERATIONS + 1],
                   cwd=tmp_path)
    assert_one_line_error(r.returncode, r.stderr, 1, "AOA_ERR_ITERATIONS")


def test_bad_arguments_no_traceback(example_csv, tmp_path):
    for args in (["locate", example_csv, "--dtype", "float16"],
                 ["locate", example_csv, "--iterations", "-1"],
                 ["locate", example_csv, "--iterations", "two"],
                 ["locate"], [], ["nosuchcommand"]):
        r = run_module(args, cwd=tmp_path)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr
        assert "error" in r.stderr


def test_version_and_help(tmp_path):
    r = run_module(["--version"], cwd=tmp_path)
    assert r.returncode == 0 and pyaoa.__version__ in r.stdout
    r = run_module(["--help"], cwd=tmp_path)
    assert r.returncode == 0 and "locate" in r.stdout


# ------------------------------------------------------------------ registry

def test_add_subcommand_registry(capsys):
    seen = {}

    def setup(p):
        p.add_argument("--n", type=int, default=1)

    def run(args):
        seen["n"] = args.n
        print("hello", args.n)
        return 0 if args.n >= 0 else 1

    def fail(args):
        raise cli.CLIError("something bad", cli.EXIT_ESTIMATION)

    cli.add_subcommand("_demo", "demo subcommand", setup, run)
    cli.add_subcommand("_fail", "always fails", lambda p: None, fail)
    try:
        code, out, err = run_main(["_demo", "--n", "4"], capsys)
        assert code == 0 and out == "hello 4\n" and seen == {"n": 4}
        code, out, err = run_main(["_fail"], capsys)
        assert_one_line_error(code, err, 1, "something bad")
        assert "_demo" in cli.build_parser().format_help()
    finally:
        cli._REGISTRY.pop("_demo", None)
        cli._REGISTRY.pop("_fail", None)
