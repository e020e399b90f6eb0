"""The shell inputs, the shell FMU and the coupled FMU through FMPy: zero
shell motion is the rigid shell bit for bit, the base load feeds through,
a constant load reaches the cabinet, CompressorInShell is the Rust library's
coupled harmonic balance (`suspension report --system coupled`), and the
compressor and shell FMUs connected as docs/fmu.md says converge to it."""

import math

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import model_fmu as path

SHELL_MOTION = [f"shell.{c}" for c in ["x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "omegaX", "omegaY", "omegaZ"]]
BASE = [f"base.{c}" for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]]
LOAD = [f"load.{c}" for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]]
CABINET = [f"cabinet.{c}" for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]]
SENSOR = ["sensor.ax", "sensor.ay", "sensor.az"]
H = 1e-3


class Slave:
    """An FMU2Slave initialised with integer start values, and its value references."""

    def __init__(self, model, name, **integers):
        fmu = path(model)
        md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        for key, value in integers.items():
            self.s.setInteger([self.vr[key.replace("_", ".")]], [value])
        self.s.exitInitializationMode()

    def get(self, names):
        return self.s.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.s.setReal([self.vr[n] for n in names], list(values))

    def derivatives(self, names, values):
        self.s.setRealInputDerivatives([self.vr[n] for n in names], [1] * len(names), list(values))

    def step(self, t, h):
        self.s.doStep(t, h)

    def free(self):
        self.s.terminate()
        self.s.freeInstance()


def test_zero_shell_motion_is_the_rigid_shell_bit_for_bit():
    watched = SENSOR + BASE + ["cg.theta", "rms.objective"]
    runs = []
    for zeros in [False, True]:
        c = Slave("CompressorSuspension", f"zeros-{zeros}")
        out = []
        for n in range(500):
            if zeros:
                c.set(SHELL_MOTION, [0.0] * 12)
                c.derivatives(SHELL_MOTION, [0.0] * 12)
            if 150 <= n < 350:
                c.derivatives(["crank.speed"], [-20.0])
            c.step(n * H, H)
            out.append(c.get(watched))
        c.free()
        runs.append(np.array(out))
    assert np.array_equal(runs[0].view(np.uint64), runs[1].view(np.uint64))


def test_the_base_load_follows_the_shell_motion_at_once_and_linearly():
    c = Slave("CompressorSuspension", "feedthrough")
    for n in range(100):
        c.step(n * H, H)
    before = np.array(c.get(BASE))
    c.set(["shell.z"], [1e-4])
    once = np.array(c.get(BASE)) - before
    c.set(["shell.z"], [2e-4])
    twice = np.array(c.get(BASE)) - before
    # f_B = f_B(0) - K_ss q_s: linear in q_s, and the springs push the shell down.
    assert once[2] < 0.0
    assert np.allclose(twice, 2 * once, rtol=1e-9, atol=1e-12 * np.abs(before).max())
    c.set(["shell.z"], [0.0])
    assert np.array_equal(np.array(c.get(BASE)), before)
    c.free()


def test_a_constant_load_reaches_the_cabinet_in_equilibrium():
    load = [4.0, -3.0, 20.0, 0.5, -0.4, 0.2]
    s = Slave("CompressorShell", "static")
    s.set(LOAD, load)
    # One exact 20 s step: the slowest grommet mode (31 Hz, damping rate
    # beta_g w^2 / 2 ~ 19 1/s) has decayed far below 1e-12.
    s.step(0.0, 20.0)
    cabinet = s.get(CABINET)
    for got, want in zip(cabinet, load):
        assert abs(got - want) <= 1e-9 * max(map(abs, load))
    assert all(abs(v) < 1e-9 for v in s.get(SHELL_MOTION[6:]))
    s.free()


def harmonic_value(harmonics, key, t):
    """sum Re((re + i im) e^{i 2 pi f t}) for the [re, im] pairs of `key`."""
    total = None
    for h in harmonics:
        phase = 2 * math.pi * h["frequency_hz"] * t
        pairs = np.array(h[key]) if key == "components" else np.array([h[a] for a in "xyz"])
        value = pairs[:, 0] * np.cos(phase) - pairs[:, 1] * np.sin(phase)
        total = value if total is None else total + value
    return total


def test_the_coupled_fmu_is_the_coupled_harmonic_balance(report):
    rust = report("--system", "coupled")
    outputs = SENSOR + SHELL_MOTION[:6] + CABINET + [
        "rms.x", "rms.y", "rms.z", "rms.objective", "rms.cabinet.Fx", "rms.cabinet.Fy", "rms.cabinet.F"]
    result = simulate_fmu(path("CompressorInShell"), stop_time=1.0, output_interval=1e-3, output=outputs)
    times = result["time"]
    series = [
        (SENSOR, "sensor_harmonics", "xyz"),
        (SHELL_MOTION[:6], "shell_motion_harmonics", "components"),
        (CABINET, "cabinet_harmonics", "components"),
    ]
    for names, key, kind in series:
        want = np.array([harmonic_value(rust[key], kind, t) for t in times])
        got = np.column_stack([result[n] for n in names])
        scale = max(np.abs(want).max(), 1e-300)
        # The bound for a time run from the periodic start: 1e-6.
        assert np.abs(got - want).max() <= 1e-6 * scale, (key, np.abs(got - want).max() / scale)
    # After 50 whole periods the running RMS are the steady-state RMS.
    for name, want in [("rms.x", rust["rms"]["x"]), ("rms.y", rust["rms"]["y"]), ("rms.z", rust["rms"]["z"]),
                       ("rms.objective", rust["objective"]),
                       ("rms.cabinet.Fx", rust["cabinet_force_rms"]["x"]),
                       ("rms.cabinet.Fy", rust["cabinet_force_rms"]["y"]),
                       ("rms.cabinet.F", rust["cabinet_force_total_rms"])]:
        assert abs(result[name][-1] - want) <= 1e-9 * want, (name, result[name][-1], want)


def connected(h, end):
    """CompressorSuspension and CompressorShell by Gauss-Seidel, the shell first
    (docs/fmu.md): sensor.ax and cabinet.Fx after each step."""
    c = Slave("CompressorSuspension", "connected-c", start_mode=1)
    s = Slave("CompressorShell", "connected-s")
    previous = None
    out = []
    for n in range(round(end / h)):
        t = n * h
        q_now = s.get(SHELL_MOTION)
        c.set(SHELL_MOTION, q_now)
        f_now = c.get(BASE)
        s.set(LOAD, f_now)
        s.derivatives(LOAD, [0.0] * 6 if previous is None else [(a - b) / h for a, b in zip(f_now, previous)])
        s.step(t, h)
        q_next = s.get(SHELL_MOTION)
        c.derivatives(SHELL_MOTION, [(a - b) / h for a, b in zip(q_next, q_now)])
        c.step(t, h)
        previous = f_now
        out.append(c.get(["sensor.ax"]) + s.get(["cabinet.Fx"]))
    c.free()
    s.free()
    return np.array(out)


def coupled(h, end):
    k = Slave("CompressorInShell", "connected-exact", start_mode=1)
    out = []
    for n in range(round(end / h)):
        k.step(n * h, h)
        out.append(k.get(["sensor.ax", "cabinet.Fx"]))
    k.free()
    return np.array(out)


def test_the_connected_fmus_converge_to_the_coupled_fmu_with_h_squared():
    errors = []
    for h in [1e-3, 5e-4]:
        got, want = connected(h, 0.1), coupled(h, 0.1)
        errors.append(np.abs(got - want).max(axis=0) / np.abs(want).max(axis=0))
    ratio = errors[0] / errors[1]
    assert np.all((ratio > 3.0) & (ratio < 5.5)), (errors, ratio)
