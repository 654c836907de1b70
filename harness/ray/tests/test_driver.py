"""The Ray driver end to end on a local one-node Ray bound to 127.0.0.1 (issue 13, acceptance 2).

The test starts `ray start --head --block` on the loopback address with 2 CPUs (two worker processes run shards at
once), in its own session and temp dir, and stops it at the end by the process ids it started (the `ray start`
process, then any of its descendants still alive). With its defaults Ray registers the node under the machine's
external address; `RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0` makes it register 127.0.0.1 (single node only), which
the test checks in the GCS log and in `ray.nodes()`. Usage stats are off, so nothing is sent to any other
address. A 40-run approach campaign (approach.json cut at 3700 s) through the driver (8 shards) is compared with the
local run file by file
(summary.json without its wall time), after one worker process running a shard was killed mid-run (Ray reruns
the task). Skipped, with a message, only where Ray cannot be imported.
"""

from __future__ import annotations

import os
import pathlib
import re
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from cislunar_ray.local import LOOPBACK_ENV, LoopbackHead  # noqa: E402

os.environ.update(LOOPBACK_ENV)  # read by Ray at import: this process (ray.init) resolves 127.0.0.1 to itself

ray = pytest.importorskip("ray", reason="Ray is not installed: pip install -r harness/ray/requirements.txt")

HERE = pathlib.Path(__file__).resolve().parent
PKG_ROOT = HERE.parent
REPO_ROOT = PKG_ROOT.parents[1]
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR", REPO_ROOT / "target" / "fmu"))
HARNESS = pathlib.Path(
    os.environ.get("HARNESS_BIN", pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO_ROOT / "target")) / "release" / "harness")
)
RUNS = 40
# approach.json cut at 3700 s: the closing, the vision filter's start at 3600 s and the start of the HP3 hold,
# every FMU and the campaign's whole output path at ~4 CPU-s a run (the full approach takes ~22).
FULL_SYSTEM = REPO_ROOT / "harness" / "systems" / "approach.json"
SYSTEM = "systems/approach_to_3700_s.json"  # as the driver stages a file outside the repo


def _approach_to_3700_s(work: pathlib.Path) -> None:
    text = FULL_SYSTEM.read_text()
    assert '"stop": 9000.0' in text, "approach.json changed its stop time"
    (work / "systems").mkdir(parents=True)
    (work / SYSTEM).write_text(text.replace('"stop": 9000.0', '"stop": 3700.0'))


@pytest.fixture(scope="module")
def head():
    for f in (HARNESS, FMU_DIR / "RendezvousGuidance.fmu"):
        if not f.is_file():
            pytest.fail(f"{f} is missing: cargo build --release -p harness && cargo xtask fmus", pytrace=False)
    with LoopbackHead(num_cpus=2) as h:
        yield h


def _ipv4s(text: str) -> set[str]:
    return set(re.findall(r"\b(?:\d{1,3}\.){3}\d{1,3}\b", text))


def test_node_is_registered_on_loopback_only(head):
    gcs = head.gcs_log.read_text(errors="replace")
    registered = [l for l in gcs.splitlines() if "register" in l.lower() and "node" in l.lower()]
    assert registered, "no node registration in the GCS log"
    addresses = _ipv4s("\n".join(registered)) - {"0.0.0.0"}
    assert addresses == {"127.0.0.1"}, registered
    ray.init(address=head.address, _node_ip_address="127.0.0.1", log_to_driver=False)
    try:
        nodes = [n for n in ray.nodes() if n["Alive"]]
        assert len(nodes) == 1 and nodes[0]["NodeManagerAddress"] == "127.0.0.1", nodes
        assert ray.cluster_resources()["CPU"] == 2
    finally:
        ray.shutdown()


def _same_files(local: pathlib.Path, merged: pathlib.Path) -> list[str]:
    names = sorted(p.name for p in local.iterdir())
    for n in names:
        a, b = (local / n).read_bytes(), (merged / n).read_bytes()
        if n == "summary.json":
            strip = lambda t: [l for l in t.decode().splitlines() if not l.strip().startswith('"wall_time_s"')]
            assert strip(a) == strip(b), n
        else:
            assert a == b, f"{n} differs"
    return names


def test_approach_through_ray_is_bit_identical_to_the_local_run_after_a_worker_dies(head, tmp_path):
    # The local reference, with the system file given as the driver gives it to the shards.
    work = tmp_path / "work"
    _approach_to_3700_s(work)
    local = subprocess.run(
        [str(HARNESS), "--fmu-dir", str(FMU_DIR), "--runs-dir", str(tmp_path), "campaign", "approach",
         "--runs", str(RUNS), "--seed", "1", "--system", SYSTEM, "--name", "local"],
        cwd=work, capture_output=True, text=True,
    )
    assert local.returncode == 0, local.stderr
    env = dict(os.environ, **LOOPBACK_ENV)
    env["PYTHONPATH"] = str(PKG_ROOT)
    driver = subprocess.Popen(
        [sys.executable, "-m", "cislunar_ray", "approach", "--runs", str(RUNS), "--seed", "1",
         "--address", head.address, "--node-ip-address", "127.0.0.1", "--shards", "8", "--max-retries", "3",
         "--runs-dir", str(tmp_path), "--name", "ray", "--harness", str(HARNESS), "--fmu-dir", str(FMU_DIR),
         "--system", str(work / SYSTEM)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )
    killed, most_at_once = None, 0
    while driver.poll() is None:
        running = head.running("ray::run_shard")
        most_at_once = max(most_at_once, len(running))
        if killed is None and len(running) >= 2:
            time.sleep(2)  # mid-shard: the task has started its harness child
            killed = running[0]
            os.kill(killed, signal.SIGKILL)
        time.sleep(0.2)
    out = driver.stdout.read()
    assert driver.returncode == 0, out
    assert killed is not None and not pathlib.Path(f"/proc/{killed}").exists(), "no shard worker was killed"
    assert most_at_once >= 2, f"{most_at_once} worker process(es) ran shards at once"
    assert "8/8 shards" in out, out
    names = _same_files(tmp_path / "local", tmp_path / "ray")
    assert {"runs.csv", "summary.json", "fig11_trajectory_lvlh.png"} <= set(names)
    rows = (tmp_path / "ray" / "runs.csv").read_text().splitlines()
    assert len(rows) == RUNS + 1
    print(out.splitlines()[-1])
