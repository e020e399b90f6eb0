"""The FMI 3.0 FMUs (`fmu/fmi3/<Model>.fmu`) in FMPy: `validate_fmu` clean,
`simulate_fmu` in Co-Simulation and Model Exchange equal to the same run of
the model's FMI 2.0 FMU within 1e-12 of each output's peak (one library
serves both), and FMU states serialised in one process restored in
another.
"""

import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import MODELS, fmu_path
from fmu_models import Interface

#: Relative agreement the issue asks of the two versions.
TOLERANCE = 1e-12


def fmi3_path(model):
    """The packaged FMI 3.0 FMU of `model` (fmu/fmi3/ beside the 2.0 ones)."""
    path = os.path.join(os.path.dirname(fmu_path(model)), "fmi3", f"{model}.fmu")
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it (scripts/build)"
    return path


def input_signal(interface, stop, moving, dt=1e-3):
    """The driven inputs as an FMPy input table (None when there are none):
    their 37 Hz test signal when `moving`, else held at their test
    amplitudes (a step at the start: CVode in FMPy's Model Exchange sees
    inputs change only at output points, which a moving signal turns into
    a kink every step)."""
    if not interface.driven:
        return None
    times = np.arange(0.0, stop + dt / 2, dt) if moving else np.array([0.0, stop])
    columns = [("time", np.float64)] + [(n, np.float64) for n in interface.driven]
    table = np.zeros(len(times), dtype=columns)
    table["time"] = times
    for k, name in enumerate(interface.driven):
        if moving:
            table[name] = interface.amplitude(name) * np.sin(2 * np.pi * 37.0 * times + 0.7 * k)
        else:
            table[name] = (1.0 if k % 2 == 0 else -0.5) * interface.amplitude(name)
    return table


def assert_agree(three, two, names, what):
    assert len(three) == len(two), what
    for name in names:
        peak = max(np.max(np.abs(two[name])), np.finfo(float).tiny)
        worst = np.max(np.abs(three[name] - two[name]))
        assert worst <= TOLERANCE * peak, f"{what}: {name} differs by {worst:e} against a peak of {peak:e}"


@pytest.mark.parametrize("model", MODELS)
def test_validate_fmu_finds_no_problem(model):
    assert validate_fmu(fmi3_path(model)) == []
    md = read_model_description(fmi3_path(model))
    assert md.fmiVersion == "3.0" and md.coSimulation and md.modelExchange


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_simulate_fmu_gives_the_fmi2_results(model, fmi_type):
    interface = Interface(fmu_path(model))
    stop = 1.0
    options = dict(stop_time=stop, output_interval=1e-3, output=interface.real_outputs, fmi_type=fmi_type,
                   input=input_signal(interface, stop, moving=fmi_type == "CoSimulation"))
    if fmi_type == "ModelExchange":
        options.update(solver="CVode", relative_tolerance=1e-8)
    three = simulate_fmu(fmi3_path(model), **options)
    two = simulate_fmu(fmu_path(model), **options)
    assert_agree(three, two, interface.real_outputs, f"{model} {fmi_type}")
    assert any(np.max(np.abs(two[n])) > 0 for n in interface.real_outputs), f"{model}: nothing moved"


#: Runs in a fresh Python: instantiates the FMI 3.0 FMU, restores the state
#: whose bytes are in argv[2] (or, without it, runs 0.2 s and writes its
#: state there), then runs 0.2 s more and prints the outputs' last values.
CHILD = r"""
import sys
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave
path, state_file, restore = sys.argv[1], sys.argv[2], sys.argv[3] == "restore"
md = read_model_description(path)
outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]
slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(path),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="child")
slave.instantiate()
slave.enterInitializationMode(startTime=0.0)
slave.exitInitializationMode()
h, t = 1e-3, 0.0
if restore:
    with open(state_file, "rb") as f:
        state = slave.deserializeFMUState(f.read())
    slave.setFMUState(state)
    slave.freeFMUState(state)
    t = 0.2
else:
    for n in range(200):
        slave.doStep(n * h, h)
    state = slave.getFMUState()
    with open(state_file, "wb") as f:
        f.write(slave.serializeFMUState(state))
    slave.freeFMUState(state)
    t = 0.2
for n in range(200):
    slave.doStep(t + n * h, h)
print(" ".join(repr(v) for v in slave.getFloat64(outputs)))
slave.terminate()
slave.freeInstance()
"""


@pytest.mark.parametrize("model", MODELS)
def test_a_state_serialised_in_one_process_restores_in_another(model, tmp_path):
    state = str(tmp_path / "state.bin")
    run = lambda how: subprocess.run([sys.executable, "-c", CHILD, fmi3_path(model), state, how],
                                     check=True, capture_output=True, text=True, timeout=120).stdout.split()
    straight = run("save")
    assert os.path.getsize(state) > 0
    restored = run("restore")
    assert restored == straight, model
