"""<ModelStructure> as FMPy reads it: every output listed with its direct
dependencies, so that a master orders the coupling of the compressor and the
shell correctly (base.* depend on the shell motion, the shell's motion on
nothing)."""

from fmpy import read_model_description

from conftest import model_fmu as require

SHELL_MOTION = [f"shell.{c}" for c in ["x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "omegaX", "omegaY", "omegaZ"]]
LOADS = [f"load.{c}" for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]]


def dependencies(fmu):
    md = read_model_description(fmu)
    return md, {u.variable.name: [d.name for d in u.dependencies] for u in md.outputs}


def test_every_output_is_listed_and_depends_only_on_inputs(any_fmu):
    md, deps = dependencies(any_fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert [u.variable.name for u in md.outputs] == outputs
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    for name, on in deps.items():
        assert set(on) <= inputs, (name, on)


def test_the_compressor_base_load_depends_on_the_shell_motion():
    _, deps = dependencies(require("CompressorSuspension"))
    for base in ["base.Fx", "base.Fy", "base.Fz", "base.Mx", "base.My", "base.Mz"]:
        assert set(SHELL_MOTION) <= set(deps[base]), (base, deps[base])
    # States do not follow any input at once.
    for state in ["cg.x", "cg.vx", "rms.objective", "crank.angle"]:
        assert deps[state] == [], state


def test_the_shell_motion_depends_on_nothing_and_its_acceleration_on_the_load():
    _, deps = dependencies(require("CompressorShell"))
    for motion in SHELL_MOTION:
        assert deps[motion] == [], motion
    for axis in ["ax", "ay", "az"]:
        assert deps[f"shellSensor.{axis}"] == LOADS
    for name in ["cabinet.Fx", "cabinet.Mz", "rms.cabinet.F"]:
        assert deps[name] == [], name


def test_the_coupled_fmu_outputs_depend_at_most_on_the_crank_speed():
    _, deps = dependencies(require("CompressorInShell"))
    assert all(set(on) <= {"crank.speed"} for on in deps.values())
    assert deps["sensor.ax"] == ["crank.speed"]
    assert deps["shell.x"] == [] and deps["cabinet.Fz"] == []
