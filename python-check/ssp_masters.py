"""Helpers of the cross-master tests (test_ssp.py, test_ecos.py, test_fmu_container.py, test_libcosim_campaign.py):
campaign runs packed as .ssp, the harness's record of a run, and the comparison of another master's outputs with it
(docs/ssp.md §Checks by other tools). No project code: the harness is run as a program and its files are read.
"""
from __future__ import annotations

import csv
import json
import os
import pathlib
import re
import subprocess
import zipfile
from dataclasses import dataclass

import pytest
from fmpy import read_model_description

from conftest import FMU_DIR, MISSING, REPO_ROOT

SYSTEMS = REPO_ROOT / "harness" / "systems"
STOP = 300.0
# A connection of an SSD as the converter writes it: (startElement, startConnector, endElement, endConnector).
CONNECTION = re.compile(r'<ssd:Connection startElement="([^"]+)" startConnector="([^"]+)" '
                        r'endElement="([^"]+)" endConnector="([^"]+)"/>')


def harness_bin() -> pathlib.Path:
    exe = pathlib.Path(os.environ.get("HARNESS_BIN", REPO_ROOT / "target" / "release" / "harness"))
    if not exe.is_file():
        pytest.fail(f"{exe} is missing: run `cargo build --release -p harness`", pytrace=False)
    return exe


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


@dataclass
class CampaignSsp:
    """Run `run` of seed `seed` of a campaign system, every component starting at 0, packed as `ssp` and unpacked
    into `dir`; `text` is its SSD."""

    ssp: pathlib.Path
    dir: pathlib.Path
    text: str

    def source(self, component: str) -> pathlib.Path:
        """The unpacked FMU of `component`."""
        return self.dir / re.search(rf'<ssd:Component name="{component}"[^>]*source="([^"]+)"', self.text).group(1)

    def components(self) -> list[str]:
        """The components in the master's order (the `cg:Component` order of the annotation)."""
        return re.findall(r'<cg:Component name="([^"]+)"', self.text)

    def parameters(self, component: str) -> dict[str, str]:
        """The `.ssv` parameters of `component`, name → value as written."""
        ssv = self.dir / f"{component}.ssv"
        if not ssv.is_file():
            return {}
        return dict(re.findall(r'<ssv:Parameter name="([^"]+)"><ssv:\w+ value="([^"]*)"/>', ssv.read_text()))


def campaign_ssp(name: str, tmp_path: pathlib.Path, stop: float = STOP, seed: int = 1, run: int = 0,
                 algorithm: str = "jacobi") -> CampaignSsp:
    """Run `run` of seed `seed` of the `name` campaign (its initialisation — seeds, target attitude, initial
    estimate drawn from truth — written into the .ssv files by `harness ssp write --campaign-run`), packed as a
    self-contained .ssp with `stop` and `algorithm` in its annotation.

    The masters compared here have no per-component start time: the system is a variant in which every component
    starts at 0 (approach.json starts the camera and the vision filter at 3600 s; nav.json starts everything at 0).
    """
    system = json.loads((SYSTEMS / f"{name}.json").read_text())
    for fmu in system["fmus"].values():
        fmu.pop("start", None)
        assert fmu.get("every", 1) == 1, "the other masters have no per-component step multiple in SSP"
    work = tmp_path / f"{name}-{seed}-{run}"
    work.mkdir()
    variant = work / f"{name}.json"
    variant.write_text(json.dumps(system))
    subprocess.run([str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "write", "--campaign-run", f"{seed}:{run}",
                    "--out", str(work / "ssd"), str(variant)], check=True, stdout=subprocess.DEVNULL)
    text = (work / "ssd" / name / "SystemStructure.ssd").read_text()
    settings = re.findall(r'<cg:Component name="[^"]+" start="([^"]+)" every="([^"]+)"', text)
    assert settings and all(s == ("0.0", "1") for s in settings), settings

    def edit(t: str) -> str:
        t = re.sub(r'stopTime="[^"]+"', f'stopTime="{stop}"', t)
        return re.sub(r'algorithm="[^"]+"', f'algorithm="{algorithm}"', t)

    ssp = pack(work / "ssd" / name, work / f"{name}.ssp", edit, fmus=True)
    unpacked = work / "unpacked"
    with zipfile.ZipFile(ssp) as z:
        z.extractall(unpacked)
    return CampaignSsp(ssp, unpacked, (unpacked / "SystemStructure.ssd").read_text())


@dataclass
class Record:
    """A run's outputs: `header` = time, then `<component>.<variable>`; `rows[k]` = the values after step k
    (row 0 after initialisation), Reals as floats, Integers and Booleans as ints."""

    header: list[str]
    rows: list[list[float | int]]

    def column(self, name: str) -> list[float | int]:
        i = self.header.index(name)
        return [r[i] for r in self.rows]


def harness_record(system: CampaignSsp, algorithm: str | None = None) -> Record:
    """`harness ssp run` of `system` (with `--algorithm` if given): every output after initialisation and after
    each step."""
    out = system.ssp.with_suffix(f".{algorithm or 'file'}.csv")
    cmd = [str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "run", str(system.ssp), "--csv", str(out)]
    if algorithm:
        cmd += ["--algorithm", algorithm]
    subprocess.run(cmd, check=True)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    types = ["Real"] + [t for _, _, t, _ in outputs(system)]
    assert header[1:] == [f"{c}.{v}" for c, v, _, _ in outputs(system)], "the harness records every output"
    return Record(header, [[float(x) if t == "Real" else int(x) for x, t in zip(r, types)] for r in rows[1:]])


def outputs(system: CampaignSsp) -> list[tuple[str, str, str, int]]:
    """Every Real, Integer and Boolean output: (component, variable, type, value reference), components in the
    master's order, variables in modelDescription order (the harness CSV's column order)."""
    found = []
    for c in system.components():
        md = read_model_description(str(system.source(c)))
        found += [(c, v.name, v.type, v.valueReference) for v in md.modelVariables
                  if v.causality == "output" and v.type in ("Real", "Integer", "Boolean")]
    return found


def differences(ours: Record, theirs: Record, rel: float = 0.0) -> list[tuple[float, str, float, float]]:
    """(time, column, ours, theirs) of every sample that differs by more than `rel` relative (0: bit for bit; NaN
    equals NaN). Both records must have the same columns and rows."""
    assert theirs.header == ours.header
    assert len(theirs.rows) == len(ours.rows), (len(theirs.rows), len(ours.rows))
    found = []
    for a, b in zip(ours.rows, theirs.rows):
        for name, x, y in zip(ours.header, a, b):
            if x == y or (x != x and y != y):
                continue
            if rel and abs(x - y) <= rel * max(abs(x), abs(y)):
                continue
            found.append((a[0], name, x, y))
    return found


def assert_equal_records(ours: Record, theirs: Record, what: str, rel: float = 0.0) -> None:
    differ = differences(ours, theirs, rel)
    n = sum(len(r) for r in ours.rows)
    print(f"{what}: {len(ours.rows)} rows x {len(ours.header)} columns, {n} samples, {len(differ)} differ"
          + (f" (relative > {rel})" if rel else " (bit for bit)"))
    assert not differ, f"{what}: {len(differ)} output samples differ, first (t, output, harness, other): {differ[:5]}"


def libcosim_record(system: CampaignSsp, steps: int, step: float = 1.0,
                    columns: list[str] | None = None) -> Record:
    """libcosim (libcosimpy, its fixed-step Jacobi algorithm) runs `system` for `steps` steps of `step` s; every
    output (or only the `<component>.<variable>` of `columns`) after each step (rows 1…steps: libcosim initialises
    in its first step, so it has no row 0)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)  # libcosim prints every FMU log message (trace level) otherwise
    ex = CosimExecution.from_ssp_file(str(system.dir), step_size=round(step * 1e9))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    wanted = [o for o in outputs(system) if columns is None or f"{o[0]}.{o[1]}" in columns]
    read = {"Real": obs.last_real_values, "Integer": obs.last_integer_values, "Boolean": obs.last_boolean_values}
    groups: dict[tuple[int, str], list[int]] = {}
    for c, _, ty, vr in wanted:
        groups.setdefault((index[c], ty), []).append(vr)
    header = ["time"] + [f"{c}.{v}" for c, v, _, _ in wanted]
    order = [(index[c], ty, vr) for c, _, ty, vr in wanted]
    rows = []
    for k in range(1, steps + 1):
        assert ex.step(1), f"libcosim step {k} failed"
        got = {}
        for (slave, ty), vrs in groups.items():
            for vr, value in zip(vrs, read[ty](slave, vrs)):
                got[(slave, ty, vr)] = float(value) if ty == "Real" else int(value)
        rows.append([k * step] + [got[key] for key in order])
    return Record(header, rows)


def require(module: str, install: str) -> None:
    """Imports `module`, or skips the test with the reason printed — except under CI (`CI` set, as .ci/run runs),
    which installs every master: there a master that cannot be imported fails the test."""
    import importlib

    try:
        importlib.import_module(module)
    except (ImportError, OSError) as e:  # OSError: a shared library of the package is missing (ecospy: libtbb)
        reason = f"{module} cannot be imported ({e}): {install}"
        print(reason)
        if os.environ.get("CI"):
            pytest.fail(f"{reason} — CI installs it (.ci/run)", pytrace=False)
        pytest.skip(reason)
