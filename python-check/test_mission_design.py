"""Issue 3 (mission design): the harness's NRHO correction and FER4BP transition vs
independent scipy references (reference.design; no Rust code is imported).

The Rust results come from the files written by
``harness design nrho --name <x> --runs-dir <tmp> --revs 6``:
``summary.json`` (corrected CR3BP orbit) and ``nodes.csv`` (patch-point epochs and
MCI states, printed at round-trip precision).  The binary is
``<repo>/target/release/harness`` (built by ``cargo xtask test``), or ``$HARNESS_BIN``.

1. CR3BP 9:2 NRHO: the symmetric single-shooting corrector is re-implemented in
   scipy (STM from the variational equations, crossing-time variation), started from
   the docs/constants.md §NRHO state rounded to 2 decimals, with z0 fixed at the harness's final
   z0.  Period agreement < 1e-9 relative; x0, vy0 and Jacobi constant too.
2. FER4BP: every transition arc (patch point i -> i + 1) is propagated with DOP853 in
   the Moon-centred J2000 point-mass model (Earth + Sun with indirect terms, DE421 legacy
   arrays); each end state must match the next patch point to < 1 m (and < 1 mm/s).
   Discrimination: without the Sun every arc ends far (> 100 m) from its patch point, so
   the bound can see the model.

Kind: replay -- runs the harness binary and checks the files it writes against
independent scipy references.
"""
from __future__ import annotations

import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

from reference import cr3bp
from reference import design as R

REPO = pathlib.Path(__file__).resolve().parent.parent
HARNESS = pathlib.Path(os.environ.get("HARNESS_BIN", REPO / "target" / "release" / "harness"))


@pytest.fixture(scope="module")
def nrho_run(tmp_path_factory):
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} not found: run `cargo build --release -p harness` "
                    "(or `cargo xtask test`)", pytrace=False)
    runs = tmp_path_factory.mktemp("design_runs")
    p = subprocess.run([str(HARNESS), "design", "nrho", "--name", "pycheck", "--runs-dir",
                        str(runs), "--revs", "6"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr + p.stdout
    d = runs / "pycheck"
    summary = json.loads((d / "summary.json").read_text())
    with open(d / "nodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    nodes = [(float(r["et_tdb_s"]),
              np.array([float(r[k]) for k in ("x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps")]))
             for r in rows]
    return summary, nodes


def test_nrho_9_2_correction(nrho_run):
    summary, _ = nrho_run
    rs = summary["cr3bp"]
    seed = [round(v, 2) for v in (cr3bp.NRHO_9_2[0], cr3bp.NRHO_9_2[4])]
    ref = R.correct_symmetric(seed[0], rs["z0"], seed[1])
    # independent periodicity check of the reference: a full period returns to the start
    s0 = np.array([ref["x0"], 0.0, ref["z0"], 0.0, ref["vy0"], 0.0])
    back = cr3bp.propagate_synodic(s0, [0.0, ref["period"] * cr3bp.TU])[-1]
    rel = abs(ref["period"] - rs["period"]) / rs["period"]
    msg = (f"period: harness {rs['period']!r}, scipy {ref['period']!r} (rel {rel:.2e}); "
           f"x0 {rs['x0']!r} vs {ref['x0']!r}; vy0 {rs['vy0']!r} vs {ref['vy0']!r}; "
           f"Jacobi {rs['jacobi']!r} vs {R.jacobi(s0)!r}; scipy iterations {ref['iterations']}, "
           f"residual {ref['residual']:.1e}; one-period return |ds| = {np.abs(back - s0).max():.1e}")
    print(msg)
    assert np.abs(back - s0).max() < 1e-8, msg
    assert rel < 1e-9, msg
    assert abs(ref["x0"] - rs["x0"]) < 1e-9 and abs(ref["vy0"] - rs["vy0"]) < 1e-9, msg
    assert abs(R.jacobi(s0) - rs["jacobi"]) < 1e-9, msg
    # the harness continued to the 9:2 resonance (2/9 synodic month, docs/constants.md §CR3BP)
    assert abs(rs["period_days"] - 2.0 / 9.0 * 29.530588853) < 1e-5, msg


def test_fer4bp_transition_every_arc(nrho_run):
    """Every arc of the transition (patch point i -> i + 1, i = 0 .. n-2), not only the first."""
    summary, nodes = nrho_run
    assert len(nodes) == summary["patch_points"] >= 37
    lines, worst_dr, worst_dv, min_ns = [], 0.0, 0.0, np.inf
    for i in range(len(nodes) - 1):
        (et0, x0), (et1, x1) = nodes[i], nodes[i + 1]
        assert et1 > et0
        end = R.propagate_fer4bp(x0, et0, et1)
        dr = np.linalg.norm(end[:3] - x1[:3])
        dv = np.linalg.norm(end[3:] - x1[3:])
        no_sun = R.propagate_fer4bp(x0, et0, et1, sun=False)
        dr_ns = np.linalg.norm(no_sun[:3] - x1[:3])
        worst_dr, worst_dv, min_ns = max(worst_dr, dr), max(worst_dv, dv), min(min_ns, dr_ns)
        lines.append(f"arc {i:2d}->{i + 1:2d} ({(et1 - et0) / 86400:.3f} d, |r0| {np.linalg.norm(x0[:3]) / 1e3:9.1f} km):"
                     f" |dr| = {dr:.3e} m, |dv| = {dv:.3e} m/s; without the Sun |dr| = {dr_ns:.3e} m")
    msg = "\n".join(lines) + f"\nworst |dr| {worst_dr:.3e} m, |dv| {worst_dv:.3e} m/s; min no-Sun miss {min_ns:.3e} m"
    print("\n" + msg)
    assert worst_dr < 1.0 and worst_dv < 1e-3, msg
    # discrimination on every arc: the model without the Sun misses each patch point by >> the bound
    assert min_ns > 100.0, msg
    # the first node is a genuine NRHO apolune-side state (~70 000 km from the Moon)
    assert 5e7 < np.linalg.norm(nodes[0][1][:3]) < 8e7, msg
