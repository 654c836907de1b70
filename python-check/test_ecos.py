"""ecos runs the nav and approach systems as the harness does under Jacobi (issue 11 acceptance 1; docs/ssp.md
§Checks by other tools).

Run 0 of seed 1 of each campaign, every component starting at 0 (`ssp_masters.campaign_ssp`), packed as .ssp and
flown over 300 s in ecos (ecospy, its fixed-step algorithm: each component steps from the values the connections
transferred after the previous step, i.e. Jacobi) and in the harness under Jacobi: every output of every component
is equal, bit for bit, after every step.

ecos applies one named parameter set at initialisation (`init(start, parameter_set)`) and collects the .ssv files'
`ssv:ParameterSet`s by their `name`. The converter names every component's set `initialValues`, so ecos loads our
.ssp as written and `init(0, "initialValues")` gives every component its own file's parameters.

Kind: independent (ecos, a third co-simulation master; the harness run as a program).
"""
from __future__ import annotations

import pytest

from ssp_masters import (STOP, CampaignSsp, Record, assert_equal_records, campaign_ssp, harness_record, outputs,
                         require)

PARAMETER_SET = "initialValues"


def ecos_record(system: CampaignSsp, steps: int, step: float = 1.0) -> Record:
    """ecos runs `system` (unpacked) for `steps` steps of `step` s; every output after initialisation and after
    each step."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(system.dir), step_size=step)
    get = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": lambda i: int(sim.get_bool(i))}
    wanted = [(get[ty], f"{c}::{v}") for c, v, ty, _ in outputs(system)]
    try:
        assert sim.init(0.0, PARAMETER_SET), "ecos init failed"
        rows = []
        for k in range(steps + 1):
            if k > 0:
                sim.step(1)
            rows.append([sim.get_time()] + [read(name) for read, name in wanted])
        sim.terminate()
    finally:
        sim.free()
    return Record(["time"] + [f"{c}.{v}" for c, v, _, _ in outputs(system)], rows)


@pytest.mark.parametrize("name", ["nav", "approach"])
def test_ecos_equals_the_harness_jacobi_run(name, tmp_path):
    require("ecospy", "pip install -r python-check/requirements.txt; apt install libtbb12")

    system = campaign_ssp(name, tmp_path)
    ours = harness_record(system)
    theirs = ecos_record(system, int(STOP))
    assert [r[0] for r in theirs.rows] == [float(k) for k in range(int(STOP) + 1)]
    assert_equal_records(ours, theirs, f"ecos {name}")
    # The parameter sets reached the components: the navigation starts from the run's initial estimate (drawn by
    # the harness from truth, written in navigation.ssv), and the nav filter uses the camera's markers.
    init = system.parameters("navigation")
    assert ours.rows[0][ours.header.index("navigation.est.x[1]")] == float(init["init.x[1]"])
    if name == "nav":
        assert all(u > 0 for u in ours.column("navigation.markers.used")[1:])
