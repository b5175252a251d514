"""Tests of ``python -m pyaoa`` (the installed package): ``locate`` (input
bounds and checks, exit codes, text / JSON / CSV output, --method, --sigma)
and the loader of the commands that live outside the library (``reproduce``,
``bench``)."""

import csv
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import pyaoa
from pyaoa import cli, cli_locate

SOURCE = (120.0, -45.0, 10.0)  # documented in data/example.csv


def run_module(args, cwd, env_update=None, drop_checkout=False, stdin=None):
    """Run ``python -m pyaoa ARGS`` in a fresh interpreter, outside the repo."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if drop_checkout:
        env.pop("AOA3D_CHECKOUT", None)
    env.update(env_update or {})
    return subprocess.run([sys.executable, "-m", "pyaoa", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=120, input=stdin)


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
    assert cli_locate.read_measurements(str(example_csv))[0].shape == (6, 3)


def test_locate_matches_api(example_csv, capsys):
    code, out, err = run_main(["locate", example_csv, "--iterations", "4"], capsys)
    assert code == 0 and err == ""
    pos, az, el = cli_locate.read_measurements(str(example_csv))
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
    ("not a number", GOOD_HEAD + GOOD_ROWS + "1,2,abc,0,0\n", r":5: row 4: column z: not a number"),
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


# ------------------------------------------------------------------ bad values: exit 2, the row named

@pytest.mark.parametrize("rows,pattern", [
    ("100,0,50,7.5,0.46\n0,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n",
     r":2: row 1: column azimuth: 7.5 is out of range"),
    ("100,0,50,0,0.46\n0,100,50,1.57,-7\n-100,0,80,3.1,0.67\n",
     r":3: row 2: column elevation: -7.0 is out of range"),
    ("100,0,50,0,0.46\n0,100,50,1.57,0.46\n-100,0,80,nan,0.67\n",
     r":4: row 3: column azimuth: 'nan' is not finite"),
    ("inf,0,50,0,0.46\n0,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n",
     r":2: row 1: column x: 'inf' is not finite"),
])
def test_bad_value_names_row(tmp_path, capsys, rows, pattern):
    code, out, err = run_main(["locate", write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert_one_line_error(code, err, 2, pattern)
    assert out == ""


def test_degrees_range(tmp_path, capsys):
    rows = "100,0,50,361,10\n0,100,50,90,10\n-100,0,80,180,20\n"
    code, out, err = run_main(["locate", "--degrees", write(tmp_path, GOOD_HEAD + rows)],
                              capsys)
    assert_one_line_error(code, err, 2, r"row 1: column azimuth: 361.0 is out of "
                          r"range \(\|azimuth\| <= 360 degrees\)")
    # the limits themselves are accepted
    rows = "100,0,50,360,10\n0,100,50,90,90\n-100,0,80,-360,-90\n"
    code, out, err = run_main(["locate", "--degrees", "--method", "msd_ls",
                               write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert "out of range" not in err


def test_elevation_past_the_pole_is_a_bearing(tmp_path, capsys):
    # 100 degrees of elevation is the bearing (az + 180, 80): accepted, as the
    # core accepts it; beyond 360 degrees is still an error naming the row.
    rows = "100,0,50,0,100\n0,100,50,90,10\n-100,0,80,180,20\n"
    code, out, err = run_main(["locate", "--degrees", "--method", "msd_ls",
                               write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert "out of range" not in err
    rows = "100,0,50,0,361\n0,100,50,90,10\n-100,0,80,180,20\n"
    code, out, err = run_main(["locate", "--degrees", write(tmp_path, GOOD_HEAD + rows)],
                              capsys)
    assert_one_line_error(code, err, 2, r"row 1: column elevation: 361.0 is out of "
                          r"range \(\|elevation\| <= 360 degrees\)")


def test_too_many_rows(tmp_path, capsys):
    n = pyaoa.MAX_UAVS + 1
    rows = "".join(f"{100 + i},{i % 7},{50 + i % 5},0.1,0.3\n" for i in range(n))
    code, out, err = run_main(["locate", write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert_one_line_error(code, err, 2, rf":{n + 1}: row {n}: too many rows "
                          rf"\(at most {n - 1} UAVs")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_unbounded_input_is_bounded(device, tmp_path):
    if not os.path.exists(device):
        pytest.skip(f"no {device}")
    r = run_module(["locate", device], cwd=tmp_path)
    assert_one_line_error(r.returncode, r.stderr, 2,
                          f"{device}: more than {cli_locate.MAX_BYTES:,} bytes")
    assert r.stdout == ""


def test_help_states_limits(tmp_path):
    r = run_module(["locate", "--help"], cwd=tmp_path)
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    assert f"{cli_locate.MAX_BYTES:,} bytes" in text and "MAX_UAVS rows" in text
    assert "'-' reads standard input" in text


def test_stdin(example_csv, tmp_path):
    r = run_module(["locate", "--format", "json", "-"], cwd=tmp_path,
                   stdin=example_csv.read_text())
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["input"]["file"] == "-" and doc["input"]["uavs"] == 6
    r = run_module(["locate", "-"], cwd=tmp_path, stdin="")
    assert_one_line_error(r.returncode, r.stderr, 2, "<stdin>: empty")


# ------------------------------------------------------------------ estimation errors (exit 1)

def test_estimation_error(tmp_path, capsys):
    # collinear with the source: the planes do not fix a point
    rows = ("60,0,80,0,0.927295218\n120,0,160,0,0.927295218\n"
            "180,0,240,0,0.927295218\n")
    code, out, err = run_main(["locate", write(tmp_path, GOOD_HEAD + rows)], capsys)
    assert_one_line_error(code, err, 1, "MSD-LS: AOA_ERR_ILL_CONDITIONED")
    assert "failed: MSD-LS: AOA_ERR_ILL_CONDITIONED" in out


# every UAV at one point, different bearings: MSD-LS finds the point, CIS and
# MSD-WLS fail (AOA_ERR_DEGENERATE)
ONE_POINT = GOOD_HEAD + "5,6,7,0,0\n5,6,7,1.5,0.3\n5,6,7,3,-0.5\n"


def test_one_failure_does_not_hide_the_others(tmp_path, capsys):
    p = write(tmp_path, ONE_POINT)
    code, out, err = run_main(["locate", p], capsys)
    assert_one_line_error(code, err, 1, "CIS: AOA_ERR_DEGENERATE.*MSD-WLS: "
                          "AOA_ERR_DEGENERATE")
    assert re.search(r"^MSD-LS\s+5\.000000\s+6\.000000\s+7\.000000$", out, re.M), out
    code, out, err = run_main(["locate", "--format", "json", p], capsys)
    assert code == 1
    res = json.loads(out)["results"]
    assert res["msd_ls"]["status"] == 0 and res["msd_ls"]["position"] == [5.0, 6.0, 7.0]
    for name in ("cis", "msd_wls"):
        assert res[name]["status"] == pyaoa.ERR_DEGENERATE
        assert res[name]["status_name"] == "AOA_ERR_DEGENERATE"
        assert res[name]["position"] == [None, None, None]
        assert "AOA_ERR_DEGENERATE" in res[name]["error"]


def test_no_numpy_warning_leaks(tmp_path):
    """Failing float32 estimates (warnings would come from NaN arithmetic)
    print one error line and nothing else on stderr."""
    r = run_module(["locate", "--dtype", "float32", write(tmp_path, ONE_POINT)],
                   cwd=tmp_path, env_update={"PYTHONWARNINGS": "always"})
    assert_one_line_error(r.returncode, r.stderr, 1)
    assert "Warning" not in r.stderr


@pytest.mark.slow
def test_bad_arguments_no_traceback(example_csv, tmp_path):
    for args in (["locate", example_csv, "--dtype", "float16"],
                 ["locate", example_csv, "--iterations", "-1"],
                 ["locate", example_csv, "--iterations", pyaoa.MAX_ITERATIONS + 1],
                 ["locate", example_csv, "--passes", pyaoa.MAX_PASSES + 1],
                 ["locate", example_csv, "--format", "xml"],
                 ["locate", example_csv, "--method", "mle"],
                 ["locate", example_csv, "--sigma", "-1"],
                 ["locate", example_csv, "--sigma", "0,0.1"],
                 ["locate", example_csv, "--sigma", "1,2,3"],
                 ["locate", example_csv, "--sigma", "nan"],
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


# ------------------------------------------------------------------ output formats, --method, --sigma

def test_json_example_subprocess(example_csv, tmp_path):
    """The issue's check: ``locate --format json example.csv`` is valid JSON."""
    r = run_module(["locate", "--format", "json", example_csv], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    doc = json.loads(r.stdout)
    assert doc["schema"] == "pyaoa.locate/1"
    assert doc["input"] == {"file": str(example_csv), "uavs": 6,
                            "angles": "radians", "dtype": "float64"}
    assert doc["options"] == {"iterations": 3, "passes": 1, "sigma": None,
                              "pfa": None, "max_exclusions": None}  # no FDE
    assert list(doc["results"]) == ["msd_ls", "cis", "msd_wls"]
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    want = {"msd_ls": pyaoa.msd_ls(pos, az, el), "cis": pyaoa.cis(pos, az, el, 3),
            "msd_wls": pyaoa.msd_wls(pos, az, el, 1)}
    for name, res in doc["results"].items():
        assert res["status"] == 0 and res["status_name"] == "AOA_OK"
        assert res["error"] is None
        assert math.dist(res["position"], SOURCE) < 5.0
        for field in pyaoa._estimators.ESTIMATORS[name].fields:
            np.testing.assert_array_equal(np.array(res[field.name]),
                                          getattr(want[name], field.name))
    assert res["title"] == "MSD-WLS" and np.array(res["covariance"]).shape == (3, 3)


def test_csv_format(example_csv, capsys):
    code, out, err = run_main(["locate", "--format", "csv", example_csv], capsys)
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["method"] for r in rows] == ["msd_ls", "cis", "msd_wls"]
    assert list(rows[0])[:6] == ["method", "status", "status_name", "x", "y", "z"]
    for col in ("radius", "sigma2_paper", "sigma2", "cov_xx", "cov_xy", "cov_zz"):
        assert col in rows[0]
    assert rows[0]["radius"] == "" and rows[0]["cov_xx"] == ""
    assert float(rows[1]["radius"]) > 0 and float(rows[2]["cov_zz"]) > 0
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    w = pyaoa.msd_wls(pos, az, el)
    assert float(rows[2]["cov_yz"]) == w.covariance[1, 2]
    assert [float(rows[2][c]) for c in "xyz"] == list(w.position)


def test_csv_failed_estimator_has_empty_cells(tmp_path, capsys):
    code, out, err = run_main(["locate", "--format", "csv", "--method", "cis",
                               write(tmp_path, ONE_POINT)], capsys)
    assert code == 1
    (row,) = list(csv.DictReader(io.StringIO(out)))
    assert row["status_name"] == "AOA_ERR_DEGENERATE" and row["x"] == ""


@pytest.mark.parametrize("method,want", [
    (["--method", "cis"], ["cis"]),
    (["--method", "msd_wls,msd_ls"], ["msd_ls", "msd_wls"]),
    (["-m", "msd_wls", "-m", "cis"], ["cis", "msd_wls"]),
])
def test_method_selection(example_csv, capsys, method, want):
    code, out, err = run_main(["locate", "--format", "json", *method, example_csv],
                              capsys)
    assert code == 0, err
    assert list(json.loads(out)["results"]) == want
    code, out, err = run_main(["locate", *method, example_csv], capsys)
    assert ("CIS (K=3)" in out) == ("cis" in want)
    assert ("MSD-WLS (P=1)" in out) == ("msd_wls" in want)
    assert ("\nMSD-LS " in out) == ("msd_ls" in want)


def test_sigma(example_csv, capsys):
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    s = math.radians(0.2)  # the noise of the example file
    for arg, pair in ((f"{s!r}", [s, s]), (f"{s!r},{2 * s!r}", [s, 2 * s])):
        code, out, err = run_main(["locate", "--format", "json", "--sigma", arg,
                                   example_csv], capsys)
        assert code == 0, err
        doc = json.loads(out)
        assert doc["options"]["sigma"] == pair
        w = pyaoa.msd_wls(pos, az, el, 1, sigma=np.array(pair))
        assert doc["results"]["msd_wls"]["sigma2"] == float(w.sigma2)
        np.testing.assert_array_equal(doc["results"]["msd_wls"]["covariance"],
                                      w.covariance)
    code, out, err = run_main(["locate", "--sigma", "0.01", "--method", "cis",
                               example_csv], capsys)
    assert_one_line_error(code, err, 2, "--sigma")


# ------------------------------------------------------------------ reproduce / bench loader

def _installed(package, cwd):
    """Is ``package`` importable in a fresh interpreter from ``cwd``?"""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    r = subprocess.run([sys.executable, "-c", f"import {package}"], cwd=cwd,
                       env=env, capture_output=True, timeout=60)
    return r.returncode == 0


FAKE_CLI = '''
import sys

def main(argv):
    import pyaoa_study, pyaoa_bench  # both checkout folders are on sys.path
    print("{name}", argv, pyaoa_bench.__file__)
    return 3
'''


def fake_checkout(root):
    """A checkout holding fake pyaoa_study / pyaoa_bench packages."""
    for folder, pkg in (("study", "pyaoa_study"), ("bench", "pyaoa_bench")):
        d = root / folder / pkg
        d.mkdir(parents=True)
        (d / "__init__.py").write_text("")
        (d / "cli.py").write_text(FAKE_CLI.replace("{name}", pkg))
    return root


@pytest.mark.parametrize("command,package", [("reproduce", "pyaoa_study"),
                                             ("bench", "pyaoa_bench")])
def test_external_command_from_checkout(tmp_path, command, package):
    if _installed(package, tmp_path):
        pytest.skip(f"{package} is installed: the checkout is not looked at")
    co = fake_checkout(tmp_path / "co")
    sub = co / "some" / "dir"
    sub.mkdir(parents=True)
    # found by walking up from the current directory
    r = run_module([command, "--x", "1"], cwd=sub, drop_checkout=True)
    assert r.returncode == 3, r.stderr
    assert r.stdout.startswith(f"{package} ['--x', '1'] {co / 'bench'}")
    # found through AOA3D_CHECKOUT, from anywhere
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    r = run_module([command, "y"], cwd=elsewhere,
                   env_update={"AOA3D_CHECKOUT": str(co)})
    assert r.returncode == 3 and f"{package} ['y']" in r.stdout, r.stderr


@pytest.mark.parametrize("command,package", [("reproduce", "pyaoa_study"),
                                             ("bench", "pyaoa_bench")])
def test_external_command_missing(tmp_path, command, package):
    if _installed(package, tmp_path):
        pytest.skip(f"{package} is installed")
    r = run_module([command, "--quick"], cwd=tmp_path, drop_checkout=True)
    assert_one_line_error(r.returncode, r.stderr, 2,
                          f"'{command}' needs .*{package}.*AOA3D_CHECKOUT")
    assert r.stdout == ""


def test_help_lists_external_commands(tmp_path):
    r = run_module(["--help"], cwd=tmp_path, drop_checkout=True)
    assert r.returncode == 0
    for word in ("locate", "reproduce", "bench"):
        assert word in r.stdout


def test_output_path_problem(tmp_path):
    # the bench harness's check of its --json / --markdown paths
    from pyaoa_bench.output_path import output_path_problem

    f = tmp_path / "f.txt"
    f.write_text("keep")
    assert output_path_problem(str(tmp_path / "new.json")) is None
    assert not (tmp_path / "new.json").exists()       # not left behind
    assert output_path_problem(str(f)) is None
    assert f.read_text() == "keep"                   # not truncated
    assert "is a directory" in output_path_problem(str(tmp_path))
    assert "no such directory" in output_path_problem(str(tmp_path / "no" / "x"))
    assert "not a directory" in output_path_problem(str(f / "x"))
    if os.path.isdir("/proc/self"):
        assert "cannot create" in output_path_problem("/proc/pyaoa-x.json")


# ------------------------------------------------------------------ issue 22: --sigma, FDE

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def degrees_csv(tmp_path, example_csv):
    """The example file with its angles in degrees (and the arrays read)."""
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    p = write(tmp_path, csv_text(pos, np.rad2deg(az), np.rad2deg(el)), "deg.csv")
    return p, cli_locate.read_measurements(str(p), degrees=True)


def test_sigma_noise_line_is_the_ratio(example_csv, capsys):
    """With --sigma, MSD-WLS's sigma2 is a unitless ratio: not shown as
    rad^2 nor converted to degrees."""
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    s = math.radians(0.5)
    code, out, err = run_main(["locate", "--method", "msd_wls", "--sigma", repr(s),
                               example_csv], capsys)
    assert code == 0, err
    ratio = float(pyaoa.msd_wls(pos, az, el, sigma=s).sigma2)
    assert "rad^2" not in out and "sigma (deg)" not in out, out
    m = re.search(r"^MSD-WLS normalised residual variance\s+(\S+)", out, re.M)
    assert m, out
    assert float(m.group(1)) == pytest.approx(ratio, rel=1e-5)
    assert "unitless" in out and "about 1 when --sigma is right" in out
    # without --sigma the estimated sigma is shown, in rad^2 and degrees
    code, out, err = run_main(["locate", "--method", "msd_wls", example_csv], capsys)
    m = re.search(r"^MSD-WLS sigma2\s+(\S+)\s+(\S+)$", out, re.M)
    assert m, out
    assert float(m.group(2)) == pytest.approx(math.degrees(math.sqrt(float(m.group(1)))),
                                              abs=1e-3)


def test_sigma_follows_degrees(example_csv, tmp_path, capsys):
    """--degrees --sigma 0.2 is 0.2 degrees: the covariance is the one of
    sigma = radians(0.2) (not of 0.2 rad)."""
    p, (pos, az, el) = degrees_csv(tmp_path, example_csv)
    code, out, err = run_main(["locate", "--degrees", "--format", "json",
                               "--sigma", "0.2,0.3", p], capsys)
    assert code == 0, err
    doc = json.loads(out)
    assert doc["options"]["sigma"] == [0.2, 0.3]        # as given, in degrees
    w = pyaoa.msd_wls(pos, az, el, sigma=np.deg2rad([0.2, 0.3]))
    np.testing.assert_array_equal(doc["results"]["msd_wls"]["covariance"], w.covariance)
    code, out, err = run_main(["locate", "--degrees", "--method", "msd_wls",
                               "--sigma", "0.2", p], capsys)
    sd = [float(v) for v in re.search(r"^  1-sigma\s+(\S+)\s+(\S+)\s+(\S+)",
                                      out, re.M).groups()]
    assert max(sd) < 5.0, out          # metres at 0.2 degrees, not hundreds
    r = run_module(["locate", "--help"], cwd=tmp_path)
    assert "--degrees" in " ".join(r.stdout.split()).split("--sigma", 2)[-1][:300]


def synthetic_degrees_csv(tmp_path, m=120, noise_deg=0.5, seed=22):
    """M UAVs around SOURCE, bearings with a known noise, in degrees."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(200.0, 600.0, m)
    phi = rng.uniform(-math.pi, math.pi, m)
    pos = np.column_stack([SOURCE[0] + r * np.cos(phi), SOURCE[1] + r * np.sin(phi),
                           rng.uniform(100.0, 300.0, m)])
    d = np.array(SOURCE) - pos                      # UAV -> emitter
    az = np.degrees(np.arctan2(d[:, 1], d[:, 0])) + rng.normal(0, noise_deg, m)
    el = (np.degrees(np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])))
          + rng.normal(0, noise_deg, m))
    return write(tmp_path, csv_text(pos, az, el), "noisy-deg.csv")


def test_known_noise_half_a_degree(tmp_path, capsys):
    """Issue 22: a file in degrees with a true noise of 0.5 degree.  With
    --degrees --sigma 0.5 the 1-sigma is that of 0.5 degree (a few metres;
    the old code took 0.5 rad: hundreds), and the noise line is the
    unitless ratio, near 1 (the old code printed it as rad^2 and as
    "31.06 deg"); without --sigma the estimated noise is near 0.5 degree."""
    p = synthetic_degrees_csv(tmp_path)
    pos, az, el = cli_locate.read_measurements(str(p), degrees=True)
    want = pyaoa.msd_wls(pos, az, el, sigma=math.radians(0.5))
    code, out, err = run_main(["locate", "--degrees", "--sigma", "0.5", p], capsys)
    assert code == 0, err
    sd = np.array([float(v) for v in re.search(
        r"^  1-sigma\s+(\S+)\s+(\S+)\s+(\S+)\s+\(MSD-WLS covariance\)$", out, re.M).groups()])
    np.testing.assert_allclose(sd, np.sqrt(np.diag(want.covariance)), rtol=1e-5)
    assert 0.1 < sd.max() < 10.0, out               # metres, not hundreds
    got = estimates(out)
    assert math.dist(got["MSD-LS"], SOURCE) < 5 * sd.max()
    m = re.search(r"^MSD-WLS normalised residual variance (\S+) \(unitless; "
                  r"about 1 when --sigma is right\)$", out, re.M)
    assert m, out
    assert 0.7 < float(m.group(1)) < 1.3
    assert not re.search(r"^MSD-WLS sigma2", out, re.M)      # no rad^2 / deg row
    # without --sigma: MSD-WLS's estimate of the noise, in rad^2 and degrees
    code, out, err = run_main(["locate", "--degrees", p], capsys)
    assert code == 0, err
    m = re.search(r"^MSD-WLS sigma2\s+(\S+)\s+(\S+)$", out, re.M)
    assert m, out
    assert 0.4 < float(m.group(2)) < 0.6
    assert "normalised residual variance" not in out


# UAV row 3 of the example with a 3-degree azimuth fault
FAULT_ROW = 3


def faulty_csv(tmp_path, example_csv):
    pos, az, el = cli_locate.read_measurements(str(example_csv))
    az = az.copy()
    az[FAULT_ROW - 1] += math.radians(3.0)
    p = write(tmp_path, csv_text(pos, az, el), "fault.csv")
    return p, cli_locate.read_measurements(str(p))


def test_fde_json(example_csv, tmp_path, capsys):
    p, (pos, az, el) = faulty_csv(tmp_path, example_csv)
    s = math.radians(0.2)
    code, out, err = run_main(["locate", "--format", "json", "--method", "msd_ls,fde",
                               "--sigma", repr(s), "--pfa", "0.01", p], capsys)
    assert code == 0, err
    doc = json.loads(out)
    assert list(doc["results"]) == ["msd_ls", "fde"]
    assert doc["options"]["pfa"] == 0.01 and doc["options"]["max_exclusions"] == 2
    want = pyaoa.fde(pos, az, el, sigma=s, pfa=0.01, max_exclusions=2)
    got = doc["results"]["fde"]
    assert got["title"] == "FDE" and got["status"] == 0 and got["error"] is None
    np.testing.assert_array_equal(got["position"], want.position)
    np.testing.assert_array_equal(got["covariance"], want.covariance)
    assert got["statistic"] == float(want.statistic)
    assert got["threshold"] == float(want.threshold)
    assert got["n_excluded"] == int(want.n_excluded) == 1
    assert got["excluded_rows"] == [i + 1 for i in np.flatnonzero(want.excluded)] == [FAULT_ROW]
    assert math.dist(got["position"], SOURCE) < 5.0


def test_fde_text_and_csv(example_csv, tmp_path, capsys):
    p, (pos, az, el) = faulty_csv(tmp_path, example_csv)
    s = math.radians(0.2)
    want = pyaoa.fde(pos, az, el, sigma=s)
    code, out, err = run_main(["locate", "--method", "fde", "--sigma", repr(s), p],
                              capsys)
    assert code == 0, err
    assert re.search(r"^FDE \(P=1\)\s+\S+\s+\S+\s+\S+$", out, re.M), out
    assert "(FDE covariance)" in out
    m = re.search(r"^FDE test: statistic (\S+) <= threshold (\S+) \(chi-square, "
                  r"(\d+) degrees of freedom, pfa 0\.001\); excluded UAVs: row (\d+)$",
                  out, re.M)
    assert m, out
    assert float(m.group(1)) == pytest.approx(float(want.statistic), rel=1e-5)
    assert float(m.group(2)) == pytest.approx(float(want.threshold), rel=1e-5)
    assert int(m.group(3)) == 2 * (len(az) - 1) - 3 and int(m.group(4)) == FAULT_ROW
    code, out, err = run_main(["locate", "--format", "csv", "--method", "fde,msd_wls",
                               "--sigma", repr(s), p], capsys)
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["method"] for r in rows] == ["msd_wls", "fde"]
    f = rows[1]
    assert float(f["statistic"]) == float(want.statistic)
    assert float(f["threshold"]) == float(want.threshold)
    assert f["n_excluded"] == "1" and f["excluded_rows"] == str(FAULT_ROW)
    assert float(f["cov_xy"]) == want.covariance[0, 1]
    assert rows[0]["excluded_rows"] == "" and rows[0]["statistic"] == ""
    # no exclusion: an empty list, and "none" in the text
    code, out, err = run_main(["locate", "--format", "json", "--method", "fde",
                               "--sigma", repr(s), example_csv], capsys)
    assert json.loads(out)["results"]["fde"]["excluded_rows"] == []
    code, out, err = run_main(["locate", "--method", "fde", "--sigma", repr(s),
                               example_csv], capsys)
    assert re.search(r"^FDE test: .*; excluded UAVs: none$", out, re.M), out


def test_fde_failure_is_reported(tmp_path, capsys):
    code, out, err = run_main(["locate", "--format", "json", "--method", "fde",
                               "--sigma", "0.01", write(tmp_path, ONE_POINT)], capsys)
    assert_one_line_error(code, err, 1, "FDE: AOA_ERR_")
    got = json.loads(out)["results"]["fde"]
    assert got["status"] != 0 and got["position"] == [None, None, None]
    assert got["n_excluded"] is None and got["excluded_rows"] is None


def test_fde_small_m_default_exclusions(tmp_path, capsys):
    """3 UAVs allow one exclusion: the default (2) is lowered, not an error."""
    code, out, err = run_main(["locate", "--format", "json", "--method", "fde",
                               "--sigma", "0.01", write(tmp_path, GOOD_HEAD + GOOD_ROWS)],
                              capsys)
    assert code == 0, err
    assert json.loads(out)["options"]["max_exclusions"] == 1


@pytest.mark.parametrize("args,pattern", [
    (["--method", "fde"], r"--method fde: FDE needs --sigma"),
    (["--pfa", "0.01"], r"argument --pfa: only FDE"),
    (["--max-exclusions", "1"], r"argument --max-exclusions: only FDE"),
    (["--method", "fde", "--sigma", "0.01", "--pfa", "0"], r"argument --pfa: .*\(0, 1\)"),
    (["--method", "fde", "--sigma", "0.01", "--pfa", "1"], r"argument --pfa: .*\(0, 1\)"),
    (["--method", "fde", "--sigma", "0.01", "--pfa", "nan"], r"argument --pfa"),
    (["--method", "fde", "--sigma", "0.01", "--max-exclusions", "5"],
     r"argument --max-exclusions: 5 is more than M - 2 = 4"),
    (["--method", "fde", "--sigma", "0.01", "--max-exclusions",
      str(pyaoa.FDE_MAX_EXCLUSIONS + 1)], r"argument --max-exclusions: must be in 0\.\."),
    (["--method", "fde", "--sigma", "0.01", "--passes", "0"],
     r"argument --passes: FDE needs at least 1"),
    (["--method", "fde", "--sigma", "0.01", "--dtype", "float32", "--pfa", "1e-50"],
     r"argument --pfa: .*float32"),
])
def test_fde_bad_options(example_csv, capsys, args, pattern):
    code, out, err = run_main(["locate", *args, example_csv], capsys)
    assert_one_line_error(code, err, 2, pattern)
    assert out == ""


def test_descriptions_name_fde(tmp_path):
    from importlib import metadata

    r = run_module(["--help"], cwd=tmp_path)
    assert r.returncode == 0 and "FDE" in r.stdout
    r = run_module(["locate", "--help"], cwd=tmp_path)
    assert "fde" in r.stdout and "--pfa" in r.stdout and "--max-exclusions" in r.stdout
    with open(os.path.join(REPO, "pyproject.toml"), encoding="utf-8") as f:
        desc = re.search(r'^description = "(.*)"$', f.read(), re.M).group(1)
    assert "FDE" in desc
    assert "FDE" in metadata.metadata("aoa3d")["Summary"]   # the installed one
    assert "FDE" in pyaoa.__doc__

# ------------------------------------------------------------------ issue 22: exit codes and messages

def run_raw(args, **kw):
    """``python -m pyaoa ARGS`` with the given stdio (fds, or a preexec_fn)."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env["PYTHONWARNINGS"] = "always"
    return subprocess.run([sys.executable, "-m", "pyaoa", *map(str, args)], env=env,
                          stderr=subprocess.PIPE, text=True, timeout=120, **kw)


def assert_output_error(r, pattern):
    assert_one_line_error(r.returncode, r.stderr, cli.EXIT_OUTPUT, pattern)
    assert "Exception ignored" not in r.stderr


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
@pytest.mark.parametrize("fmt", ["text", "json", "csv"])
def test_output_to_a_full_device(example_csv, tmp_path, fmt):
    with open("/dev/full", "w") as full:
        r = run_raw(["locate", "--format", fmt, example_csv], cwd=tmp_path,
                    stdout=full)
    assert_output_error(r, r"cannot write standard output: No space left on device")


def test_output_with_stdout_closed(example_csv, tmp_path):
    r = run_raw(["locate", example_csv], cwd=tmp_path,
                preexec_fn=lambda: os.close(1))
    assert_output_error(r, r"standard output is closed")


def test_output_to_a_broken_pipe(example_csv, tmp_path):
    rd, wr = os.pipe()
    os.close(rd)                      # nobody reads: EPIPE on the first write
    try:
        r = run_raw(["locate", example_csv], cwd=tmp_path, stdout=wr)
    finally:
        os.close(wr)
    assert_output_error(r, r"cannot write standard output: broken pipe")


def test_stdin_closed(tmp_path):
    r = run_raw(["locate", "-"], cwd=tmp_path, stdout=subprocess.PIPE,
                preexec_fn=lambda: os.close(0))
    assert_one_line_error(r.returncode, r.stderr, 2, r"<stdin>: standard input is closed")
    assert r.stdout == ""


def test_error_with_stderr_closed_is_not_written_to_stdout(tmp_path):
    """With fd 2 closed the error line is lost, not printed into the output
    (print(file=sys.stderr) with sys.stderr None writes to stdout)."""
    r = subprocess.run([sys.executable, "-m", "pyaoa", "locate", tmp_path / "missing.csv"],
                       stdout=subprocess.PIPE, text=True, timeout=120, cwd=tmp_path,
                       preexec_fn=lambda: os.close(2))
    assert r.returncode == 2 and r.stdout == "", r.stdout


@pytest.mark.parametrize("args,pattern", [
    (["locate", "EX", "--dtype", "float16"], r"argument --dtype: invalid choice"),
    (["locate", "EX", "--iterations", "two"], r"argument --iterations"),
    (["locate", "EX", "--bogus"],
     r"unrecognized arguments: --bogus \(see 'pyaoa locate --help'\)$"),
    (["--bogus", "locate", "EX"], r"unrecognized arguments: --bogus"),
    (["locate"], r"required: FILE"),
    ([], r"required: COMMAND"),
    (["nosuchcommand"], r"invalid choice: 'nosuchcommand'"),
])
def test_argument_errors_are_one_line(example_csv, tmp_path, args, pattern):
    args = [example_csv if a == "EX" else a for a in args]
    r = run_module(args, cwd=tmp_path)
    assert_one_line_error(r.returncode, r.stderr, 2, pattern)
    assert "usage:" not in r.stderr and "--help" in r.stderr
    assert r.stdout == ""


def test_value_not_finite_in_float32_is_a_reading_error(tmp_path):
    rows = "100,0,50,0,0.46\n1e39,100,50,1.57,0.46\n-100,0,80,3.1,0.67\n"
    p = write(tmp_path, GOOD_HEAD + rows)
    r = run_raw(["locate", "--dtype", "float32", p], cwd=tmp_path,
                stdout=subprocess.PIPE)
    assert_one_line_error(r.returncode, r.stderr, 2,
                          r":3: row 2: column x: 1e\+39 is not finite in float32")
    assert "Warning" not in r.stderr and r.stdout == ""
    # the largest float32 is accepted; float64 takes 1e39
    big = float(np.finfo(np.float32).max)
    p2 = write(tmp_path, GOOD_HEAD + rows.replace("1e39", repr(big)), "big.csv")
    assert cli_locate.read_measurements(str(p2), dtype="float32")[0][1, 0] == big
    assert cli_locate.read_measurements(str(p))[0][1, 0] == 1e39


@pytest.mark.parametrize("brk", ["\u2028", "\u2029", "\x85", "\x0c", "\x0b", "\x1c",
                                 "\x1d", "\x1e"])
def test_comment_holding_a_unicode_line_break(tmp_path, capsys, brk):
    text = (f"# note{brk}1,2,3,4,5\n" + GOOD_HEAD + f"# a{brk}b,c\n" + GOOD_ROWS
            + "1,2,x,0,0\n")
    code, out, err = run_main(["locate", write(tmp_path, text)], capsys)
    # the comments stay comments; line numbers count newlines only
    assert_one_line_error(code, err, 2, r":7: row 4: column z: not a number")


def test_crlf_and_cr_line_ends(tmp_path, capsys):
    for nl in ("\r\n", "\r"):
        text = (GOOD_HEAD + GOOD_ROWS + "1,2,x,0,0\n").replace("\n", nl)
        p = tmp_path / "nl.csv"
        p.write_bytes(text.encode())
        code, out, err = run_main(["locate", p], capsys)
        assert_one_line_error(code, err, 2, r":5: row 4: column z: not a number")


def test_exit_code_table_matches_the_code():
    """docs/CLI.md's exit-code table, cli.py's docstring and --help all say
    what cli.EXIT_CODES says."""
    with open(os.path.join(REPO, "docs", "CLI.md"), encoding="utf-8") as f:
        doc = f.read()
    table = dict(re.findall(r"^\| (\d+) \| (.+?) \|$", doc, re.M))
    assert {int(k): v for k, v in table.items()} == cli.EXIT_CODES
    plain = " ".join(cli.__doc__.split())
    for code, meaning in cli.EXIT_CODES.items():
        assert f"{code} {meaning}" in plain, (code, meaning)
    epilog = " ".join(cli.build_parser().epilog.split())
    for code, meaning in cli.EXIT_CODES.items():
        assert f"{code} {meaning}" in epilog
    constants = {v for k, v in vars(cli).items() if k.startswith("EXIT_") and k != "EXIT_CODES"}
    assert constants == set(cli.EXIT_CODES) - {0}        # every EXIT_* is in the table
    assert len({cli.EXIT_ESTIMATION, cli.EXIT_INPUT, cli.EXIT_OUTPUT}) == 3


def _doc_sections():
    """docs/CLI.md's sections "## `command`": the options of their tables."""
    with open(os.path.join(REPO, "docs", "CLI.md"), encoding="utf-8") as f:
        doc = f.read()
    sections = {}
    for name, body in re.findall(r"^## `(\w+)`\n(.*?)(?=^## |\Z)", doc, re.M | re.S):
        rows = [ln.split(" | ")[0] for ln in body.splitlines() if ln.startswith("| `-")]
        sections[name] = set(re.findall(r"`(-[-\w]+)", " ".join(rows)))
    return sections


def _command_parsers():
    import pyaoa_bench.cli
    import pyaoa_study.cli

    sub = next(a for a in cli.build_parser()._actions
               if isinstance(a, __import__("argparse")._SubParsersAction))
    return {"locate": sub.choices["locate"],
            "selftest": sub.choices["selftest"],
            "reproduce": pyaoa_study.cli.build_parser(),
            "bench": pyaoa_bench.cli.build_parser()}, set(sub.choices)


def test_docs_list_every_option_of_every_command():
    """Every option of each command's argparse parser (and no other) is in
    the option table of its section of docs/CLI.md."""
    sections = _doc_sections()
    parsers, commands = _command_parsers()
    assert set(parsers) == commands == set(sections), (commands, set(sections))
    for name, parser in parsers.items():
        opts = {o for a in parser._actions for o in a.option_strings} - {"-h", "--help"}
        assert opts == sections[name], (name, opts ^ sections[name])


def run_bench_cmd(args, cwd):
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    return subprocess.run([sys.executable, "-m", "pyaoa", "bench", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env, timeout=120)


def assert_bench_error(r, pattern):
    assert r.returncode == 2, r.stderr
    assert r.stdout == "" and "[bench]" not in r.stderr        # no work started
    lines = r.stderr.strip("\n").split("\n")
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("pyaoa bench: error: "), r.stderr
    assert re.search(pattern, lines[0]), lines[0]


@pytest.mark.skipif(not os.path.isfile("/bin/true"), reason="no /bin/true")
def test_bench_core_bench_that_is_not_a_bench_core(tmp_path):
    """Issue 22: /bin/true is an executable but not a bench_core (it writes
    no result): an error before any measurement, not a report of "not
    measured" rows with exit 0."""
    r = run_bench_cmd(["--quick", "--core-bench", "/bin/true"], tmp_path)
    assert_bench_error(r, r"argument --core-bench: /bin/true: not a bench_core: "
                          r"run on a 1-case input it reported no result for cis f32")
    fake = tmp_path / "fake_core"   # one result line of six
    fake.write_text("#!/bin/sh\necho 'result msd_ls f64 4 1 1 1 1 0 0'\n")
    fake.chmod(0o755)
    r = run_bench_cmd(["--quick", "--core-bench", fake], tmp_path)
    assert_bench_error(r, r"not a bench_core: .*no result for cis f32, cis f64, "
                          r"msd_ls f32, msd_wls f32, msd_wls f64 \(see ")
    r = run_bench_cmd(["--quick", "--core-bench", "/bin/false"], tmp_path)
    assert_bench_error(r, r"/bin/false: not a bench_core: bench_core failed \(1\) \(see ")


def test_bench_argument_error_is_one_line(tmp_path):
    r = run_bench_cmd(["--bogus"], tmp_path)
    assert_bench_error(r, r"unrecognized arguments: --bogus \(see 'pyaoa bench --help'\)")


@pytest.mark.parametrize("args, pattern", [
    (["--bogus"], r"unrecognized arguments: --bogus"),
    (["--figure", "nope"], r"argument --figure: invalid choice: 'nope'"),
    (["--trials", "x"], r"argument --trials"),
])
def test_reproduce_argument_error_is_one_line(tmp_path, args, pattern):
    """Issue 22 item 6: reproduce printed argparse's 4-line usage block."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    r = subprocess.run([sys.executable, "-m", "pyaoa", "reproduce", *args],
                       capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip("\n").split("\n")
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("pyaoa reproduce: error: "), r.stderr
    assert re.search(pattern, lines[0]) and "(see 'pyaoa reproduce --help')" in lines[0]


@pytest.mark.skipif(not shutil.which(os.environ.get("CC") or "cc"), reason="no C compiler")
def test_bench_core_bench_probe_accepts_a_bench_core(tmp_path):
    from pathlib import Path

    import pyaoa_bench
    from pyaoa_bench.core import core_bench_problem

    exe, how = pyaoa_bench.build_core_bench(Path(REPO), tmp_path, pyaoa.MAX_UAVS)
    assert exe is not None, how
    assert core_bench_problem(str(exe), tmp_path) is None
    assert core_bench_problem(str(tmp_path / "nothing"), tmp_path) == "not an executable file"


# ---------------------------------------------------------------- selftest

def test_selftest_command(tmp_path):
    r = run_module(["selftest"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    n = len(pyaoa._api.SELFTEST_CASES)
    assert r.stdout.splitlines() == [
        f"selftest float32: OK ({n} cases, bit-exact)",
        f"selftest float64: OK ({n} cases, bit-exact)"]


def test_selftest_command_one_precision(capsys):
    code, out, err = run_main(["selftest", "--dtype", "float64"], capsys)
    assert (code, err) == (0, "")
    assert out.startswith("selftest float64: OK") and "float32" not in out


def test_selftest_command_reports_a_mismatch(monkeypatch, capsys):
    """A core that does not compute the golden bits: exit 1, one line naming
    the precision and the first mismatching case; float64 is not reached
    after a float32 failure."""
    calls = []

    class FailingCore:
        def selftest_core(self, f64):
            calls.append(f64)
            return pyaoa.Status.ERR_SELFTEST, 2

    monkeypatch.setattr(pyaoa._api, "_core", FailingCore())
    code, out, err = run_main(["selftest"], capsys)
    assert_one_line_error(code, err, 1, "AOA_ERR_SELFTEST")
    assert "float32 self-test, case 2 (cis)" in err
    assert out == "" and calls == [False]


def test_selftest_command_bad_dtype(capsys):
    code, out, err = run_main(["selftest", "--dtype", "float16"], capsys)
    assert_one_line_error(code, err, 2, "--dtype")
