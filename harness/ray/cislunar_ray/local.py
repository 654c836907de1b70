"""A one-node Ray on the loopback interface, started and stopped by process id (tests and benchmarks).

With its defaults Ray registers a node started with ``--node-ip-address 127.0.0.1`` under the machine's external
address and resolves a ``127.0.0.1:port`` address to it; ``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0`` (read at
``import ray``) makes every process use 127.0.0.1, at the price of a single node. Usage stats are off. Set
:data:`LOOPBACK_ENV` in ``os.environ`` before importing Ray in the process that connects.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

LOOPBACK_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0", "RAY_USAGE_STATS_ENABLED": "0"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def parents() -> dict[int, int]:
    """pid → parent pid of every process."""
    out = {}
    for d in pathlib.Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                out[int(d.name)] = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    return out


def descendants(root: int) -> list[int]:
    pp = parents()
    found, frontier = [], [root]
    while frontier:
        p = frontier.pop()
        kids = [c for c, q in pp.items() if q == p]
        found += kids
        frontier += kids
    return found


def start_time(pid: int) -> str | None:
    """The process's start time (field 22 of /proc/<pid>/stat): with the pid, an identity that survives reuse."""
    try:
        return pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return None


def cmdline(pid: int) -> str:
    try:
        return pathlib.Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


class LoopbackHead:
    """``ray start --head --block`` on 127.0.0.1 with `num_cpus` CPUs (worker processes) in its own session and
    temp dir. On exit: SIGTERM to the ``ray start`` process (which stops what it started), then SIGKILL to any
    process this object saw it start (pid and start time) that is still alive, and removes its temp dir."""

    def __init__(self, num_cpus: int = 2, timeout_s: float = 120.0):
        self.num_cpus, self.timeout_s = num_cpus, timeout_s
        self.started: dict[int, str | None] = {}

    def __enter__(self) -> "LoopbackHead":
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="cr", dir="/tmp"))  # short: Ray's socket paths live here
        self.port = free_port()
        self.address = f"127.0.0.1:{self.port}"
        ray_exe = pathlib.Path(sys.executable).parent / "ray"
        self._log = open(self.tmp / "ray_start.log", "w")
        self.proc = subprocess.Popen(
            [
                str(ray_exe), "start", "--head", "--block", "--node-ip-address", "127.0.0.1",
                "--port", str(self.port), "--num-cpus", str(self.num_cpus), "--include-dashboard=false",
                "--disable-usage-stats", "--temp-dir", str(self.tmp / "ray"),
            ],
            env=dict(os.environ, **LOOPBACK_ENV), stdout=self._log, stderr=subprocess.STDOUT, start_new_session=True,
        )
        deadline = time.monotonic() + self.timeout_s
        self.gcs_log = None
        while time.monotonic() < deadline and self.proc.poll() is None:
            self._saw(descendants(self.proc.pid))
            logs = list((self.tmp / "ray").glob("session_*/logs/gcs_server.out"))
            raylet = any("raylet" in cmdline(p) for p in descendants(self.proc.pid))
            if logs and raylet and "127.0.0.1" in logs[0].read_text(errors="replace"):
                self.gcs_log = logs[0]
                break
            time.sleep(1)
        if self.gcs_log is None:
            self.__exit__()
            raise RuntimeError(f"ray start did not come up: {(self.tmp / 'ray_start.log').read_text()}")
        time.sleep(3)  # the raylet registers its resources
        return self

    def running(self, title: str) -> list[int]:
        """Descendant processes whose title starts with `title` (Ray names a worker `ray::<task>` while it runs one)."""
        pids = [p for p in descendants(self.proc.pid) if cmdline(p).startswith(title)]
        self._saw(pids)
        return pids

    def _saw(self, pids: list[int]) -> None:
        for p in pids:
            self.started.setdefault(p, start_time(p))

    def __exit__(self, *exc) -> None:
        self._saw(descendants(self.proc.pid))
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(60)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for pid, t0 in self.started.items():
            if t0 is None or start_time(pid) != t0:
                continue  # gone (or the pid now names another process)
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self._log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)
