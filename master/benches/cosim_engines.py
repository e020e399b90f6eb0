"""Times the refrigerator system (the package argv[1]) in libcosim
(libcosimpy) and FMPy's simulate_ssp, or with `--omsimulator CS.ssp
ME.ssp` in OMSimulator (fixed step on the co-simulated package, CVODE at a
relative tolerance of 1e-10 and at most the step on the strongly coupled
one; run by the Python that has OMSimulator): ns per communication step,
best of 3, at the package's 1 ms step over STOP seconds. Called by
`cargo bench --bench cosim`; prints one `engine ns_per_step` line each."""

import sys
import time

STOP = 7.5
H = 1e-3
NS = 1_000_000_000


def libcosim(path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import log_output_level, CosimLogLevel

    log_output_level(CosimLogLevel.ERROR)
    best = float("inf")
    for _ in range(3):
        execution = CosimExecution.from_ssp_file(path)
        start = time.perf_counter()
        assert execution.simulate_until(int(round(STOP * NS)))
        best = min(best, time.perf_counter() - start)
    return best / round(STOP / H) * 1e9


def fmpy(path):
    from fmpy.ssp.simulation import simulate_ssp

    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        simulate_ssp(path, stop_time=STOP, step_size=H)
        best = min(best, time.perf_counter() - start)
    return best / round(STOP / H) * 1e9


def omsimulator(path, strong):
    import os
    import tempfile
    from OMSimulator import SSP

    best = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(3):
            instance = SSP(path).instantiate()
            instance.setResultFile(os.path.join(tmp, "run.csv"))
            instance.setStopTime(STOP)
            if strong:
                instance.setTolerance(1e-10)
                instance.setVariableStepSize(1e-6, 1e-12, H)
                instance.setLoggingInterval(H)
            else:
                instance.setFixedStepSize(H)
            start = time.perf_counter()
            instance.initialize()
            instance.simulate()
            instance.terminate()
            best = min(best, time.perf_counter() - start)
            instance.delete()
    return best / round(STOP / H) * 1e9


if __name__ == "__main__":
    if sys.argv[1] == "--omsimulator":
        print(f"omsimulator-cs {omsimulator(sys.argv[2], False):.0f}")
        print(f"omsimulator-me {omsimulator(sys.argv[3], True):.0f}")
    else:
        path = sys.argv[1]
        print(f"libcosim {libcosim(path):.0f}")
        print(f"fmpy {fmpy(path):.0f}")
