#!/usr/bin/env python3
"""Write the committed seed corpus of the libFuzzer targets.

    python3 tests/fuzz/make_corpus.py          # (re)writes tests/fuzz/corpus/

Each seed is a small input in the byte format that tests/fuzz/fuzz.template.c
decodes (keep the two in step): one per decoding mode (RAW floats of a real
scene, MIXED, SCENE with each degenerate layout, SCENE+), plus the edges of
the counts (m = 0, 1, AOA_MAX_UAVS + 1; K and passes at and past their
limits) and the optional pointers both NULL and given.  Deterministic: the
same files every run.  Only the standard library is used.
"""
import math
import os
import shutil
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")

RAW, MIXED, SCENE, SCENE_PLUS = 0, 1, 2, 3

# fz_count(): bytes < 200 give b % 12; 245..248 give MAX-1 .. MAX+2.
M_BYTE = {0: 0, 1: 1, 2: 2, 3: 3, 5: 5, 8: 8, "max": 246, "max+1": 247}
# fz_iterations(): < 150 gives b % 8; 200 = limit, 202 = limit + 1,
# 205 = 0xFFFFFFFF.
K_BYTE = {0: 0, 1: 1, 3: 3, 7: 7, "limit": 200, "limit+1": 202, "huge": 205}


def fmt(prec):
    return "<f" if prec == 32 else "<d"


def raw(prec, *values):
    """Floats as their raw little-endian bytes (the RAW decoding)."""
    return b"".join(struct.pack(fmt(prec), v) for v in values)


def u16(v):
    return struct.pack(">H", v)  # fz_u16 reads the high byte first


def unit(x):
    """Bytes that fz_unit() decodes to about x in [-1, 1)."""
    return u16(max(0, min(65535, int(round(x * 32768.0 + 32768.0)))))


def scene(prec, m, src=(10.0, -20.0, 5.0), spread=100.0, noise=0.0):
    """A real scene's UAVs, raw floats: pos, az, el per UAV."""
    out = b""
    for i in range(m):
        ang = 2.0 * math.pi * i / max(m, 1)
        p = (src[0] + spread * math.cos(ang), src[1] + spread * math.sin(ang),
             src[2] + 50.0 + 10.0 * i)
        d = [src[k] - p[k] for k in range(3)]
        az = math.atan2(d[1], d[0]) + noise * ((-1) ** i)
        el = math.atan2(d[2], math.hypot(d[0], d[1])) - noise * ((-1) ** i)
        out += raw(prec, p[0], p[1], p[2], az, el)
    return out


def geom(scale=3, offset=0, noise=0, layout=0, frm=0, grid=0):
    """fz_geom_init(): scale, offset, noise, layout, from, grid, then six
    fz_unit values (source, direction)."""
    return (bytes([scale, offset, noise, layout, frm, grid]) +
            unit(0.1) + unit(-0.2) + unit(0.05) +
            unit(0.6) + unit(0.3) + unit(-0.7))


def oneshot_seeds(entry, prec):
    """Seeds for aoa_msd_ls / aoa_cis / aoa_msd_wls."""
    seeds = {}

    def extra(mode, k=1, opt=False):
        """The per-entry bytes between the count and the scene: K or passes,
        then the optional init (cis) or sigma (msd_wls)."""
        if entry == "msd_ls":
            return b""
        b = bytes([K_BYTE[k] if k in K_BYTE else k])
        values = (12.0, -18.0, 4.0) if entry == "cis" else (0.01, 0.02)
        if not opt:
            return b + b"\x00"                       # NULL
        if mode in (SCENE, SCENE_PLUS):               # typical * (1 + u)
            return b + b"\x03" + b"".join(unit(0.1) for _ in values)
        if mode == MIXED:                             # selector 0: raw
            return b + b"\x01" + b"".join(b"\x00" + raw(prec, v)
                                          for v in values)
        return b + b"\x01" + raw(prec, *values)       # RAW

    # RAW: a genuine scene in raw floats, so bit flips start from valid input
    for m in (2, 3, 5, 8):
        seeds["raw_m%d" % m] = (bytes([RAW, 0, M_BYTE[m]]) + extra(RAW) +
                                scene(prec, m, noise=1e-3 * (m > 2)))
    seeds["raw_opt"] = (bytes([RAW, 0, M_BYTE[5]]) + extra(RAW, 3, True) +
                        scene(prec, 5, noise=1e-3))
    # MIXED: typical values (selector >= 112), a special, a raw
    mixed = b""
    for i in range(4):
        mixed += bytes([200]) + unit(0.1 * i) + bytes([200]) + unit(-0.2)
        mixed += bytes([200]) + unit(0.05 * i) + bytes([200]) + unit(0.3)
        mixed += bytes([60 + i]) + b"\x04"  # a special for el: +-pi/2 ...
    seeds["mixed_m4"] = bytes([MIXED, 0, 4]) + extra(MIXED, 1, True) + mixed
    # SCENE: every layout, a few noises and scales
    for layout in range(10):
        seeds["scene_layout%d" % layout] = (
            bytes([SCENE, 0, M_BYTE[5]]) + extra(SCENE, 3, layout % 2 == 1) +
            geom(scale=layout % 8, offset=layout % 8, noise=layout % 8,
                 layout=layout, frm=layout % 2))
    seeds["scene_m_max"] = (bytes([SCENE, 0, M_BYTE["max"]]) +
                            extra(SCENE, 1) + geom(noise=4))
    seeds["scene_plus"] = (bytes([SCENE_PLUS, 0, M_BYTE[8]]) +
                           extra(SCENE_PLUS, 2, True) + geom(noise=3))
    # the edges of the counts and of the pointers
    seeds["m0"] = bytes([SCENE, 0, M_BYTE[0]]) + extra(SCENE)
    seeds["m1"] = bytes([SCENE, 0, M_BYTE[1]]) + extra(SCENE) + geom()
    seeds["m_max_plus1"] = (bytes([SCENE, 0, M_BYTE["max+1"]]) +
                            extra(SCENE) + geom())
    seeds["null_pos"] = bytes([SCENE, 244, M_BYTE[3]]) + extra(SCENE) + geom()
    seeds["null_out"] = bytes([SCENE, 248, M_BYTE[3]]) + extra(SCENE) + geom()
    if entry in ("cis", "msd_wls"):
        seeds["k_limit"] = (bytes([SCENE, 0, M_BYTE[3]]) +
                            extra(SCENE, "limit") + geom(noise=5))
        seeds["k_past_limit"] = (bytes([SCENE, 0, M_BYTE[3]]) +
                                 extra(SCENE, "limit+1") + geom())
        seeds["k_huge"] = (bytes([SCENE, 0, M_BYTE[3]]) +
                           extra(SCENE, "huge") + geom())
        seeds["k0"] = bytes([SCENE, 0, M_BYTE[5]]) + extra(SCENE, 0) + geom()
    return seeds


def fde_seeds(prec, dirs=False):
    """Seeds for aoa_fde (and, dirs, aoa_fde_dir): fuzz_fde.part.c reads
    mode, NULL choice, m, P, max_exclusions (byte % 11), pfa (byte: < 160
    picks 1e-3, 1e-2, 0.5 by b % 3; < 240 also 1e-30, 0.999, 0, 1, -0.1,
    1.5 by b % 9), the per-UAV sigmas (byte, then per value), the position
    sigmas, the scene, the fault count (byte % 4: that many bearings 0.3
    rad off in scene modes), then (dirs) per UAV a length byte and a
    vertical byte.  The scenes have bearing noise 1e-3 against sigmas of
    0.01-0.02, so mostly the faults fail the test.  A name gives the
    intended fault count; the decoded one can differ (the scene reads some
    bytes the seed leaves to the PRNG).  Measured with FUZZ_VERBOSE=1 (it
    prints the status and the exclusions): the seeds of either target end
    with 0, 1, 2 and 3 exclusions, AOA_ERR_UNTRUSTED after the loop ran
    out, and AOA_ERR_EXCLUSIONS, _PFA, _ITERATIONS, _NULL at the bounds of
    E, pfa, P and the sigma pointer."""
    pfa_byte = {1e-3: 0, 1e-2: 1, 0.5: 2, 1e-30: 165, 0.999: 166,
                0.0: 167, 1.0: 168}

    def seed(m, faults, e, pfa=1e-3, k=1, mode=SCENE, psig=False,
             sigma=True, layout=0):
        n = 256 if m == "max" else m  # AOA_MAX_UAVS of the fuzz build
        sig = (b"\x03" + unit(0.5) * (2 * n)) if sigma else b"\x00"
        ps = (b"\x03" + unit(0.0) * n) if psig else b"\x00"
        tail = bytes([faults])
        if dirs:  # length 1 (byte 0), not vertical (byte 1)
            tail += b"\x00\x01" * n
        return (bytes([mode, 0, M_BYTE.get(m, m), K_BYTE.get(k, k), e,
                       pfa_byte[pfa]]) + sig + ps +
                geom(noise=4, layout=layout) + uavs(n) + tail)

    def uavs(n):
        """fz_geom_uav's bytes per UAV: t, x, y, z, the height above the
        source, the two bearing noises; spread UAVs (golden angle)."""
        out = b""
        for i in range(n):
            a = 2.399963 * i
            out += (unit(0.0) + unit(0.9 * math.cos(a)) +
                    unit(0.9 * math.sin(a)) + unit(0.0) +
                    unit(0.3 + 0.5 * ((i * 0.618) % 1.0)) +
                    unit(0.5 * math.sin(3 * a)) + unit(0.5 * math.cos(5 * a)))
        return out

    seeds = {}
    for m, f, e in ((5, 0, 2), (5, 1, 1), (8, 1, 2), (8, 2, 2), (8, 2, 3),
                    (8, 3, 3), (8, 3, 2), (8, 2, 1), (5, 1, 0)):
        seeds["scene_m%d_faults%d_e%d" % (m, f, e)] = seed(m, f, e)
    seeds["scene_m10_faults3_e8_bound"] = seed(10, 3, 8)  # E = FDE max
    seeds["scene_m10_e9_past_bound"] = seed(10, 1, 9)
    seeds["scene_m5_e3_at_m_minus_2"] = seed(5, 2, 3)
    seeds["scene_m5_e4_past_m_minus_2"] = seed(5, 1, 4)
    seeds["scene_pfa_1e-30"] = seed(8, 2, 3, pfa=1e-30)
    seeds["scene_pfa_0.999"] = seed(8, 1, 3, pfa=0.999)
    seeds["scene_pfa_0.5"] = seed(8, 2, 2, pfa=0.5)
    seeds["scene_pfa_0"] = seed(8, 1, 2, pfa=0.0)
    seeds["scene_pfa_1"] = seed(8, 1, 2, pfa=1.0)
    seeds["scene_psig_faults2"] = seed(8, 2, 2, psig=True, k=2)
    seeds["scene_p0"] = seed(8, 1, 2, k=0)
    seeds["scene_sigma_null"] = seed(8, 1, 2, sigma=False)
    seeds["scene_m_max_faults3"] = seed("max", 3, 3)
    seeds["scene_plus_faults2"] = seed(8, 2, 2, mode=SCENE_PLUS)
    return seeds


def incremental_seeds(prec):
    """Seeds for the reset / add / solve sequences.  Op bytes: code (b % 16:
    0 reset, 1-5 add, 6-7 bulk add, 8-10 msd, 11-12 cis, 13-14 wls, 15 all
    three), then null_a (>= 250: NULL), then null_b when null_a is not."""
    def op(code, *data, null_a=0, null_b=0):
        b = bytes([code, null_a])
        if null_a < 250:
            b += bytes([null_b])
        return b + b"".join(data)

    def add_raw(p, az, el):
        return op(1, raw(prec, p[0], p[1], p[2], az, el))

    cis_args = bytes([K_BYTE[3], 0])       # K = 3, init NULL
    wls_args = bytes([K_BYTE[1], 0])       # P = 1, sigma NULL
    seeds = {}
    # RAW: four genuine bearings, then every solve
    body = b""
    src = (10.0, -20.0, 5.0)
    for i in range(4):
        ang = 2.0 * math.pi * i / 4
        p = (src[0] + 100.0 * math.cos(ang), src[1] + 100.0 * math.sin(ang),
             60.0 + 7.0 * i)
        d = [src[k] - p[k] for k in range(3)]
        body += add_raw(p, math.atan2(d[1], d[0]),
                        math.atan2(d[2], math.hypot(d[0], d[1])))
    seeds["raw_four_then_solve"] = (bytes([RAW, 0xFF]) + body +
                                    op(15, cis_args, wls_args))
    seeds["raw_reset_between"] = (bytes([RAW, 0x00]) + body + op(8) +
                                  op(0) + body[: len(body) // 2] + op(8))
    # SCENE: the geometry, then adds, a bulk add, solves
    for layout in (0, 1, 3, 5, 6, 7):
        seeds["scene_layout%d" % layout] = (
            bytes([SCENE]) + geom(noise=3, layout=layout) + b"\x00" +
            op(1) + op(2) + op(8) + op(3) + op(11, cis_args) +
            op(13, wls_args) + op(15, cis_args, wls_args))
    seeds["scene_bulk_full"] = (bytes([SCENE]) + geom(noise=2) + b"\x00" +
                                op(6, bytes([M_BYTE["max+1"]])) +
                                op(15, cis_args, wls_args))
    seeds["scene_plus"] = (bytes([SCENE_PLUS]) + geom(noise=4) + b"\x00" +
                           op(6, bytes([M_BYTE[8]])) + op(15, cis_args,
                                                          wls_args))
    seeds["nulls"] = (bytes([SCENE]) + geom() + b"\x00" +
                      op(1, null_a=255) + op(1, null_b=255) + op(0, null_a=255) +
                      op(8, null_b=255) + op(11, cis_args, null_a=255) +
                      op(13, wls_args, null_b=255))
    seeds["mixed_specials"] = (bytes([MIXED, 0xA5]) +
                               op(1, bytes([60, 4] * 5)) +
                               op(1, bytes([60, 13] * 5)) + op(15, cis_args,
                                                               wls_args))
    return seeds


def sincos_seeds(prec):
    """fz_angle(): selector < 64 raw, < 96 special, < 160 near k pi/4,
    < 200 in +-2 pi, < 230 in the whole accepted range, else tiny; then the
    NULL choice byte (% 16: 0 s NULL, 1 c NULL, 2 both, else neither)."""
    seeds = {}
    for name, v in (("zero", 0.0), ("neg_zero", -0.0), ("one", 1.0),
                    ("pi", math.pi), ("two_pi", 2 * math.pi),
                    ("limit", 6.28318548 if prec == 32 else 6.283185307179586),
                    ("past_limit", 4096.0 if prec == 32 else 1048576.0),
                    ("inf", math.inf), ("nan", math.nan)):
        seeds["raw_" + name] = bytes([0]) + raw(prec, v) + bytes([3])
    seeds["near_3pi4"] = bytes([100, 8 + 3]) + u16(300) + bytes([3])
    seeds["uniform"] = bytes([170]) + unit(0.37) + bytes([5])
    seeds["wide"] = bytes([210]) + unit(-0.9) + bytes([7])
    seeds["tiny"] = bytes([240]) + unit(0.7) + bytes([33, 3])
    seeds["null_s"] = bytes([170]) + unit(0.1) + bytes([0])
    seeds["null_c"] = bytes([170]) + unit(0.1) + bytes([1])
    seeds["null_both"] = bytes([170]) + unit(0.1) + bytes([2])
    return seeds


def main():
    targets = {}
    for prec in (32, 64):
        for entry in ("msd_ls", "cis", "msd_wls"):
            targets["%s_f%d" % (entry, prec)] = oneshot_seeds(entry, prec)
        targets["incremental_f%d" % prec] = incremental_seeds(prec)
        targets["sincos_f%d" % prec] = sincos_seeds(prec)
        targets["fde_f%d" % prec] = fde_seeds(prec)
        targets["fde_dir_f%d" % prec] = fde_seeds(prec, dirs=True)
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    total = 0
    for target, seeds in sorted(targets.items()):
        d = os.path.join(OUT, target)
        os.makedirs(d)
        for name, data in sorted(seeds.items()):
            with open(os.path.join(d, "seed_" + name), "wb") as f:
                f.write(data)
            total += 1
    print("make_corpus: %d seeds for %d targets in %s" %
          (total, len(targets), os.path.relpath(OUT)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
