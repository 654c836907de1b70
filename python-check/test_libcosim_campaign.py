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

The approach does not dock through libcosim, for a reason of libcosim's (docs/ssp.md §Cross-master checks):
approach.json starts the camera and the vision filter at 3600 s, libcosim has no per-component start time and
refuses a slave added after the start (`add_slave: Precondition violated: !initialized_`), and in the variant
where every component starts at 0 the vision filter gates every marker from HP3 on and returns fmi2Discard (NaN
estimate) at 4658 s, in the harness too. `test_harness_jacobi_approach_docks` checks the harness half.

Kind: independent (libcosim, a second master; metrics computed here with scipy) and replay (harness campaign).
"""
from __future__ import annotations

import json
import subprocess
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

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
