"""<ModelStructure> as FMPy reads it: every output listed with its
dependencies on the knowns of an instant (inputs, continuous states, time),
every state's derivative in <Derivatives>, so that a master orders the
coupling of the compressor and the shell correctly (base.* depend on the
shell motion at once, the shell's motion on nothing) and a Model Exchange
importer knows the Jacobian's structure."""

from fmpy import read_model_description

from conftest import model_fmu as require

SHELL_MOTION = [f"shell.{c}" for c in ["x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "omegaX", "omegaY", "omegaZ"]]
LOADS = [f"load.{c}" for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]]


def structure(fmu):
    """The description, each output's dependencies, the states and the inputs."""
    md = read_model_description(fmu)
    deps = {u.variable.name: [d.name for d in u.dependencies] for u in md.outputs}
    states = [u.variable.derivative.name for u in md.derivatives]
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    return md, deps, states, inputs


def direct(deps, inputs):
    """The direct feedthrough: each output's dependencies on inputs."""
    return {name: [d for d in on if d in inputs] for name, on in deps.items()}


def test_every_output_is_listed_and_depends_only_on_knowns(any_fmu):
    md, deps, states, inputs = structure(any_fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert [u.variable.name for u in md.outputs] == outputs
    knowns = set(inputs) | set(states) | {"time"}
    for name, on in deps.items():
        assert set(on) <= knowns, (name, on)
    # One derivative per state, each declaring the state it is the rate of.
    assert len(md.derivatives) == len(set(states))
    for u in md.derivatives:
        assert u.variable.derivative is not None, u.variable.name
        assert set(d.name for d in u.dependencies) <= set(inputs) | set(states), u.variable.name


def test_the_compressor_base_load_depends_on_the_shell_motion():
    _, deps, states, inputs = structure(require("CompressorSuspension"))
    feedthrough = direct(deps, inputs)
    for base in ["base.Fx", "base.Fy", "base.Fz", "base.Mx", "base.My", "base.Mz"]:
        assert set(SHELL_MOTION) <= set(feedthrough[base]), (base, deps[base])
    # States do not follow any input at once; the RMS follow their integral and time.
    for state in ["cg.x", "cg.vx", "rms.objective", "crank.angle"]:
        assert feedthrough[state] == [], state
    assert deps["rms.x"] == ["time", "rms.integral.x"]
    assert "cg.x" in states and "crank.rotation" in states and "rms.integral.z" in states


def test_the_shell_motion_depends_on_nothing_and_its_acceleration_on_the_load():
    _, deps, _, inputs = structure(require("CompressorShell"))
    feedthrough = direct(deps, inputs)
    for motion in SHELL_MOTION:
        assert deps[motion] == [], motion
    for axis in ["ax", "ay", "az"]:
        assert feedthrough[f"shellSensor.{axis}"] == LOADS
    for name in ["cabinet.Fx", "cabinet.Mz", "rms.cabinet.F"]:
        assert feedthrough[name] == [], name


def test_the_coupled_fmu_outputs_depend_at_most_on_the_crank_inputs():
    _, deps, _, inputs = structure(require("CompressorInShell"))
    feedthrough = direct(deps, inputs)
    assert inputs == ["crank.speed", "crank.speedRate"]
    assert feedthrough["sensor.ax"] == ["crank.speed", "crank.speedRate"]
    assert feedthrough["shell.x"] == [] and feedthrough["cabinet.Fz"] == []
