"""2. fmpy.simulate_fmu runs: jittered communication steps, finite outputs, OK status,
and agreement of runs with different output intervals with the FER4BP reference.

Reference: reference.dynamics.propagate_translation (see test_fer4bp_reference.py),
started from the FMU's t = 0 state.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import re

import numpy as np

from fmucheck import simulate, vec
from reference import dynamics as D

STOP = 3600.0
TOL_POS_M = 0.1


def _run(dynamics_dir, interval, log=None):
    kw = {}
    if log is not None:
        kw["fmi_call_logger"] = log.append
    return simulate(dynamics_dir, STOP, interval, **kw)


def test_simulate_jittered_steps_all_ok(dynamics_dir):
    """output_interval 0.1 s: fmpy computes t_{n+1} = (n+1)*0.1 so the step sizes are
    jittered (0.1, 0.10000000000000003, 0.09999999999999998 ...); 36 000 steps."""
    log: list[str] = []
    res = _run(dynamics_dir, 0.1, log)
    t = res["time"]
    assert np.isclose(t[-1], STOP, rtol=0, atol=1e-9), f"stopped at {t[-1]}"
    assert len(t) == 36001, len(t)
    bad = [n for n in res.dtype.names if not np.all(np.isfinite(res[n]))]
    assert not bad, f"non-finite outputs: {bad}"
    steps = [m for m in log if m.startswith("fmi2DoStep(")]
    assert len(steps) == 36000, len(steps)
    not_ok = [m for m in steps if not m.endswith("-> OK")]
    assert not not_ok, f"{len(not_ok)} doStep calls not OK, first: {not_ok[0]}"
    sizes = sorted({float(re.search(r"communicationStepSize=([^,)]+)", m).group(1)) for m in steps})
    assert len(sizes) > 1, "expected jittered step sizes"  # docs/fmi.md §Time and stop time
    status = re.compile(r" -> (OK|WARNING|DISCARD|ERROR|FATAL|PENDING|-?\d+)$")
    statuses = [m for m in log if status.search(m)]
    assert len(statuses) > 36000
    others = [m for m in statuses if not m.endswith("-> OK")]
    assert not others, others[:3]


def test_output_intervals_agree_with_reference(dynamics_dir):
    """Two runs (0.1*36 s and 10 s intervals): at the common times (every 90 s) both
    agree with the reference propagated from the t = 0 state to < 0.1 m."""
    ra = _run(dynamics_dir, 0.1 * 36)
    rb = _run(dynamics_dir, 10.0)
    ta, tb = np.asarray(ra["time"]), np.asarray(rb["time"])
    common = np.arange(0.0, STOP + 1, 90.0)
    ia = [int(np.argmin(np.abs(ta - c))) for c in common]
    ib = [int(np.argmin(np.abs(tb - c))) for c in common]
    assert np.allclose(ta[ia], common, atol=1e-9) and np.allclose(tb[ib], common, atol=1e-9)
    cfg = D.config_from_params({})
    msgs = []
    ok = True
    for p in ("target", "chaser"):
        sc = D.spacecraft_from_params(p, {})
        r_a, r_b = vec(ra, f"{p}.r", 3)[ia], vec(rb, f"{p}.r", 3)[ib]
        v_a = vec(ra, f"{p}.v", 3)[ia]
        assert np.array_equal(r_a[0], r_b[0]), "t = 0 states differ between runs"
        _, r_ref, _ = D.propagate_translation(r_a[0], v_a[0], common, sc, cfg)
        da = np.linalg.norm(r_a - r_ref, axis=1).max()
        db = np.linalg.norm(r_b - r_ref, axis=1).max()
        dab = np.linalg.norm(r_a - r_b, axis=1).max()
        msgs.append(f"{p}: |run3.6 - ref| = {da:.3e} m, |run10 - ref| = {db:.3e} m, "
                    f"|run3.6 - run10| = {dab:.3e} m")
        ok &= da < TOL_POS_M and db < TOL_POS_M
    print("; ".join(msgs))
    assert ok, "; ".join(msgs)
