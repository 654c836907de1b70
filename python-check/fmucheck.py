"""Small helpers around fmpy for the CislunarDynamics tests (no project code)."""
from __future__ import annotations

import numpy as np
from fmpy import simulate_fmu


def vec(res, name: str, n: int) -> np.ndarray:
    """Stack `name[1..n]` columns of an fmpy result into an (rows, n) array."""
    return np.column_stack([res[f"{name}[{i}]"] for i in range(1, n + 1)]).astype(float)


def simulate(fmu, stop_time, output_interval, start_values=None, output=None, **kw):
    return simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=stop_time,
        output_interval=output_interval,
        start_values=dict(start_values or {}),
        output=output,
        **kw,
    )


def state_names(prefix: str) -> list[str]:
    names = []
    for n, k in (("r", 3), ("v", 3), ("q", 4), ("w", 3)):
        names += [f"{prefix}.{n}[{i}]" for i in range(1, k + 1)]
    return names


def initial_state(res, prefix: str):
    """(r0, v0, q0, w0) of `prefix` from the first (t = 0) row."""
    return (vec(res, f"{prefix}.r", 3)[0], vec(res, f"{prefix}.v", 3)[0],
            vec(res, f"{prefix}.q", 4)[0], vec(res, f"{prefix}.w", 3)[0])
