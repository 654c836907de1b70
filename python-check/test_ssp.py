"""SSP 1.0 system files (docs/ssp.md; issue 11 acceptance 4 and 1).

1. Every generated harness/systems/<name>/SystemStructure.ssd, with its .ssv files, passes the schema validation
   of fmpy's SSP reader, `fmpy.ssp.ssd.read_ssd(path, validate=True)` (SSP 1.0 XSDs bundled with fmpy), and so do
   the packed target/ssp/<name>.ssp archives when `cargo xtask ssp` has written them.
2. The nav and approach systems, packed as .ssp, run in libcosim (libcosimpy, its fixed-step Jacobi algorithm) with every
   output equal, bit for bit, to the harness's Jacobi run of the same .ssp (`harness ssp run`), at every step.

Kind: independent (fmpy's schemas; libcosim, a second co-simulation master).
"""
from __future__ import annotations

import pytest
from fmpy.ssp.ssd import read_ssd

from conftest import REPO_ROOT
from ssp_masters import (STOP, SYSTEMS, Record, assert_equal_records, campaign_ssp, harness_record,
                         libcosim_record, pack, require)

SSDS = sorted(SYSTEMS.glob("*/SystemStructure.ssd"))


def test_there_is_an_ssd_per_json_system():
    jsons = sorted(p.stem for p in SYSTEMS.glob("*.json"))
    assert jsons and [p.parent.name for p in SSDS] == jsons


@pytest.mark.parametrize("ssd", SSDS, ids=[p.parent.name for p in SSDS])
def test_ssd_passes_fmpy_schema_validation(ssd, tmp_path):
    system = read_ssd(str(pack(ssd.parent, tmp_path / "s.ssp")), validate=True)
    names = [c.name for c in system.system.elements]
    assert names and len(system.system.connections) > 0
    # Every connection is component to component (libcosim and ecos reject system-level connectors).
    assert all(c.startElement in names and c.endElement in names for c in system.system.connections)


def test_packed_ssp_archives_pass_fmpy_schema_validation():
    archives = sorted((REPO_ROOT / "target" / "ssp").glob("*.ssp"))
    if not archives:
        pytest.skip("no target/ssp/*.ssp: `cargo xtask ssp` packs them (the SSDs are validated above)")
    for a in archives:
        read_ssd(str(a), validate=True)


@pytest.mark.parametrize("name", ["nav", "approach"])
def test_libcosim_equals_the_harness_jacobi_run(name, tmp_path):
    require("libcosimpy.CosimExecution", "pip install -r python-check/requirements.txt")

    # Run 0 of seed 1 of the campaign, every component starting at 0 (ssp_masters.campaign_ssp), shortened to STOP;
    # the annotation asks our master for Jacobi, the scheme of libcosim's fixed-step algorithm.
    system = campaign_ssp(name, tmp_path)
    ours = harness_record(system)
    assert len(ours.rows) == int(STOP) + 1
    theirs = libcosim_record(system, int(STOP))
    assert_equal_records(Record(ours.header, ours.rows[1:]), theirs, f"libcosim {name}")
    # The nav run exercises the camera → filter path the issue found broken under Jacobi: every filter step uses
    # the camera's markers and drops no sample. (The approach's first STOP s are flown before the camera's range:
    # there the check covers the plant, the sensors, the radiometric filter and the guidance.)
    assert all(d == 0 for d in ours.column("navigation.meas.dropped"))
    if name == "nav":
        used = ours.column("navigation.markers.used")
        assert all(u > 0 for u in used[1:]), used[:10]
