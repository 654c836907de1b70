"""SSP 1.0 system files (docs/ssp.md; issue 11 acceptance 4 and 1).

1. Every generated harness/systems/<name>/SystemStructure.ssd, with its .ssv files, passes the schema validation
   of fmpy's SSP reader, `fmpy.ssp.ssd.read_ssd(path, validate=True)` (SSP 1.0 XSDs bundled with fmpy), and so do
   the packed target/ssp/<name>.ssp archives when `cargo xtask ssp` has written them.
2. The nav and approach systems, packed as .ssp, run in libcosim (libcosimpy, its fixed-step Jacobi algorithm) with every
   output equal, bit for bit, to the harness's Jacobi run of the same .ssp (`harness ssp run`), at every step.

Kind: independent (fmpy's schemas; libcosim, a second co-simulation master).
"""
from __future__ import annotations

import csv
import json
import os
import pathlib
import re
import subprocess
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd

from conftest import FMU_DIR, MISSING, REPO_ROOT

SYSTEMS = REPO_ROOT / "harness" / "systems"
SSDS = sorted(SYSTEMS.glob("*/SystemStructure.ssd"))


def pack(ssd_dir: pathlib.Path, out: pathlib.Path, edit=lambda text: text, fmus: bool = False) -> pathlib.Path:
    """A .ssp of the SSD in `ssd_dir` (text edited by `edit`) and its .ssv files, with resources/*.fmu if `fmus`."""
    text = edit((ssd_dir / "SystemStructure.ssd").read_text())
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        for ssv in sorted(ssd_dir.glob("*.ssv")):
            z.write(ssv, ssv.name)
        if fmus:
            for source in sorted(set(re.findall(r'source="(resources/[^"]+\.fmu)"', text))):
                fmu = FMU_DIR / pathlib.Path(source).name
                if not fmu.is_file():
                    pytest.fail(f"{fmu} is missing: {MISSING}", pytrace=False)
                z.write(fmu, source)
    return out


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


def harness_bin() -> pathlib.Path:
    exe = pathlib.Path(os.environ.get("HARNESS_BIN", REPO_ROOT / "target" / "release" / "harness"))
    if not exe.is_file():
        pytest.fail(f"{exe} is missing: run `cargo build --release -p harness`", pytrace=False)
    return exe


STOP = 300.0


@pytest.mark.parametrize("name", ["nav", "approach"])
def test_libcosim_equals_the_harness_jacobi_run(name, tmp_path):
    try:
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimObserver import CosimObserver
    except ImportError as e:  # pragma: no cover - depends on the venv
        print(f"libcosimpy is not installed ({e}): pip install -r python-check/requirements.txt")
        pytest.skip(f"libcosimpy is not installed: {e}")

    # libcosim has no per-component start time: a variant of the system in which every component starts at 0
    # (approach.json starts the camera and the vision filter at 3600 s; nav.json starts everything at 0).
    system = json.loads((SYSTEMS / f"{name}.json").read_text())
    for fmu in system["fmus"].values():
        fmu.pop("start", None)
        assert fmu.get("every", 1) == 1, "libcosim has no per-component step multiple in SSP"
    variant = tmp_path / f"{name}.json"
    variant.write_text(json.dumps(system))
    # Run 0 of seed 1 of the campaign, its initialisation (seeds, target attitude, initial estimate) written into
    # the .ssv files, so that both masters fly the same run; shortened to STOP, and the annotation asks our master
    # for Jacobi, the scheme of libcosim's fixed-step algorithm.
    subprocess.run([str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "write", "--campaign-run", "1:0",
                    "--out", str(tmp_path / "ssd"), str(variant)], check=True)
    text = (tmp_path / "ssd" / name / "SystemStructure.ssd").read_text()
    settings = re.findall(r'<cg:Component name="[^"]+" start="([^"]+)" every="([^"]+)"', text)
    assert settings and all(s == ("0.0", "1") for s in settings), settings

    def edit(t: str) -> str:
        t = re.sub(r'stopTime="[^"]+"', f'stopTime="{STOP}"', t)
        return t.replace('algorithm="gauss-seidel"', 'algorithm="jacobi"')

    ssp = pack(tmp_path / "ssd" / name, tmp_path / f"{name}.ssp", edit, fmus=True)
    out = tmp_path / "harness.csv"
    subprocess.run([str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "run", str(ssp), "--csv", str(out)],
                   check=True)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    assert len(data) == int(STOP) + 1

    unpacked = tmp_path / "unpacked"
    with zipfile.ZipFile(ssp) as z:
        z.extractall(unpacked)
    ex = CosimExecution.from_ssp_file(str(unpacked), step_size=int(1e9))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    outputs = []  # (column, slave index, type, value reference)
    for s in ex.slave_infos():
        name = s.name.decode()
        source = re.search(rf'<ssd:Component name="{name}"[^>]*source="([^"]+)"', text).group(1)
        md = read_model_description(str(unpacked / source))
        for v in md.modelVariables:
            if v.causality == "output" and v.type in ("Real", "Integer", "Boolean"):
                outputs.append((header.index(f"{name}.{v.name}"), s.index, v.type, v.valueReference))
    assert len(outputs) == len(header) - 1, "the harness CSV has every output of every component"

    read = {"Real": obs.last_real_values, "Integer": obs.last_integer_values, "Boolean": obs.last_boolean_values}
    groups = {}
    for col, slave, ty, vr in outputs:
        groups.setdefault((slave, ty), []).append((col, vr))
    differ = []
    for k in range(1, int(STOP) + 1):
        ex.step(1)
        row = data[k]
        assert float(row[0]) == k
        for (slave, ty), cols in groups.items():
            values = read[ty](slave, [vr for _, vr in cols])
            for (col, _), v in zip(cols, values):
                ours = float(row[col]) if ty == "Real" else int(row[col])
                theirs = float(v) if ty == "Real" else int(v)
                if ours != theirs and not (ours != ours and theirs != theirs):  # NaN equals NaN here
                    differ.append((k, header[col], ours, theirs))
    assert not differ, f"{len(differ)} output samples differ, first: {differ[:5]}"
    # The nav run exercises the camera → filter path the issue found broken under Jacobi: every filter step uses
    # the camera's markers and drops no sample. (The approach's first STOP s are flown before the camera's range:
    # there the check covers the plant, the sensors, the radiometric filter and the guidance.)
    used, dropped = header.index("navigation.markers.used"), header.index("navigation.meas.dropped")
    assert all(int(r[dropped]) == 0 for r in data)
    if name == "nav":
        assert all(int(r[used]) > 0 for r in data[1:]), [r[used] for r in data[:10]]
