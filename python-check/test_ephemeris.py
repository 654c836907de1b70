"""3. The FMU's `earth.r`/`sun.r` outputs vs jplephem on the de421 legacy arrays.

Reference: jplephem.ephem.Ephemeris(de421).position(name, tdb, tdb2) with a two-part
Julian date (Earth = -moon; Sun = sun - earthmoon - moon*EMRAT/(1+EMRAT)).  On the
6-hour output grid the Julian date is exactly representable, so jplephem's day-based
time arithmetic is exact there; the second-based evaluator used by the dynamics
reference (reference.ephem.LegacyDE421) is checked against it at the same points.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import numpy as np
import pytest

from fmucheck import simulate, vec
from reference import ephem as E

OUT = [f"earth.r[{i}]" for i in (1, 2, 3)] + [f"sun.r[{i}]" for i in (1, 2, 3)]
TOL_M = 1e-3

CASES = {
    "default-2027-01-01": None,  # readme default epoch 852 033 600 s
    "2031-06-15": E.tdb_seconds_past_j2000(2031, 6, 15),
}


@pytest.mark.parametrize("case", list(CASES))
def test_earth_sun_positions(dynamics_dir, case):
    epoch = CASES[case]
    sv = {} if epoch is None else {"epoch": epoch}
    epoch_used = 852033600.0 if epoch is None else epoch
    res = simulate(dynamics_dir, 10 * 86400.0, 6 * 3600.0, start_values=sv, output=OUT)
    t = res["time"]
    assert len(t) == 41 and np.isclose(t[-1], 864000.0), t[-3:]
    r_e = vec(res, "earth.r", 3)
    r_s = vec(res, "sun.r", 3)
    L = E.legacy()
    err_e = []
    err_s = []
    for k, tk in enumerate(t):
        ref_e, ref_s = E.jpl_earth_sun_rel_moon(epoch_used, float(tk))
        # reference self-check: second-based evaluator == jplephem on this grid
        my_e, my_s = L.earth_sun_rel_moon(epoch_used, float(tk))
        assert np.abs(my_e - ref_e).max() < 1e-6 and np.abs(my_s - ref_s).max() < 1e-4
        err_e.append(np.linalg.norm(r_e[k] - ref_e))
        err_s.append(np.linalg.norm(r_s[k] - ref_s))
    err_e = np.array(err_e)
    err_s = np.array(err_s)
    msg = (f"{case}: max |earth.r - jplephem| = {err_e.max():.3e} m "
           f"(at t={t[err_e.argmax()]:.0f} s), max |sun.r - jplephem| = {err_s.max():.3e} m "
           f"(at t={t[err_s.argmax()]:.0f} s)")
    print(msg)
    assert err_e.max() < TOL_M and err_s.max() < TOL_M, msg
    # sanity of the reference itself: Earth-Moon ~ 3.6e8..4.1e8 m, Sun ~ 1 AU
    assert np.all((np.linalg.norm(r_e, axis=1) > 3.5e8) & (np.linalg.norm(r_e, axis=1) < 4.1e8))
    assert np.all(np.abs(np.linalg.norm(r_s, axis=1) / 1.495978707e11 - 1) < 0.03)
