"""Every model as Model Exchange, integrated by FMPy's CVode, against its own
Co-Simulation result: each output within 1e-6 of its peak over the run.

Two scenarios per model, as in test_reference_results.py: the periodic start
(where the model has `start.mode`) and a run-up from rest with the crank speed
ramped 0 -> 50 Hz over 0.2 s and every other input moving. The inputs are
piecewise linear on the 1 ms grid, so Co-Simulation (value and input
derivative at each step start) and Model Exchange (the inputs set at every
right-hand side evaluation) see the same functions of time;
the crank's acceleration reaches Model Exchange through `crank.speedRate`.
The drive runs its start, switch-off and restart cycle, whose switches are
time events.
"""

import math

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import MODELS, fmu_path

#: CVode's relative tolerance (FMPy sets the absolute ones from the nominals).
RELATIVE_TOLERANCE = 1e-10
#: The largest ME - CS difference, relative to each output's peak.
AGREEMENT = 1e-6

STEP = 1e-3
STEPS = 300
#: The crank run-up: rate [Hz/s] until RAMP_END [s], then 50 Hz held.
RAMP_RATE, RAMP_END = 250.0, 0.2

AMPLITUDE = {"m": 2e-5, "rad": 2e-4, "m/s": 2e-3, "rad/s": 2e-2, "N": 2.0, "N.m": 0.1}


def moving_input(unit, k, t):
    a = AMPLITUDE[unit]
    return a * math.sin(2 * math.pi * (17.0 + 3.0 * k) * t + k)


def piecewise_input(unit, k, t):
    """moving_input interpolated linearly between the nodes of the 1 ms grid."""
    n = math.floor(t / STEP + 1e-9)
    left, right = moving_input(unit, k, n * STEP), moving_input(unit, k, (n + 1) * STEP)
    return left + (right - left) * (t - n * STEP) / STEP


def crank_speed(t):
    return RAMP_RATE * t if t < RAMP_END - 1e-12 else RAMP_RATE * RAMP_END


def scenarios(md):
    names = {v.name for v in md.modelVariables}
    if md.modelName == "CompressorDrive":
        return ["cycle"]
    return (["periodic"] if "start.mode" in names else []) + ["run-up"]


def setup(md, scenario):
    """Start values, the moving inputs and the grid of one scenario."""
    variables = {v.name: v for v in md.modelVariables}
    start = {}
    if scenario == "run-up":
        if "start.mode" in variables:
            start["start.mode"] = 1
        if "rms.startTime" in variables:
            start["rms.startTime"] = 0.05
    moving = [v for v in md.modelVariables
              if v.causality == "input" and v.name not in ("crank.speed", "crank.speedRate")]
    crank = scenario == "run-up" and "crank.speed" in variables
    step, steps = (0.01, 900) if scenario == "cycle" else (STEP, STEPS)
    return start, (moving if scenario == "run-up" else []), crank, step, steps


def co_simulation(path, md, scenario, outputs):
    start, moving, crank, step, steps = setup(md, scenario)
    variables = {v.name: v for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for name, value in start.items():
        vr = [variables[name].valueReference]
        slave.setInteger(vr, [value]) if isinstance(value, int) else slave.setReal(vr, [value])
    if crank:
        slave.setReal([variables["crank.speed"].valueReference], [0.0])
    slave.exitInitializationMode()
    vrs = [variables[name].valueReference for name in outputs]
    rows = []
    for n in range(steps):
        t = n * step
        if crank:
            vr = variables["crank.speed"].valueReference
            slave.setReal([vr], [crank_speed(t)])
            slave.setRealInputDerivatives([vr], [1], [(crank_speed(t + step) - crank_speed(t)) / step])
        for k, v in enumerate(moving):
            now, later = moving_input(v.unit, k, t), moving_input(v.unit, k, t + step)
            slave.setReal([v.valueReference], [now])
            slave.setRealInputDerivatives([v.valueReference], [1], [(later - now) / step])
        slave.doStep(t, step)
        rows.append(slave.getReal(vrs))
    slave.terminate()
    slave.freeInstance()
    return np.array(rows)


def model_exchange(path, md, scenario, outputs):
    """FMPy's simulate_fmu where no input moves; with moving inputs FMPy's CVode
    over FMPy's ME calls, the inputs set at every right-hand side evaluation.
    (simulate_fmu sets inputs only at output points and root-function calls,
    so inside CVode's steps they hold: a zero-order hold that would make this
    comparison measure FMPy's input sampling, not the model.)"""
    start, moving, crank, step, steps = setup(md, scenario)
    if not (crank or moving):
        result = simulate_fmu(path, fmi_type="ModelExchange", solver="CVode",
                              relative_tolerance=RELATIVE_TOLERANCE, start_time=0.0,
                              stop_time=steps * step, output_interval=step,
                              start_values=start, output=outputs, validate=True)
        # Events add rows at their times; one row per grid point is kept.
        rows = {round(t / step): row for t, row in zip(result["time"], result)}
        return np.array([[rows[n][name] for name in outputs] for n in range(1, steps + 1)])
    return driven_model_exchange(path, md, start, moving, crank, step, steps, outputs)


def driven_model_exchange(path, md, start, moving, crank, step, steps, outputs):
    from ctypes import POINTER, c_double, c_uint32
    from fmpy.fmi2 import FMU2Model
    from fmpy.sundials import CVodeSolver

    variables = {v.name: v for v in md.modelVariables}
    names = [v.name for v in moving] + (["crank.speed", "crank.speedRate"] if crank else [])
    vrs = (c_uint32 * len(names))(*[variables[n].valueReference for n in names])
    values = (c_double * len(names))()
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")

    ramp = {"ended": False}

    def set_inputs(t):
        for k, v in enumerate(moving):
            values[k] = piecewise_input(v.unit, k, t)
        if crank:
            values[len(moving)] = crank_speed(t)
            # Left-continuous until the ramp's end has been passed.
            ramping = t < RAMP_END + 1e-12 and not ramp["ended"]
            values[len(moving) + 1] = RAMP_RATE if ramping else 0.0
        fmu.fmi2SetReal(fmu.component, vrs, len(names), values)

    def set_time(t):
        fmu.setTime(t)
        set_inputs(t)

    class Inputs:
        """What CVodeSolver's root function applies (the model has none)."""
        apply = staticmethod(set_inputs)

    def events():
        while True:
            update = fmu.newDiscreteStates()
            if not update[0]:
                return update[4], update[5]

    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in start.items():
        vr = [variables[name].valueReference]
        fmu.setInteger(vr, [value]) if isinstance(value, int) else fmu.setReal(vr, [value])
    set_inputs(0.0)
    fmu.exitInitializationMode()
    defined, next_event = events()
    fmu.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    solver = CVodeSolver(nx=nx, nz=0, get_x=fmu.getContinuousStates,
                         set_x=fmu.setContinuousStates, get_dx=fmu.getDerivatives,
                         get_z=fmu.getEventIndicators,
                         get_nominals=fmu.getNominalsOfContinuousStates, set_time=set_time,
                         startTime=0.0, maxStep=step, relativeTolerance=RELATIVE_TOLERANCE,
                         input=Inputs())
    out = [variables[n].valueReference for n in outputs]
    rows = []
    for n in range(1, steps + 1):
        target = n * step
        _, _, t = solver.step(target - step, target)
        assert abs(t - target) < 1e-12, (t, target)
        set_time(target)
        fmu.completedIntegratorStep()
        restart = crank and abs(target - RAMP_END) < 1e-12
        if defined and abs(target - next_event) < 1e-12:
            fmu.enterEventMode()
            defined, next_event = events()
            fmu.enterContinuousTimeMode()
            restart = True
        rows.append(fmu.getReal(out))
        if restart:
            ramp["ended"] = target >= RAMP_END - 1e-12
            set_inputs(target)  # the values after the discontinuity
            solver.reset(target)
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


CASES = [(m, s) for m in MODELS for s in scenarios(read_model_description(fmu_path(m)))]


@pytest.mark.parametrize("model,scenario", CASES)
def test_model_exchange_equals_co_simulation(model, scenario):
    path = fmu_path(model)
    md = read_model_description(path)
    assert md.modelExchange is not None and md.coSimulation is not None
    outputs = [v.name for v in md.modelVariables if v.type == "Real" and v.causality == "output"]
    cs = co_simulation(path, md, scenario, outputs)
    me = model_exchange(path, md, scenario, outputs)
    assert cs.shape == me.shape
    unit = {v.name: v.unit for v in md.modelVariables}
    peaks = np.max(np.abs(cs), axis=0)
    assert np.count_nonzero(peaks) >= len(outputs) // 2, "the scenario moves too little"
    for j, name in enumerate(outputs):
        peak = peaks[j]
        if peak == 0:
            # An output the preset keeps at zero (a symmetric direction) is
            # held to the peak of its unit's other outputs.
            peak = max(p for p, n in zip(peaks, outputs) if unit[n] == unit[name])
        difference = me[:, j] - cs[:, j]
        if name == "crank.angle":
            # The angle is wrapped to [0, 2 pi): compare it on the circle.
            difference = (difference + math.pi) % (2 * math.pi) - math.pi
        worst = np.max(np.abs(difference))
        assert worst <= AGREEMENT * peak, \
            f"{model} {scenario} {name}: ME - CS {worst:e} > {AGREEMENT} x peak {peak:e}"
