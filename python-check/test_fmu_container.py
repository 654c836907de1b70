"""FMU containers of fmu-manipulation-toolbox run the nav and approach systems as the harness does (issue 11
acceptance 1; docs/ssp.md §Checks by other tools).

Run 0 of seed 1 of each campaign, every component starting at 0 (`ssp_masters.campaign_ssp`), is built into one
FMU container (fmu-manipulation-toolbox's `AssemblyNode`, the API under its `fmucontainer` CLI) with the SSD's
connections as links, the .ssv parameters as start values, and every output of every component exposed as
`out.<component>.<variable>`. fmpy runs the container over 300 s with a 1 s communication step (= the container's
internal step) and records every output at every step:

- `sequential` (the CLI's `-sequential`): the embedded FMUs step one after the other in the SSD's master order,
  each from the outputs just computed by the previous ones: Gauss-Seidel, compared with the harness's Gauss-Seidel
  run, whose order is the same;
- default ("parallel" mode): every FMU steps from the outputs of the previous step: Jacobi, compared with the
  harness's Jacobi run.

Every output equals the harness's, bit for bit, at every step. Why the toolbox's own SSP reader is not used: it
reads the components and connections but not the ParameterBindings (the .ssv files), and it ignores `-sequential`
(docs/ssp.md).

Kind: independent (the toolbox's container runtime, a fourth co-simulation master, driven by fmpy).
"""
from __future__ import annotations

import logging
import shutil

import pytest
from fmpy import simulate_fmu

from ssp_masters import (CONNECTION, STOP, CampaignSsp, Record, assert_equal_records, campaign_ssp, harness_record,
                         outputs, require)

# Prefix of the container outputs: the container already names the variables of its links `<component>.<variable>`.
OUT = "out."


def build_container(system: CampaignSsp, sequential: bool) -> str:
    """The container FMU of `system` (module doc); returns its path."""
    from fmu_manipulation_toolbox.assembly import AssemblyNode

    work = system.dir.with_name("container-seq" if sequential else "container-par")
    work.mkdir()
    node = AssemblyNode("system.fmu", step_size=1.0, sequential=sequential, auto_link=False, auto_input=False,
                        auto_output=False, auto_parameter=False)
    for c in system.components():  # the master's order: the order in which `sequential` steps them
        shutil.copy(system.source(c), work / f"{c}.fmu")
        node.add_fmu(f"{c}.fmu")
        for name, value in system.parameters(c).items():
            node.add_start_value(f"{c}.fmu", name, value)
    links = CONNECTION.findall(system.text)
    assert links, "the SSD has connections"
    for a, x, b, y in links:
        node.add_link(f"{a}.fmu", x, f"{b}.fmu", y)
    for c, v, _, _ in outputs(system):
        node.add_output(f"{c}.fmu", v, f"{OUT}{c}.{v}")
    logging.getLogger("fmu_manipulation_toolbox").setLevel(logging.WARNING)
    node.make_fmu(work)
    return str(work / "system.fmu")


def container_record(fmu: str, system: CampaignSsp, steps: int) -> Record:
    """fmpy runs the container `fmu` of `system` for `steps` steps of 1 s; every output of every component."""
    names = [f"{c}.{v}" for c, v, _, _ in outputs(system)]
    types = [ty for _, _, ty, _ in outputs(system)]
    res = simulate_fmu(fmu, fmi_type="CoSimulation", start_time=0.0, stop_time=float(steps), output_interval=1.0,
                       output=[OUT + n for n in names])
    rows = [[float(r["time"])] + [float(r[OUT + n]) if ty == "Real" else int(r[OUT + n])
                                  for n, ty in zip(names, types)] for r in res]
    return Record(["time"] + names, rows)


@pytest.mark.parametrize("sequential", [True, False], ids=["sequential-gauss-seidel", "parallel-jacobi"])
@pytest.mark.parametrize("name", ["nav", "approach"])
def test_fmu_container_equals_the_harness_in_the_same_scheme(name, sequential, tmp_path):
    require("fmu_manipulation_toolbox.assembly", "pip install -r python-check/requirements.txt")

    algorithm = "gauss-seidel" if sequential else "jacobi"
    system = campaign_ssp(name, tmp_path, algorithm=algorithm)
    ours = harness_record(system)
    theirs = container_record(build_container(system, sequential), system, int(STOP))
    assert [r[0] for r in theirs.rows] == [float(k) for k in range(int(STOP) + 1)]
    assert_equal_records(ours, theirs, f"container ({algorithm}) {name}")
    if name == "nav":
        assert all(u > 0 for u in ours.column("navigation.markers.used")[1:])
