"""Every model's Co-Simulation outputs against reference results recorded
from the FMUs of commit 3afc0a4 (before the Model Exchange redesign): each
output may differ from its reference by rounding only, at most 1e-13 of its
peak over the run.

The scenarios start from the paper preset: on the periodic steady state, and
from rest through a ramped crank speed with moving shell or load inputs (each
with its input derivative), with `rms.startTime` inside the run. The reference
CSV files in `tests/reference/` were written by this module with
`UPDATE_REFERENCE=1`; they are data, not expectations tuned to a result.
"""

import csv
import math
import os

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import MODELS, fmu_path

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = os.path.join(ROOT, "tests", "reference")

#: The largest difference from the reference, relative to each output's peak.
ROUNDING = 1e-13

#: Communication step [s], steps per run and the recording stride.
STEP = 1e-3
STEPS = 300
STRIDE = 5

AMPLITUDE = {"m": 2e-5, "rad": 2e-4, "m/s": 2e-3, "rad/s": 2e-2, "N": 2.0, "N.m": 0.1}


def input_value(unit, k, t):
    """A smooth test input and its time derivative."""
    a = AMPLITUDE[unit]
    w = 2 * math.pi * (17.0 + 3.0 * k)
    return a * math.sin(w * t + k), a * w * math.cos(w * t + k)


def scenarios(md):
    names = {v.name for v in md.modelVariables}
    found = ["periodic"] if "start.mode" in names else []
    if md.modelName != "CompressorDrive":
        found.append("driven")
    else:
        found.append("cycle")
    return found


def run(path, scenario):
    md = read_model_description(path)
    variables = {v.name: v for v in md.modelVariables}
    outputs = [v for v in md.modelVariables
               if v.type == "Real" and v.causality in ("output", "calculatedParameter")]
    # crank.speedRate came after the reference: it stays at its start, 0, as then.
    inputs = [v for v in md.modelVariables
              if v.causality == "input" and v.name not in ("crank.speed", "crank.speedRate")]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="reference")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    driven = scenario == "driven"
    if driven and "start.mode" in variables:
        slave.setInteger([variables["start.mode"].valueReference], [1])
    if driven and "rms.startTime" in variables:
        slave.setReal([variables["rms.startTime"].valueReference], [0.05])
    if driven and "crank.speed" in variables:
        slave.setReal([variables["crank.speed"].valueReference], [0.0])
    slave.exitInitializationMode()
    step, steps = (STEP, STEPS) if scenario != "cycle" else (0.01, 900)
    rows = []
    vrs = [v.valueReference for v in outputs]
    for n in range(steps):
        t = n * step
        if driven:
            if "crank.speed" in variables:
                vr = variables["crank.speed"].valueReference
                speed, rate = (250.0 * t, 250.0) if t < 0.2 - 1e-12 else (50.0, 0.0)
                slave.setReal([vr], [speed])
                slave.setRealInputDerivatives([vr], [1], [rate])
            for k, v in enumerate(inputs):
                value, rate = input_value(v.unit, k, t)
                slave.setReal([v.valueReference], [value])
                slave.setRealInputDerivatives([v.valueReference], [1], [rate])
        slave.doStep(t, step)
        if (n + 1) % STRIDE == 0:
            rows.append([t + step] + slave.getReal(vrs))
    slave.terminate()
    slave.freeInstance()
    return [v.name for v in outputs], rows


def reference_file(model, scenario):
    return os.path.join(REFERENCE, f"{model}-{scenario}.csv")


CASES = [(m, s) for m in MODELS for s in scenarios(read_model_description(fmu_path(m)))]


@pytest.mark.parametrize("model,scenario", CASES)
def test_outputs_equal_the_reference_up_to_rounding(model, scenario):
    names, rows = run(fmu_path(model), scenario)
    path = reference_file(model, scenario)
    if os.environ.get("UPDATE_REFERENCE") == "1":
        os.makedirs(REFERENCE, exist_ok=True)
        with open(path, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["time"] + names)
            for row in rows:
                w.writerow([repr(x) for x in row])
        return
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader)
        reference = [[float(x) for x in row] for row in reader]
    # Outputs added after the reference was recorded are not compared.
    assert set(header[1:]) <= set(names), set(header[1:]) - set(names)
    assert len(reference) == len(rows)
    column = {name: k + 1 for k, name in enumerate(names)}
    for j, name in enumerate(header[1:], start=1):
        want = [row[j] for row in reference]
        got = [row[column[name]] for row in rows]
        peak = max(abs(x) for x in want)
        worst = max(abs(a - b) for a, b in zip(got, want))
        assert worst <= ROUNDING * peak, f"{model} {scenario} {name}: {worst:e} > {ROUNDING} x peak {peak:e}"
