"""Shared fixtures: the packaged FMU and the `suspension` program.

scripts/test builds both before running these tests; the paths come from the
environment so that the tests always use what was just built.
"""

import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="session")
def fmu():
    path = os.environ.get("FMU", os.path.join(ROOT, "fmu", "CompressorSuspension.fmu"))
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it"
    return path


@pytest.fixture(scope="session")
def suspension():
    path = os.environ.get("SUSPENSION", os.path.join(ROOT, "target", "release", "suspension"))
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it"
    return path


@pytest.fixture(scope="session")
def report(suspension):
    """The Rust library's report for a preset, as a dict."""

    def run(*args):
        out = subprocess.run([suspension, "report", "--json", *args], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run
