"""The navigation campaign meets the issue-4 accuracy under Jacobi through libcosim and through the harness
(issue 11 acceptance 2; paper §5.2.6: after convergence e_ρ < 0.1 m, e_θ < 0.2°).

Runs 0…RUNS−1 of seed 1 of the nav campaign: each run's initialisation (seeds, target attitude, initial estimate
drawn from truth) is written into its .ssv files by `harness ssp write --campaign-run 1:r`, the run is packed as
.ssp and flown over the whole 3800 s in libcosim (libcosimpy, fixed step 1 s, Jacobi). From libcosim's recorded
outputs (the plant's `rel.x`, `rel.dq` and the filter's `est.x`, `est.dq`) this test computes e_ρ = |x − x̂|
(eq. 31) and e_θ = the rotation angle of δq ⊗ δq̂⁻¹ (eq. 32), averages them over the runs at each step and then
over t ≥ 300 s, as `harness campaign nav` summarises a point (harness/src/campaign/stats.rs):

- through libcosim: mean e_ρ < 0.1 m and mean e_θ < 0.2°;
- through the harness: `harness campaign nav --runs RUNS` of the same system under Jacobi gives the same two
  figures (its own metric code, nalgebra) to 1e-9 relative, and so meets the same bounds.

The approach through libcosim: approach.json starts the camera and the vision filter at 3600 s, libcosim has no
per-component start time and refuses a slave added after the start (`add_slave: Precondition violated:
!initialized_`), so libcosim runs the variant where every component starts at 0 (docs/ssp.md §Cross-master checks).
There the vision filter coasts from t = 0 with the target out of the camera's view until HP3; it acquires from the
first stereo frame by its pose fix (fmus/navigation/readme.md §Acquisition and re-acquisition) and stays finite
(`test_libcosim_all_at_0_vision_filter_acquires_and_stays_finite`), and the approach docks there
(`test_libcosim_all_at_0_approach_docks`): the guidance's "markers not seen" check applies once the vision
filter has seen the target. `test_harness_jacobi_approach_docks` checks the
harness with the start times of approach.json.

Kind: independent (libcosim, a second master; metrics computed here with scipy) and replay (harness campaign).
"""
from __future__ import annotations

import json
import subprocess
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fmpy import read_model_description

from conftest import FMU_DIR
from ssp_masters import SYSTEMS, campaign_ssp, harness_bin, libcosim_record, require

RUNS = 10
STOP = 3800.0  # nav.json's stop: 200 m → 10 m at 5 cm/s
AFTER = 300.0

REL = [f"dynamics.rel.{n}[{i}]" for n, k in (("x", 3), ("dq", 4)) for i in range(1, k + 1)]
EST = [c.replace("dynamics.rel.", "navigation.est.") for c in REL]


def nav_errors(record) -> tuple[np.ndarray, np.ndarray]:
    """e_ρ (m) and e_θ (deg) at each recorded step (eqs. 31, 32; quaternions scalar-last, Hamilton)."""
    cols = {name: np.array(record.column(name)) for name in REL + EST}
    x = np.column_stack([cols[f"dynamics.rel.x[{i}]"] for i in (1, 2, 3)])
    x_hat = np.column_stack([cols[f"navigation.est.x[{i}]"] for i in (1, 2, 3)])
    dq = Rotation.from_quat(np.column_stack([cols[f"dynamics.rel.dq[{i}]"] for i in (1, 2, 3, 4)]))
    dq_hat = Rotation.from_quat(np.column_stack([cols[f"navigation.est.dq[{i}]"] for i in (1, 2, 3, 4)]))
    return np.linalg.norm(x - x_hat, axis=1), np.degrees((dq * dq_hat.inv()).magnitude())


def harness_campaign(tmp_path) -> dict:
    """`harness campaign nav --runs RUNS` of nav.json's system under Jacobi: its point summary."""
    subprocess.run([str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "write", "--out", str(tmp_path / "ssd"),
                    str(SYSTEMS / "nav.json")], check=True, stdout=subprocess.DEVNULL)
    ssd = tmp_path / "ssd" / "nav" / "SystemStructure.ssd"
    text = ssd.read_text()
    assert 'algorithm="gauss-seidel"' in text
    ssd.write_text(text.replace('algorithm="gauss-seidel"', 'algorithm="jacobi"'))
    subprocess.run([str(harness_bin()), "campaign", "nav", "--fmu-dir", str(FMU_DIR), "--runs", str(RUNS),
                    "--seed", "1", "--system", str(ssd), "--runs-dir", str(tmp_path / "runs"), "--name", "jacobi"],
                   check=True, stdout=subprocess.DEVNULL)
    summary = json.loads((tmp_path / "runs" / "jacobi" / "summary.json").read_text())
    points = summary["points"] if "points" in summary else [summary]
    assert len(points) == 1
    return points[0]


def test_nav_campaign_accuracy_under_jacobi_through_libcosim_and_the_harness(tmp_path):
    require("libcosimpy.CosimExecution", "pip install -r python-check/requirements.txt")

    start = time.perf_counter()
    e_rho, e_theta = [], []
    for run in range(RUNS):
        system = campaign_ssp("nav", tmp_path, stop=STOP, run=run)
        record = libcosim_record(system, int(STOP), columns=REL + EST)
        rho, theta = nav_errors(record)
        e_rho.append(rho)
        e_theta.append(theta)
    wall = time.perf_counter() - start
    t = np.arange(1, int(STOP) + 1, dtype=float)  # libcosim's rows: after steps 1…STOP
    after = t >= AFTER
    mean_rho = float(np.mean(np.mean(e_rho, axis=0)[after]))
    mean_theta = float(np.mean(np.mean(e_theta, axis=0)[after]))
    print(f"libcosim, {RUNS} runs x {STOP:.0f} s ({wall:.1f} s wall): mean e_rho(t >= {AFTER:.0f} s) "
          f"{mean_rho:.4f} m, mean e_theta {mean_theta:.4f} deg")
    assert mean_rho < 0.1 and mean_theta < 0.2

    ours = harness_campaign(tmp_path)
    print(f"harness campaign nav (Jacobi), {RUNS} runs: mean e_rho {ours['mean_e_rho_after_300s_m']:.4f} m, "
          f"mean e_theta {ours['mean_e_theta_after_300s_deg']:.4f} deg")
    assert ours["runs"] == RUNS
    assert ours["mean_e_rho_after_300s_m"] == pytest.approx(mean_rho, rel=1e-9)
    assert ours["mean_e_theta_after_300s_deg"] == pytest.approx(mean_theta, rel=1e-9)


APPROACH_RUNS = 2


def test_harness_jacobi_approach_docks(tmp_path):
    """`harness campaign approach` of approach.json (camera and vision filter joining at 3600 s) under Jacobi:
    every run docks by the campaign's criteria (harness/src/campaign/approach.rs: docking < 5 cm, < 1 cm/s,
    < 0.5°, |v| ≤ 10 cm/s in the FAS, exchanged angular momentum < 100 N m s, no CAM)."""
    subprocess.run([str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "write", "--out", str(tmp_path / "ssd"),
                    str(SYSTEMS / "approach.json")], check=True, stdout=subprocess.DEVNULL)
    ssd = tmp_path / "ssd" / "approach" / "SystemStructure.ssd"
    text = ssd.read_text()
    assert 'algorithm="gauss-seidel"' in text and 'name="navigation" start="3600.0"' in text
    ssd.write_text(text.replace('algorithm="gauss-seidel"', 'algorithm="jacobi"'))
    subprocess.run([str(harness_bin()), "campaign", "approach", "--fmu-dir", str(FMU_DIR), "--runs",
                    str(APPROACH_RUNS), "--seed", "1", "--system", str(ssd), "--runs-dir", str(tmp_path / "runs"),
                    "--name", "jacobi"], check=True, stdout=subprocess.DEVNULL)
    summary = json.loads((tmp_path / "runs" / "jacobi" / "summary.json").read_text())
    print(f"harness campaign approach (Jacobi): {summary['docked']} of {summary['runs']} runs docked, "
          f"failures {summary['failures']}")
    assert summary["runs"] == APPROACH_RUNS and summary["docked"] == APPROACH_RUNS, summary["failures"]



APPROACH_STOP = 9000  # approach.json's stop
DOCK_COLUMNS = ([f"dynamics.{n}[{i}]" for n, k in (("rel.x", 3), ("rel.xdot", 3), ("rel.dq", 4), ("target.q", 4),
                                                    ("target.w", 3), ("chaser.q", 4), ("chaser.w", 3))
                 for i in range(1, k + 1)]
                + [f"navigation.{n}[{i}]" for n, k in (("est.x", 3), ("est.dq", 4), ("sigma.x", 3), ("sigma.theta", 3))
                   for i in range(1, k + 1)]
                + ["guidance.status", "guidance.phase", "guidance.monitor.check", "navigation.reacq.count",
                   "navigation.valid", "navigation.markers.invalid"])


@pytest.fixture(scope="module")
def all_at_0_approach(tmp_path_factory):
    """Run 0 of seed 1 of the approach, every component starting at 0, flown for 9000 s in libcosim (Jacobi)."""
    require("libcosimpy.CosimExecution", "pip install -r python-check/requirements.txt")
    start = time.perf_counter()
    system = campaign_ssp("approach", tmp_path_factory.mktemp("all-at-0"), stop=float(APPROACH_STOP), run=0)
    record = libcosim_record(system, APPROACH_STOP, columns=DOCK_COLUMNS)
    print(f"libcosim approach, all components at 0, {APPROACH_STOP} steps: {time.perf_counter() - start:.1f} s wall")
    return system, record


def vector(record, row: int, name: str, n: int) -> np.ndarray:
    return np.array([record.column(f"{name}[{i}]")[row] for i in range(1, n + 1)])


def docking_errors(system, record, row: int) -> tuple[float, float, float]:
    """Port-to-port position (m) and velocity (m/s) and the attitude angle (deg) at `row`, as the harness computes
    them (cislunar/src/docking.rs, `Docking::error`: |x + A_C p_C − A_T p_T| and
    |ẋ + A_C(ω_C × p_C) − A_T(ω_T × p_T)|; the rotation angle of rel.dq), with the ports of the guidance's
    parameters (its .ssv, else its start values)."""
    md = read_model_description(str(system.source("guidance")))
    start = {v.name: v.start for v in md.modelVariables}
    start.update(system.parameters("guidance"))
    port = {n: np.array([float(start[f"dock.{n}[{i}]"]) for i in (1, 2, 3)]) for n in ("port_target", "port_chaser")}
    a_t = Rotation.from_quat(vector(record, row, "dynamics.target.q", 4))
    a_c = Rotation.from_quat(vector(record, row, "dynamics.chaser.q", 4))
    w_t, w_c = vector(record, row, "dynamics.target.w", 3), vector(record, row, "dynamics.chaser.w", 3)
    x, xdot = vector(record, row, "dynamics.rel.x", 3), vector(record, row, "dynamics.rel.xdot", 3)
    pos = x + a_c.apply(port["port_chaser"]) - a_t.apply(port["port_target"])
    vel = xdot + a_c.apply(np.cross(w_c, port["port_chaser"])) - a_t.apply(np.cross(w_t, port["port_target"]))
    att = np.degrees(Rotation.from_quat(vector(record, row, "dynamics.rel.dq", 4)).magnitude())
    return float(np.linalg.norm(pos)), float(np.linalg.norm(vel)), float(att)


def test_libcosim_all_at_0_vision_filter_acquires_and_stays_finite(all_at_0_approach):
    """The failure this variant had (docs/ssp.md): the vision filter, running from t = 0 with the target out of
    the camera's view, gated every marker once they appeared, its covariance overflowed and it returned NaN and
    fmi2Discard at 4658 s. Now (fmus/navigation/readme.md §Acquisition and re-acquisition): libcosim completes all
    9000 steps (`libcosim_record` asserts each step), the estimate and its σ are finite at every step, the filter
    acquired from the measurement (reacq.count ≥ 1, first while the target came into view), its `valid` turns
    true, and over the last 1000 s its position error against the plant's truth is below 0.5 m (eq. 31)."""
    _, record = all_at_0_approach
    cols = {n: np.array(record.column(n), dtype=float) for n in DOCK_COLUMNS}
    est = [n for n in DOCK_COLUMNS if n.startswith("navigation.") and "[" in n]
    assert all(np.isfinite(cols[n]).all() for n in est), "a non-finite estimate or sigma"
    reacq = cols["navigation.reacq.count"]
    first = int(np.argmax(reacq >= 1))
    assert reacq[-1] >= 1 and cols["navigation.markers.invalid"][first] < 25
    assert cols["navigation.valid"].any()
    e_rho = np.linalg.norm(np.column_stack([cols[f"dynamics.rel.x[{i}]"] - cols[f"navigation.est.x[{i}]"]
                                            for i in (1, 2, 3)]), axis=1)
    t = np.array([r[0] for r in record.rows])
    print(f"first fix at {t[first]:.0f} s, {reacq[-1]:.0f} fixes, first valid at "
          f"{t[int(np.argmax(cols['navigation.valid'] > 0))]:.0f} s, max e_rho over the last 1000 s "
          f"{e_rho[t > APPROACH_STOP - 1000].max():.3f} m")
    assert e_rho[t > APPROACH_STOP - 1000].max() < 0.5


def test_libcosim_all_at_0_approach_docks(all_at_0_approach):
    """Issue 11 acceptance 2 for the approach through libcosim (Jacobi, every component starting at 0): the guidance
    reports contact (status 3) and the docking errors at that step meet the campaign's criteria
    (harness/src/campaign/approach.rs: < 5 cm, < 1 cm/s, < 0.5°)."""
    system, record = all_at_0_approach
    status = record.column("guidance.status")
    contact = next((k for k, s in enumerate(status) if s == 3), None)
    phases, checks = (sorted(set(record.column(f"guidance.{n}"))) for n in ("phase", "monitor.check"))
    print(f"contact at {None if contact is None else record.rows[contact][0]} s, phases {phases}, monitor checks "
          f"{checks}")
    assert contact is not None, f"no contact: last status {status[-1]}, phase {record.column('guidance.phase')[-1]}"
    pos, vel, att = docking_errors(system, record, contact)
    print(f"docking errors: {pos * 1e3:.2f} mm, {vel * 1e3:.3f} mm/s, {att:.4f} deg")
    assert pos < 0.05 and vel < 0.01 and att < 0.5
