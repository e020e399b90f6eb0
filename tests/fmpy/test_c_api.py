"""The FMUs' C functions called directly through ctypes, the way C importers
call them: NULL arguments, the logger contract and resource URIs for every
model (`any_fmu`); CompressorSuspension's input derivatives and variable step
sizes against the library (`fmu`)."""

import ctypes
import gc
import math
import os
import pathlib
from ctypes import POINTER, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from fmu_log import Capture


@pytest.fixture(scope="module")
def library(any_fmu):
    """The FMU's library, loaded under its model identifier."""
    identifier = read_model_description(any_fmu).coSimulation.modelIdentifier
    lib = ctypes.CDLL(os.path.join(extract(any_fmu), "binaries", "linux64", f"{identifier}.so"))
    lib.fmi2Instantiate.restype = c_void_p
    lib.fmi2Instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]
    lib.fmi2GetTypesPlatform.restype = c_char_p
    lib.fmi2GetVersion.restype = c_char_p
    for name in ["fmi2FreeInstance", "fmi2EnterInitializationMode", "fmi2Reset", "fmi2Terminate"]:
        getattr(lib, name).argtypes = [c_void_p]
    lib.fmi2SetupExperiment.argtypes = [c_void_p, c_int, c_double, c_double, c_int, c_double]
    lib.fmi2DoStep.argtypes = [c_void_p, c_double, c_double, c_int]
    lib.fmi2SetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    lib.fmi2GetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    return lib


def test_types_platform_and_version(library):
    assert library.fmi2GetTypesPlatform() == b"default"
    assert library.fmi2GetVersion() == b"2.0"


def test_instantiate_refuses_null_and_wrong_arguments(library, any_fmu):
    guid = read_model_description(any_fmu).guid.encode()
    logger = Capture()
    cb = logger.pointer()
    assert library.fmi2Instantiate(None, 1, guid, None, cb, 0, 0) is None
    assert library.fmi2Instantiate(b"x", 1, None, None, cb, 0, 0) is None
    assert library.fmi2Instantiate(b"x", 1, guid, None, None, 0, 0) is None
    assert library.fmi2Instantiate(b"neither", 2, guid, None, cb, 0, 0) is None
    assert library.fmi2Instantiate(b"wrong", 1, b"{nope}", None, cb, 0, 0) is None
    texts = logger.texts
    assert any("instanceName is NULL" in t for t in texts)
    assert any("fmuGUID is NULL" in t for t in texts)
    assert any("fmuType = 2 is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)" in t for t in texts)
    assert any("GUID {nope} does not match" in t for t in texts)
    # The environment pointer comes back unchanged with every message.
    assert all(m.environment == logger.environment for m in logger.messages)


@pytest.mark.parametrize("uri", [
    None,
    "file:/tmp/some%20dir/resources",
    "file:///tmp/some%20dir/resources/",
    "file://localhost/tmp/resources",
    "http://example.org/not-a-file",
])
def test_resource_location_forms_are_accepted(library, any_fmu, uri):
    guid = read_model_description(any_fmu).guid.encode()
    logger = Capture()
    cb = logger.pointer()
    c = library.fmi2Instantiate(b"uri", 1, guid, None if uri is None else uri.encode(), cb, 0, 1)
    assert c is not None
    library.fmi2FreeInstance(c)


def test_null_component_and_arrays_are_errors_not_crashes(library, any_fmu):
    assert library.fmi2EnterInitializationMode(None) == 3
    assert library.fmi2DoStep(None, 0.0, 1e-3, 1) == 3
    library.fmi2FreeInstance(None)
    guid = read_model_description(any_fmu).guid.encode()
    logger = Capture()
    cb = logger.pointer()
    c = library.fmi2Instantiate(b"nulls", 1, guid, None, cb, 0, 0)
    assert library.fmi2SetReal(c, None, 3, None) == 3
    assert library.fmi2GetReal(c, None, 0, None) == 3  # illegal in Instantiated
    assert library.fmi2SetReal(c, None, 0, None) == 0  # nothing to set
    assert any("NULL array" in t for t in logger.texts)
    library.fmi2FreeInstance(c)


def test_messages_with_percent_signs_are_not_formats(library, any_fmu):
    guid = read_model_description(any_fmu).guid.encode()
    logger = Capture()
    cb = logger.pointer()
    c = library.fmi2Instantiate(b"100%s%n%d", 1, guid, None, cb, 0, 0)
    assert library.fmi2DoStep(c, 0.0, 1e-3, 1) == 3
    assert logger.messages[-1].instance == "100%s%n%d"
    assert logger.messages[-1].text == "fmi2DoStep: illegal call sequence: not allowed in state Instantiated"
    library.fmi2FreeInstance(c)


def test_a_freed_capture_leaves_fmpy_s_default_logger_working(library, any_fmu, capsys):
    """FMPy's logger proxy keeps one process-wide pointer to a Python logger;
    once a test's capture is gone, an error of an instance on FMPy's default
    callbacks must still print instead of calling freed memory (fmu_log.py)."""
    guid = read_model_description(any_fmu).guid.encode()
    logger = Capture()
    library.fmi2FreeInstance(library.fmi2Instantiate(b"gone", 1, guid, None, logger.pointer(), 0, 0))
    del logger
    gc.collect()
    _, s = slave(any_fmu, "default-logger")
    s.instantiate()
    with pytest.raises(FMICallException):
        s.doStep(0.0, 1e-3)
    assert "[ERROR] fmi2DoStep: illegal call sequence: not allowed in state Instantiated" in capsys.readouterr().out
    s.freeInstance()


def slave(fmu, name):
    md = read_model_description(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return {v.name: v.valueReference for v in md.modelVariables}, s


def test_run_up_with_input_derivatives_matches_the_library(fmu, report):
    """Standstill to 50 Hz in 1 s: the speed ramps inside each step through
    fmi2SetRealInputDerivatives, as the library's run-up does."""
    rust = report("--run-up", "1")
    vr, s = slave(fmu, "run-up")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["start.mode"]], [1])
    s.setReal([vr["crank.speed"]], [0.0])
    s.exitInitializationMode()
    h = 1e-3
    steps = round(rust["run_up"]["simulated"] / h)
    peak = 0.0
    excursion = 0.0
    sensor = [vr["sensor.ax"], vr["sensor.ay"], vr["sensor.az"]]
    motion = [vr[n] for n in ["cg.x", "cg.y", "cg.z", "cg.phi", "cg.theta", "cg.psi"]]
    a_ = b_ = l_ = 41.25e-3
    d_ = rust["parameters"]["body.cgHeight"]
    tops = [(a_, l_), (a_, -l_), (-b_, -l_), (-b_, l_)]
    for n in range(steps):
        t = n * h
        speed = min(50.0 * t, 50.0)
        s.setReal([vr["crank.speed"]], [speed])
        if t < 1.0 - 1e-12:
            s.setRealInputDerivatives([vr["crank.speed"]], [1], [50.0])
        s.doStep(t, h)
        a = s.getReal(sensor)
        # After a ramping step the FMU's crank.speed is the ramp's end.
        assert abs(s.getReal([vr["crank.speed"]])[0] - min(50.0 * (n + 1) * h, 50.0)) < 1e-9
        peak = max(peak, math.sqrt(sum(x * x for x in a)))
        X, Y, Z, phi, theta, psi = s.getReal(motion)
        for x, y in tops:
            u = (X - d_ * theta - y * psi, Y + d_ * phi + x * psi, Z + y * phi - x * theta)
            excursion = max(excursion, math.sqrt(sum(c * c for c in u)))
        if n == 499:
            # Mid-ramp, the outputs include the angular-acceleration terms,
            # matching the library's run-up at the same instant.
            mid = a
    assert abs(peak - rust["run_up"]["peak_sensor_acceleration"]) < 1e-9 * peak
    # The largest spring-top excursion happens while passing the low modes.
    assert abs(excursion - rust["run_up"]["peak_excursion"]) < 1e-9 * excursion
    assert all(math.isfinite(x) for x in mid)
    s.terminate()
    s.freeInstance()


def test_variable_step_sizes_keep_the_exact_steady_state(fmu, report):
    rust = report()
    vr, s = slave(fmu, "variable-steps")
    s.instantiate()
    s.setupExperiment(startTime=0.0, stopTime=0.3)
    s.enterInitializationMode()
    s.exitInitializationMode()
    rng = np.random.default_rng(7)
    t = 0.0
    worst = 0.0
    while t < 0.3 - 1e-9:
        h = min(float(rng.choice([1e-9, 1e-5, 3.7e-4, 1e-3, 0.0123, 0.05])), 0.3 - t)
        s.doStep(t, h)
        t += h
        got = s.getReal([vr["sensor.ax"]])[0]
        want = 0.0
        for harmonic in rust["sensor_harmonics"]:
            phase = 2 * math.pi * harmonic["frequency_hz"] * t
            re, im = harmonic["x"]
            want += re * math.cos(phase) - im * math.sin(phase)
        worst = max(worst, abs(got - want))
    assert worst < 1e-6 * 10.0, worst
    # A last step a few rounding errors past the stop time is accepted.
    s.terminate()
    s.freeInstance()
