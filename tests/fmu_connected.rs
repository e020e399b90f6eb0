//! CompressorSuspension and CompressorShell connected as docs/fmu.md says
//! (names matched, Gauss-Seidel with the shell first, input derivatives)
//! converge to CompressorInShell, the exact coupled system, with the square
//! of the communication step.
//!
//! Input derivatives are not in the `fmi` crate: the project's importer
//! (`suspension_master::Session`) calls the same C functions.

mod common;

use common::importer::{initialized, read, refs};
use common::model;
use common::names::{BASE, LOAD, SENSOR, SHELL_MOTION};
use suspension_master::Fmu;

/// Both compressor models start at rest: the periodic starts of the
/// compressor alone and of the coupled system are different states.
const REST: [(&str, i32); 1] = [("start.mode", 1)];

/// Compared: the compressor's sensor and the cabinet force.
const COMPRESSOR_OUT: [&str; 3] = SENSOR;
// (cabinet.Fz is exactly 0 here: the paper excitation is planar.)
const SHELL_OUT: [&str; 3] = ["cabinet.Fx", "cabinet.Fy", "cabinet.My"];
const END: f64 = 0.2;

/// COMPRESSOR_OUT and SHELL_OUT after each step of `h` up to END.
type Trace = Vec<Vec<f64>>;

fn exact(coupled: &Fmu, h: f64) -> Trace {
    let mut s = initialized(coupled, "exact", &REST);
    let out = refs(coupled, &[&COMPRESSOR_OUT[..], &SHELL_OUT].concat());
    let steps = (END / h).round() as usize;
    (0..steps)
        .map(|n| {
            s.step(n as f64 * h, h).unwrap();
            read(&mut s, &out)
        })
        .collect()
}

/// The two FMUs connected, stepped as docs/fmu.md describes.
fn gauss_seidel(compressor: &Fmu, shell: &Fmu, h: f64) -> Trace {
    let mut c = initialized(compressor, "connected-compressor", &REST);
    let mut s = initialized(shell, "connected-shell", &[]);
    let motion_out = refs(shell, &SHELL_MOTION);
    let motion_in = refs(compressor, &SHELL_MOTION);
    let base = refs(compressor, &BASE);
    let load = refs(shell, &LOAD);
    let c_out = refs(compressor, &COMPRESSOR_OUT);
    let s_out = refs(shell, &SHELL_OUT);
    let steps = (END / h).round() as usize;
    let mut previous_load: Option<Vec<f64>> = None;
    let mut trace = Vec::new();
    for n in 0..steps {
        let t = n as f64 * h;
        // 1. The shell's motion (a state) into the compressor; its base load
        //    (direct feedthrough) into the shell, extrapolated over the step.
        let q_now = read(&mut s, &motion_out);
        c.set_reals(&motion_in, &q_now).unwrap();
        let f_now = read(&mut c, &base);
        s.set_reals(&load, &f_now).unwrap();
        let rate: Vec<f64> = match &previous_load {
            Some(f_before) => f_now
                .iter()
                .zip(f_before)
                .map(|(a, b)| (a - b) / h)
                .collect(),
            None => vec![0.0; 6],
        };
        s.set_input_derivatives(&load, &rate).unwrap();
        // 2. The shell steps first.
        s.step(t, h).unwrap();
        // 3. The compressor follows the shell's motion interpolated over the step.
        let q_next = read(&mut s, &motion_out);
        let dq: Vec<f64> = q_next
            .iter()
            .zip(&q_now)
            .map(|(a, b)| (a - b) / h)
            .collect();
        c.set_input_derivatives(&motion_in, &dq).unwrap();
        c.step(t, h).unwrap();
        previous_load = Some(f_now);
        let mut row = read(&mut c, &c_out);
        row.extend(read(&mut s, &s_out));
        trace.push(row);
    }
    trace
}

/// Largest error of each compared signal over the run, relative to its peak.
fn errors(got: &Trace, want: &Trace) -> Vec<f64> {
    (0..want[0].len())
        .map(|k| {
            let peak = want.iter().map(|w| w[k].abs()).fold(0.0, f64::max);
            got.iter()
                .zip(want)
                .map(|(g, w)| (g[k] - w[k]).abs())
                .fold(0.0, f64::max)
                / peak
        })
        .collect()
}

#[test]
fn gauss_seidel_with_the_shell_first_converges_to_the_coupled_fmu_with_h_squared() {
    let compressor = Fmu::open(model("CompressorSuspension").path()).unwrap();
    let shell = Fmu::open(model("CompressorShell").path()).unwrap();
    let coupled = Fmu::open(model("CompressorInShell").path()).unwrap();
    let mut previous: Option<Vec<f64>> = None;
    for h in [1e-3, 5e-4, 2.5e-4] {
        let e = errors(&gauss_seidel(&compressor, &shell, h), &exact(&coupled, h));
        eprintln!("h = {h}: relative errors {e:?}");
        if let Some(p) = &previous {
            for (k, (before, now)) in p.iter().zip(&e).enumerate() {
                // Second order: halving h divides the error by about 4.
                let ratio = before / now;
                assert!(
                    (3.0..5.5).contains(&ratio),
                    "signal {k}: error ratio {ratio} at h = {h}"
                );
            }
        }
        previous = Some(e);
    }
    // At 0.25 ms the co-simulation is within 1 % of the exact coupling.
    assert!(previous.unwrap().iter().all(|e| *e < 1e-2));
}
