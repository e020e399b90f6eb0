//! `suspension report`: what the model says about one parameter set.

use compressor_physics::model::params::ParamGroup;
use compressor_physics::model::steady::Amplitude;
use compressor_physics::model::{
    modes, simulate, Compressor, Coupled, CoupledSteady, Param, Parameters, PeriodicSolution,
    SpeedProfile, StartMode,
};
use serde::Serialize;

use crate::modes::System;
use crate::settings::ParameterArgs;

/// Options of `suspension report`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    params: ParameterArgs,
    /// The compressor alone (rigid shell) or the compressor in its shell on
    /// grommets (modes, steady state and the force into the cabinet).
    #[arg(long, value_enum, default_value_t = System::Compressor)]
    system: System,
    /// Duration of the run-up from standstill to crank.speed [s] (default 1;
    /// compressor system only).
    #[arg(long, value_name = "SECONDS")]
    run_up: Option<f64>,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Axes {
    x: f64,
    y: f64,
    z: f64,
}

impl From<[f64; 3]> for Axes {
    fn from([x, y, z]: [f64; 3]) -> Self {
        Axes { x, y, z }
    }
}

#[derive(Serialize)]
struct RunUp {
    /// Ramp duration [s].
    duration: f64,
    /// Simulated time [s].
    simulated: f64,
    /// Largest spring-top excursion [m].
    peak_excursion: f64,
    /// Largest sensor acceleration magnitude [m/s^2].
    peak_sensor_acceleration: f64,
    /// Sensor RMS over the last second [m/s^2].
    final_rms: Axes,
}

/// One harmonic of the steady sensor acceleration:
/// `a(t) = Re((re + i im) exp(i order w t))` per axis, crank angle 0 at t = 0.
#[derive(Serialize)]
struct SensorHarmonic {
    order: u32,
    frequency_hz: f64,
    x: [f64; 2],
    y: [f64; 2],
    z: [f64; 2],
}

#[derive(Serialize)]
struct Report {
    preset: String,
    modes_hz: Vec<f64>,
    mode_labels: Vec<&'static str>,
    rms: Axes,
    objective: f64,
    transmitted_force_rms: Axes,
    transmitted_moment_rms: Axes,
    sensor_harmonics: Vec<SensorHarmonic>,
    spring: compressor_physics::model::spring::SpringSummary,
    run_up: RunUp,
    parameters: serde_json::Map<String, serde_json::Value>,
}

impl SensorHarmonic {
    fn new(order: u32, frequency: f64, a: &Amplitude<3>) -> Self {
        SensorHarmonic {
            order,
            frequency_hz: frequency / std::f64::consts::TAU,
            x: [a[0].re, a[0].im],
            y: [a[1].re, a[1].im],
            z: [a[2].re, a[2].im],
        }
    }
}

/// One harmonic of a force and moment (or of a 6-DoF motion):
/// `Re((re + i im) exp(i order w t))` per component.
#[derive(Serialize)]
struct LoadHarmonic {
    order: u32,
    frequency_hz: f64,
    /// `[re, im]` of the six components, in the order Fx Fy Fz Mx My Mz
    /// (or X Y Z phi theta psi).
    components: [[f64; 2]; 6],
}

impl LoadHarmonic {
    fn new(order: u32, frequency: f64, a: &Amplitude<6>) -> Self {
        LoadHarmonic {
            order,
            frequency_hz: frequency / std::f64::consts::TAU,
            components: std::array::from_fn(|i| [a[i].re, a[i].im]),
        }
    }
}

#[derive(Serialize)]
struct CoupledMode {
    frequency_hz: f64,
    label: &'static str,
    compressor_share: f64,
    shell_share: f64,
}

#[derive(Serialize)]
struct CoupledReport {
    system: &'static str,
    preset: String,
    modes: Vec<CoupledMode>,
    rms: Axes,
    objective: f64,
    shell_sensor_rms: Axes,
    transmitted_force_rms: Axes,
    transmitted_moment_rms: Axes,
    cabinet_force_rms: Axes,
    cabinet_moment_rms: Axes,
    cabinet_force_total_rms: f64,
    sensor_harmonics: Vec<SensorHarmonic>,
    shell_sensor_harmonics: Vec<SensorHarmonic>,
    shell_motion_harmonics: Vec<LoadHarmonic>,
    cabinet_harmonics: Vec<LoadHarmonic>,
    parameters: serde_json::Map<String, serde_json::Value>,
}

/// Runs `suspension report`.
pub fn run(args: &Args) -> crate::CliResult<()> {
    let params = args.system.parameters(&args.params)?;
    if args.system == System::Coupled {
        if args.run_up.is_some() {
            return Err(
                "--run-up applies to --system compressor only: the coupled report \
                        shows modes and the periodic steady state"
                    .into(),
            );
        }
        return run_coupled(args, &params);
    }
    let run_up_duration = args.run_up.unwrap_or(1.0);
    if !(run_up_duration > 0.0 && run_up_duration.is_finite() && run_up_duration <= 600.0) {
        return Err(format!("--run-up {run_up_duration} must be in (0, 600] s").into());
    }
    let model = Compressor::new(&params).map_err(|e| e.to_string())?;
    let found = modes(&model);
    let periodic = PeriodicSolution::solve(&model, model.omega).map_err(|e| e.to_string())?;
    let steady = periodic.rms(&model);
    let sensor_harmonics = periodic
        .harmonics
        .iter()
        .map(|h| SensorHarmonic::new(h.order, h.frequency, &h.acceleration(&model.sensor_map)))
        .collect();
    let speed = params[Param::CrankSpeed];
    let simulated = run_up_duration + 3.0;
    let run = simulate(
        &model,
        SpeedProfile::run_up(speed, run_up_duration),
        StartMode::Rest,
        1e-3,
        simulated,
    )
    .map_err(|e| e.to_string())?;
    let run_up = RunUp {
        duration: run_up_duration,
        simulated,
        peak_excursion: run.peak_mount_excursion(&model),
        peak_sensor_acceleration: run
            .outputs
            .iter()
            .map(|o| o.sensor_acc.norm())
            .fold(0.0, f64::max),
        final_rms: run.sensor_rms(simulated - 1.0).into(),
    };
    let report = Report {
        preset: args.params.preset.clone(),
        modes_hz: found.iter().map(|m| m.frequency).collect(),
        mode_labels: found.iter().map(|m| m.label).collect(),
        rms: steady.sensor.into(),
        objective: steady.objective,
        transmitted_force_rms: steady.base_force.into(),
        transmitted_moment_rms: steady.base_moment.into(),
        sensor_harmonics,
        spring: model.spring,
        run_up,
        parameters: parameter_map(&params, false),
    };
    if args.json {
        let text = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
        println!("{text}");
    } else {
        print!("{}", render(&report, &model));
    }
    Ok(())
}

/// Every parameter by name (the shell's only with `with_shell`): numbers for
/// real values, names for the others.
fn parameter_map(
    params: &Parameters,
    with_shell: bool,
) -> serde_json::Map<String, serde_json::Value> {
    Param::ALL
        .iter()
        .filter(|p| match p.group() {
            ParamGroup::Compressor => true,
            ParamGroup::Shell => with_shell,
            ParamGroup::Drive => false,
        })
        .map(|p| {
            let value = match p.spec().kind {
                compressor_physics::model::params::Kind::Real => {
                    serde_json::json!(params[*p])
                }
                _ => serde_json::json!(params.display(*p)),
            };
            (p.name().to_string(), value)
        })
        .collect()
}

/// `suspension report --system coupled`.
fn run_coupled(args: &Args, params: &Parameters) -> crate::CliResult<()> {
    let coupled = Coupled::new(params).map_err(|e| e.to_string())?;
    let found = modes(&coupled);
    let steady = CoupledSteady::solve(&coupled, coupled.omega()).map_err(|e| e.to_string())?;
    let harmonics = &steady.solution.harmonics;
    let three = |values: &[Amplitude<3>]| -> Vec<SensorHarmonic> {
        harmonics
            .iter()
            .zip(values)
            .map(|(h, a)| SensorHarmonic::new(h.order, h.frequency, a))
            .collect()
    };
    let six = |values: &[Amplitude<6>]| -> Vec<LoadHarmonic> {
        harmonics
            .iter()
            .zip(values)
            .map(|(h, a)| LoadHarmonic::new(h.order, h.frequency, a))
            .collect()
    };
    let rms = &steady.rms;
    let report = CoupledReport {
        system: "coupled",
        preset: args.params.preset.clone(),
        modes: found
            .iter()
            .map(|m| CoupledMode {
                frequency_hz: m.frequency,
                label: m.label,
                compressor_share: m.share_of(0..6),
                shell_share: m.share_of(6..12),
            })
            .collect(),
        rms: rms.sensor.into(),
        objective: rms.objective,
        shell_sensor_rms: rms.shell_sensor.into(),
        transmitted_force_rms: rms.base_force.into(),
        transmitted_moment_rms: rms.base_moment.into(),
        cabinet_force_rms: rms.cabinet_force.into(),
        cabinet_moment_rms: rms.cabinet_moment.into(),
        cabinet_force_total_rms: rms.cabinet_force_total,
        sensor_harmonics: three(&steady.sensor),
        shell_sensor_harmonics: three(&steady.shell_sensor),
        shell_motion_harmonics: six(&steady.shell_motion),
        cabinet_harmonics: six(&steady.cabinet),
        parameters: parameter_map(params, true),
    };
    if args.json {
        let text = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
        println!("{text}");
    } else {
        print!("{}", render_coupled(&report, &found, params));
    }
    Ok(())
}

fn render_coupled(
    r: &CoupledReport,
    found: &[compressor_physics::model::Mode<12>],
    p: &Parameters,
) -> String {
    let mut out = format!(
        "Compressor in its shell on grommets: report (preset {}, crank {} Hz)\n\n",
        r.preset,
        p[Param::CrankSpeed]
    );
    out += "Natural frequencies of the coupled system (12 modes)\n";
    out += &crate::modes::coupled_table(found);
    out += "\nPeriodic steady state at the compressor sensor (RMS, m/s2)\n";
    out += &sensor_line(&r.rms, r.objective);
    out += "At the shell sensor (RMS, m/s2)\n";
    out += &format!(
        "  x {:.4}   y {:.4}   z {:.4}\n",
        r.shell_sensor_rms.x, r.shell_sensor_rms.y, r.shell_sensor_rms.z
    );
    out += "\nSpring load on the shell at B (RMS)\n";
    out += &load_lines(&r.transmitted_force_rms, &r.transmitted_moment_rms, "");
    out += "\nInto the cabinet through the grommets (about B's rest position)\n";
    out += "  amplitudes per harmonic\n";
    out += &format!(
        "  {:>5}  {:>8}  {:>8} {:>8} {:>8}  {:>9} {:>9} {:>9}\n",
        "order", "f [Hz]", "Fx [N]", "Fy [N]", "Fz [N]", "Mx [N.m]", "My [N.m]", "Mz [N.m]"
    );
    for h in &r.cabinet_harmonics {
        let a: Vec<f64> = h.components.iter().map(|[re, im]| re.hypot(*im)).collect();
        out += &format!(
            "  {:>5}  {:8.3}  {:8.4} {:8.4} {:8.4}  {:9.5} {:9.5} {:9.5}\n",
            h.order, h.frequency_hz, a[0], a[1], a[2], a[3], a[4], a[5]
        );
    }
    out += &format!(
        "  RMS force  x {:.4} N   y {:.4} N   z {:.4} N   total (rms.cabinet.F) {:.4} N\n",
        r.cabinet_force_rms.x,
        r.cabinet_force_rms.y,
        r.cabinet_force_rms.z,
        r.cabinet_force_total_rms
    );
    out += &format!(
        "  RMS moment x {:.5} N.m y {:.5} N.m z {:.5} N.m\n",
        r.cabinet_moment_rms.x, r.cabinet_moment_rms.y, r.cabinet_moment_rms.z
    );
    out
}

/// The sensor RMS line with the Eq. 17 objective.
fn sensor_line(rms: &Axes, objective: f64) -> String {
    format!(
        "  x {:.3}   y {:.3}   z {:.3}   objective (Eq. 17) {:.3}\n",
        rms.x, rms.y, rms.z, objective
    )
}

/// Force and moment RMS lines; `about` follows the moment.
fn load_lines(force: &Axes, moment: &Axes, about: &str) -> String {
    format!(
        "  force  x {:.4} N   y {:.4} N   z {:.4} N\n  moment x {:.5} N.m y {:.5} N.m z {:.5} N.m{about}\n",
        force.x, force.y, force.z, moment.x, moment.y, moment.z
    )
}

fn render(r: &Report, model: &Compressor) -> String {
    let mut out = String::new();
    let p = &model.params;
    out += &format!(
        "Compressor suspension report (preset {}, crank {} Hz)\n\n",
        r.preset,
        p[Param::CrankSpeed]
    );
    out += "Natural frequencies\n";
    for (f, label) in r.modes_hz.iter().zip(&r.mode_labels) {
        out += &format!("  {f:8.3} Hz  {label}\n");
    }
    out += "\nPeriodic steady state at the sensor (RMS, m/s2)\n";
    out += &sensor_line(&r.rms, r.objective);
    out += "\nTransmitted to the shell through the springs (RMS)\n";
    out += &load_lines(
        &r.transmitted_force_rms,
        &r.transmitted_moment_rms,
        " (about the base centre)",
    );
    let s = &r.spring;
    out += &format!("\nSprings ({})\n", p.display(Param::SpringMode));
    out += &format!(
        "  K {:.1} N/m   k' {:.1} N/m   static sag {:.2} mm   load m g {:.2} N\n",
        s.axial_rate,
        s.lateral_rate,
        s.static_sag * 1e3,
        s.working_load
    );
    if let Some(hs) = s.loaded_length {
        out += &format!("  h_s {:.2} mm\n", hs * 1e3);
    }
    if let Some(d) = &s.design {
        out += &format!(
            "  G {:.1} GPa   C {:.2}   K_B {:.3}   L_s {:.2} mm   L0 {:.2} mm\n",
            d.shear_modulus / 1e9,
            d.index,
            d.bergstraesser,
            d.solid_length * 1e3,
            d.free_length * 1e3
        );
        out += &format!(
            "  solid stress {:.0} MPa   S_sy {:.0} MPa   safety {:.2}   buckling limit {:.1} mm (margin {:+.3})\n",
            d.solid_stress / 1e6,
            d.yield_strength / 1e6,
            d.safety_factor,
            d.buckling_length * 1e3,
            d.buckling_margin
        );
    }
    let u = &r.run_up;
    out += &format!(
        "\nRun-up from standstill to {} Hz in {} s (simulated {} s from rest)\n",
        p[Param::CrankSpeed],
        u.duration,
        u.simulated
    );
    out += &format!(
        "  peak spring-top excursion {:.2} mm   peak sensor acceleration {:.2} m/s2\n",
        u.peak_excursion * 1e3,
        u.peak_sensor_acceleration
    );
    out += &format!(
        "  sensor RMS over the last second: x {:.3}  y {:.3}  z {:.3} m/s2\n",
        u.final_rms.x, u.final_rms.y, u.final_rms.z
    );
    out
}
