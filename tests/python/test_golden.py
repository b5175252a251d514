"""Golden vectors (tests/golden/*.txt, written by tests/golden/generate.py
from pyaoa.reference): the installed extension and the NumPy reference must
both reproduce every case bit for bit, status included.  The C test
tests/c/test_golden.c checks the same files against the C core directly.

For ``msd_wls`` cases the case line's last two fields are <passes>
<has_sigma>, the optional ``sigma`` line is the (sigma_az, sigma_el)
argument, and the outputs are position, covariance (the upper triangle
xx xy xz yy yz zz of the result's 3x3 matrix) and sigma2.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pyaoa = pytest.importorskip("pyaoa", exc_type=ModuleNotFoundError)
from pyaoa import reference  # noqa: E402

GOLDEN = Path(__file__).resolve().parents[1] / "golden"
FILES = ["msd_ls_f32.txt", "msd_ls_f64.txt", "cis_f32.txt", "cis_f64.txt",
         "msd_wls_f32.txt", "msd_wls_f64.txt"]
HEADER = "# aoa3d golden vectors v1 - "
DTYPE = {"f32": np.float32, "f64": np.float64}
UINT = {"f32": np.uint32, "f64": np.uint64}
DIGITS = {"f32": 8, "f64": 16}
OUTPUTS = {"msd_ls": ("position",),
           "cis": ("position", "radius", "sigma2_paper", "sigma2"),
           "msd_wls": ("position", "covariance", "sigma2")}
# the optional input line that the case line's last field announces
OPTIONAL_INPUT = {"msd_ls": "init", "cis": "init", "msd_wls": "sigma"}
# covariance (..., 3, 3) -> upper triangle xx xy xz yy yz zz
UPPER = (np.array([0, 0, 0, 1, 1, 2]), np.array([0, 1, 2, 1, 2, 2]))


def parse(path: Path):
    """The cases of one file: dicts with the case-line fields, 'uav' (a list
    of 5-value rows), 'status', and every other keyed line by name, values
    as Python ints (bit patterns)."""
    lines = path.read_text().splitlines()
    assert lines and lines[0].startswith(HEADER), f"{path.name}: bad header"
    cases, case = [], None
    for lineno, raw in enumerate(lines, 1):
        where = f"{path.name}:{lineno}"
        text = raw.split("#", 1)[0].split()
        if not text:
            continue
        key, args = text[0], text[1:]
        if key == "case":
            assert case is None, f"{where}: 'case' before 'end'"
            assert len(args) == 6, f"{where}: case needs 6 fields"
            case = {"id": args[0], "estimator": args[1], "precision": args[2],
                    "m": int(args[3]), "iterations": int(args[4]),
                    "has_init": int(args[5]), "uav": [], "where": where}
            assert case["precision"] in DIGITS, f"{where}: precision"
            continue
        assert case is not None, f"{where}: {key!r} outside a case"
        if key == "end":
            assert len(case["uav"]) == case["m"], f"{where}: uav line count"
            opt = OPTIONAL_INPUT.get(case["estimator"], "init")
            assert (opt in case) == bool(case["has_init"]), f"{where}: {opt}"
            if case["estimator"] == "msd_wls":
                assert "init" not in case, f"{where}: init line in msd_wls"
                assert len(case.get("sigma", [0, 0])) == 2, f"{where}: sigma"
            cases.append(case)
            case = None
        elif key == "status":
            case["status"] = int(args[0])
        else:
            w = DIGITS[case["precision"]]
            for tok in args:
                assert (tok.startswith("0x") and len(tok) == 2 + w
                        and tok == tok.lower()), f"{where}: bad value {tok!r}"
            vals = [int(tok, 16) for tok in args]
            if key == "uav":
                assert len(vals) == 5, f"{where}: uav needs 5 values"
                case["uav"].append(vals)
            else:
                case[key] = vals
    assert case is None, f"{path.name}: file ends inside {case['id']}"
    return cases


def _values(bits, prec):
    return np.array(bits, dtype=UINT[prec]).view(DTYPE[prec])


def inputs(case):
    prec = case["precision"]
    u = _values(case["uav"], prec).reshape(case["m"], 5)
    pos, az, el = (np.ascontiguousarray(u[:, :3]), np.ascontiguousarray(u[:, 3]),
                   np.ascontiguousarray(u[:, 4]))
    opt = OPTIONAL_INPUT[case["estimator"]]
    extra = _values(case[opt], prec) if case["has_init"] else None
    return pos[None], az[None], el[None], None if extra is None else extra[None]


def run(module, case):
    pos, az, el, extra = inputs(case)
    if case["estimator"] == "msd_ls":
        return module.msd_ls(pos, az, el, on_error="nan")
    if case["estimator"] == "msd_wls":  # extra: sigma (1, 2) or None
        return module.msd_wls(pos, az, el, case["iterations"], extra,
                              on_error="nan")
    return module.cis(pos, az, el, case["iterations"], extra, on_error="nan")


def mismatches(result, case):
    """Descriptions of every difference between a result and the case."""
    prec = case["precision"]
    out = []
    status = int(np.asarray(result.status).reshape(-1)[0])
    if status != case["status"]:
        out.append(f"status {status}, expected {case['status']}")
    for key in OUTPUTS[case["estimator"]]:
        got = np.asarray(getattr(result, key))
        if key == "covariance":  # (1, 3, 3) -> the 6 stored values
            assert got.shape[-2:] == (3, 3), f"covariance shape {got.shape}"
            full = np.ascontiguousarray(got)
            if got.dtype == DTYPE[prec]:
                b = full.view(UINT[prec])
                if not np.array_equal(b, np.swapaxes(b, -1, -2)):
                    out.append("covariance: not bit-symmetric")
            got = got[..., UPPER[0], UPPER[1]]
        got = np.ascontiguousarray(got).reshape(-1)
        if got.dtype != DTYPE[prec]:
            out.append(f"{key}: dtype {got.dtype}")
            continue
        got = [int(b) for b in got.view(UINT[prec])]
        want = case.get(key)
        if got != want:
            w = DIGITS[prec]
            out.append(f"{key}: " + " ".join(f"0x{b:0{w}x}" for b in got)
                       + " expected " + " ".join(f"0x{b:0{w}x}" for b in want or []))
    return out


def _check(module, path, name, max_m=None):
    failures, n = [], 0
    for case in parse(path):
        if case["estimator"] not in OUTPUTS:
            continue  # an estimator this test does not know yet
        if max_m is not None and case["m"] > max_m:
            continue  # more UAVs than the extension was built for
        n += 1
        diff = mismatches(run(module, case), case)
        if diff:
            failures.append(f"{case['id']}: " + "; ".join(diff))
    assert n > 0, f"{path.name}: no case"
    assert not failures, (f"{name}: {len(failures)} of {n} golden cases of "
                          f"{path.name} differ:\n  " + "\n  ".join(failures))


@pytest.mark.parametrize("fname", FILES)
def test_golden_reference(fname):
    _check(reference, GOLDEN / fname, "pyaoa.reference")


@pytest.mark.parametrize("fname", FILES)
def test_golden_extension(fname):
    core = pytest.importorskip("pyaoa._core", exc_type=ModuleNotFoundError)
    _check(pyaoa, GOLDEN / fname, "pyaoa (extension)", core.MAX_UAVS)


def test_golden_ids_unique():
    ids = [c["id"] for f in FILES for c in parse(GOLDEN / f)]
    assert len(ids) == len(set(ids)), "duplicate case IDs"
    for f in FILES:
        est, prec = f[:-4].rsplit("_", 1)
        for c in parse(GOLDEN / f):
            assert (c["estimator"], c["precision"]) == (est, prec), c["id"]
            assert c["id"].startswith(f"{est}_{prec}_"), c["id"]
