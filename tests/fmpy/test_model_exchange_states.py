"""FMU states of Model Exchange instances, through FMPy: a state taken in
continuous-time mode and restored after the states, the time and the inputs
moved gives bit for bit the same continuous states and derivatives; its
serialized bytes restore in a fresh instance to the same.
"""

from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

from conftest import MODELS, fmu_path


def continuous(md, path, name):
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    while fmu.newDiscreteStates()[0]:
        pass
    fmu.enterContinuousTimeMode()
    return fmu


def vectors(fmu, nx):
    """The continuous states and their derivatives."""
    x, dx = np.zeros(nx), np.zeros(nx)
    if nx:
        fmu.getContinuousStates(x.ctypes.data_as(POINTER(c_double)), nx)
        fmu.getDerivatives(dx.ctypes.data_as(POINTER(c_double)), nx)
    return x, dx


def move(fmu, md, nx, t):
    """Moves the time, the states and every real input."""
    fmu.setTime(t)
    if nx:
        x, _ = vectors(fmu, nx)
        nominal = np.zeros(nx)
        fmu.getNominalsOfContinuousStates(nominal.ctypes.data_as(POINTER(c_double)), nx)
        x = x + 0.2 * nominal * np.cos(np.arange(nx) + t)
        fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), nx)
    for k, v in enumerate(v for v in md.modelVariables if v.causality == "input" and v.type == "Real"):
        fmu.setReal([v.valueReference], [float(v.start) * 0.9 + 1e-3 * (k + 1)])


@pytest.mark.parametrize("model", MODELS)
def test_an_me_state_restores_bit_for_bit(model):
    path = fmu_path(model)
    md = read_model_description(path)
    nx = md.numberOfContinuousStates
    fmu = continuous(md, path, "me-state")
    move(fmu, md, nx, 0.0137)
    saved = fmu.getFMUstate()
    x0, dx0 = vectors(fmu, nx)
    move(fmu, md, nx, 0.0421)
    x1, dx1 = vectors(fmu, nx)
    assert nx == 0 or not np.array_equal(dx0, dx1)
    fmu.setFMUstate(saved)
    x, dx = vectors(fmu, nx)
    assert x.tobytes() == x0.tobytes() and dx.tobytes() == dx0.tobytes()
    data = fmu.serializeFMUstate(saved)
    other = continuous(md, path, "me-state-other")
    restored = other.deSerializeFMUstate(data)
    other.setFMUstate(restored)
    x, dx = vectors(other, nx)
    assert x.tobytes() == x0.tobytes() and dx.tobytes() == dx0.tobytes()
    for f, s in ((fmu, saved), (other, restored)):
        f.freeFMUstate(s)
        f.terminate()
        f.freeInstance()
