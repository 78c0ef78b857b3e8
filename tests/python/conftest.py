# SPDX-License-Identifier: Apache-2.0
# The Python module's tests (docs/python.md), run by ctest (tests/CMakeLists.txt) with hydrosim
# importable from the build tree. HYDROSIM_EXE is the command-line hydrosim they compare with.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = SOURCE_DIR / "scenarios"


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
