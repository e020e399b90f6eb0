"""The importer's side of the FMI Cross-Check, run with FMPy over the tree
`suspension cross-check OUTDIR` writes (`fmus/<2.0|3.0>/<cs|me>/linux64/
<tool>/<version>/<Model>/`).

For each folder it simulates the FMU as its `<Model>_ref.opt` says (with
`<Model>_in.csv` as the input where there is one; CVode for Model Exchange),
and writes

* into the FMU's folder `<Model>_cc.csv` and `<Model>_cc.log`: FMPy's result
  and what the run logged (the rules' "other tool" run);
* `results/<version>/<cs|me>/linux64/FMPy/<FMPy version>/<tool>/<tool
  version>/<Model>/` with `<Model>_out.csv`, `ReadMe.md` and, where FMPy's
  result lies within the reference's band (`fmpy.cross_check.validate_result`,
  the cross-check's own criterion) and, in Co-Simulation, within
  `CS_TOLERANCE` of each output's peak, `passed`.

Co-Simulation in FMPy steps as the reference does (inputs held over a step),
so the two agree to rounding. In Model Exchange FMPy sets the inputs after
each CVode step without restarting the solver, so with moving inputs its
result departs from the exact solution by several per cent of a peak (the
band check still passes); without inputs it is CVode's error. The
deviation is written to the log and the ReadMe either way.
"""

import os
import warnings

import numpy as np
import fmpy
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.util import read_csv, read_ref_opt_file, write_csv

#: Agreement asked of FMPy's Co-Simulation result beyond the cross-check
#: band: a fraction of each output's peak (it steps exactly as the reference).
CS_TOLERANCE = 1e-9

IMPORTER = "FMPy"


def folders(root):
    """Every FMU folder of the tree under `root`: (path, fmi version, fmi type, tool, tool version, model)."""
    base = os.path.join(root, "fmus")
    for version in sorted(os.listdir(base)):
        for kind in sorted(os.listdir(os.path.join(base, version))):
            for platform in sorted(os.listdir(os.path.join(base, version, kind))):
                for tool in sorted(os.listdir(os.path.join(base, version, kind, platform))):
                    for tool_version in sorted(os.listdir(os.path.join(base, version, kind, platform, tool))):
                        here = os.path.join(base, version, kind, platform, tool, tool_version)
                        for model in sorted(os.listdir(here)):
                            yield os.path.join(here, model), version, kind, platform, tool, tool_version, model


#: Below this (in SI units) an output's reference counts as zero: its
#: deviation is measured against this instead of its peak.
ZERO = 1e-9


def worst_deviation(result, reference):
    """The largest |result - reference| over the reference's outputs, as a
    fraction of each output's peak, at the reference's times."""
    worst = 0.0
    for name in reference.dtype.names[1:]:
        at = np.interp(reference["time"], result["time"], result[name])
        peak = max(np.max(np.abs(reference[name])), ZERO)
        worst = max(worst, float(np.max(np.abs(at - reference[name]))) / peak)
    return worst


def check_folder(folder, version, kind, platform, tool, tool_version, model, root):
    """Runs one folder; returns (passed, deviation)."""
    fmu = os.path.join(folder, f"{model}.fmu")
    options = read_ref_opt_file(os.path.join(folder, f"{model}_ref.opt"))
    reference = read_csv(os.path.join(folder, f"{model}_ref.csv"))
    input_file = os.path.join(folder, f"{model}_in.csv")
    inputs = read_csv(input_file) if os.path.isfile(input_file) else None
    log = []
    settings = dict(
        fmi_type="ModelExchange" if kind == "me" else "CoSimulation",
        start_time=options["StartTime"],
        stop_time=options["StopTime"],
        output_interval=options["StepSize"],
        output=list(reference.dtype.names[1:]),
        input=inputs,
        validate=True,
        logger=lambda *args: log.append(" ".join(str(a) for a in args[3:])),
    )
    if kind == "me":
        settings.update(solver="CVode", relative_tolerance=options["RelTol"])
    else:
        settings.update(step_size=options["StepSize"])
    result = simulate_fmu(fmu, **settings)
    write_csv(os.path.join(folder, f"{model}_cc.csv"), result)
    deviation = worst_deviation(result, reference)
    with warnings.catch_warnings():
        # FMPy's band check imports SciPy's deprecated scipy.ndimage.filters.
        warnings.simplefilter("ignore", DeprecationWarning)
        problem = validate_result(result, reference, options["StartTime"], options["StopTime"])
    passed = problem is None and (kind == "me" or deviation <= CS_TOLERANCE)
    with open(os.path.join(folder, f"{model}_cc.log"), "w") as f:
        f.write(f"FMPy {fmpy.__version__}: {settings['fmi_type']} from {settings['start_time']} to "
                f"{settings['stop_time']} s, output every {settings['output_interval']} s\n")
        f.writelines(line + "\n" for line in log)
        f.write(f"largest deviation from the reference: {deviation:.3e} of an output's peak; "
                f"band check: {problem or 'passed'}\n")
    results = os.path.join(root, "results", version, kind, platform, IMPORTER, fmpy.__version__,
                           tool, tool_version, model)
    os.makedirs(results, exist_ok=True)
    write_csv(os.path.join(results, f"{model}_out.csv"), result)
    with open(os.path.join(results, "ReadMe.md"), "w") as f:
        f.write(f"# {model}.fmu in {IMPORTER} {fmpy.__version__}\n\n"
                f"Simulated with `fmpy.simulate_fmu` ({settings['fmi_type']}"
                + (f", CVode with relative tolerance {options['RelTol']}" if kind == "me" else "")
                + f") from {options['StartTime']} to {options['StopTime']} s, output every "
                f"{options['StepSize']} s" + (f", inputs from {model}_in.csv" if inputs is not None else "")
                + f".\n\nLargest deviation from the reference: {deviation:.3e} of an output's peak"
                + (f" (allowed: {CS_TOLERANCE:g})" if kind == "cs" else " (FMPy sets the inputs after each "
                   "CVode step without restarting it)")
                + f"; the cross-check band: {problem or 'inside'}.\n")
    passed_file = os.path.join(results, "passed")
    if passed:
        open(passed_file, "w").close()
    elif os.path.exists(passed_file):
        os.remove(passed_file)
    return passed, deviation


def run(root):
    """Runs every folder of the tree under `root`; returns [(folder, passed, deviation)]."""
    return [(entry[0], *check_folder(*entry, root)) for entry in folders(root)]
