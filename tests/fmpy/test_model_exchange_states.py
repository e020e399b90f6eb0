"""FMU states of Model Exchange instances, through FMPy: a state taken in
continuous-time mode and restored after the states, the time and the inputs
moved gives bit for bit the same continuous states and derivatives; its
serialized bytes restore in a fresh instance to the same; and bytes from a
Co-Simulation instance are refused by an ME one with fmi2Error and a message
naming both interfaces, the instance left as it was (docs/fmu.md, FMU
states), so the standard's way on after an fmi2Error, fmi2SetFMUstate of a
state saved before, works.
"""

from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave

from conftest import MODELS, fmu_path
from fmu_log import Capture


def continuous(md, path, name, callbacks=None):
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
    fmu.instantiate(callbacks=callbacks)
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


@pytest.mark.parametrize("model", MODELS)
def test_a_co_simulation_state_is_refused_by_model_exchange(model):
    path = fmu_path(model)
    md = read_model_description(path)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs-state")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.doStep(0.0, 1e-3)
    cs_state = slave.getFMUstate()
    data = slave.serializeFMUstate(cs_state)
    slave.freeFMUstate(cs_state)
    slave.terminate()
    slave.freeInstance()
    log = Capture()
    fmu = continuous(md, path, "me-refuses", log.callbacks)
    nx = md.numberOfContinuousStates
    move(fmu, md, nx, 0.0137)
    saved = fmu.getFMUstate()
    before = vectors(fmu, nx)
    with pytest.raises(FMICallException) as refused:
        fmu.deSerializeFMUstate(data)
    assert refused.value.status == 3  # fmi2Error
    last = log.messages[-1]
    assert (last.instance, last.status, last.category) == ("me-refuses", 3, "logStatusError"), log.messages
    assert last.text == ("fmi2DeSerializeFMUstate: the FMU state is of a Co-Simulation "
                         "instance, not of this Model Exchange instance")
    after = vectors(fmu, nx)
    assert all(a.tobytes() == b.tobytes() for a, b in zip(before, after))
    move(fmu, md, nx, 0.0421)
    fmu.setFMUstate(saved)
    assert all(a.tobytes() == b.tobytes() for a, b in zip(before, vectors(fmu, nx)))
    fmu.freeFMUstate(saved)
    fmu.terminate()
    fmu.freeInstance()
