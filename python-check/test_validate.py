"""1. Static checks of every built FMU (fmpy.validate_fmu, archive layout, interface).

References: the FMI 2.0 XSD/rules as implemented by fmpy.validate_fmu; the
interface table of fmus/dynamics/readme.md; the de421 legacy arrays for the bundled
SPK excerpt.

Kind: independent (only the .fmu archives, fmpy and lxml).
"""
from __future__ import annotations

import math
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from reference import dynamics as D
from reference import ephem as E

BSP = "resources/de421_2026_2036.bsp"


def test_validate_fmu_no_problems(fmu_paths):
    bad = {}
    for p in fmu_paths:
        problems = validate_fmu(str(p))
        if problems:
            bad[p.name] = problems
    assert not bad, f"fmpy.validate_fmu problems: {bad}"


def test_archive_layout(fmu_paths, dynamics_fmu):
    for p in fmu_paths:
        md = read_model_description(str(p))
        assert md.fmiVersion == "2.0", p.name
        assert md.coSimulation is not None, f"{p.name}: no CoSimulation element"
        ident = md.coSimulation.modelIdentifier
        with zipfile.ZipFile(p) as z:
            names = set(z.namelist())
        assert "modelDescription.xml" in names, p.name
        assert f"binaries/linux64/{ident}.so" in names, (p.name, sorted(names))
        if p == dynamics_fmu:
            assert ident == "CislunarDynamics"
            assert BSP in names, (p.name, sorted(names))


def test_dynamics_capabilities(dynamics_md):
    cs = dynamics_md.coSimulation
    assert cs.canGetAndSetFMUstate, "canGetAndSetFMUstate must be true (test_state.py)"
    assert cs.canSerializeFMUstate, "canSerializeFMUstate must be true (test_state.py)"
    assert cs.canHandleVariableCommunicationStepSize


# ------------------------------------------------------------------------------------
# interface vs readme
# ------------------------------------------------------------------------------------
def _vec_names(prefix, n):
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


README_INPUTS = []
for _sc in ("chaser", "target"):
    README_INPUTS += _vec_names(f"{_sc}.u.a", 3) + _vec_names(f"{_sc}.u.alpha", 3) \
        + _vec_names(f"{_sc}.u.dv", 3) + [f"{_sc}.u.dv_count"]

README_OUTPUTS = []
for _sc in ("target", "chaser"):
    README_OUTPUTS += _vec_names(f"{_sc}.r", 3) + _vec_names(f"{_sc}.v", 3) \
        + _vec_names(f"{_sc}.q", 4) + _vec_names(f"{_sc}.w", 3) \
        + [f"{_sc}.dv_total", f"{_sc}.shadow"]
README_OUTPUTS += _vec_names("rel.x", 3) + _vec_names("rel.xdot", 3) \
    + _vec_names("rel.x_lvlh", 3) + _vec_names("rel.v_lvlh", 3) + _vec_names("rel.dq", 4) \
    + _vec_names("rel.dw", 3) + ["rel.range", "rel.range_rate"] \
    + _vec_names("chaser.h_ctrl", 3) + ["chaser.h_ctrl_total"] \
    + _vec_names("earth.r", 3) + _vec_names("sun.r", 3)

README_TYPES = {"model": "Integer", "target.orbit": "Integer", "chaser.init_frame": "Integer",
                "chaser.att_init": "Integer", "ephemeris_file": "String",
                "chaser.u.dv_count": "Integer", "target.u.dv_count": "Integer"}


def test_interface_matches_readme(dynamics_md):
    """Every readme parameter/input/output exists with the readme's causality,
    type and default (parameters)."""
    vars_ = {v.name: v for v in dynamics_md.modelVariables}
    errors = []
    params = dict(D.READ_ME_DEFAULTS)
    params["ephemeris_file"] = ""
    for name, default in params.items():
        v = vars_.get(name)
        if v is None:
            errors.append(f"missing parameter {name}")
            continue
        if v.causality != "parameter":
            errors.append(f"{name}: causality {v.causality}")
        want = README_TYPES.get(name, "Boolean" if name.startswith("enable.") else "Real")
        if v.type != want:
            errors.append(f"{name}: type {v.type}, readme implies {want}")
        s = v.start
        if want == "Real":
            ok = s is not None and float(s) == float(default)
        elif want == "Integer":
            ok = s is not None and int(s) == int(default)
        elif want == "Boolean":
            ok = s is not None and (str(s).lower() in ("true", "1")) == bool(default)
        else:
            ok = (s or "") == default
        if not ok:
            errors.append(f"{name}: start {s!r}, readme default {default!r}")
    for name in README_INPUTS:
        v = vars_.get(name)
        if v is None or v.causality != "input":
            errors.append(f"input {name}: {None if v is None else v.causality}")
    for name in README_OUTPUTS:
        v = vars_.get(name)
        if v is None or v.causality != "output":
            errors.append(f"output {name}: {None if v is None else v.causality}")
    assert not errors, "\n".join(errors)


def test_readme_constants_are_de421():
    """The readme's GMs agree with the de421 header constants (reference self-check)."""
    gm = E.de421_gms_m3s2()
    for key, val in (("E", D.MU_E), ("M", D.MU_M), ("S", D.MU_S)):
        assert math.isclose(gm[key], val, rel_tol=1e-12), (key, gm[key], val)  # readme rounds to 13 digits


def test_bundled_spk_matches_de421_legacy(dynamics_fmu):
    """The SPK excerpt inside the FMU equals the de421 legacy arrays over
    2026-01-01 .. 2036-01-01 (Earth and Sun relative to the Moon, < 0.1 mm)."""
    from jplephem.spk import SPK

    with tempfile.TemporaryDirectory() as d:
        with zipfile.ZipFile(dynamics_fmu) as z:
            path = z.extract(BSP, d)
        kernel = SPK.open(path)
        try:
            segs = {(s.center, s.target): s for s in kernel.segments}
            for key in ((0, 3), (0, 10), (3, 301), (3, 399)):
                assert key in segs, f"segment {key} missing; have {sorted(segs)}"
                s = segs[key]
                assert s.frame == 1 and s.data_type == 2, (key, s.frame, s.data_type)
            t_lo = E.tdb_seconds_past_j2000(2026, 1, 1)
            t_hi = E.tdb_seconds_past_j2000(2036, 1, 1)
            for s in segs.values():
                assert s.start_second <= t_lo and s.end_second >= t_hi, (s, t_lo, t_hi)
            L = E.legacy()
            rng = np.random.default_rng(421)
            # quarter-day grid: jd exactly representable, so jplephem's day-based
            # time arithmetic is exact and the comparison tests coefficients only
            n_q = int((t_hi - t_lo) / 21600)
            worst_e = worst_s = 0.0
            for k in rng.integers(0, n_q + 1, 300):
                et = t_lo + 21600.0 * int(k)
                jd = E.J2000_JD + et / E.DAY
                emb = segs[(0, 3)].compute(jd)
                sun = segs[(0, 10)].compute(jd)
                moon = segs[(3, 301)].compute(jd)
                earth = segs[(3, 399)].compute(jd)
                r_e = (earth - moon) * 1e3
                r_s = (sun - emb - moon) * 1e3
                ref_e, ref_s = L.earth_sun_rel_moon(et)
                worst_e = max(worst_e, np.abs(r_e - ref_e).max())
                worst_s = max(worst_s, np.abs(r_s - ref_s).max())
            assert worst_e < 1e-4 and worst_s < 1e-4, (worst_e, worst_s)
        finally:
            kernel.close()
