"""6. FMU state get/set/serialize (bit-exact replay) and rejection of invalid inputs,
driven through the low-level fmpy.fmi2.FMU2Slave API.

Reference: the FMU itself (a replay must reproduce its own outputs bit for bit), and
the FMI 2.0 status semantics (fmi2Error -> fmpy FMICallException).

Kind: independent (only the .fmu through fmpy; the FMU itself and reference.dynamics are the references).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Error

H = 60.0
K1, K2 = 10, 20  # t1 = 600 s, t2 = 1200 s

PARAMS = {  # non-default parameters: the state must carry them
    "target.w0[1]": 1e-3, "target.w0[2]": -2e-3, "target.w0[3]": 5e-4,
    "target.inertia.xy": 2.0e4, "chaser.att_init": 1,
    "chaser.w0[1]": -1e-3, "chaser.w0[2]": 2e-3, "chaser.w0[3]": 1e-3,
    "chaser.x0_lvlh[1]": -750.0, "chaser.x0_lvlh[3]": 120.0,
}

# deterministic input schedule by step index (before doStep k): both sides of t1
SCHEDULE = {
    3: {"chaser.u.a[1]": 1e-3, "chaser.u.a[2]": -2e-3, "chaser.u.a[3]": 5e-4,
        "chaser.u.alpha[1]": 1e-5, "chaser.u.alpha[3]": -2e-5},
    7: {"chaser.u.dv[1]": 0.01, "chaser.u.dv[2]": -0.02, "chaser.u.dv_count": 1},
    12: {"chaser.u.dv[3]": 0.03, "chaser.u.dv_count": 2, "target.u.a[2]": 1e-4,
         "target.u.alpha[1]": -3e-6},
    15: {"chaser.u.a[1]": 0.0, "chaser.u.alpha[2]": 4e-5},
}


class Instance:
    def __init__(self, dynamics_dir, md, name, params=None):
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(dynamics_dir),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for k, v in (params or {}).items():
            self.set(k, v)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.out_names = [v.name for v in md.modelVariables
                          if v.causality == "output" and v.type == "Real"]
        self.out_vrs = [self.vars[n].valueReference for n in self.out_names]

    def set(self, name, value):
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError(v.type)

    def outputs(self) -> np.ndarray:
        return np.array(self.fmu.getReal(self.out_vrs), dtype=np.float64)

    def run(self, k_from, k_to, schedule=SCHEDULE):
        for k in range(k_from, k_to):
            for name, val in schedule.get(k, {}).items():
                self.set(name, val)
            self.fmu.doStep(k * H, H, noSetFMUStatePriorToCurrentPoint=False)
        return self.outputs()

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def _same(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def _diff(names, a, b):
    d = [(n, x, y) for n, x, y in zip(names, a, b) if x != y or math.isnan(x) != math.isnan(y)]
    return f"{len(d)} outputs differ, e.g. {d[:4]}"


@pytest.fixture
def inst_factory(dynamics_dir, dynamics_md):
    made = []

    def make(name, params=PARAMS):
        i = Instance(dynamics_dir, dynamics_md, name, params)
        made.append(i)
        return i

    yield make
    for i in reversed(made):
        i.close()


def test_get_set_state_replay_bit_exact(inst_factory):
    a = inst_factory("a")
    y1 = a.run(0, K1)
    s = a.fmu.getFMUstate()
    y2 = a.run(K1, K2)
    assert np.all(np.isfinite(y2))
    assert not _same(y1, y2)
    a.fmu.setFMUstate(s)
    assert _same(a.outputs(), y1), "outputs right after setFMUstate: " + _diff(a.out_names, a.outputs(), y1)
    y2b = a.run(K1, K2)
    assert _same(y2, y2b), "replay after setFMUstate: " + _diff(a.out_names, y2, y2b)
    # the state can be restored more than once
    a.fmu.setFMUstate(s)
    y2c = a.run(K1, K2)
    assert _same(y2, y2c), "second replay: " + _diff(a.out_names, y2, y2c)
    a.fmu.freeFMUstate(s)


def test_serialized_state_into_fresh_instance(inst_factory):
    a = inst_factory("a")
    a.run(0, K1)
    s = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(s)
    assert isinstance(blob, bytes) and len(blob) > 0
    y1 = a.outputs()
    y2 = a.run(K1, K2)
    a.fmu.freeFMUstate(s)

    b = inst_factory("b")  # same parameters, fresh instance, at t = 0
    sb = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(sb)
    assert _same(b.outputs(), y1), "after deserialize: " + _diff(b.out_names, b.outputs(), y1)
    y2b = b.run(K1, K2)
    assert _same(y2, y2b), "fresh instance replay: " + _diff(b.out_names, y2, y2b)
    # the serialized bytes are stable: serialize(deserialize(blob)) == blob
    assert b.fmu.serializeFMUstate(sb) == blob
    b.fmu.freeFMUstate(sb)


def test_serialized_state_carries_parameters(inst_factory):
    """Stricter (FMI: the FMU state is *all* of the instance's values): a fresh instance
    with DEFAULT parameters reproduces the run after deSerialize + setFMUstate."""
    a = inst_factory("a")
    a.run(0, K1)
    s = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(s)
    y2 = a.run(K1, K2)
    a.fmu.freeFMUstate(s)
    c = inst_factory("c", params={})
    sc = c.fmu.deSerializeFMUstate(blob)
    c.fmu.setFMUstate(sc)
    y2c = c.run(K1, K2)
    c.fmu.freeFMUstate(sc)
    assert _same(y2, y2c), "default-parameter instance replay: " + _diff(c.out_names, y2, y2c)


def test_nan_input_rejected_then_continues(inst_factory):
    a = inst_factory("a")
    a.run(0, 2)
    vr = a.vars["chaser.u.a[1]"].valueReference
    with pytest.raises(FMICallException) as ei:
        a.fmu.setReal([vr], [float("nan")])
    assert ei.value.status == fmi2Error, ei.value
    y = a.run(2, 6)  # doStep raises on a non-OK status, so stepping succeeded
    assert np.all(np.isfinite(y)), _diff(a.out_names, y, y)


def test_rejected_input_leaves_previous_value(inst_factory):
    """After a rejected setReal(NaN) the input keeps its previous value: the run is
    bit-identical to one without the bad call."""
    sched = {2: {"chaser.u.a[1]": 2e-3}}
    a = inst_factory("a")
    b = inst_factory("b")
    a.run(0, 3, sched)
    b.run(0, 3, sched)
    vr = a.vars["chaser.u.a[1]"].valueReference
    with pytest.raises(FMICallException):
        a.fmu.setReal([vr], [float("nan")])
    assert a.fmu.getReal([vr])[0] == 2e-3
    ya = a.run(3, 6, sched)
    yb = b.run(3, 6, sched)
    assert _same(ya, yb), _diff(a.out_names, ya, yb)


def test_impulsive_dv(inst_factory):
    """chaser.u.dv is applied at the start of the step after chaser.u.dv_count changes
    (once), in MCI axes; dv_total grows by |dv|.  The vector alone, held over a full
    doStep with the counter unchanged, does nothing: that step is bit-identical to a
    second instance that never saw u.dv.  Reference: the twin instance (bit equality),
    and the FMU's own state before the impulse step + dv, propagated 60 s with
    reference.dynamics."""
    from reference import dynamics as D

    # without execution errors (exec.sigma_mag = 0): the impulse applied is the commanded one
    a = inst_factory("dv", params={"exec.sigma_mag": 0.0})
    b = inst_factory("nodv", params={"exec.sigma_mag": 0.0})
    a.run(0, 2, {})
    b.run(0, 2, {})
    get = lambda n: np.array(a.fmu.getReal([a.vars[f"{n}[{i}]"].valueReference for i in (1, 2, 3)]))  # noqa: E731
    tot = lambda i: i.fmu.getReal([i.vars["chaser.dv_total"].valueReference])[0]  # noqa: E731
    dv = np.array([0.1, -0.2, 0.05])
    for i in range(3):
        a.set(f"chaser.u.dv[{i + 1}]", dv[i])
    # the vector alone does nothing until the counter changes: step both instances
    a.fmu.doStep(2 * H, H, noSetFMUStatePriorToCurrentPoint=False)
    b.fmu.doStep(2 * H, H, noSetFMUStatePriorToCurrentPoint=False)
    ya, yb = a.outputs(), b.outputs()
    assert _same(ya, yb), "u.dv without a counter change: " + _diff(a.out_names, ya, yb)
    assert tot(a) == 0.0, tot(a)
    # now the counter changes: the impulse is applied at the start of the next step
    r0, v0 = get("chaser.r"), get("chaser.v")
    tot0 = tot(a)
    a.set("chaser.u.dv_count", 1)
    a.fmu.doStep(3 * H, H, noSetFMUStatePriorToCurrentPoint=False)
    b.fmu.doStep(3 * H, H, noSetFMUStatePriorToCurrentPoint=False)
    r1, v1 = get("chaser.r"), get("chaser.v")
    tot1 = tot(a)
    sc = D.spacecraft_from_params("chaser", {})
    cfg = D.config_from_params({})
    _, rr, vr = D.propagate_translation(r0, v0 + dv, np.array([3 * H, 4 * H]), sc, cfg)
    _, rn, _ = D.propagate_translation(r0, v0, np.array([3 * H, 4 * H]), sc, cfg)
    msg = (f"|r - ref| = {np.linalg.norm(r1 - rr[-1]):.3e} m, |v - ref| = "
           f"{np.linalg.norm(v1 - vr[-1]):.3e} m/s (no-impulse distance "
           f"{np.linalg.norm(r1 - rn[-1]):.3f} m); dv_total {tot0} -> {tot1}")
    assert np.linalg.norm(r1 - rr[-1]) < 1e-4 and np.linalg.norm(v1 - vr[-1]) < 1e-7, msg
    assert abs((tot1 - tot0) - np.linalg.norm(dv)) < 1e-12, msg
    # the twin without the impulse follows the no-impulse reference and is now far off
    rb = np.array(b.fmu.getReal([b.vars[f"chaser.r[{i}]"].valueReference for i in (1, 2, 3)]))
    assert np.linalg.norm(rb - rn[-1]) < 1e-4, (np.linalg.norm(rb - rn[-1]), msg)
    assert tot(b) == 0.0, tot(b)
    # unchanged counter: no second impulse
    a.fmu.doStep(4 * H, H, noSetFMUStatePriorToCurrentPoint=False)
    tot2 = tot(a)
    assert tot2 == tot1, (tot1, tot2)
