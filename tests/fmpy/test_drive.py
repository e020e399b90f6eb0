"""CompressorDrive through FMPy: the crank speed of a whole thermostat cycle
against the closed form of docs/model.md §12 (written again here from the
documentation, independently of the Rust code), and its output derivative
through fmi2GetRealOutputDerivatives."""

import math

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import model_fmu

NOMINAL, RAMP, ON, OFF, TAU = 50.0, 0.2, 6.0, 3.0, 0.1  # the paper preset's drive


def closed_form(s, cycles=1):
    """Speed [Hz] and rate [Hz/s] at time s: the table of docs/model.md §12."""
    period = ON + OFF
    k = min(math.floor(s / period), cycles - 1)
    u = s - k * period
    r = min(ON / RAMP, 1.0)
    decay = math.exp(-OFF / TAU)
    a, b = (1.0 - r) * decay, r * NOMINAL * decay
    start = b * (1.0 - a ** k) / (1.0 - a)
    if u < min(RAMP, ON):
        rate = (NOMINAL - start) / RAMP
        return start + rate * u, rate
    if u < ON:
        return NOMINAL, 0.0
    speed = (start + (NOMINAL - start) * r) * math.exp(-(u - ON) / TAU)
    return speed, -speed / TAU


def test_a_thermostat_cycle_is_the_documented_speed_history():
    fmu = model_fmu("CompressorDrive")
    md = read_model_description(fmu)
    assert float(md.defaultExperiment.stopTime) == ON + OFF
    assert md.coSimulation.maxOutputDerivativeOrder == 1
    # Two cycles: the second ramp starts from what is left of the first coast-down.
    result = simulate_fmu(fmu, stop_time=2 * (ON + OFF), output_interval=1e-3,
                          start_values={"drive.cycles": 2}, output=["crank.speed", "crank.speedRate"])
    assert len(result) > 18000
    for row in result:
        speed, rate = closed_form(row["time"], cycles=2)
        # FMPy's time is n * 1e-3 rounded; |f'| <= 500 Hz/s moves f by 1e-12 at most.
        assert abs(row["crank.speed"] - speed) <= 1e-9, row
        assert abs(row["crank.speedRate"] - rate) <= 1e-9 * (1.0 + abs(rate)), row
    # The run saw the start, the steady phase and the coast-down.
    assert result["crank.speed"].max() == NOMINAL
    assert result["crank.speedRate"].min() < -0.9 * NOMINAL / TAU


def test_the_output_derivative_is_the_speed_rate():
    fmu = model_fmu("CompressorDrive")
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="drive-derivative")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0
    for target in [0.125, 3.0, 6.0, 6.0625, 8.5]:
        s.doStep(t, target - t)
        t = target
        [derivative] = s.getRealOutputDerivatives([vr["crank.speed"]], [1])
        assert abs(derivative - closed_form(t)[1]) <= 1e-9 * (1.0 + abs(derivative)), t
    s.terminate()
    s.freeInstance()
