# Shared by the Python module's tests: the built pronk executable (CTest passes its path
# in PRONK_EXECUTABLE) to compare the module with, and the shipped presets.
import os
import subprocess
import sys
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("PRONK_SOURCE_DIR", Path(__file__).resolve().parents[2]))
PRESETS = SOURCE_DIR / "presets"


def pronk_executable():
    exe = os.environ.get("PRONK_EXECUTABLE")
    if not exe:
        pytest.fail("PRONK_EXECUTABLE is not set: run these tests through ctest (tests/python.cmake)")
    return exe


def run_cli(*args):
    """Runs the pronk executable; returns (exit status, stdout, stderr)."""
    p = subprocess.run([pronk_executable(), *map(str, args)], capture_output=True, text=True, timeout=240)
    return p.returncode, p.stdout, p.stderr


def cli_error(command, *args):
    """The CLI's error for a command, without its "pronk <command>: " prefix."""
    rc, _, err = run_cli(command, *args)
    assert rc == 1, f"pronk {command} {args} exited {rc}, stderr {err!r}"
    prefix = f"pronk {command}: "
    assert err.startswith(prefix), err
    return err[len(prefix):].rstrip("\n")


@pytest.fixture(scope="session")
def pronk():
    import pronk as module
    return module
