"""The FMUs as FMPy sees them: validation, dump, FMU states across processes,
threads, unloading and errors for every model (`any_fmu`); CompressorSuspension's
simulation against the Rust library's exact results (`fmu`)."""

import io
import math
import os
import subprocess
import sys
import threading
from contextlib import redirect_stdout

import numpy as np

from fmpy import dump, extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from fmu_log import Capture
from fmu_models import Interface

OUTPUTS = ["sensor.ax", "sensor.ay", "sensor.az", "rms.x", "rms.y", "rms.z", "rms.objective"]


def test_validator_reports_nothing(any_fmu):
    assert validate_fmu(any_fmu) == []


def test_dump_lists_every_variable(any_fmu):
    text = io.StringIO()
    with redirect_stdout(text):
        dump(any_fmu)
    listing = text.getvalue()
    md = read_model_description(any_fmu)
    assert f"Variables          {len(md.modelVariables)}" in listing
    shown = [v for v in md.modelVariables if v.causality in ("input", "output")]
    assert shown
    for v in shown:
        assert v.name in listing and v.description in listing, v.name
    assert "Co-Simulation" in listing and md.coSimulation.modelIdentifier in listing


def test_compressor_dump_shows_its_inputs_and_outputs(fmu):
    md = read_model_description(fmu)
    shown = [v for v in md.modelVariables if v.causality in ("input", "output")]
    # crank.speed, the 12 shell-motion inputs, crank.speedRate, and 33 outputs.
    inputs = [v.name for v in shown if v.causality == "input"]
    assert inputs[0] == "crank.speed" and inputs[-1] == "crank.speedRate" and len(inputs) == 14, inputs
    assert len(shown) - len(inputs) == 33


def exact_sensor(report, times):
    """a(t) = sum Re(A_h exp(i h w t)) from the library's harmonics."""
    result = {axis: np.zeros_like(times) for axis in "xyz"}
    for h in report["sensor_harmonics"]:
        phase = 2 * math.pi * h["frequency_hz"] * times
        for axis in "xyz":
            re, im = h[axis]
            result[axis] += re * np.cos(phase) - im * np.sin(phase)
    return result


def test_simulation_reproduces_the_rust_steady_state(fmu, report):
    rust = report()
    result = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-3, output=OUTPUTS)
    times = result["time"]
    exact = exact_sensor(rust, times)
    for axis in "xyz":
        error = np.max(np.abs(result[f"sensor.a{axis}"] - exact[axis]))
        assert error < 1e-6 * 10.0, (axis, error)
    for axis in "xyz":
        assert abs(result[f"rms.{axis}"][-1] - rust["rms"][axis]) < 1e-6 * rust["rms"][axis]
    assert abs(result["rms.objective"][-1] - rust["objective"]) < 1e-6 * rust["objective"]


def test_start_values_select_the_spring_design(fmu, report):
    rust = report("--preset", "paper-design", "--set", "spring.d=1.8e-3", "--set", "spring.material=chromeSilicon")
    start = {"spring.mode": 1, "spring.d": 1.8e-3, "spring.D": 13.9e-3, "spring.material": 4}
    result = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3, start_values=start,
                          output=OUTPUTS + ["derived.spring.K", "derived.spring.L0"])
    assert abs(result["derived.spring.K"][-1] - rust["spring"]["K"]) < 1e-9 * rust["spring"]["K"]
    assert abs(result["derived.spring.L0"][-1] - rust["spring"]["L0"]) < 1e-12
    assert abs(result["rms.objective"][-1] - rust["objective"]) < 1e-6 * rust["objective"]


def test_from_rest_the_response_converges(fmu, report):
    rust = report()
    result = simulate_fmu(fmu, stop_time=30.0, output_interval=1e-3, output=OUTPUTS,
                          start_values={"start.mode": 1, "rms.startTime": 29.0})
    assert abs(result["rms.objective"][-1] - rust["objective"]) < 1e-3 * rust["objective"]


STATE_SCRIPT = r"""
import sys, numpy as np
from fmpy import extract
from fmpy.fmi2 import FMU2Slave
tests, fmu, mode, path = sys.argv[1:5]
sys.path.insert(0, tests)
from fmu_models import Interface
model = Interface(fmu)
slave = FMU2Slave(guid=model.md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=model.identifier, instanceName=mode)
slave.instantiate()
h = 1e-3
if mode == "save":
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode(); slave.exitInitializationMode()
    for n in range(300):
        model.drive(slave, n * h)
        slave.doStep(n * h, h)
    state = slave.getFMUstate()
    open(path + ".state", "wb").write(bytes(slave.serializeFMUstate(state)))
else:
    state = slave.deSerializeFMUstate(open(path + ".state", "rb").read())
    slave.setFMUstate(state)
values = []
for n in range(300, 600):
    model.drive(slave, n * h)
    slave.doStep(n * h, h)
    values.append(slave.getReal(model.refs(model.real_outputs)))
np.save(path + "." + mode + ".npy", np.array(values))
slave.terminate(); slave.freeInstance()
"""


def test_fmu_state_restores_bit_identically_in_another_process(any_fmu, tmp_path):
    script = tmp_path / "state.py"
    script.write_text(STATE_SCRIPT)
    base = str(tmp_path / "run")
    tests = os.path.dirname(os.path.abspath(__file__))
    for mode in ["save", "load"]:
        subprocess.run([sys.executable, str(script), tests, any_fmu, mode, base], check=True)
    saved = np.load(base + ".save.npy")
    loaded = np.load(base + ".load.npy")
    assert saved.shape == (300, len(Interface(any_fmu).real_outputs))
    assert np.any(saved != 0.0)
    assert np.array_equal(saved.view(np.uint64), loaded.view(np.uint64))


def slave_of(fmu, name):
    md = read_model_description(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return md, slave


def test_instances_created_stepped_and_freed_on_different_threads(any_fmu):
    md, slave = slave_of(any_fmu, "threads")
    model = Interface(any_fmu)
    watched = model.refs(model.real_outputs)
    results = []

    def create():
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()

    def step():
        # Communication points as FMPy computes them: start + n * interval.
        for n in range(500):
            t, t_next = n * 1e-3, (n + 1) * 1e-3
            model.drive(slave, t)
            slave.doStep(t, t_next - t)
            results.append(slave.getReal(watched))

    def free():
        slave.terminate()
        slave.freeInstance()

    for job in [create, step, free]:
        t = threading.Thread(target=job)
        t.start()
        t.join()
    # The same run on this thread, in another instance.
    _, other = slave_of(any_fmu, "reference")
    other.instantiate()
    other.setupExperiment(startTime=0.0)
    other.enterInitializationMode()
    other.exitInitializationMode()
    reference = []
    for n in range(500):
        t, t_next = n * 1e-3, (n + 1) * 1e-3
        model.drive(other, t)
        other.doStep(t, t_next - t)
        reference.append(other.getReal(watched))
    other.terminate()
    other.freeInstance()
    assert np.any(np.array(reference) != 0.0)
    assert np.array_equal(np.array(results), np.array(reference))


def test_repeated_load_and_unload_is_safe(any_fmu):
    outputs = Interface(any_fmu).real_outputs
    for k in range(20):
        result = simulate_fmu(any_fmu, stop_time=0.01, output_interval=1e-3, output=outputs)
        assert all(np.all(np.isfinite(result[n])) for n in outputs)


def test_bad_values_raise_and_the_logger_names_them(any_fmu):
    model = Interface(any_fmu)
    ranged = model.first_ranged_parameter()
    md, slave = slave_of(any_fmu, "errors")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log = Capture()
    slave.instantiate(callbacks=log.callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    raised = False
    try:
        slave.setReal([vr[ranged.name]], [float("nan")])
    except Exception:
        raised = True
    assert raised
    prefix = f"fmi2SetReal: {ranged.name} = NaN is out of range: valid is ["
    assert any((m.instance, m.status, m.category) == ("errors", 3, "logStatusError") and m.text.startswith(prefix) for m in log.messages), log.messages
    inside = float(ranged.start) * 1.01 if float(ranged.start) * 1.01 <= float(ranged.max) else float(ranged.start)
    slave.setReal([vr[ranged.name]], [inside])
    slave.exitInitializationMode()
    slave.doStep(0.0, 1e-3)
    assert slave.getReal([vr[ranged.name]]) == [inside]
    slave.terminate()
    slave.freeInstance()


def test_compressor_refuses_a_closing_index_out_of_range(fmu):
    md, slave = slave_of(fmu, "percent")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log = Capture()
    slave.instantiate(callbacks=log.callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    raised = False
    try:
        slave.setReal([vr["spring.xi"]], [150.0])
    except Exception:
        raised = True
    assert raised and any("spring.xi = 150 is out of range: valid is [0.15, 20]" in t for t in log.texts), log.texts
    slave.freeInstance()
