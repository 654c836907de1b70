"""Runs the harness's Monte Carlo campaigns sharded on a Ray cluster (issue 13).

The driver stages the harness binary, the packed FMUs and the system files into one folder, ships it to every
worker as the Ray runtime environment's ``working_dir``, runs each shard (``harness … --shard k/M``) as a Ray task
with retries, gathers the shard folders and merges them with ``harness campaign merge``: the merged runs.csv,
summary.json and figures are the local run's, bit for bit (README §Running campaigns on a cluster).
"""

from .driver import Campaign, main, plan_shards, run_campaign, stage

__all__ = ["Campaign", "main", "plan_shards", "run_campaign", "stage"]
