"""Master overhead per macro step and per connection: the harness against libcosim on the same .ssp, in the same
run (issue 11 acceptance 5; BENCHMARKS.md §Master overhead). Not a test: run it by hand (needs `perf`),

    python-check/.venv/bin/python python-check/bench_master_overhead.py [--steps 500 3000] [--repeat 5]

The system: run 0 of seed 1 of the nav campaign (`ssp_masters.campaign_ssp`), Jacobi, 1 s steps, and its variant
without connections (same components, parameters and FMUs). Each master runs it as a process — the harness
`harness ssp run FILE --stop N` without `--csv` (it records nothing), libcosim `CosimExecution.step(N)` without an
observer — under `perf record`, which samples the CPU time of the process and its threads by shared object.

- CPU time per step: the samples of a LONG-step run less those of a SHORT-step run, over LONG − SHORT (loading,
  unpacking and initialisation cancel).
- The FMUs' own cost: the samples in the FMU binaries and in libm (the masters do no floating-point math of their
  own). Everything else — the master's code and libraries, libc, the kernel — is the master's overhead. (The FMUs'
  own calls into libc count as overhead: they are the same in both masters, whose runs are bit-identical, so they
  pull the ratio towards 1.)
- Overhead per macro step: the master's CPU time per step without connections; per connection: the increase of
  that time with the connections, divided by their number (the FMUs' extra work with inputs is in the FMU share).

Each figure is the median of `--repeat` interleaved rounds (a drift of the machine's load reaches every case).
"""
from __future__ import annotations

import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import zipfile
from collections import Counter

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from fmpy import read_model_description  # noqa: E402

from conftest import FMU_DIR  # noqa: E402
from ssp_masters import CONNECTION, CampaignSsp, campaign_ssp, harness_bin  # noqa: E402

# Samples per second of `perf record` (cpu-clock): each sample stands for 1/FREQ s of CPU time.
FREQ = 4000
LIBCOSIM = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.ERROR)
ex = CosimExecution.from_ssp_file(sys.argv[1], step_size=int(1e9))
assert ex.step(int(sys.argv[2]))
"""


def without_connections(system: CampaignSsp) -> CampaignSsp:
    """The same system with no connection (the `ssd:Connections` element removed), packed and unpacked anew."""
    text = re.sub(r"\s*<ssd:Connections>.*?</ssd:Connections>", "", system.text, flags=re.S)
    assert "<ssd:Connection " not in text
    ssp = system.ssp.with_name(system.ssp.stem + "-nc.ssp")
    with zipfile.ZipFile(system.ssp) as src, zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as out:
        for item in src.infolist():
            data = text.encode() if item.filename == "SystemStructure.ssd" else src.read(item)
            out.writestr(item, data)
    unpacked = system.dir.with_name("unpacked-nc")
    with zipfile.ZipFile(ssp) as z:
        z.extractall(unpacked)
    return CampaignSsp(ssp, unpacked, text)


def profile(cmd: list[str]) -> Counter:
    """CPU samples of `cmd` (and its threads) by shared object, from `perf record -F FREQ`."""
    with tempfile.NamedTemporaryFile(suffix=".perf") as data:
        subprocess.run(["perf", "record", "-q", "-F", str(FREQ), "-o", data.name, "--"] + cmd, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        out = subprocess.run(["perf", "script", "-i", data.name, "-F", "ip,dso"], check=True, capture_output=True,
                             text=True).stdout
    # Lines `<ip> (<shared object path>)`.
    return Counter(pathlib.PurePath(line.split("(", 1)[1].rstrip(")")).name for line in out.splitlines() if "(" in line)


def command(master: str, system: CampaignSsp, steps: int) -> list[str]:
    if master == "harness":
        return [str(harness_bin()), "--fmu-dir", str(FMU_DIR), "ssp", "run", str(system.ssp), "--stop", str(steps)]
    return [sys.executable, "-c", LIBCOSIM, str(system.dir), str(steps)]


def fmu_objects(system: CampaignSsp) -> set[str]:
    """The shared objects of the FMUs' own code: their binaries, and libm."""
    ids = {read_model_description(str(system.source(c))).coSimulation.modelIdentifier for c in system.components()}
    return {f"{i}.so" for i in ids} | {"libm.so.6"}


def cpu_per_step(master: str, system: CampaignSsp, short: int, long: int) -> tuple[float, float]:
    """(FMU, master) CPU time per step of `master` running `system` (module doc)."""
    a, b = profile(command(master, system, short)), profile(command(master, system, long))
    fmu = fmu_objects(system)

    def per_step(of_fmus: bool) -> float:
        return sum(b[o] - a[o] for o in set(a) | set(b) if (o in fmu) == of_fmus) / FREQ / (long - short)

    return per_step(True), per_step(False)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, nargs=2, default=[500, 3000], metavar=("SHORT", "LONG"))
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    short, long = args.steps
    work = pathlib.Path(tempfile.mkdtemp(prefix="bench_master_"))
    full = campaign_ssp("nav", work, stop=float(long))
    bare = without_connections(full)
    connections = len(CONNECTION.findall(full.text))
    cases = [(m, v) for m in ("harness", "libcosim") for v in ("bare", "full")]
    samples: dict[tuple[str, str], list[tuple[float, float]]] = {c: [] for c in cases}
    for _ in range(args.repeat):
        for m, v in cases:
            samples[(m, v)].append(cpu_per_step(m, bare if v == "bare" else full, short, long))
    med = {c: [statistics.median(x[i] for x in samples[c]) for i in (0, 1)] for c in cases}
    print(f"nav: {len(full.components())} FMUs, {connections} connections, 1 s steps ({long} - {short}), "
          f"perf -F {FREQ}, median of {args.repeat}; load average {os.getloadavg()}")
    over = {}
    for m in ("harness", "libcosim"):
        (f0, o0), (f1, o1) = med[(m, "bare")], med[(m, "full")]
        over[m] = (o0, (o1 - o0) / connections)
        print(f"{m:9s} CPU per step: FMU code {f0 * 1e6:6.1f} us ({f1 * 1e6:6.1f} with connections); master "
              f"{o0 * 1e6:6.1f} us per macro step ({o1 * 1e6:6.1f} with connections), {over[m][1] * 1e9:6.1f} ns "
              f"per connection")
    print(f"ratio harness / libcosim: per macro step {over['harness'][0] / over['libcosim'][0]:.2f}, "
          f"per connection {over['harness'][1] / over['libcosim'][1]:.2f}")


if __name__ == "__main__":
    main()
