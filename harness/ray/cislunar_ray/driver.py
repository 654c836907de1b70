"""The Ray driver: stage, submit the shards as tasks, gather, merge (README §Running campaigns on a cluster)."""

from __future__ import annotations

import argparse
import ctypes
import dataclasses
import json
import math
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REPO_ROOT = pathlib.Path(__file__).resolve().parents[3]
SHARD_FILES = ("manifest.json", "records.cbor")


@dataclasses.dataclass(frozen=True)
class Campaign:
    """A harness campaign: its subcommand, its default system file (repo-relative, None: it has none) and the
    default number of runs per shard (each shard pays one process start, one system load and, for far-range,
    one target trajectory: the defaults keep that below ~1 % of the shard's time, BENCHMARKS.md)."""

    command: tuple[str, ...]
    system: str | None
    runs_per_shard: int


CAMPAIGNS = {
    "approach": Campaign(("campaign", "approach"), "harness/systems/approach.json", 20),
    "nav": Campaign(("campaign", "nav"), "harness/systems/nav.json", 20),
    "radionav": Campaign(("campaign", "radionav"), "harness/systems/radionav.json", 10),
    "far-range": Campaign(("design", "far-range"), None, 250),
}


def plan_shards(runs: int, runs_per_shard: int, shards: int | None = None) -> int:
    """The shard count: `shards`, else ceil(runs / runs_per_shard); never more shards than runs."""
    m = shards if shards is not None else math.ceil(runs / max(1, runs_per_shard))
    return max(1, min(m, runs))


def stage(dest: pathlib.Path, harness: pathlib.Path, fmu_dir: pathlib.Path, system: pathlib.Path | None) -> str | None:
    """Copies the harness binary to `dest/bin/harness`, this package to `dest/cislunar_ray/`, the packed FMUs to `dest/target/fmu/` and the system
    file's folder to its repo-relative place (`dest/systems/` for a file outside the repo). Returns the system
    file's path relative to `dest` (what the shards are given, and what summary.json records), or None."""
    (dest / "bin").mkdir(parents=True, exist_ok=True)
    shutil.copy2(harness, dest / "bin" / "harness")
    # The task function is pickled by reference to this package: the workers import it from the working_dir.
    shutil.copytree(pathlib.Path(__file__).parent, dest / "cislunar_ray", ignore=shutil.ignore_patterns("__pycache__"))
    fmus = sorted(fmu_dir.glob("*.fmu"))
    if not fmus:
        raise SystemExit(f"cislunar_ray: no .fmu in {fmu_dir}: run `cargo xtask fmus`")
    (dest / "target" / "fmu").mkdir(parents=True, exist_ok=True)
    for f in fmus:
        shutil.copy2(f, dest / "target" / "fmu" / f.name)
    if system is None:
        return None
    system = system.resolve()
    try:
        rel = system.relative_to(REPO_ROOT)
    except ValueError:
        rel = pathlib.Path("systems") / system.name
    shutil.copytree(system.parent, dest / rel.parent, dirs_exist_ok=True)
    return str(rel)


try:
    _LIBC = ctypes.CDLL(None)  # loaded before any fork: the child below only makes one C call
except OSError:
    _LIBC = None


def _die_with_parent() -> None:
    """In the harness child (between fork and exec): receive SIGKILL when the worker that started it dies
    (Linux `PR_SET_PDEATHSIG`), so that a killed worker leaves no orphan shard behind."""
    if _LIBC is not None and hasattr(_LIBC, "prctl"):
        _LIBC.prctl(1, int(signal.SIGKILL))


def run_shard(argv: list[str], k: int, m: int, cpus: int) -> dict[str, bytes]:
    """The Ray task: runs shard k/m in the task's working directory (the staged folder) and returns the shard
    folder's files."""
    wd = pathlib.Path.cwd()
    exe = wd / "bin" / "harness"
    exe.chmod(0o755)
    out = tempfile.mkdtemp(prefix="cislunar_shard_")
    try:
        cmd = [str(exe), "--fmu-dir", "target/fmu", "--runs-dir", out, *argv, "--shard", f"{k}/{m}", "--name", "shard"]
        env = dict(os.environ, RAYON_NUM_THREADS=str(cpus))
        p = subprocess.run(cmd, cwd=wd, env=env, capture_output=True, text=True, preexec_fn=_die_with_parent)
        if p.returncode != 0:
            raise RuntimeError(f"shard {k}/{m}: {' '.join(cmd)} exited with {p.returncode}: {p.stderr[-4000:]}")
        d = pathlib.Path(out) / "shard"
        return {name: (d / name).read_bytes() for name in SHARD_FILES}
    finally:
        shutil.rmtree(out, ignore_errors=True)


def run_campaign(
    campaign: str,
    runs: int,
    seed: int,
    address: str,
    *,
    name: str | None = None,
    runs_dir: pathlib.Path = REPO_ROOT / "runs",
    shards: int | None = None,
    runs_per_shard: int | None = None,
    cpus_per_task: int = 1,
    max_retries: int = 3,
    harness: pathlib.Path = REPO_ROOT / "target" / "release" / "harness",
    fmu_dir: pathlib.Path = REPO_ROOT / "target" / "fmu",
    system: pathlib.Path | None = None,
    extra: tuple[str, ...] = (),
    node_ip_address: str | None = None,
    log=lambda s: print(s, file=sys.stderr, flush=True),
) -> dict:
    """Runs `campaign` on the Ray cluster at `address` and merges it into `runs_dir/name`. Returns timing:
    wall time, Σ shard wall times, worker CPUs and the scheduling overhead (the share of the workers' time that is
    not spent inside a shard)."""
    import ray

    c = CAMPAIGNS[campaign]
    name = name or campaign
    m = plan_shards(runs, runs_per_shard or c.runs_per_shard, shards)
    if system is None and c.system is not None:
        system = REPO_ROOT / c.system
    with tempfile.TemporaryDirectory(prefix="cislunar_ray_stage_") as st:
        staged = stage(pathlib.Path(st), harness, fmu_dir, system)
        argv = [*c.command, "--runs", str(runs), "--seed", str(seed), *extra]
        if staged is not None:
            argv += ["--system", staged]
        init = {"address": address, "runtime_env": {"working_dir": st}, "log_to_driver": False}
        if node_ip_address:
            init["_node_ip_address"] = node_ip_address
        ray.init(**init)
    try:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        task = ray.remote(run_shard).options(num_cpus=cpus_per_task, max_retries=max_retries)
        start = time.monotonic()
        pending = {task.remote(argv, k, m, cpus_per_task): k for k in range(1, m + 1)}
        log(f"[cislunar_ray] {campaign}: {runs} runs in {m} shards on {cpus} CPUs ({address})")
        shard_root = pathlib.Path(runs_dir) / f"{name}.shards"
        shutil.rmtree(shard_root, ignore_errors=True)
        dirs, shard_wall = [], 0.0
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            k = pending.pop(done[0])
            files = ray.get(done[0])
            d = shard_root / f"shard_{k:05d}_of_{m:05d}"
            d.mkdir(parents=True)
            for f, b in files.items():
                (d / f).write_bytes(b)
            shard_wall += json.loads(files["manifest.json"])["wall_time_s"]
            dirs.append(d)
            el = time.monotonic() - start
            n = len(dirs)
            log(f"[cislunar_ray] {n}/{m} shards, {el:.0f} s, ~{el / n * (m - n):.0f} s left")
        wall = time.monotonic() - start
    finally:
        ray.shutdown()
    merge = [str(harness), "--runs-dir", str(runs_dir), "campaign", "merge", "--name", name, *map(str, sorted(dirs))]
    p = subprocess.run(merge, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"merge failed ({p.returncode}): {p.stderr}")
    workers = min(cpus // cpus_per_task, m)
    overhead = 1.0 - shard_wall / (wall * workers)
    timing = {
        "runs": runs,
        "shards": m,
        "worker_processes": workers,
        "wall_s": wall,
        "shard_wall_sum_s": shard_wall,
        "runs_per_min": 60.0 * runs / wall,
        "scheduling_overhead": overhead,
    }
    log(f"[cislunar_ray] merged into {pathlib.Path(runs_dir) / name}: {json.dumps(timing)}")
    return timing


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m cislunar_ray",
        description="Run a harness Monte Carlo campaign sharded on a Ray cluster; merged bit-identically to a local run.",
    )
    ap.add_argument("campaign", choices=sorted(CAMPAIGNS))
    ap.add_argument("--runs", type=int, required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--address", default="auto", help="Ray cluster address (auto: the running cluster)")
    ap.add_argument("--name", help="run name of the merged results (default: the campaign)")
    ap.add_argument("--runs-dir", type=pathlib.Path, default=REPO_ROOT / "runs", help="default: <repo>/runs")
    ap.add_argument("--shards", type=int, help="shard count (default: runs / runs-per-shard)")
    ap.add_argument("--runs-per-shard", type=int, help="default: the campaign's (approach, nav 20)")
    ap.add_argument("--cpus-per-task", type=int, default=1, help="CPUs (rayon threads) per shard task")
    ap.add_argument("--max-retries", type=int, default=3, help="reruns of a task whose worker or node died")
    ap.add_argument("--harness", type=pathlib.Path, default=REPO_ROOT / "target" / "release" / "harness")
    ap.add_argument("--fmu-dir", type=pathlib.Path, default=REPO_ROOT / "target" / "fmu")
    ap.add_argument("--system", type=pathlib.Path, help="system file (default: the campaign's in harness/systems)")
    ap.add_argument("--node-ip-address", help="this driver's address on the cluster network")
    ap.add_argument("extra", nargs="*", help="after --: more harness options, e.g. -- --duration 400 --sweep sigma")
    a = ap.parse_args(argv)
    if a.runs < 1:
        ap.error("--runs must be >= 1")
    run_campaign(
        a.campaign,
        a.runs,
        a.seed,
        a.address,
        name=a.name,
        runs_dir=a.runs_dir,
        shards=a.shards,
        runs_per_shard=a.runs_per_shard,
        cpus_per_task=a.cpus_per_task,
        max_retries=a.max_retries,
        harness=a.harness,
        fmu_dir=a.fmu_dir,
        system=a.system,
        extra=tuple(a.extra),
        node_ip_address=a.node_ip_address,
    )
    return 0
