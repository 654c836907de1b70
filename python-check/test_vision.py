"""StereoCamera and VisionNavigation through fmpy (issue 4 acceptance 1-2).

References: an independent numpy pinhole projection (eqs. 26-30 with rho = q_C^-1 (q_T P - x), quaternions
converted to matrices here, not by project code); the harness campaign's own record of the navigation FMU's
inputs and estimates (the FMU replayed through fmpy must reproduce it bit for bit).

Kind: mixed -- the camera projection and FMU-state tests are independent; the navigation replay test runs
the harness binary (`harness campaign nav`) and replays its record.
"""
from __future__ import annotations

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, MISSING, REPO_ROOT

CAMERA = FMU_DIR / "StereoCamera.fmu"
NAV = FMU_DIR / "VisionNavigation.fmu"
HARNESS = REPO_ROOT / "target" / "release" / "harness"


def _fmu(path):
    if not path.is_file():
        pytest.fail(f"{path} not found: {MISSING}", pytrace=False)
    return path


class Slave:
    """A thin fmpy FMU2Slave with access by variable name."""

    def __init__(self, path: pathlib.Path, tmp: pathlib.Path, name: str):
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        d = tmp / name
        extract(str(path), str(d))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=str(d),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, values: dict):
        by_type = {}
        for n, x in values.items():
            by_type.setdefault(self.vars[n].type, []).append((self.vars[n].valueReference, x))
        for ty, items in by_type.items():
            vrs = [i[0] for i in items]
            xs = [i[1] for i in items]
            if ty == "Real":
                self.fmu.setReal(vrs, [float(x) for x in xs])
            elif ty == "Integer":
                self.fmu.setInteger(vrs, [int(x) for x in xs])
            elif ty == "Boolean":
                self.fmu.setBoolean(vrs, [bool(int(x)) if not isinstance(x, bool) else x for x in xs])
            else:
                self.fmu.setString(vrs, [str(x) for x in xs])

    def real(self, names):
        return np.array(self.fmu.getReal(self.vr(names)))

    def boolean(self, names):
        return np.array(self.fmu.getBoolean(self.vr(names)), dtype=bool)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def quat_to_matrix(q):
    """Hamilton rotation matrix of a scalar-last unit quaternion [x, y, z, w] (v_I = R v_B)."""
    x, y, z, w = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def project(P, x, q_c, q_t, f_px=0.03 / 5.5e-6, c=1024.0, b=1.0, size=2048.0):
    """Numpy eqs. 26-29 in pixels; returns (pixels (n, 4), valid (n,))."""
    rho = (quat_to_matrix(q_c).T @ (quat_to_matrix(q_t) @ P.T - x[:, None])).T
    X, Y, Z = rho[:, 0], rho[:, 1], rho[:, 2]
    z = np.column_stack([c + f_px * X / Z, c + f_px * Y / Z, c + f_px * (X + b) / Z, c + f_px * Y / Z])
    valid = (Z > 0) & np.all((z >= 0) & (z <= size), axis=1)
    return z, valid


PIX = ["uL", "vL", "uR", "vR"]


def test_both_vision_fmus_validate():
    for p in (_fmu(CAMERA), _fmu(NAV)):
        assert validate_fmu(str(p)) == [], p.name
        cs = read_model_description(str(p)).coSimulation
        assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate, p.name


@pytest.mark.parametrize("marker_source", ["random", "file"])
def test_camera_matches_numpy_projection_without_noise(tmp_path, marker_source):
    rng = np.random.default_rng(4)
    n = 30
    cam = Slave(_fmu(CAMERA), tmp_path, "cam")
    params = {"sigma_pix": 0.0, "markers.count": n}
    if marker_source == "file":
        P_file = rng.uniform([-1.2, -2, -1.2], [1.2, 2, 1.2], size=(n, 3))
        f = tmp_path / "markers.txt"
        f.write_text("# x y z\n" + "\n".join(" ".join(repr(float(c)) for c in p) for p in P_file) + "\n")
        params["markers.file"] = str(f)
    cam.set(params)

    def random_state():
        q_c = rng.normal(size=4)
        q_t = rng.normal(size=4)
        q_c /= np.linalg.norm(q_c)
        q_t /= np.linalg.norm(q_t)
        los = np.array([rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(8, 200)])
        x = -quat_to_matrix(q_c) @ los
        return x, q_c, q_t

    def inputs(x, q_c, q_t):
        d = {f"rel.x[{k + 1}]": x[k] for k in range(3)}
        d.update({f"chaser.q[{k + 1}]": q_c[k] for k in range(4)})
        d.update({f"target.q[{k + 1}]": q_t[k] for k in range(4)})
        return d

    state = random_state()
    cam.set(inputs(*state))
    cam.fmu.exitInitializationMode()
    P = np.array([cam.real([f"marker[{i}].P[{k}]" for k in (1, 2, 3)]) for i in range(1, n + 1)])
    if marker_source == "file":
        assert np.array_equal(P, P_file)
    else:
        assert np.all(P >= [-1.2, -2, -1.2]) and np.all(P <= [1.2, 2, 1.2])
    worst, seen, invalid = 0.0, 0, 0
    for k in range(60):
        if k > 0:
            state = random_state()
            cam.set(inputs(*state))
            cam.fmu.doStep(currentCommunicationPoint=float(k - 1), communicationStepSize=1.0)
        z_np, valid_np = project(P, *state)
        names = [f"meas[{i}].{c}" for i in range(1, n + 1) for c in PIX]
        z = cam.real(names).reshape(n, 4)
        valid = cam.boolean([f"meas[{i}].valid" for i in range(1, n + 1)])
        assert np.array_equal(valid, valid_np), k
        if valid.any():
            worst = max(worst, float(np.max(np.abs(z[valid] - z_np[valid]))))
        assert np.all(z[~valid] == -1.0), z[~valid]
        seen += int(valid.sum())
        invalid += int((~valid).sum())
    cam.close()
    assert worst < 1e-9, f"max |FMU - numpy| = {worst} px"
    assert seen > 0.5 * 60 * n and invalid > 0, (seen, invalid)


def test_navigation_replay_through_fmpy_reproduces_the_harness_estimate(tmp_path):
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} not found: run `cargo build --release -p harness` (cargo xtask test does)", pytrace=False)
    rec = tmp_path / "record"
    subprocess.run([str(HARNESS), "--fmu-dir", str(FMU_DIR), "--runs-dir", str(tmp_path), "campaign", "nav",
                    "--runs", "2", "--duration", "120", "--record", str(rec), "--name", "replay"],
                   check=True, capture_output=True, text=True)
    params = json.loads((rec / "navigation_parameters.json").read_text())
    with open(rec / "navigation_io.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 121
    nav = Slave(_fmu(NAV), tmp_path, "nav")
    inputs = [n for n, v in nav.vars.items() if v.causality == "input"]
    outputs = [n for n in rows[0] if n != "time" and nav.vars[n].causality == "output"]
    assert len(outputs) == 13
    nav.set(params)

    def row_inputs(r):
        return {n: (int(r[n]) if nav.vars[n].type == "Boolean" else float(r[n])) for n in inputs}

    nav.set(row_inputs(rows[0]))
    nav.fmu.exitInitializationMode()
    used = 0
    for k in range(1, len(rows)):
        nav.set(row_inputs(rows[k]))
        t0 = float(rows[k - 1]["time"])
        nav.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=float(rows[k]["time"]) - t0)
        got = nav.real(outputs)
        want = np.array([float(rows[k][n]) for n in outputs])
        assert np.array_equal(got, want), (k, got - want)
        used += int(nav.fmu.getInteger(nav.vr(["markers.used"]))[0])
    nav.close()
    assert used > 100 * 20, f"the replay used only {used} markers"


@pytest.mark.parametrize("which", ["camera", "navigation"])
def test_fmu_state_get_set_and_serialize_replay_bit_identically(tmp_path, which):
    path = _fmu(CAMERA if which == "camera" else NAV)
    s = Slave(path, tmp_path, which)
    if which == "camera":
        s.set({"rel.x[3]": -60.0, "sigma_pix": 1.0})
        watch = [f"meas[{i}].{c}" for i in range(1, 26) for c in PIX]
    else:
        watch = ["est.x[1]", "est.x[3]", "est.dq[1]", "sigma.x[3]"]
    s.fmu.exitInitializationMode()
    for k in range(3):
        s.fmu.doStep(currentCommunicationPoint=float(k), communicationStepSize=1.0)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)

    def run():
        out = []
        for k in range(3, 8):
            s.fmu.doStep(currentCommunicationPoint=float(k), communicationStepSize=1.0)
            out.append(s.real(watch))
        return np.array(out)

    first = run()
    s.fmu.setFMUstate(state)
    again = run()
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(blob))
    third = run()
    s.fmu.freeFMUstate(state)
    s.close()
    assert np.array_equal(first, again) and np.array_equal(first, third)
    if which == "camera":
        assert not np.array_equal(first[0], first[1]), "the noise changes from step to step"
