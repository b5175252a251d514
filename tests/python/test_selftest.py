"""pyaoa.selftest and its known answers (csrc/selftest_vectors.h).

The C side (the self-test passes; a changed expected bit is caught) is
tests/c/test_selftest.c; here: the Python front end, that the committed
vectors header is what tests/golden/gen_selftest.py writes from the golden
files, and that those answers are pyaoa.reference's (through the golden
files, which test_golden.py checks bit for bit).
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pyaoa
from pyaoa import _api

ROOT = Path(__file__).resolve().parents[2]
GEN = ROOT / "tests" / "golden" / "gen_selftest.py"


def test_selftest_passes_both_precisions():
    assert pyaoa.selftest() is None
    assert pyaoa.selftest(np.float32) is None
    assert pyaoa.selftest("float64") is None
    assert "selftest" in pyaoa.__all__


def test_selftest_core_reports_every_case():
    from pyaoa import _core
    for f64 in (False, True):
        assert _core.selftest_core(f64) == (0, len(_api.SELFTEST_CASES))


def test_selftest_rejects_other_dtypes():
    with pytest.raises(TypeError, match="float16"):
        pyaoa.selftest(np.float16)


def test_selftest_failure_raises_aoaerror_naming_the_case(monkeypatch):
    """A failing core self-test (simulated: the C variant that really
    fails is tests/c test selftest-detects-*) raises AOAError with
    ERR_SELFTEST, naming the precision and the case."""
    code = int(pyaoa.Status.ERR_SELFTEST)
    monkeypatch.setattr(_api._core, "selftest_core",
                        lambda f64: (code, 2) if f64 else (0, 6))
    with pytest.raises(pyaoa.AOAError) as err:
        pyaoa.selftest()
    assert err.value.status == pyaoa.Status.ERR_SELFTEST
    assert err.value.name == "AOA_ERR_SELFTEST"
    assert "float64 self-test, case 2 (cis)" in str(err.value)
    pyaoa.selftest(np.float32)  # the float32 half still passes


def test_status_is_last_and_named():
    assert int(pyaoa.Status.ERR_SELFTEST) == -17 == pyaoa.ERR_SELFTEST
    # the last before the tracker's statuses (-18 .. -21, issue 24)
    assert min(int(s) for s in pyaoa.Status
               if not s.name.startswith(("ERR_GATED", "ERR_TIME", "ERR_GAP",
                                         "ERR_CONFIG"))) == -17
    assert pyaoa.status_name(-17) == "AOA_ERR_SELFTEST"


def test_selftest_vectors_header_is_up_to_date():
    r = subprocess.run([sys.executable, str(GEN), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_selftest_vectors_check_fails_on_a_stale_header(tmp_path, monkeypatch):
    """--check must be able to fail: a header one bit off is out of date."""
    sys.path.insert(0, str(GEN.parent))
    try:
        import gen_selftest
    finally:
        sys.path.pop(0)
    stale = tmp_path / "selftest_vectors.h"
    text = gen_selftest.OUTPUT.read_text(encoding="utf-8")
    first = text.index("0x", text.index("aoa_selftest_out_f32"))
    digit = text[first + 9]
    stale.write_text(text[:first + 9] + ("0" if digit != "0" else "1")
                     + text[first + 10:], encoding="utf-8")
    monkeypatch.setattr(gen_selftest, "OUTPUT", stale)
    monkeypatch.setattr(gen_selftest, "ROOT", tmp_path)
    assert gen_selftest.main(["--check"]) == 1
    assert gen_selftest.main([]) == 0  # rewrites it
    assert stale.read_text(encoding="utf-8") == text


def test_known_answers_are_the_references():
    """Each case's expected outputs, recomputed by pyaoa.reference from the
    golden file's inputs, are the header's (the chain the header rests on)."""
    sys.path.insert(0, str(GEN.parent))
    try:
        import gen_selftest
        import golden_format as gf
        import golden_forms
    finally:
        sys.path.pop(0)
    ref = pyaoa.reference
    for prec, dt in (("f32", np.float32), ("f64", np.float64)):
        for kind, stem, number in gen_selftest.CASES:
            c = gen_selftest.load_case(stem, prec, number)
            est = gf.ESTIMATORS[c.estimator]
            u = np.array([[gf.to_float(b, prec) for b in row] for row in c.uav], dt)
            bearings = ((u[:, 3:6],) if u.shape[1] == gf.DIR_UAV_WIDTH
                        else (u[:, 3], u[:, 4]))
            extra = (None if c.extra is None else
                     np.array([gf.to_float(b, prec) for b in c.extra], dt))
            r = golden_forms.call(ref, est, u[:, :3], bearings, c.count, extra)
            assert int(np.asarray(r.status).reshape(-1)[0]) == 0
            for f in est.fields:
                got = np.asarray(getattr(r, f.name), dt).reshape(-1)
                if f.shape == (3, 3):
                    got = np.asarray(getattr(r, f.name), dt)[0][np.triu_indices(3)]
                want = np.array([gf.to_float(b, prec) for b in c.outputs[f.name]], dt)
                assert got.tobytes() == want.tobytes(), (c.id, f.name)
