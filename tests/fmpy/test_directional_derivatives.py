"""fmi2GetDirectionalDerivative against central finite differences, through
FMPy: for Model Exchange the derivatives with respect to every state and
input (of fmi2GetDerivatives), for Co-Simulation the outputs with respect to
every input (of fmi2GetReal after fmi2SetReal, no step between).

The models are linear in their states and inputs, so a central difference is
exact up to rounding: each column of the Jacobian must agree within 1e-7 of
that column's largest entry (rounding of differences over a step of 1e-3 of
each variable's nominal size leaves about 1e-10).
"""

from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave

from conftest import MODELS, fmu_path

AGREEMENT = 1e-7
#: The finite-difference step, relative to a variable's nominal size.
RELATIVE_STEP = 1e-3
#: A nominal size by unit, for inputs (states use the FMU's nominals).
INPUT_SIZE = {"m": 1e-4, "rad": 1e-3, "m/s": 1e-2, "rad/s": 1e-1, "N": 10.0, "N.m": 1.0,
              "Hz": 10.0, "Hz/s": 100.0}


def inputs_of(md):
    return [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]


def assert_columns_agree(what, dd, fd):
    scale = np.max(np.abs(fd))
    worst = np.max(np.abs(dd - fd))
    assert worst <= AGREEMENT * max(scale, 1e-300), f"{what}: {worst:e} vs column peak {scale:e}"


def started(md, cls, path, name):
    fmu = cls(guid=md.guid, unzipDirectory=extract(path), instanceName=name,
              modelIdentifier=(md.modelExchange if cls is FMU2Model else md.coSimulation).modelIdentifier)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


@pytest.mark.parametrize("model", MODELS)
def test_model_exchange_jacobian_equals_finite_differences(model):
    path = fmu_path(model)
    md = read_model_description(path)
    nx = md.numberOfContinuousStates
    fmu = started(md, FMU2Model, path, "dd-me")
    while fmu.newDiscreteStates()[0]:
        pass
    fmu.enterContinuousTimeMode()
    fmu.setTime(0.0123)
    x0 = np.zeros(nx)
    fmu.getContinuousStates(x0.ctypes.data_as(POINTER(c_double)), nx)
    nominal = np.zeros(nx)
    fmu.getNominalsOfContinuousStates(nominal.ctypes.data_as(POINTER(c_double)), nx)
    # A state off the start, so that no column vanishes by symmetry of the point.
    x0 = x0 + 0.3 * nominal * np.sin(np.arange(nx) + 1.0)

    def derivatives(x):
        fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), nx)
        dx = np.zeros(nx)
        fmu.getDerivatives(dx.ctypes.data_as(POINTER(c_double)), nx)
        return dx

    states = [d.variable.derivative for d in md.derivatives]
    unknowns = [d.variable.valueReference for d in md.derivatives]
    for j, state in enumerate(states):
        # The crank rotation enters through sines: a smaller step keeps the
        # central difference's truncation (step^2 / 6) below the tolerance.
        step = (1e-5 if state.name == "crank.rotation" else RELATIVE_STEP) * nominal[j]
        up, down = x0.copy(), x0.copy()
        up[j] += step
        down[j] -= step
        fd = (derivatives(up) - derivatives(down)) / (2 * step)
        derivatives(x0)
        dd = np.array(fmu.getDirectionalDerivative(unknowns, [state.valueReference], [1.0]))
        assert_columns_agree(f"{model} d(derivatives)/d({state.name})", dd, fd)
    derivatives(x0)
    for v in inputs_of(md):
        step = RELATIVE_STEP * INPUT_SIZE[v.unit]
        start = float(v.start)
        base = start if start != 0 else 0.0
        fmu.setReal([v.valueReference], [base + step])
        up = derivatives(x0)
        fmu.setReal([v.valueReference], [base - step])
        down = derivatives(x0)
        fmu.setReal([v.valueReference], [base])
        derivatives(x0)
        dd = np.array(fmu.getDirectionalDerivative(unknowns, [v.valueReference], [1.0]))
        assert_columns_agree(f"{model} d(derivatives)/d({v.name})", dd, (up - down) / (2 * step))
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("model", MODELS)
def test_co_simulation_output_jacobian_equals_finite_differences(model):
    path = fmu_path(model)
    md = read_model_description(path)
    fmu = started(md, FMU2Slave, path, "dd-cs")
    for n in range(7):
        fmu.doStep(n * 1e-3, 1e-3)
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type == "Real"]
    checked = 0
    for v in inputs_of(md):
        step = RELATIVE_STEP * INPUT_SIZE[v.unit]
        base = fmu.getReal([v.valueReference])[0]
        fmu.setReal([v.valueReference], [base + step])
        up = np.array(fmu.getReal(outputs))
        fmu.setReal([v.valueReference], [base - step])
        down = np.array(fmu.getReal(outputs))
        fmu.setReal([v.valueReference], [base])
        dd = np.array(fmu.getDirectionalDerivative(outputs, [v.valueReference], [1.0]))
        assert_columns_agree(f"{model} d(outputs)/d({v.name})", dd, (up - down) / (2 * step))
        checked += 1
    assert checked == len(inputs_of(md))
    fmu.terminate()
    fmu.freeInstance()
