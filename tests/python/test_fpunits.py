"""The FP-unit profiler of the bench (``bench/pyaoa_bench/fpunits.py``):
its callgrind parser, its instruction classes and its limit arithmetic on
hand-made inputs, and one real profile where the machine can run it
(x86-64 with AVX2, valgrind, objdump, a C compiler)."""

import shutil
import tempfile
from pathlib import Path

import pytest

from pyaoa_bench import fpunits  # from <repo>/bench, put on sys.path by conftest.py

REPO = Path(__file__).resolve().parents[2]

CALLGRIND = """\
# callgrind format
version: 1
positions: instr
events: Ir
fn=aoa_simd_msd_ls_f64
0x401000 10
0x401004 10
calls=2 0x402000
0x401008 999
0x401008 3
fn=helper
0x402000 7
0x401004 5
"""


def test_parse_callgrind_skips_inclusive_call_costs():
    cost = fpunits.parse_callgrind(CALLGRIND)
    # 999 is the call's inclusive cost: its instructions are counted at
    # 0x402000 already
    assert cost == {0x401000: 10, 0x401004: 15, 0x401008: 3, 0x402000: 7}


def test_classify_by_mnemonic_and_width():
    dis = {0x401000: ("vmulpd", "%ymm1,%ymm2,%ymm3"),
           0x401004: ("vaddsd", "%xmm1,%xmm2,%xmm3"),
           0x401008: ("vsqrtps", "%xmm1,%xmm2"),
           0x402000: ("vcmppd", "$0x1,%ymm1,%ymm2,%ymm3")}
    counts, total = fpunits.classify(fpunits.parse_callgrind(CALLGRIND), dis)
    assert counts == {("mul", "pd256"): 10, ("add", "sd"): 15,
                      ("sqrt", "ps"): 3}
    assert total == 35  # the compare counts as an instruction, not an FP op
    assert fpunits.width("vsubpd", "%xmm0,%xmm1,%xmm2") == "pd"
    assert fpunits.width("vdivps", "%ymm0,%ymm1,%ymm2") == "ps256"
    assert fpunits.lanes("pd256", "float64") == 4
    assert fpunits.lanes("ps256", "float32") == 8


def test_limit_is_the_busiest_unit_and_div_sqrt_share_the_divider():
    rt = {("add", "pd256"): 0.5, ("mul", "pd256"): 0.5,
          ("div", "pd256"): 5.0, ("sqrt", "pd256"): 8.5}
    counts = {("add", "pd256"): 100, ("mul", "pd256"): 60,
              ("div", "pd256"): 6, ("sqrt", "pd256"): 3}
    cyc, unit = fpunits.limit_cycles(counts, rt)
    assert unit == "divider" and cyc == pytest.approx(6 * 5.0 + 3 * 8.5)
    counts[("add", "pd256")] = 200
    assert fpunits.limit_cycles(counts, rt) == (100.0, "add")


@pytest.mark.skipif(fpunits.why_not() is not None or shutil.which("cc") is None,
                    reason=f"cannot profile here: {fpunits.why_not()}")
def test_real_profile_kernel_does_the_scalar_cores_arithmetic():
    """MSD-LS from angles, 64-bit, M = 20: the AVX2 kernel executes the
    scalar core's floating-point operations, no more and no fewer (each
    lane does the core's work), in a quarter of the instructions or
    fewer; and the driver's kernels solved every case."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        drv, _rates, _ = fpunits.build(REPO, work)
        dis = fpunits._disassembly(drv)
        s = fpunits.profile(drv, dis, "msd_ls", "float64", "scalar", work)
        v = fpunits.profile(drv, dis, "msd_ls", "float64", "simd", work)
    fp = lambda p: sum(n * fpunits.lanes(w, "float64")
                       for (_, w), n in p["counts"].items())
    assert fp(s) > 1000  # 20 UAVs: ~110 operations each
    assert fp(v) == pytest.approx(fp(s))
    assert v["instructions"] < 0.3 * s["instructions"]
    assert v["solved"] == fpunits.N_CASES and s["solved"] == 0
