//! The exporter's side of the FMI Cross-Check (github.com/modelica/
//! fmi-cross-check): every model of the library, in FMI 2.0 and 3.0, for
//! Co-Simulation and Model Exchange, as the folder
//! `fmus/<2.0|3.0>/<cs|me>/linux64/compressor-suspension/<version>/<Model>/`
//! holding the FMU, `<Model>_ref.csv` (the master's run), `<Model>_ref.opt`,
//! `<Model>_in.csv` where the model has inputs, `ReadMe.md` and
//! `LICENSE.txt`.
//!
//! The reference is the master's run of the model's FMI 2.0 Co-Simulation
//! FMU, whose steps are exact to rounding (the linear models' exact
//! discretisation, the drive's closed forms): the solution at the
//! communication points, for both interfaces and both versions (the 3.0
//! FMU is the same library). The inputs are held over each step, as FMI
//! 3.0 Co-Simulation holds them, and the outputs are read at the end of a
//! step before the next input is set, as importers record them. The crank
//! angle, a sawtooth that wraps at 2 pi, is left out: a solver's error of a
//! microsecond at a wrap moves it by a full turn.

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

use crate::experiment::{csv_header, csv_row, CsvRecorder, Outputs};
use crate::importer::{Causality, ValueKind};
use crate::{Experiment, Fmu, InputSeries, MasterError, Session};

use compressor_suspension::export::MODELS;

use super::{build_model_fmu, Version};

/// The exporting tool's name in the tree.
pub const TOOL: &str = "compressor-suspension";
/// The exporting tool's version in the tree.
pub const TOOL_VERSION: &str = env!("CARGO_PKG_VERSION");
/// The platform folder of this build.
pub const PLATFORM: &str = "linux64";
/// The communication step of the reference runs [s].
pub const STEP: f64 = 1e-3;
/// The relative tolerance the options file asks of a variable-step solver.
pub const RELATIVE_TOLERANCE: f64 = 1e-6;
/// The cross-check rules' limit on a CSV file (bytes).
const CSV_LIMIT: usize = 1 << 20;
/// Frequency of the input test signal [Hz].
pub const SIGNAL_HZ: f64 = 37.0;

/// Amplitude of the harmonic test signal for an input in `unit`: small
/// against the models' static deflections (~mm, mrad) and loads (~50 N),
/// so every model stays in its linear, well-conditioned range.
pub fn signal_amplitude(unit: &str) -> f64 {
    match unit {
        "m" => 2e-5,
        "rad" => 2e-4,
        "m/s" => 2e-3,
        "rad/s" => 2e-2,
        "N" => 2.0,
        _ => 0.1,
    }
}

/// The value at time `t` of the test signal of the `k`-th driven input,
/// in `unit`: a 37 Hz sine with a phase per input.
pub fn signal(unit: &str, k: usize, t: f64) -> f64 {
    signal_amplitude(unit) * (TAU * SIGNAL_HZ * t + 0.7 * k as f64).sin()
}

/// The real inputs of `fmu` that start at 0 (shell motion, loads): the
/// inputs the reference drives, so that a model without excitation of
/// its own moves. Not the crank-speed rate, the rate of another input.
pub fn driven_inputs(fmu: &Fmu) -> Vec<(String, String)> {
    fmu.info
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Input
                && v.kind == ValueKind::Real
                && v.start.as_deref().and_then(|s| s.parse::<f64>().ok()) == Some(0.0)
                && v.name != "crank.speedRate"
        })
        .map(|v| (v.name.clone(), v.unit.clone().unwrap_or_default()))
        .collect()
}

/// One folder of the tree: its FMI version and interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cell {
    /// FMI version.
    pub version: Version,
    /// Model Exchange (`me`) or Co-Simulation (`cs`).
    pub model_exchange: bool,
}

impl Cell {
    /// The four cells: 2.0 and 3.0, cs and me.
    pub const ALL: [Cell; 4] = [
        Cell::new(Version::Fmi2, false),
        Cell::new(Version::Fmi2, true),
        Cell::new(Version::Fmi3, false),
        Cell::new(Version::Fmi3, true),
    ];

    const fn new(version: Version, model_exchange: bool) -> Cell {
        Cell {
            version,
            model_exchange,
        }
    }

    /// `fmus/<2.0|3.0>/<cs|me>/linux64/<tool>/<version>/<model>` under `root`.
    pub fn folder(self, root: &Path, model: &str) -> PathBuf {
        root.join("fmus")
            .join(self.version.pick("2.0", "3.0"))
            .join(if self.model_exchange { "me" } else { "cs" })
            .join(PLATFORM)
            .join(TOOL)
            .join(TOOL_VERSION)
            .join(model)
    }
}

/// The reference runs of one model: their files' contents.
struct Reference {
    /// Co-Simulation's: inputs held over each step, outputs read before
    /// the next input is set.
    csv: String,
    /// Model Exchange's: inputs linear between their samples (the exact
    /// first-order hold), so that no output jumps at a sample.
    csv_me: String,
    inputs: Option<String>,
    options: String,
    stop: f64,
}

/// The stop time that keeps a run of `columns` values per row under the
/// CSV limit (about 24 bytes a value), at most `wanted`.
fn stop_within_limit(wanted: f64, columns: usize) -> f64 {
    let rows = (CSV_LIMIT * 7 / 8) / (24 * (columns + 1));
    let budget = (rows.saturating_sub(1)) as f64 * STEP;
    // Whole tenths of a second when the limit cuts the run short.
    let stop = if wanted <= budget {
        wanted
    } else {
        (budget * 10.0).floor() / 10.0
    };
    (stop / STEP).round() * STEP
}

/// Outputs the references leave out (see the module's notes).
const LEFT_OUT: &[&str] = &["crank.angle"];

/// The master's run of the FMI 2.0 FMU at `fmu_path` from 0 to its default
/// stop time (within the CSV limit) in steps of [`STEP`], its driven
/// inputs on the test signal held over each step.
fn reference(fmu_path: &Path) -> Result<Reference, MasterError> {
    let fmu = Fmu::open(fmu_path)?;
    let names = fmu.info.outputs();
    let kept: Vec<&str> = names
        .iter()
        .map(String::as_str)
        .filter(|n| !LEFT_OUT.contains(n))
        .collect();
    let outputs = Outputs::named(&fmu, &kept)?;
    let stop = stop_within_limit(Experiment::default_for(&fmu).stop, outputs.names.len());
    let mut experiment = Experiment::new(0.0, stop, STEP);
    let steps = experiment.steps()?;
    let times: Vec<f64> = (0..=steps).map(|n| experiment.time(n)).collect();
    let driven = driven_inputs(&fmu);
    for (k, (name, unit)) in driven.iter().enumerate() {
        let values = times.iter().map(|t| signal(unit, k, *t)).collect();
        experiment
            .inputs
            .push(InputSeries::new(&fmu, name, times.clone(), values)?);
    }
    let inputs = (!driven.is_empty()).then(|| {
        let names: Vec<String> = driven.iter().map(|(name, _)| name.clone()).collect();
        let mut text = csv_header(&names);
        for (n, t) in times.iter().enumerate() {
            let row: Vec<f64> = experiment.inputs.iter().map(|i| i.value[n]).collect();
            text.push_str(&csv_row(*t, &row));
        }
        text
    });
    let csv = run_holding_inputs(&fmu, &experiment, &outputs)?;
    experiment.interpolate_inputs = true;
    let mut recorder = CsvRecorder::new(outputs, Vec::new(), None);
    let mut session = Session::new(&fmu, "cross-check")?;
    crate::run(&mut session, &experiment, &mut recorder)?;
    let (bytes, _) = recorder
        .finish()
        .map_err(|e| MasterError::Experiment(format!("cannot record the reference: {e}")))?;
    let csv_me = String::from_utf8(bytes)
        .map_err(|e| MasterError::Experiment(format!("the reference is not text: {e}")))?;
    let options = format!(
        "StartTime, 0.0\nStopTime, {stop}\nStepSize, {STEP}\nRelTol, {RELATIVE_TOLERANCE}\n"
    );
    Ok(Reference {
        csv,
        csv_me,
        inputs,
        options,
        stop,
    })
}

/// The CSV of `outputs` over `experiment`, each input set at the start of
/// a step and the outputs read at its end before the next input is set
/// (what an importer of FMI 3.0 Co-Simulation, which has no input
/// derivatives, records).
fn run_holding_inputs(
    fmu: &Fmu,
    experiment: &Experiment,
    outputs: &Outputs,
) -> Result<String, MasterError> {
    let steps = experiment.steps()?;
    let mut session = Session::new(fmu, "cross-check")?;
    session.initialize(experiment.start, Some(experiment.stop), &[])?;
    let input_vrs: Vec<u32> = experiment
        .inputs
        .iter()
        .map(|i| i.value_reference)
        .collect();
    let mut values = vec![0.0; outputs.names.len()];
    let mut csv = csv_header(&outputs.names);
    let mut record = |session: &mut Session, t: f64, csv: &mut String| {
        session.get_reals(&outputs.value_references, &mut values)?;
        csv.push_str(&csv_row(t, &values));
        Ok::<(), MasterError>(())
    };
    for n in 0..steps {
        let t = experiment.time(n);
        let inputs: Vec<f64> = experiment
            .inputs
            .iter()
            .map(|i| i.value[n as usize])
            .collect();
        if !input_vrs.is_empty() {
            session.set_reals(&input_vrs, &inputs)?;
        }
        if n == 0 {
            record(&mut session, t, &mut csv)?;
        }
        session.step(t, experiment.time(n + 1) - t)?;
        record(&mut session, experiment.time(n + 1), &mut csv)?;
    }
    session.terminate()?;
    Ok(csv)
}

/// `ReadMe.md` of one folder.
fn readme(model: &str, cell: Cell, reference: &Reference) -> String {
    let (version, interface) = (
        cell.version.pick("2.0", "3.0"),
        if cell.model_exchange {
            "Model Exchange"
        } else {
            "Co-Simulation"
        },
    );
    let inputs = if reference.inputs.is_some() {
        format!(
            "Its real inputs that start at zero follow `{model}_in.csv`: a {SIGNAL_HZ} Hz sine \
             each, sampled every {STEP} s and held over each step."
        )
    } else {
        "It has no input that the run drives.".to_string()
    };
    format!(
        "# {model} (FMI {version}, {interface})\n\n\
         Exported by {TOOL} {TOOL_VERSION}: a hermetic refrigerator compressor on four helical \
         springs (6-DoF rigid body), its shell on grommets, both coupled, or the drive's \
         on/off crank speed. One Rust library serves every model in both FMI versions and \
         both interfaces.\n\n\
         ## Reference\n\n\
         `{model}_ref.csv` is the run of the FMI 2.0 Co-Simulation FMU by {TOOL}'s own master \
         from 0 to {stop} s in steps of {STEP} s. Each step is exact to rounding (the linear \
         model's exact discretisation; the drive's closed forms), so the file is the model's \
         solution at the communication points, for Model Exchange as well. {inputs} The \
         outputs are read at the end of each step, before the next input is set. The crank \
         angle is left out: a sawtooth that wraps at 2 pi, whose wrap a solver's error of a \
         microsecond moves by a full turn.\n\n\
         ## Simulation\n\n\
         `{model}_ref.opt` gives the start and stop time, the step and the relative tolerance \
         for a variable-step solver. No start value needs setting.\n",
        stop = reference.stop,
    )
}

/// The licence the FMUs carry.
const LICENSE: &str = "compressor-suspension is licensed under either of the MIT licence or \
the Apache License, Version 2.0, at your option.\n\n\
MIT licence:\n\n\
Permission is hereby granted, free of charge, to any person obtaining a copy of this software \
and associated documentation files (the \"Software\"), to deal in the Software without \
restriction, including without limitation the rights to use, copy, modify, merge, publish, \
distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the \
Software is furnished to do so, subject to the following conditions:\n\n\
The above copyright notice and this permission notice shall be included in all copies or \
substantial portions of the Software.\n\n\
THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, \
INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR \
PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR \
ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, \
ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE \
SOFTWARE.\n\n\
Apache License 2.0: https://www.apache.org/licenses/LICENSE-2.0\n";

/// Writes the exporter's tree under `root` from the FMU library at
/// `library`: every model, in every [`Cell`]. Returns the folders written.
pub fn write_fmus(library: &Path, root: &Path) -> Result<Vec<PathBuf>, MasterError> {
    let mut written = Vec::new();
    for model in MODELS {
        let id = model.identifier;
        // The reference comes from the FMI 2.0 FMU, the one the master imports.
        let first = Cell::ALL[0];
        let reference = reference_of(&place_fmu(library, root, id, first)?)?;
        for cell in Cell::ALL {
            let folder = cell.folder(root, id);
            if cell != first {
                place_fmu(library, root, id, cell)?;
            }
            let csv = if cell.model_exchange {
                &reference.csv_me
            } else {
                &reference.csv
            };
            let mut files = vec![
                (format!("{id}_ref.csv"), csv.as_str()),
                (format!("{id}_ref.opt"), reference.options.as_str()),
                ("LICENSE.txt".to_string(), LICENSE),
            ];
            let text = readme(id, cell, &reference);
            files.push(("ReadMe.md".to_string(), text.as_str()));
            if let Some(inputs) = &reference.inputs {
                files.push((format!("{id}_in.csv"), inputs.as_str()));
            }
            for (name, content) in files {
                crate::error::write_file(&folder.join(name), content.as_bytes())?;
            }
            written.push(folder);
        }
    }
    Ok(written)
}

/// Packages the FMU of model `id` into its folder of `cell` under `root`;
/// its path.
fn place_fmu(library: &Path, root: &Path, id: &str, cell: Cell) -> Result<PathBuf, MasterError> {
    let folder = cell.folder(root, id);
    std::fs::create_dir_all(&folder)
        .map_err(|e| MasterError::input(&folder, format!("cannot create it: {e}")))?;
    let fmu = folder.join(format!("{id}.fmu"));
    build_model_fmu((id, cell.version), library, &fmu)?;
    Ok(fmu)
}

/// The reference of the FMI 2.0 FMU at `fmu`, its CSV files checked
/// against the rules' size limit.
fn reference_of(fmu: &Path) -> Result<Reference, MasterError> {
    let reference = reference(fmu)?;
    for (what, text) in [
        ("reference", Some(&reference.csv)),
        ("Model Exchange reference", Some(&reference.csv_me)),
        ("input", reference.inputs.as_ref()),
    ] {
        if let Some(text) = text {
            if text.len() > CSV_LIMIT {
                return Err(MasterError::Experiment(format!(
                    "the {what} CSV of {} has {} bytes, above the cross-check limit of {CSV_LIMIT}",
                    fmu.display(),
                    text.len()
                )));
            }
        }
    }
    Ok(reference)
}
