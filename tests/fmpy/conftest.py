"""Shared fixtures: the packaged FMUs and the `suspension` program.

scripts/test builds both before running these tests; the paths come from the
environment so that the tests always use what was just built.

`fmu` is CompressorSuspension (its model-specific tests and the Dask sweep);
`any_fmu` is parametrised over every model the library serves: one FMU per
committed `modelDescription/<Model>.xml` (the Rust test
`model_description_folder_holds_exactly_the_registry_models` keeps that folder
equal to the registry), found next to `$FMU` or in `fmu/`.
"""

import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_FMU = os.path.join(ROOT, "fmu", "CompressorSuspension.fmu")

#: Every model of the registry, in name order.
MODELS = sorted(name[:-4] for name in os.listdir(os.path.join(ROOT, "modelDescription")) if name.endswith(".xml"))


def _has_rms(model):
    with open(os.path.join(ROOT, "modelDescription", f"{model}.xml"), encoding="utf-8") as f:
        return 'name="rms.' in f.read()


#: The models with running RMS outputs (the three bodies; not the drive).
RMS_MODELS = [m for m in MODELS if _has_rms(m)]


def fmu_path(model):
    """The packaged FMU of `model`, beside the one `$FMU` names."""
    folder = os.path.dirname(os.path.abspath(os.environ.get("FMU", DEFAULT_FMU)))
    path = os.path.join(folder, f"{model}.fmu")
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it (scripts/build)"
    return path


def model_fmu(model):
    """The packaged FMU of `model`, which must be one of the registry's."""
    if model not in MODELS:
        pytest.fail(f"{model} is not among the models {MODELS}")
    return fmu_path(model)


@pytest.fixture(scope="session")
def fmu():
    path = os.environ.get("FMU", DEFAULT_FMU)
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it"
    return path


@pytest.fixture(scope="session", params=MODELS)
def any_fmu(request):
    return fmu_path(request.param)


@pytest.fixture(scope="session", params=RMS_MODELS)
def rms_fmu(request):
    assert len(RMS_MODELS) >= 3, RMS_MODELS
    return fmu_path(request.param)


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
