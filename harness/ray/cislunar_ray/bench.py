"""Throughput of the Ray driver on a loopback one-node Ray with 1 and 2 worker processes against the local rayon
run (BENCHMARKS.md §Sharded campaigns through Ray): ``python -m cislunar_ray.bench --runs 24 --shards 4``."""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import subprocess
import tempfile
import time

from .local import LOOPBACK_ENV, LoopbackHead

os.environ.update(LOOPBACK_ENV)  # before Ray is imported (run_campaign imports it)

from .driver import REPO_ROOT, run_campaign  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(prog="python -m cislunar_ray.bench")
    ap.add_argument("--runs", type=int, default=24)
    ap.add_argument("--shards", type=int, default=4)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--threads", type=int, default=2, help="rayon threads of the local run")
    ap.add_argument("--harness", type=pathlib.Path, default=REPO_ROOT / "target" / "release" / "harness")
    ap.add_argument("--fmu-dir", type=pathlib.Path, default=REPO_ROOT / "target" / "fmu")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.monotonic()
        subprocess.run(
            [str(a.harness), "--fmu-dir", str(a.fmu_dir), "--runs-dir", tmp, "campaign", "approach", "--runs",
             str(a.runs), "--threads", str(a.threads), "--name", "local"],
            check=True, capture_output=True,
        )
        wall = time.monotonic() - t0
        rows.append({"how": f"local rayon, {a.threads} threads", "wall_s": wall, "runs_per_min": 60 * a.runs / wall})
        for w in a.workers:
            with LoopbackHead(num_cpus=w) as h:
                t = run_campaign(
                    "approach", a.runs, 1, h.address, name=f"ray{w}", runs_dir=pathlib.Path(tmp), shards=a.shards,
                    harness=a.harness, fmu_dir=a.fmu_dir, node_ip_address="127.0.0.1",
                )
            rows.append({"how": f"Ray, {w} worker process(es), {a.shards} shards", **t})
    load = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(json.dumps({"runs": a.runs, "uptime": load, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
