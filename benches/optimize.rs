//! GA benchmark: `cargo bench --bench optimize`.
//!
//! Prints the wall time of the paper-sized GA (six variables, population 50,
//! generation limit 600, tolerance 1e-7, 50 stall generations) with the
//! library's exact objective and through the FMU in time domain, as
//! `suspension optimize` runs it (process start included).

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

fn suspension(args: &[&str]) -> f64 {
    let start = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(args)
        .output()
        .expect("suspension runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    start.elapsed().as_secs_f64()
}

fn main() {
    let fmu = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-optimize.fmu");
    suspension(&["build-fmu", "--output", fmu.to_str().unwrap()]);
    for (label, extra) in [
        ("library objective", vec![]),
        (
            "through the FMU",
            vec!["--through-fmu", fmu.to_str().unwrap()],
        ),
    ] {
        let mut best = f64::INFINITY;
        for _ in 0..3 {
            let mut args = vec!["optimize", "--json", "--constraints", "none"];
            args.extend(extra.iter().copied());
            best = best.min(suspension(&args));
        }
        println!("paper-sized GA, {label:<18}: {best:6.3} s wall (best of 3)");
    }
}
