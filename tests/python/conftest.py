"""Shared fixtures of the tests of `import blue`.

CTest runs them (tests/python/CMakeLists.txt) with PYTHONPATH set to the build tree, where the
module is, and BLUE_EXE naming the built `blue` program, whose output the tests compare with.
By hand, from the repository root:  PYTHONPATH=build python3 -m pytest tests/python -q
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def blue_exe():
    """Path of the built `blue` program."""
    exe = os.environ.get("BLUE_EXE") or str(SOURCE_DIR / "build" / "tools" / "blue")
    if not os.access(exe, os.X_OK):
        pytest.fail(f"the blue program is not built at {exe} (set BLUE_EXE)")
    return exe


@pytest.fixture(scope="session")
def run_blue(blue_exe):
    """Runs `blue ARGS... --json` and returns (exit code, parsed stdout)."""

    def run(*args):
        p = subprocess.run([blue_exe, *args, "--json"], capture_output=True, text=True, check=False)
        try:
            doc = json.loads(p.stdout)
        except json.JSONDecodeError as e:
            raise AssertionError(f"blue {' '.join(args)} --json printed no JSON (exit {p.returncode}): "
                                 f"{p.stdout[:500]} {p.stderr[-2000:]}") from e
        return p.returncode, doc

    return run


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR
