"""The refrigerator system package (systems/refrigerator.ssp) in the engines
a system-simulation engineer uses, judged against the exact coupled
solution (docs/cosim.md):

* its .ssd and .ssv files are valid against the SSP 1.0 schemas (the copies
  FMPy ships, identical to modelica/ssp-standard's);
* libcosim (libcosimpy) and FMPy's simulate_ssp run the package unchanged.
  Both step Jacobi and hold the inputs over each step, as the Rust master's
  `--algorithm jacobi` without extrapolation does, but pass direct
  feedthrough outputs on as read after the step. The package connects the
  drive's crank.speedRate, so the compressor still follows the crank's
  acceleration: their error against the reference converges at first order
  (cabinet force RMS and shell peak acceleration), and the two engines
  converge to each other at first order (FMPy's first step starts from
  connectors at zero).

FMPy does not apply the package's parameter bindings (it ignores them
silently): the test passes them as its `parameter_set`, built by
python/suspension_ssp, which refuses a parameter that is not a variable of
its FMU, as docs/cosim.md tells FMPy users to."""

import csv
import math
import os
import subprocess
import zipfile

import fmpy.ssp
import numpy as np
import pytest
from lxml import etree

from conftest import ROOT
from suspension_ssp import parameter_set

SSP = os.path.join(ROOT, "systems", "refrigerator.ssp")
FILES = os.path.join(ROOT, "systems", "refrigerator")
RECORDED = ["housing.cabinet.Fx", "housing.cabinet.Fy", "housing.cabinet.Fz",
            "housing.shellSensor.ax", "housing.shellSensor.ay", "housing.shellSensor.az"]
H = 1e-3
#: The study's windows for the paper preset's cycle (docs/cosim.md): start, steady, coast-down.
WINDOWS = [(0.0, 1.0), (4.0, 6.0), (6.0, 7.5)]
STOP = 7.5
#: The steps each engine runs at: 1 ms, and three finer ones for its own convergence.
ENGINE_STEPS = (1e-3, 5e-4, 2.5e-4, 1.25e-4)
#: The reference's sampling: the finest step the tests run.
REF_STEP = 1.25e-4


def package():
    assert os.path.isfile(SSP), f"{SSP} is missing: run scripts/test, which builds it (scripts/build)"
    return SSP


def schema(name):
    return etree.XMLSchema(etree.parse(os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema", name)))


@pytest.mark.parametrize("system", ["refrigerator", "refrigerator-me"])
def test_the_package_files_are_valid_against_the_ssp_schemas(system):
    """Both packages: the co-simulated one and the strongly coupled one
    (whose OMSimulator annotation sits in an ssc:Annotation, as SSP allows)."""
    ssd = schema("SystemStructureDescription.xsd")
    ssv = schema("SystemStructureParameterValues.xsd")
    path = os.path.join(ROOT, "systems", system + ".ssp")
    assert os.path.isfile(path), f"{path} is missing: run scripts/test, which builds it (scripts/build)"
    files = os.path.join(ROOT, "systems", system)
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        assert "SystemStructure.ssd" in names
        documents = {n: z.read(n) for n in names if n.endswith((".ssd", ".ssv"))}
    assert len(documents) == 4, names
    for name, text in documents.items():
        doc = etree.fromstring(text)
        checker = ssd if name.endswith(".ssd") else ssv
        assert checker.validate(doc), (name, checker.error_log)
        # The committed copy is the packaged one.
        with open(os.path.join(files, name), "rb") as f:
            assert f.read() == text, name
    # A broken document is refused: the check can fail.
    bad = documents["SystemStructure.ssd"].replace(b'kind="input"', b'kind="bogus"', 1)
    assert not ssd.validate(etree.fromstring(bad))


def metrics(time, rows):
    """Per window: RMS of |F_cab| and peak |a_S| over the points in it."""
    out = []
    for start, end in WINDOWS:
        inside = [(t, r) for t, r in zip(time, rows) if start - 1e-9 <= t < end - 1e-9]
        rms = math.sqrt(sum(r[0] ** 2 + r[1] ** 2 + r[2] ** 2 for _, r in inside) / len(inside))
        peak = max(math.sqrt(r[3] ** 2 + r[4] ** 2 + r[5] ** 2) for _, r in inside)
        out.append((rms, peak))
    return out


def errors(got, reference):
    """Largest relative errors over the windows: (cabinet RMS, shell peak)."""
    return tuple(max(abs(g[k] - r[k]) / r[k] for g, r in zip(got, reference)) for k in (0, 1))


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return body[:, 0], body[:, [header.index(n) for n in RECORDED]]


@pytest.fixture(scope="module")
def runs(suspension, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("refrigerator")
    subprocess.run([suspension, "cosim-study", "--reference-csv", str(tmp / "reference.csv"), "--step", str(REF_STEP)],
                   check=True, capture_output=True)
    reference = read_csv(tmp / "reference.csv")
    jacobi = {}
    for h in (H,):
        out = tmp / f"jacobi-{h}.csv"
        subprocess.run([suspension, "cosim", package(), "--algorithm", "jacobi", "--stop", str(STOP), "--step", str(h),
                        "--record", ",".join(RECORDED), "-o", str(out)], check=True, capture_output=True)
        jacobi[h] = read_csv(out)
    return reference, jacobi


def reference_metrics(reference, h):
    time, rows = reference
    every = round(h / REF_STEP)
    return metrics(time[::every], rows[::every])


def libcosim_run(h, ssp=None, stop=STOP):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimLogging import log_output_level, CosimLogLevel

    log_output_level(CosimLogLevel.ERROR)
    ns = 1_000_000_000
    # The package's own step (its OSP annotation) at 1 ms; others given.
    ssp = ssp or package()
    execution = (CosimExecution.from_ssp_file(ssp) if h == H
                 else CosimExecution.from_ssp_file(ssp, step_size=int(round(h * ns))))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    steps = round(stop / h)
    series = CosimObserver.create_time_series(buffer_size=steps + 1)
    execution.add_observer(series)
    refs = []
    for full in RECORDED:
        component, name = full.split(".", 1)
        vr = next(v.reference for v in execution.slave_variables(index[component]) if v.name.decode() == name)
        refs.append((index[component], vr))
        series.start_time_series(index[component], vr, CosimVariableType.REAL)
    assert execution.simulate_until(int(round(stop * ns)))
    columns = []
    for slave, vr in refs:
        # from_step=1: libcosimpy drops the last sample when asked from step 0.
        times, _, values = series.time_series_real_samples(slave, vr, from_step=1, sample_count=steps)
        assert len(values) == steps
        columns.append(values)
    time = np.array(times) / ns
    return np.concatenate([[0.0], time]), np.vstack([np.zeros(len(RECORDED)), np.array(columns).T])


def fmpy_run(h, ssp=None, stop=STOP):
    from fmpy.ssp.simulation import simulate_ssp

    ssp = ssp or package()
    result = simulate_ssp(ssp, stop_time=stop, step_size=h, parameter_set=parameter_set(ssp))
    # simulate_ssp labels each row with the step's start but holds the values
    # at its end; its first step starts from every connector at 0 (the rest
    # state here).
    time = np.concatenate([[0.0], result["time"] + h])
    rows = np.vstack([np.zeros(len(RECORDED)), np.column_stack([result[n] for n in RECORDED])])
    return time, rows


ENGINES = {"libcosim": libcosim_run, "fmpy": fmpy_run}
CABINET = slice(0, 3)


@pytest.fixture(scope="module")
def engine_runs():
    return {name: {h: run(h) for h in ENGINE_STEPS} for name, run in ENGINES.items()}


def largest_difference(a, b):
    """The largest difference of two runs relative to each column's peak."""
    scale = np.maximum(np.abs(b).max(axis=0), 1e-300)
    return (np.abs(a - b).max(axis=0) / scale).max()


@pytest.mark.parametrize("engine", list(ENGINES))
def test_each_engine_runs_the_package_and_has_the_error_its_scheme_predicts(engine, runs, engine_runs):
    reference, jacobi = runs
    mine = engine_runs[engine]
    time, rows = mine[H]
    rust_time, rust_rows = jacobi[H]
    assert len(time) == len(rust_time) and np.allclose(time, rust_time, rtol=0, atol=1e-9)
    # Both engines pass the compressor's base.* to the shell as read right
    # after the step, before the compressor's new shell.* inputs are set (a
    # stale direct feedthrough), where the Rust master sets those first; and
    # they read the shell's sensor acceleration before its new load. Neither
    # sets input derivatives, but the package connects crank.speedRate, so
    # the compressor follows the drive's acceleration over each step: the
    # cabinet force RMS error converges at first order like the Rust
    # Jacobi's, below 1 % at 1 ms ...
    got = {h: errors(metrics(*mine[h]), reference_metrics(reference, h)) for h in mine}
    rust_got = errors(metrics(rust_time, rust_rows), reference_metrics(reference, H))
    print(f"{engine}: errors (cabinet RMS, shell peak) {got}; Rust Jacobi at 1 ms {rust_got}")
    assert got[H][0] < 0.01 and rust_got[0] < 0.01, (got, rust_got)
    c025, c0125 = (got[h][0] for h in (2.5e-4, 1.25e-4))
    assert 0.8 <= math.log2(c025 / c0125) <= 1.3, got
    # ... and the shell's peak converges at first order once the step is
    # fine enough (at 1 ms the load's lag still shapes it): the 0.5 ms error
    # is what the two finer steps' observed order predicts, to 15 %.
    e05, e025, e0125 = (got[h][1] for h in (5e-4, 2.5e-4, 1.25e-4))
    order = math.log2(e025 / e0125)
    assert 0.8 <= order <= 1.3, got
    predicted = e025 * 2**order
    assert abs(e05 - predicted) <= 0.15 * predicted, (got, predicted)


def test_libcosim_and_fmpy_converge_to_each_other_at_first_order(engine_runs):
    # They run the same Jacobi but start differently: FMPy applies the
    # connections only after each step, from connectors at zero, so its
    # first step sees neither the drive's start rate (crank.speedRate) nor
    # any other initial output. That difference falls with the step.
    differences = []
    for h in ENGINE_STEPS:
        (ta, a), (tb, b) = engine_runs["libcosim"][h], engine_runs["fmpy"][h]
        # FMPy steps while its summed time is below the stop time: rounding
        # can add one step past it.
        n = min(len(ta), len(tb))
        assert abs(len(ta) - len(tb)) <= 1 and n >= round(STOP / h)
        (ta, a), (tb, b) = (ta[:n], a[:n]), (tb[:n], b[:n])
        assert np.allclose(ta, tb, rtol=0, atol=1e-9)
        differences.append(largest_difference(a, b))
    print(f"libcosim - FMPy, largest difference per column peak: {differences}")
    assert differences[0] < 0.05, differences
    for coarse, fine in zip(differences, differences[1:]):
        assert 0.8 <= math.log2(coarse / fine) <= 1.3, differences


def edited_package(tmp_path, name, edits):
    """A copy of the package with `(resource, old, new)` text replacements."""
    out = tmp_path / f"{name}.ssp"
    with zipfile.ZipFile(package()) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            for resource, old, new in edits:
                if item.filename == resource:
                    text = data.decode()
                    assert old in text, (resource, old)
                    data = text.replace(old, new, 1).encode()
            dst.writestr(item, data)
    return str(out)


def test_a_parameter_no_fmu_has_is_refused_with_its_name(tmp_path):
    ssp = edited_package(tmp_path, "misspelled", [("resources/compressor.ssv", 'name="body.mass"', 'name="body.mas"')])
    with pytest.raises(ValueError, match=r"component compressor, resources/compressor.ssv: parameter body.mas "
                                         r"is not a variable of resources/CompressorSuspension.fmu"):
        parameter_set(ssp)


@pytest.mark.parametrize("engine", list(ENGINES))
def test_every_edited_parameter_set_reaches_its_fmu(engine, tmp_path, suspension):
    # One value changed in one component's .ssv at a time: the engine's run
    # (FMPy with the sets from suspension_ssp, libcosim with the package's
    # bindings) moves with it as the Rust master's run of the same package
    # does, by far more than the engines differ.
    run = ENGINES[engine]
    edits = {"compressor": ("resources/compressor.ssv", "body.mass", '<ssv:Real value="5.49" unit="kg"/>', "9"),
             "motor": ("resources/motor.ssv", "drive.nominalSpeed", '<ssv:Real value="50" unit="Hz"/>', "30"),
             "housing": ("resources/housing.ssv", "grommet.kz", '<ssv:Real value="150000" unit="N/m"/>', "450000")}
    stop = 2.0

    # Each recorded column's RMS over the second half of the run (the
    # engines sample it alike, whatever their rows' time labels).
    def late_rms(rows):
        rows = rows[len(rows) // 2:]
        return np.sqrt((rows**2).mean(axis=0))

    before = late_rms(run(H, stop=stop)[1])
    for component, (resource, parameter, old, value) in edits.items():
        new = old.replace(old.split('"')[1], value, 1)
        ssp = edited_package(tmp_path, component, [(resource, old, new)])
        assert {p.name: p.value for p in parameter_set(ssp).parameters}[f"{component}.{parameter}"] == value
        out = tmp_path / f"rust-{component}.csv"
        subprocess.run([suspension, "cosim", ssp, "--algorithm", "jacobi", "--stop", str(stop),
                        "--record", ",".join(RECORDED), "-o", str(out)], check=True, capture_output=True)
        after, rust = late_rms(run(H, ssp, stop=stop)[1]), late_rms(read_csv(out)[1])
        moved = np.abs(after - before).max() / after.max()
        apart = np.abs(after - rust).max() / after.max()
        print(f"{engine}: {component}.{parameter} = {value}: moved {moved:.3g}, from Rust {apart:.3g}")
        assert moved > 0.05 and apart < 0.2 * moved, (engine, component, moved, apart)


def test_libcosim_warns_of_a_parameter_no_fmu_has(tmp_path, capfd):
    # libcosim applies the bindings itself: a misspelled name is reported
    # (a warning naming it), and the run goes on with the FMU's start value.
    ssp = edited_package(tmp_path, "misspelled", [("resources/compressor.ssv", 'name="body.mass"', 'name="body.mas"')])
    from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
    from libcosimpy.CosimExecution import CosimExecution

    log_output_level(CosimLogLevel.WARNING)
    try:
        CosimExecution.from_ssp_file(ssp)
    finally:
        log_output_level(CosimLogLevel.ERROR)
    captured = capfd.readouterr()
    assert "No such variable: compressor:body.mas" in captured.out + captured.err, captured
