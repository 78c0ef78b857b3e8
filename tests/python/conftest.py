# SPDX-License-Identifier: Apache-2.0
# The Python module's tests (docs/python.md), run by ctest (tests/CMakeLists.txt) with hydrosim
# importable from the build tree. HYDROSIM_EXE is the command-line hydrosim they compare with.
import os
import pathlib
import shutil
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = SOURCE_DIR / "scenarios"


def pytest_sessionfinish(session, exitstatus):
    """As the C++ tests' scratch folders (tests/CliHarness.h): gone when every test passed, kept
    (under --basetemp, build/tests/scratch/python) to look at when one failed."""
    base = session.config.option.basetemp
    if exitstatus == 0 and base:
        shutil.rmtree(base, ignore_errors=True)


@pytest.fixture(scope="session")
def hydrosim_exe():
    exe = os.environ.get("HYDROSIM_EXE")
    if not exe:
        pytest.fail("HYDROSIM_EXE is not set: run these tests through ctest")
    return exe


def run_cli(exe, *args, cwd=None):
    """hydrosim ARGS...: (exit code, stdout, stderr)."""
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def shipped_scenarios():
    """Every runnable scenario file that ships: the bench's, the mechanisms', and the ones in
    subfolders (a <scenario> root; sweeps and plants are not scenarios)."""
    files = []
    for f in sorted(SCENARIOS.rglob("*.xml")):
        head = f.read_text(encoding="utf-8", errors="replace")[:4000]
        if "<scenario" in head and "<sweep" not in head:
            files.append(f)
    return files
