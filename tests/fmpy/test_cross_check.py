"""The FMI Cross-Check tree: `suspension cross-check OUTDIR` writes the
exporter's folders of every model, FMI version and interface, `python -m
suspension_crosscheck OUTDIR` runs FMPy over them, and FMPy's cross-check
validators accept every folder: the test FMUs (`validate_test_fmu`), the
results (`validate_cross_check_result`), and the repository as a whole
(`validate_repo`, which reads the FMI 1.0 and 2.0 folders only)."""

import os
import subprocess
import sys

import pytest
from fmpy.cross_check.validate_vendor_repo import validate_cross_check_result, validate_repo, validate_test_fmu

from conftest import MODELS

from suspension_crosscheck import CS_TOLERANCE, folders

# FMPy's band check imports SciPy's deprecated scipy.ndimage.filters.
pytestmark = pytest.mark.filterwarnings("ignore:Please import:DeprecationWarning")


@pytest.fixture(scope="module")
def tree(suspension, tmp_path_factory):
    root = str(tmp_path_factory.mktemp("cross-check"))
    subprocess.run([suspension, "cross-check", root], check=True, capture_output=True, text=True, timeout=300)
    done = subprocess.run([sys.executable, "-m", "suspension_crosscheck", root],
                          capture_output=True, text=True, timeout=600)
    return root, done


def test_every_model_version_and_interface_has_its_folder(tree):
    root, _ = tree
    found = {(version, kind, model) for _, version, kind, _, _, _, model in folders(root)}
    assert found == {(v, k, m) for v in ("2.0", "3.0") for k in ("cs", "me") for m in MODELS}
    for folder, version, kind, platform, tool, tool_version, model in folders(root):
        names = set(os.listdir(folder))
        for required in (f"{model}.fmu", f"{model}_ref.csv", f"{model}_ref.opt", "ReadMe.md", "LICENSE.txt",
                         f"{model}_cc.csv", f"{model}_cc.log"):
            assert required in names, f"{folder}: {required}"


def test_fmpy_passes_every_folder(tree):
    root, done = tree
    assert done.returncode == 0, done.stdout + done.stderr
    for folder, version, kind, platform, tool, tool_version, model in folders(root):
        results = os.path.join(root, "results", version, kind, platform, "FMPy")
        (fmpy_version,) = os.listdir(results)
        result = os.path.join(results, fmpy_version, tool, tool_version, model)
        assert os.path.isfile(os.path.join(result, "passed")), result
        assert os.path.isfile(os.path.join(result, f"{model}_out.csv")), result


def test_fmpy_s_validators_accept_the_tree(tree):
    root, _ = tree
    for folder, *_ in folders(root):
        assert validate_test_fmu(folder) == [], folder
    for dirpath, dirnames, filenames in os.walk(os.path.join(root, "results")):
        if "passed" in filenames:
            assert validate_cross_check_result(dirpath) == [], dirpath
    fmu_count, result_count, problems = validate_repo(root)
    assert problems == []
    # Counted: every folder; validated: the 2.0 ones (FMPy 0.3.32 skips 3.0).
    assert (fmu_count, result_count) == (2 * 2 * len(MODELS), 2 * 2 * len(MODELS))


def test_co_simulation_agrees_with_the_reference_to_rounding(tree):
    root, _ = tree
    for folder, version, kind, platform, tool, tool_version, model in folders(root):
        with open(os.path.join(folder, f"{model}_cc.log")) as f:
            log = f.read()
        deviation = float(log.split("largest deviation from the reference: ")[1].split()[0])
        if kind == "cs":
            assert deviation <= CS_TOLERANCE, (folder, deviation)
        elif not os.path.isfile(os.path.join(folder, f"{model}_in.csv")):
            # Without inputs, Model Exchange is CVode's error at RelTol 1e-6.
            assert deviation <= 1e-3, (folder, deviation)
