"""Fixtures the test modules share."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def cli_exe():
    """The CLI to compare against: ``$POISSON_LAB_BIN``, else the workspace's
    ``target/debug/poisson-lab`` (built by ``cargo test`` before ``scripts/python.sh`` runs
    in CI); a missing binary fails the tests with how to build it."""
    exe = os.environ.get("POISSON_LAB_BIN") or str(ROOT / "target" / "debug" / "poisson-lab")
    if not Path(exe).is_file():
        pytest.fail(f"no CLI at {exe}: build it with `cargo build -p poisson-lab` or set "
                    "POISSON_LAB_BIN to a poisson-lab binary")
    return exe
