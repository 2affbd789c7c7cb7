"""Shared fixtures of the Python module's tests (run by ctest with PYTHONPATH=build/python and
BRAVER_EXE=the command-line program, see python/CMakeLists.txt)."""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def braver_exe():
    exe = os.environ.get("BRAVER_EXE", str(REPO / "build" / "apps" / "braver"))
    if not os.access(exe, os.X_OK):
        pytest.fail("the command-line program is not built at %s (set BRAVER_EXE)" % exe)
    return exe


@pytest.fixture(scope="session")
def run_cli(braver_exe):
    """Runs `braver ARGS...` and returns the CompletedProcess (timeout: 300 s)."""

    def run(*args, check=True):
        p = subprocess.run([braver_exe, *map(str, args)], capture_output=True, text=True, timeout=300)
        if check and p.returncode not in (0, 3):
            raise AssertionError("braver %s failed (%d): %s" % (" ".join(map(str, args)), p.returncode, p.stderr))
        return p

    return run


def read_csv(path):
    """log.csv as (header names without units, rows as lists of floats read exactly)."""
    lines = pathlib.Path(path).read_text().splitlines()
    names = [c.split(" [")[0] for c in lines[0].split(",")]
    rows = [[float(x) for x in line.split(",")] for line in lines[1:]]
    return names, rows


def read_json(path):
    return json.loads(pathlib.Path(path).read_text())
