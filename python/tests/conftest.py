# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Shared fixtures. CTest runs this suite with PYTHONPATH=build/default/python and
PINBALL_BINARY set; run by hand from the repository root after a build, it finds both in
build/default."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = ROOT / "build" / "default"

if not any(pathlib.Path(p, "pinball", "__init__.py").exists() for p in sys.path if p):
    sys.path.insert(0, str(BUILD / "python"))

# A relative PYTHONPATH (PYTHONPATH=build/default/python, from the repository root) would not
# find the module from the subprocesses that tests start in another working directory.
if os.environ.get("PYTHONPATH"):
    os.environ["PYTHONPATH"] = os.pathsep.join(
        str(pathlib.Path(p).resolve()) if p else p
        for p in os.environ["PYTHONPATH"].split(os.pathsep))


@pytest.fixture(scope="session")
def binary():
    path = os.environ.get("PINBALL_BINARY", str(BUILD / "pinball"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"no pinball binary at {path} (build first, or set PINBALL_BINARY)")
    return path


@pytest.fixture(scope="session")
def run_pinball(binary):
    """Runs `pinball ARGS... --json` and returns the JSON of its last line."""

    def run(*args):
        out = subprocess.run([binary, *args, "--json"], check=True, capture_output=True,
                             text=True, timeout=120).stdout
        return json.loads(out.strip().splitlines()[-1])

    return run
