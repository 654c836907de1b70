"""FaultInjection through fmpy (issue 12, acceptance 1): fmpy.validate_fmu, fmpy.simulate_fmu with a scheduled
fault, exact pass-through with no fault scheduled, FMU state get/set/serialize replay.

Reference: the FMU's own inputs (a pass-through must return them bit for bit), the fault definitions of
fmus/faults/readme.md computed here by hand, and the FMU itself (a replay must reproduce its outputs bit for bit).

Kind: independent (only the .fmu through fmpy).
"""
from __future__ import annotations

import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, MISSING

FAULTS_FMU = FMU_DIR / "FaultInjection.fmu"
H = 1.0
STEPS = 60


@pytest.fixture(scope="module")
def faults_dir():
    if not FAULTS_FMU.is_file():
        pytest.fail(f"{FAULTS_FMU} not found: {MISSING}", pytrace=False)
    d = tempfile.mkdtemp(prefix="faults_fmu_")
    extract(str(FAULTS_FMU), d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def md(faults_dir):
    return read_model_description(faults_dir)


class Instance:
    def __init__(self, faults_dir, md, name, params=None):
        self.vars = {v.name: v for v in md.modelVariables}
        self.inputs = [v for v in md.modelVariables if v.causality == "input"]
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=faults_dir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for k, v in (params or {}).items():
            self.set(k, v)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def set(self, name, value):
        v = self.vars[name]
        {"Real": lambda: self.fmu.setReal([v.valueReference], [float(value)]),
         "Integer": lambda: self.fmu.setInteger([v.valueReference], [int(value)]),
         "Boolean": lambda: self.fmu.setBoolean([v.valueReference], [bool(value)])}[v.type]()

    def get(self, names, ty):
        vrs = [self.vars[n].valueReference for n in names]
        return {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger, "Boolean": self.fmu.getBoolean}[ty](vrs)

    def outputs(self):
        outs = sorted(n for n, v in self.vars.items() if v.causality == "output" and v.type == "Real")
        return np.array(self.get(outs, "Real"), dtype=np.float64)

    def step(self):
        self.fmu.doStep(self.t, H)
        self.t += H

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def output_of(name):
    for p in ("cmd.", "cam.", "gs."):
        if name.startswith(p):
            return name[len(p):]
    raise AssertionError(name)


def random_finite(rng, n):
    """Finite Reals (the FMI layer refuses non-finite ones at fmi2SetReal): random bit patterns with the
    non-finite ones replaced, plus -0, subnormals and the extremes."""
    bits = rng.integers(0, 2**63, size=n, dtype=np.uint64) | (rng.integers(0, 2, size=n, dtype=np.uint64) << 63)
    x = bits.view(np.float64)
    special = np.array([-0.0, 5e-324, -2.2250738585072014e-308, 1.7976931348623157e308, 1.0, 0.0])
    x = np.where(np.isfinite(x), x, special[rng.integers(0, len(special), size=n)])
    mix = rng.random(n) < 0.2
    x[mix] = special[rng.integers(0, len(special), size=mix.sum())]
    return x


def test_validate(faults_dir):
    assert validate_fmu(str(FAULTS_FMU)) == [], validate_fmu(str(FAULTS_FMU))


def test_no_fault_is_an_exact_pass_through(faults_dir, md):
    rng = np.random.default_rng(12)
    inst = Instance(faults_dir, md, "pass")
    try:
        by_type = {ty: [v.name for v in inst.inputs if v.type == ty] for ty in ("Real", "Integer", "Boolean")}
        assert sum(map(len, by_type.values())) == 366
        for k in range(STEPS):
            reals = random_finite(rng, len(by_type["Real"]))
            ints = rng.integers(-2**31, 2**31, size=len(by_type["Integer"]))
            bools = rng.random(len(by_type["Boolean"])) < 0.5
            for n, x in zip(by_type["Real"], reals):
                inst.set(n, x)
            for n, x in zip(by_type["Integer"], ints):
                inst.set(n, x)
            for n, x in zip(by_type["Boolean"], bools):
                inst.set(n, x)
            inst.step()
            out = np.array(inst.get([output_of(n) for n in by_type["Real"]], "Real"), dtype=np.float64)
            assert np.array_equal(out.view(np.uint64), reals.view(np.uint64)), f"Reals differ at step {k}"
            assert list(inst.get([output_of(n) for n in by_type["Integer"]], "Integer")) == list(ints)
            assert list(inst.get([output_of(n) for n in by_type["Boolean"]], "Boolean")) == list(bools)
            assert inst.get(["faults.active", "faults.started"], "Integer") == [0, 0]
    finally:
        inst.close()


def test_simulate_with_a_stuck_thruster(faults_dir):
    """fmpy.simulate_fmu, thruster stuck on (kind 4) with 2e-3 m/s2 along (0, 3, 4)/5 on [10, 20) s: the outputs
    at each communication point t carry it exactly when 10 <= t < 20 (window evaluated at the step end time)."""
    res = simulate_fmu(
        faults_dir, fmi_type="CoSimulation", start_time=0.0, stop_time=30.0, output_interval=1.0,
        start_values={"fault[1].kind": 4, "fault[1].start": 10.0, "fault[1].duration": 10.0,
                      "fault[1].magnitude": 2e-3, "fault[1].axis[2]": 3.0, "fault[1].axis[3]": 4.0,
                      "cmd.u.a[1]": 1e-4, "cmd.u.a[2]": -1e-4},
        output=["u.a[1]", "u.a[2]", "u.a[3]", "faults.active", "faults.started"])
    t = res["time"]
    on = (t >= 10.0) & (t < 20.0)
    assert on.sum() == 10
    assert np.all(res["u.a[1]"] == 1e-4)
    assert np.array_equal(res["u.a[2]"], np.where(on, -1e-4 + 2e-3 * 0.6, -1e-4))
    assert np.array_equal(res["u.a[3]"], np.where(on, 2e-3 * 0.8, 0.0))
    assert np.array_equal(res["faults.active"], np.where(on, 1, 0))
    assert np.array_equal(res["faults.started"], np.where(t >= 10.0, 1, 0))


SCHEDULE = {  # two faults active across the saved point (k = 10): a latched missed burn and marker outliers
    "fault[1].kind": 1, "fault[1].start": 5.0, "fault[1].duration": 20.0,
    "fault[2].kind": 8, "fault[2].start": 8.0, "fault[2].duration": 30.0, "fault[2].magnitude": 4.0,
    "fault[2].select": 0.4, "seed": 3,
}


def drive(inst, k_from, k_to):
    rows = []
    for k in range(k_from, k_to):
        inst.set("cmd.u.dv[1]", 0.01 * k)
        inst.set("cmd.u.dv_count", k // 4)
        inst.set("cam.meas.t", float(k))
        for i in range(1, 11):
            inst.set(f"cam.meas[{i}].uL", 100.0 + i + k)
            inst.set(f"cam.meas[{i}].valid", True)
        inst.step()
        rows.append(inst.outputs())
    return np.array(rows)


def test_state_get_set_and_serialize_replay_bit_identically(faults_dir, md):
    a = Instance(faults_dir, md, "a", SCHEDULE)
    b = Instance(faults_dir, md, "b", SCHEDULE)
    try:
        drive(a, 0, 10)
        s = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(s)
        t_saved = a.t
        y = drive(a, 10, 40)
        assert not np.array_equal(y[0], y[-1])
        a.fmu.setFMUstate(s)
        a.t = t_saved
        assert np.array_equal(drive(a, 10, 40).view(np.uint64), y.view(np.uint64)), "replay after setFMUstate"
        a.fmu.freeFMUstate(s)
        sb = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(sb)
        b.t = t_saved
        assert np.array_equal(drive(b, 10, 40).view(np.uint64), y.view(np.uint64)), "replay in a fresh instance"
        b.fmu.freeFMUstate(sb)
    finally:
        a.close()
        b.close()


# ------------------------------------------------------------------------------------
# in the actuator path of the real CislunarDynamics FMU (Gauss-Seidel order: FaultInjection, then the plant)
# ------------------------------------------------------------------------------------
IMPULSES = {2: ([0.01, 0.0, 0.0], 1), 5: ([0.0, -0.02, 0.0], 2), 8: ([0.0, 0.0, 0.03], 3)}  # step: (u.dv, counter)
PLANT_OUT = [f"chaser.{n}[{i}]" for n in ("r", "v") for i in (1, 2, 3)] + ["chaser.dv_total"]


def fly(dynamics_dir, dynamics_md, faults_dir, md, impulses, faults=None, steps=12, h=10.0):
    """Steps the plant with the scripted impulses, through a FaultInjection instance when `faults` is given (its
    parameters), else connected directly; returns the plant outputs after each step."""
    # without the plant's own execution errors (exec.sigma_mag = 0): only the faults change the impulses
    plant = Instance(str(dynamics_dir), dynamics_md, "plant", {"exec.sigma_mag": 0.0})
    fi = Instance(faults_dir, md, "faults", faults) if faults is not None else None
    rows = []
    try:
        for k in range(steps):
            if k in impulses:
                dv, count = impulses[k]
                src = fi if fi else plant
                prefix = "cmd.u" if fi else "chaser.u"
                for i in range(3):
                    src.set(f"{prefix}.dv[{i + 1}]", dv[i])
                src.set(f"{prefix}.dv_count", count)
            if fi:
                fi.fmu.doStep(fi.t, h)
                fi.t += h
                names = [f"u.dv[{i}]" for i in (1, 2, 3)] + [f"u.a[{i}]" for i in (1, 2, 3)]
                for n, x in zip(names, fi.get(names, "Real")):
                    plant.set("chaser." + n, x)
                plant.set("chaser.u.dv_count", fi.get(["u.dv_count"], "Integer")[0])
            plant.fmu.doStep(plant.t, h)
            plant.t += h
            rows.append(plant.get(PLANT_OUT, "Real"))
    finally:
        plant.close()
        if fi:
            fi.close()
    return np.array(rows, dtype=np.float64)


def test_missed_burn_through_the_plant(dynamics_dir, dynamics_md, faults_dir, md):
    """No fault: the plant flies bit-identically to a direct connection. A missed burn over the second impulse's
    step: the plant (its own counter rule) flies bit-identically to a run in which that impulse was never
    commanded, and its dv_total counts the other two impulses only."""
    direct = fly(dynamics_dir, dynamics_md, faults_dir, md, IMPULSES)
    passed = fly(dynamics_dir, dynamics_md, faults_dir, md, IMPULSES, faults={})
    assert np.array_equal(direct.view(np.uint64), passed.view(np.uint64))
    # FaultInjection is stepped first: its outputs of step k stand for t_k+1 = (k + 1) h = 60 s for k = 5.
    missed = fly(dynamics_dir, dynamics_md, faults_dir, md, IMPULSES,
                 faults={"fault[1].kind": 1, "fault[1].start": 55.0, "fault[1].duration": 10.0})
    without = fly(dynamics_dir, dynamics_md, faults_dir, md, {k: v for k, v in IMPULSES.items() if k != 5})
    assert np.array_equal(missed.view(np.uint64), without.view(np.uint64))
    assert not np.array_equal(missed, direct)
    assert missed[-1, -1] == pytest.approx(0.01 + 0.03, abs=1e-15)
    assert direct[-1, -1] == pytest.approx(0.01 + 0.02 + 0.03, abs=1e-15)
