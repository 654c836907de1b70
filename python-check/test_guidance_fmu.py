"""RendezvousGuidance through fmpy (issue 5 acceptance 1).

fmpy.validate_fmu of every built FMU, this one included, is test_validate.py::test_validate_fmu_no_problems (it
globs target/fmu/*.fmu); here: the capability flags, a replay of the harness's record of the closed-loop approach,
FMU state get/set/serialize, and bad inputs.

Reference: the harness's own record of run 0 of `harness campaign approach` (guidance_io.csv: every guidance
input and the commands, one row after initialisation and one after each step; guidance_parameters.json). The
guidance is deterministic, so the FMU replayed alone through fmpy must reproduce every recorded output bit for bit.

Kind: replay -- runs the harness binary (`harness campaign approach`) and replays its record through
fmpy.
"""
from __future__ import annotations

import csv
import json
import pathlib
import subprocess
import time

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard, fmi2Error

from conftest import FMU_DIR, MISSING, REPO_ROOT

GUIDANCE = FMU_DIR / "RendezvousGuidance.fmu"
HARNESS = REPO_ROOT / "target" / "release" / "harness"
BUILD_HARNESS = "run `cargo build --release -p harness` (cargo xtask test does)"

# Recorded outputs (harness/src/campaign/approach.rs GUIDANCE_RECORDED_OUTPUTS), compared exactly.
COMMAND = [f"u.{n}[{k}]" for n in ("a", "alpha", "dv") for k in (1, 2, 3)] + ["u.dv_count", "phase", "status"]
OUTPUTS = COMMAND + ["plan.cost"]
# State test: snapshot after k steps, then N_STATE steps. Windows: the closing's replans at 120 s and 240 s; the
# end of the closing at 3600 s with the handover from the radiometric to the vision estimate and the HP3 hold
# (approach.json: the vision filter starts at 3600 s and is valid to the FAS values after ~300 s); the final
# translation on the vision estimate.
K_STATE, N_STATE = (100, 3550, 4100), 150


def _guidance_fmu() -> pathlib.Path:
    if not GUIDANCE.is_file():
        pytest.fail(f"{GUIDANCE} not found: {MISSING}", pytrace=False)
    return GUIDANCE


class Recording:
    """guidance_io.csv and guidance_parameters.json of run 0."""

    def __init__(self, folder: pathlib.Path):
        self.params = json.loads((folder / "guidance_parameters.json").read_text())
        with open(folder / "guidance_io.csv", newline="") as f:
            reader = csv.reader(f)
            self.header = next(reader)
            rows = [[float(x) for x in r] for r in reader]  # Rust `{:?}` of f64 (round-trips), integers
        self.data = np.array(rows)
        self.t = self.data[:, 0]
        self.col = {n: i for i, n in enumerate(self.header)}
        missing = [n for n in OUTPUTS if n not in self.col]
        assert not missing, f"guidance_io.csv lacks {missing}; has {self.header}"
        self.out = self.data[:, [self.col[n] for n in OUTPUTS]]

    def inputs(self, names: list[str], k: int) -> np.ndarray:
        return self.data[k, [self.col[n] for n in names]]


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Recording:
    """One closed-loop approach run (approach.json: 9000 s of 1 s steps, seven FMUs) with --record, once per module."""
    _guidance_fmu()
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} not found: {BUILD_HARNESS}", pytrace=False)
    tmp = tmp_path_factory.mktemp("approach")
    rec = tmp / "record"
    cmd = [str(HARNESS), "--fmu-dir", str(FMU_DIR), "--runs-dir", str(tmp), "campaign", "approach",
           "--runs", "1", "--threads", "1", "--record", str(rec), "--name", "replay"]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0 or not (rec / "guidance_io.csv").is_file():
        hint = (f" (the harness binary predates `campaign approach`: {BUILD_HARNESS})"
                if "approach" in p.stderr and "unrecognized" in p.stderr else "")
        pytest.fail(f"{' '.join(cmd)} exited {p.returncode} after {wall:.0f} s{hint}\n"
                    f"stdout: {p.stdout[-2000:]}\nstderr: {p.stderr[-2000:]}", pytrace=False)
    print(f"harness campaign approach --runs 1: {wall:.1f} s")
    return Recording(rec)


class Guidance:
    """One RendezvousGuidance instance through fmpy.fmi2.FMU2Slave, initialised from recorded row 0."""

    def __init__(self, tmp: pathlib.Path, name: str, rec: Recording, params: dict | None = None, row0=None):
        path = _guidance_fmu()
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.inputs = [n for n, v in self.vars.items() if v.causality == "input"]
        assert all(self.vars[n].type in ("Real", "Integer", "Boolean") for n in self.inputs)
        assert set(self.inputs) <= set(rec.header), sorted(set(self.inputs) - set(rec.header))
        self.real_in = [i for i, n in enumerate(self.inputs) if self.vars[n].type == "Real"]
        self.int_in = [i for i, n in enumerate(self.inputs) if self.vars[n].type == "Integer"]
        self.bool_in = [i for i, n in enumerate(self.inputs) if self.vars[n].type == "Boolean"]
        self.real_in_vr = self.vr([self.inputs[i] for i in self.real_in])
        self.int_in_vr = self.vr([self.inputs[i] for i in self.int_in])
        self.bool_in_vr = self.vr([self.inputs[i] for i in self.bool_in])
        self.real_out = [n for n in OUTPUTS if self.vars[n].type == "Real"]
        self.int_out = [n for n in OUTPUTS if self.vars[n].type == "Integer"]
        assert len(self.real_out) + len(self.int_out) == len(OUTPUTS)
        pos = {n: i for i, n in enumerate(self.real_out + self.int_out)}
        self.order = [pos[n] for n in OUTPUTS]
        self.rec = rec
        d = tmp / name
        extract(str(path), str(d))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=str(d),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0, stopTime=float(rec.t[-1]))
        self.fmu.enterInitializationMode()
        self.set(rec.params if params is None else params)
        self.set_inputs(rec.inputs(self.inputs, 0) if row0 is None else row0)
        self.fmu.exitInitializationMode()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, values: dict):
        for n, x in values.items():
            v = self.vars[n]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(x)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(x)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(x)])
            else:
                self.fmu.setString([v.valueReference], [str(x)])

    def set_inputs(self, x):
        """All inputs, in `self.inputs` order (integers and booleans recorded as numbers, booleans as 0/1)."""
        self.fmu.setReal(self.real_in_vr, [float(x[i]) for i in self.real_in])
        self.fmu.setInteger(self.int_in_vr, [int(x[i]) for i in self.int_in])
        self.fmu.setBoolean(self.bool_in_vr, [bool(x[i]) for i in self.bool_in])

    def outputs(self) -> np.ndarray:
        r = list(self.fmu.getReal(self.vr(self.real_out)))
        i = [float(c) for c in self.fmu.getInteger(self.vr(self.int_out))]
        return np.array(r + i)[self.order]

    def step(self, k: int, x=None):
        """Recorded row k's inputs (or `x`), then doStep(t_{k-1}, t_k - t_{k-1})."""
        self.set_inputs(self.rec.inputs(self.inputs, k) if x is None else x)
        t0 = float(self.rec.t[k - 1])
        self.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=float(self.rec.t[k]) - t0)

    def run(self, k0: int, k1: int) -> np.ndarray:
        """Rows k0 + 1 .. k1; outputs after each step."""
        out = []
        for k in range(k0 + 1, k1 + 1):
            self.step(k)
            out.append(self.outputs())
        return np.array(out)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _diff(got: np.ndarray, want: np.ndarray, t: np.ndarray) -> str:
    """Per differing column: first time it differs and the largest difference."""
    bad = ~((got == want) | (np.isnan(got) & np.isnan(want)))
    lines = []
    for j in np.flatnonzero(bad.any(axis=0)):
        i = int(np.argmax(bad[:, j]))
        d = np.abs(got[:, j] - want[:, j])
        lines.append(f"{OUTPUTS[j]}: first at t = {t[i]} s ({float(got[i, j])!r} vs {float(want[i, j])!r}), "
                     f"max |diff| {np.nanmax(d):.3e}, {int(bad[:, j].sum())} rows")
    return "\n".join(lines)


def _same(a, b) -> bool:
    return np.array_equal(a, b, equal_nan=True)


def test_capabilities_and_recorded_interface():
    md = read_model_description(str(_guidance_fmu()))
    cs = md.coSimulation
    assert cs.modelIdentifier == "RendezvousGuidance"
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    causality = {v.name: v.causality for v in md.modelVariables}
    assert all(causality.get(n) == "output" for n in OUTPUTS), {n: causality.get(n) for n in OUTPUTS}


def test_replay_through_fmpy_reproduces_the_harness_record(recording, tmp_path):
    rec = recording
    n = len(rec.t)
    # One row after initialisation and one after each 1 s step up to approach.json's stop time.
    stop = json.loads((REPO_ROOT / "harness" / "systems" / "approach.json").read_text())["stop"]
    assert n == int(stop) + 1 and np.array_equal(rec.t, np.arange(n, dtype=float)), (n, rec.t[:3], rec.t[-3:])
    t0 = time.monotonic()
    g = Guidance(tmp_path, "replay", rec)
    got = np.empty_like(rec.out)
    got[0] = g.outputs()
    used_vr = g.vr(["nav.used"])
    used_from = None
    for k in range(1, n):
        g.step(k)
        got[k] = g.outputs()
        if used_from is None and g.fmu.getInteger(used_vr)[0] == 1:
            used_from = rec.t[k]
    g.close()
    print(f"fmpy replay of {n - 1} steps: {time.monotonic() - t0:.1f} s; vision estimate used from t = {used_from} s")
    assert _same(got, rec.out), "replay differs from the harness record:\n" + _diff(got, rec.out, rec.t)
    phase = rec.out[:, OUTPUTS.index("phase")]
    assert {2.0, 3.0} <= set(phase), sorted(set(phase))
    assert np.any(rec.out[:, :3] != 0.0), "no acceleration was commanded"
    assert used_from is not None, "the replay never planned on the vision estimate"


@pytest.mark.parametrize("k0", K_STATE)
def test_fmu_state_get_set_and_serialize_replay_bit_identically(recording, tmp_path, k0):
    rec = recording
    k1 = k0 + N_STATE
    g = Guidance(tmp_path, "a", rec)
    g.run(0, k0)
    state = g.fmu.getFMUstate()
    blob = g.fmu.serializeFMUstate(state)
    first = g.run(k0, k1)
    g.fmu.setFMUstate(state)
    again = g.run(k0, k1)
    g.fmu.freeFMUstate(state)
    g.close()

    fresh = Guidance(tmp_path, "b", rec)  # instantiated and initialised with the same parameters
    s = fresh.fmu.deSerializeFMUstate(blob)
    fresh.fmu.setFMUstate(s)
    third = fresh.run(k0, k1)
    fresh.fmu.freeFMUstate(s)
    fresh.close()

    t = rec.t[k0 + 1:k1 + 1]
    assert _same(first, rec.out[k0 + 1:k1 + 1]), _diff(first, rec.out[k0 + 1:k1 + 1], t)
    assert _same(again, first), "setFMUstate:\n" + _diff(again, first, t)
    assert _same(third, first), "deSerializeFMUstate into a fresh instance:\n" + _diff(third, first, t)
    cost = first[:, OUTPUTS.index("plan.cost")]
    assert len(set(cost)) > 1, "no replan inside the window: the state test would not cover the warm start"


def test_bad_inputs_nan_rejected_and_non_unit_quaternion_discarded(recording, tmp_path):
    """With nav.source = 2 (radiometric always) the guidance computes exactly what the recorded run (nav.source =
    3, which plans on the radiometric inputs until the vision navigation starts at 3600 s) did over its first
    steps. fmi2SetReal rejects a NaN (fmi2Error, nothing stored: the shared FMI layer, fmus/fmi2/src/instance.rs),
    so a non-finite rad.x cannot reach doStep through FMI; the doStep Discard path is exercised with a finite but
    non-unit chaser.q = 0 (the attitude the radiometric state is built from), which the step must discard keeping
    the previous command; setFMUstate to before the step recovers."""
    rec = recording
    params = dict(rec.params)
    params["nav.source"] = 2
    names = [v.name for v in read_model_description(str(_guidance_fmu())).modelVariables if v.causality == "input"]
    g = Guidance(tmp_path, "bad", rec, params=params)
    assert _same(g.outputs(), rec.out[0]), _diff(g.outputs()[None], rec.out[:1], rec.t[:1])
    for k in (1, 2, 3):
        g.step(k)
    before = g.outputs()
    assert _same(before, rec.out[3]), _diff(before[None], rec.out[3:4], rec.t[3:4])
    assert g.fmu.getInteger(g.vr(["nav.used"]))[0] == 2, "nav.source = 2 must plan on the radiometric estimate"

    # NaN: fmi2SetReal returns fmi2Error and stores nothing
    x1 = g.vr(["rad.x[1]"])
    old = g.fmu.getReal(x1)[0]
    with pytest.raises(FMICallException) as ei:
        g.fmu.setReal(x1, [float("nan")])
    assert ei.value.status == fmi2Error, ei.value
    assert g.fmu.getReal(x1)[0] == old

    # finite but unusable attitude: doStep returns fmi2Discard, the outputs keep the previous command
    state = g.fmu.getFMUstate()
    bad = rec.inputs(names, 4).copy()
    for i in range(4):
        bad[names.index(f"chaser.q[{i + 1}]")] = 0.0
    with pytest.raises(FMICallException) as ei:
        g.step(4, bad)
    assert ei.value.status == fmi2Discard, ei.value
    assert ei.value.function == "fmi2DoStep", ei.value
    assert _same(g.outputs(), before), _diff(g.outputs()[None], before[None], rec.t[3:4])

    # back to the state before the discarded step: the step and the next ones are as recorded
    g.fmu.setFMUstate(state)
    g.fmu.freeFMUstate(state)
    out = []
    for k in (4, 5, 6):
        g.step(k)
        out.append(g.outputs())
    g.close()
    assert _same(np.array(out), rec.out[4:7]), _diff(np.array(out), rec.out[4:7], rec.t[4:7])
