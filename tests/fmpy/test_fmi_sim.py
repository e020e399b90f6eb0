"""rust-fmi's `fmi-sim` (crates.io, installed by scripts/setup) runs every
model's FMI 3.0 FMU in Co-Simulation and Model Exchange, with the driven
inputs' test signal from a CSV file, and gives the outputs of the same run
of the model's FMI 2.0 FMU within 1e-12 of each output's peak."""

import csv
import math
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import MODELS, fmu_path
from fmu_models import Interface
from test_fmi3_fmus import TOLERANCE, fmi3_path

#: The version scripts/setup installs.
FMI_SIM_VERSION = "0.7.0"


def fmi_sim():
    """The fmi-sim program: $FMI_SIM, or the one cargo installed."""
    path = os.environ.get("FMI_SIM") or shutil.which("fmi-sim") or os.path.expanduser("~/.cargo/bin/fmi-sim")
    assert os.path.isfile(path), f"fmi-sim is missing: run scripts/setup, which installs fmi-sim {FMI_SIM_VERSION}"
    return path


def write_inputs(interface, path, stop, dt=1e-3):
    """The driven inputs' 37 Hz test signal as fmi-sim's input CSV; None without inputs."""
    if not interface.driven:
        return None
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time", *interface.driven])
        for n in range(int(round(stop / dt)) + 1):
            t = n * dt
            writer.writerow([repr(t)] + [repr(interface.amplitude(name) * math.sin(2 * math.pi * 37.0 * t + 0.7 * k))
                                         for k, name in enumerate(interface.driven)])
    return path


def run(fmu, command, inputs, out, stop, step):
    """fmi-sim's result of `fmu` as {column: values} (its column order differs by version)."""
    args = [fmi_sim(), "--model", fmu, "-o", str(out), "-q"]
    if inputs:
        args += ["-i", str(inputs)]
    args += [command, "--step", repr(step), "-f", repr(stop), "-n", "0"]
    done = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{' '.join(args)}: {done.stderr[-2000:]}"
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header = [h for h in rows[0] if h]
    values = np.array([[float(x) for x in row[:len(header)]] for row in rows[1:]])
    return {name: values[:, k] for k, name in enumerate(header)}


def installed_version():
    """fmi-sim's version (0.7.0 prints it through its error path, on stderr)."""
    done = subprocess.run([fmi_sim(), "--version"], capture_output=True, text=True, timeout=60)
    found = re.search(r"fmi-sim (\d+\.\d+\.\d+)", done.stdout + done.stderr)
    return found and found.group(1)


def test_fmi_sim_is_the_pinned_version():
    assert installed_version() == FMI_SIM_VERSION


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("command,stop,step", [("co-simulation", 0.5, 1e-3), ("model-exchange", 0.2, 1e-4)])
def test_fmi_sim_runs_fmi3_as_fmi2(model, command, stop, step, tmp_path):
    interface = Interface(fmu_path(model))
    inputs = write_inputs(interface, tmp_path / "inputs.csv", stop)
    three = run(fmi3_path(model), command, inputs, tmp_path / "three.csv", stop, step)
    two = run(fmu_path(model), command, inputs, tmp_path / "two.csv", stop, step)
    assert sorted(three) == sorted(two), model
    assert len(three["time"]) > 100
    for name in two:
        peak = max(np.max(np.abs(two[name])), np.finfo(float).tiny)
        worst = np.max(np.abs(three[name] - two[name]))
        assert worst <= TOLERANCE * peak, f"{model} {command}: {name} differs by {worst:e} against {peak:e}"
    moved = [n for n in two if n != "time" and np.max(np.abs(two[n])) > 0]
    assert moved, f"{model}: nothing moved"
