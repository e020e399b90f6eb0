"""Times the refrigerator system (systems/refrigerator.ssp or argv[1]) in
libcosim (libcosimpy) and FMPy's simulate_ssp: ns per communication step,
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


if __name__ == "__main__":
    path = sys.argv[1]
    print(f"libcosim {libcosim(path):.0f}")
    print(f"fmpy {fmpy(path):.0f}")
