"""The FMUs under hostile or unusual use through FMPy and ctypes: huge
counts, corrupted states, communication points that jump, and masters with
different step patterns; every test runs for every model (`any_fmu`)."""

import ctypes
import os
import random
from ctypes import POINTER, c_double, c_size_t, c_uint, c_void_p

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from fmu_log import Capture
from fmu_models import Interface


def started(fmu, name, integers=()):
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.log = Capture()
    s.instantiate(callbacks=s.log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for key, value in integers:
        s.setInteger([vr[key]], [value])
    s.exitInitializationMode()
    return vr, s


def run_steps(fmu, name, steps, integers):
    """Every running RMS after `steps`, the driven inputs held constant."""
    model = Interface(fmu)
    vr, s = started(fmu, name, integers)
    model.hold(s)
    t = 0.0
    for h in steps:
        s.doStep(t, h)
        t += h
    rms = s.getReal(model.refs(model.rms))
    s.terminate()
    s.freeInstance()
    return rms


def uneven(end, seed):
    rng = random.Random(seed)
    steps, t = [], 0.0
    while True:
        h = rng.uniform(1e-4, 3e-3)
        if t + h >= end - 1e-4:
            steps.append(end - t)
            return steps
        steps.append(h)
        t += h


def test_rms_is_the_same_for_any_step_pattern(rms_fmu):
    model = Interface(rms_fmu)
    assert model.rms
    # Every start mode the model has (the shell alone starts at rest only).
    starts = [(("start.mode", m),) for m in (1, 2)] if "start.mode" in model.vr else [()]
    for integers in starts:
        fixed = run_steps(rms_fmu, "fixed", [1e-3] * 1000, integers)
        # Some RMS may be exactly 0 (the paper excitation is planar: no cabinet.Fz).
        assert all(x >= 0.0 for x in fixed) and any(x > 0.0 for x in fixed), (integers, fixed)
        for name, steps in [("uneven", uneven(1.0, 5)), ("tiny-last", [1e-3] * 1000 + [1e-16]), ("one", [1.0])]:
            other = run_steps(rms_fmu, name, steps, integers)
            for a, b in zip(other, fixed):
                assert abs(a - b) <= 1e-9 * b, (integers, name, other, fixed)


def test_every_sampled_bit_flip_of_a_state_is_refused(any_fmu):
    model = Interface(any_fmu)
    vr, s = started(any_fmu, "flips")
    for n in range(100):
        model.drive(s, n * 1e-3)
        s.doStep(n * 1e-3, 1e-3)
    good = s.serializeFMUstate(s.getFMUstate())
    watched = model.refs(model.real_outputs + ["time"])
    before = s.getReal(watched)
    rng = random.Random(11)
    bits = rng.sample(range(len(good) * 8), 400)
    for bit in bits:
        bad = bytearray(good)
        bad[bit // 8] ^= 1 << (bit % 8)
        with pytest.raises(FMICallException):
            s.deSerializeFMUstate(bytes(bad))
    assert len(s.log.messages) == len(bits)
    assert all("fmi2DeSerializeFMUstate" in t for t in s.log.texts)
    assert s.getReal(watched) == before
    s.setFMUstate(s.deSerializeFMUstate(good))
    s.doStep(0.1, 1e-3)
    s.terminate()
    s.freeInstance()


def test_a_jump_of_the_communication_point_is_refused(any_fmu):
    vr, s = started(any_fmu, "jump")
    with pytest.raises(FMICallException):
        s.doStep(9.0, 1e3)
    s.doStep(0.0, 1e-3)
    with pytest.raises(FMICallException):
        s.doStep(1e-3 * 1.005, 1e-3)
    s.doStep(1e-3, 1e-3)
    assert s.getReal([vr["time"]])[0] == pytest.approx(2e-3, abs=1e-18)
    s.terminate()
    s.freeInstance()


def test_huge_counts_are_refused_before_any_array_is_read(any_fmu):
    md = read_model_description(any_fmu)
    lib = ctypes.CDLL(os.path.join(extract(any_fmu), "binaries", "linux64", f"{md.coSimulation.modelIdentifier}.so"))
    lib.fmi2Instantiate.restype = c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                    c_void_p, ctypes.c_int, ctypes.c_int]
    lib.fmi2GetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    lib.fmi2SetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    lib.fmi2EnterInitializationMode.argtypes = [c_void_p]
    lib.fmi2FreeInstance.argtypes = [c_void_p]
    log = Capture()
    guid = md.guid.encode()
    c = lib.fmi2Instantiate(b"counts", 1, guid, None, log.pointer(), 0, 0)
    lib.fmi2EnterInitializationMode(c)
    vr = (c_uint * 1)(1)
    value = (c_double * 1)(0.0)
    for n in [2 ** 32, 2 ** 64 - 1]:
        assert lib.fmi2GetReal(c, vr, n, value) == 3
        assert lib.fmi2SetReal(c, vr, n, value) == 3
    assert any("nvr = 4294967296 exceeds the" in t for t in log.texts), log.texts
    lib.fmi2FreeInstance(c)
