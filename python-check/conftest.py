"""Shared fixtures: locate the built FMUs under <repo>/target/fmu/.

A missing FMU is a test FAILURE (not a skip): run `cargo xtask fmus` first.
"""
from __future__ import annotations

import os
import pathlib
import shutil
import sys
import tempfile
import warnings

import pytest

# Single-threaded BLAS (set before numpy is first imported): the references make tens of thousands of small
# linear-algebra calls, for which OpenBLAS threads on the 2 shared cores made test_ekf_reference.py ~6x slower.
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

HERE = pathlib.Path(__file__).resolve().parent
REPO_ROOT = HERE.parent
FMU_DIR = REPO_ROOT / "target" / "fmu"
DYNAMICS_FMU = FMU_DIR / "CislunarDynamics.fmu"

if str(HERE) not in sys.path:  # make `reference` and `fmucheck` importable
    sys.path.insert(0, str(HERE))

# scipy warns that rtol=1e-13 is below 100*eps for DOP853; it is clipped to 2.2e-14
# lower bound only, i.e. 1e-13 is honoured. Silence the noise.
warnings.filterwarnings("ignore", message="At least one element of `rtol` is too small")

MISSING = "run `cargo xtask fmus` first"


@pytest.fixture(scope="session")
def fmu_paths() -> list[pathlib.Path]:
    paths = sorted(FMU_DIR.glob("*.fmu"))
    if not paths:
        pytest.fail(f"no FMU in {FMU_DIR}: {MISSING}", pytrace=False)
    return paths


@pytest.fixture(scope="session")
def dynamics_fmu() -> pathlib.Path:
    if not DYNAMICS_FMU.is_file():
        pytest.fail(f"{DYNAMICS_FMU} not found: {MISSING}", pytrace=False)
    return DYNAMICS_FMU


@pytest.fixture(scope="session")
def dynamics_dir(dynamics_fmu):
    """The CislunarDynamics FMU extracted once per session (fmpy accepts the directory)."""
    from fmpy import extract

    d = tempfile.mkdtemp(prefix="cislunar_fmu_")
    extract(str(dynamics_fmu), d)
    yield pathlib.Path(d)
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def dynamics_md(dynamics_dir):
    from fmpy import read_model_description

    return read_model_description(str(dynamics_dir))
