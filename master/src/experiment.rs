//! What to run and the one loop that runs it: an [`Experiment`] (times, start
//! values, input series) stepped on a [`Session`] by [`run`], which hands
//! every communication point to a [`Recorder`].

use std::io::Write;
use std::path::Path;

use crate::importer::session::{typed_number, Assignment};
use crate::importer::{Fmu, Session, ValueKind};
use crate::MasterError;

/// Most steps one run may take.
pub const MAX_STEPS: f64 = 1e12;

/// A time series for one real input, linear between samples and held beyond
/// its ends.
#[derive(Clone, Debug, PartialEq)]
pub struct InputSeries {
    /// The input's name.
    pub name: String,
    /// Its value reference.
    pub value_reference: u32,
    /// Sample times, increasing.
    pub time: Vec<f64>,
    /// Sample values.
    pub value: Vec<f64>,
}

impl InputSeries {
    /// A series for the real input `name`, each value checked against its range.
    pub fn new(
        fmu: &Fmu,
        name: &str,
        time: Vec<f64>,
        value: Vec<f64>,
    ) -> Result<InputSeries, MasterError> {
        let variable = fmu.variable(name.trim())?;
        if variable.causality != crate::importer::Causality::Input
            || variable.kind != ValueKind::Real
        {
            return Err(MasterError::Variable(format!(
                "{} is not a Real input of the FMU",
                variable.name
            )));
        }
        if time.is_empty() || time.len() != value.len() {
            return Err(MasterError::Variable(format!(
                "{}: a series needs as many values as times, at least one",
                variable.name
            )));
        }
        for (k, (t, v)) in time.iter().zip(&value).enumerate() {
            if !t.is_finite() || (k > 0 && *t <= time[k - 1]) {
                return Err(MasterError::Variable(format!(
                    "{}: sample {k} at time {t}: times must be finite and increase",
                    variable.name
                )));
            }
            typed_number(fmu, variable, *v)?;
        }
        Ok(InputSeries {
            name: variable.name.clone(),
            value_reference: variable.value_reference,
            time,
            value,
        })
    }

    /// Reads `time,value` rows after a header from a CSV file.
    pub fn from_csv(fmu: &Fmu, name: &str, path: &Path) -> Result<InputSeries, MasterError> {
        let bad = |reason: String| MasterError::input(path, reason);
        let file = crate::files::open_regular(path).map_err(&bad)?;
        let mut reader =
            csv::Reader::from_reader(std::io::Read::take(file, crate::files::DATA_LIMIT));
        let (mut time, mut value) = (Vec::new(), Vec::new());
        for (row, record) in reader.records().enumerate() {
            let line = row + 2;
            let record = record.map_err(|e| bad(format!("malformed CSV: {e}")))?;
            let cell = |k: usize| -> Result<f64, MasterError> {
                let text = record
                    .get(k)
                    .ok_or_else(|| bad(format!("line {line}: expected two columns time,value")))?;
                text.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad(format!("line {line}: '{text}' is not a finite number")))
            };
            let (t, v) = (cell(0)?, cell(1)?);
            if time.last().is_some_and(|last| t <= *last) {
                return Err(bad(format!("line {line}: times must increase")));
            }
            time.push(t);
            value.push(v);
        }
        if time.is_empty() {
            return Err(bad("no samples".to_string()));
        }
        InputSeries::new(fmu, name, time, value).map_err(|e| match e {
            MasterError::Variable(m) => bad(m),
            other => other,
        })
    }

    /// The value at `t`.
    pub fn at(&self, t: f64) -> f64 {
        let k = self.time.partition_point(|x| *x <= t);
        if k == 0 {
            return self.value[0];
        }
        if k == self.time.len() {
            return self.value[k - 1];
        }
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let (v0, v1) = (self.value[k - 1], self.value[k]);
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }
}

/// One run: a fixed communication step from `start` to `stop`.
#[derive(Clone, Debug, PartialEq)]
pub struct Experiment {
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s].
    pub step: f64,
    /// Values set in initialisation mode.
    pub assignments: Vec<Assignment>,
    /// Inputs set at every communication point.
    pub inputs: Vec<InputSeries>,
    /// Also give the inputs' slope over each step (`fmi2SetRealInputDerivatives`),
    /// so an FMU that interpolates inputs follows the series exactly between
    /// samples that fall on communication points.
    pub interpolate_inputs: bool,
}

impl Experiment {
    /// `start` to `stop` in steps of `step`, with nothing set.
    pub fn new(start: f64, stop: f64, step: f64) -> Experiment {
        Experiment {
            start,
            stop,
            step,
            assignments: Vec::new(),
            inputs: Vec::new(),
            interpolate_inputs: false,
        }
    }

    /// The FMU's default experiment, with 0 s, 1 s and 1 ms where it gives none.
    pub fn default_for(fmu: &Fmu) -> Experiment {
        let (start, stop, step) = fmu.info.default_experiment;
        Experiment::new(
            start.unwrap_or(0.0),
            stop.unwrap_or(1.0),
            step.unwrap_or(1e-3),
        )
    }

    /// Number of steps; the interval must be a whole number of steps.
    pub fn steps(&self) -> Result<u64, MasterError> {
        let ok = self.start.is_finite()
            && self.stop.is_finite()
            && self.step > 0.0
            && self.step.is_finite();
        if !ok || self.stop <= self.start {
            return Err(MasterError::Experiment(format!(
                "start {} stop {} step {}: need finite times with start < stop and a positive step",
                self.start, self.stop, self.step
            )));
        }
        let n = ((self.stop - self.start) / self.step).round();
        if ((self.start + n * self.step) - self.stop).abs() > 1e-9 * self.step {
            return Err(MasterError::Experiment(format!(
                "stop time {} is not a whole number of steps of {} after the start {}",
                self.stop, self.step, self.start
            )));
        }
        if n > MAX_STEPS {
            return Err(MasterError::Experiment(format!(
                "{n} steps: more than {MAX_STEPS:e} per run"
            )));
        }
        Ok(n as u64)
    }

    /// The time of communication point `n`: `start + n step`, without drift.
    pub fn time(&self, n: u64) -> f64 {
        self.start + n as f64 * self.step
    }
}

/// What a run hands its results to, at every communication point.
pub trait Recorder {
    /// Called once before the first point with the number of steps to come.
    fn begin(&mut self, _steps: u64) -> Result<(), MasterError> {
        Ok(())
    }

    /// Called at every communication point (the start included, the inputs
    /// for it set); reads what it records from `session`.
    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError>;

    /// Called after the last step, before the instance terminates.
    fn end(&mut self, _session: &mut Session) -> Result<(), MasterError> {
        Ok(())
    }
}

/// Runs `experiment` on `session` (instantiated, not initialised; reset a
/// used one first): initialises, steps to the stop time setting the inputs at
/// every point, records, terminates.
pub fn run(
    session: &mut Session,
    experiment: &Experiment,
    recorder: &mut dyn Recorder,
) -> Result<(), MasterError> {
    let steps = experiment.steps()?;
    session.initialize(
        experiment.start,
        Some(experiment.stop),
        &experiment.assignments,
    )?;
    let input_vrs: Vec<u32> = experiment
        .inputs
        .iter()
        .map(|i| i.value_reference)
        .collect();
    let mut input_values = vec![0.0; input_vrs.len()];
    let mut slopes = vec![0.0; input_vrs.len()];
    let mut set_inputs = |session: &mut Session, n: u64| -> Result<(), MasterError> {
        if input_vrs.is_empty() {
            return Ok(());
        }
        let (t, next) = (experiment.time(n), experiment.time(n + 1));
        for (value, input) in input_values.iter_mut().zip(&experiment.inputs) {
            *value = input.at(t);
        }
        session.set_reals(&input_vrs, &input_values)?;
        if experiment.interpolate_inputs && n < steps {
            for ((slope, input), value) in
                slopes.iter_mut().zip(&experiment.inputs).zip(&input_values)
            {
                *slope = (input.at(next) - value) / (next - t);
            }
            session.set_input_derivatives(&input_vrs, &slopes)?;
        }
        Ok(())
    };
    recorder.begin(steps)?;
    set_inputs(session, 0)?;
    recorder.record(session, experiment.start)?;
    for n in 0..steps {
        let (t, next) = (experiment.time(n), experiment.time(n + 1));
        session.step(t, next - t)?;
        set_inputs(session, n + 1)?;
        recorder.record(session, next)?;
    }
    recorder.end(session)?;
    session.terminate()
}

/// Recorded outputs, kept in memory: at most `capacity` points per output,
/// evenly thinned when the run has more.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// Output names.
    pub names: Vec<String>,
    /// Times.
    pub time: Vec<f64>,
    /// One column per output.
    pub columns: Vec<Vec<f64>>,
}

impl Series {
    /// No points yet, of the outputs `names`.
    pub fn empty(names: &[String]) -> Series {
        Series {
            names: names.to_vec(),
            time: Vec::new(),
            columns: vec![Vec::new(); names.len()],
        }
    }

    /// Appends one point.
    pub fn push(&mut self, t: f64, values: &[f64]) {
        self.time.push(t);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(*v);
        }
    }

    /// The column named `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

/// The outputs to record: names and value references, Real only.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    /// Names.
    pub names: Vec<String>,
    /// Value references.
    pub value_references: Vec<u32>,
}

impl Outputs {
    /// The named Real variables.
    pub fn named(fmu: &Fmu, names: &[&str]) -> Result<Outputs, MasterError> {
        if names.is_empty() {
            return Err(MasterError::Variable(
                "no outputs selected: name at least one".to_string(),
            ));
        }
        let mut out = Outputs {
            names: Vec::new(),
            value_references: Vec::new(),
        };
        for name in names {
            let v = fmu.variable(name.trim())?;
            if v.kind != ValueKind::Real {
                return Err(MasterError::Variable(format!(
                    "{} is not a Real variable",
                    v.name
                )));
            }
            out.names.push(v.name.clone());
            out.value_references.push(v.value_reference);
        }
        Ok(out)
    }

    /// Every output of the FMU.
    pub fn all(fmu: &Fmu) -> Result<Outputs, MasterError> {
        let names = fmu.info.outputs();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        Outputs::named(fmu, &names)
    }
}

/// The CSV header line of a run recording `names`: `time,name,...`.
pub fn csv_header(names: &[String]) -> String {
    let mut head = String::from("time");
    for n in names {
        head.push(',');
        head.push_str(n);
    }
    head.push('\n');
    head
}

/// One CSV row: `t` and `values`, shortest round-trip numbers.
pub fn csv_row(t: f64, values: &[f64]) -> String {
    let mut row = t.to_string();
    for v in values {
        row.push(',');
        row.push_str(&v.to_string());
    }
    row.push('\n');
    row
}

/// Records outputs as CSV rows written as they come (`time` and the
/// outputs, shortest round-trip numbers), and optionally a thinned copy in
/// memory for plots. Memory stays bounded for any run length.
pub struct CsvRecorder<W: Write> {
    outputs: Outputs,
    writer: W,
    values: Vec<f64>,
    keep: Option<usize>,
    stride: u64,
    count: u64,
    /// The thinned copy (when asked for).
    pub series: Series,
}

impl<W: Write> CsvRecorder<W> {
    /// Writes every point of `outputs` to `writer`; keeps at most
    /// `keep` points per output in [`CsvRecorder::series`] when given.
    pub fn new(outputs: Outputs, writer: W, keep: Option<usize>) -> CsvRecorder<W> {
        CsvRecorder {
            values: vec![0.0; outputs.names.len()],
            series: Series::empty(&outputs.names),
            outputs,
            writer,
            keep,
            stride: 1,
            count: 0,
        }
    }

    /// The writer, flushed.
    pub fn finish(mut self) -> Result<(W, Series), std::io::Error> {
        self.writer.flush()?;
        Ok((self.writer, self.series))
    }
}

fn write_error(e: std::io::Error) -> MasterError {
    MasterError::Write {
        path: "the output".into(),
        source: e,
    }
}

impl<W: Write> Recorder for CsvRecorder<W> {
    fn begin(&mut self, steps: u64) -> Result<(), MasterError> {
        if let Some(keep) = self.keep {
            self.stride = (steps + 1).div_ceil(keep.max(1) as u64).max(1);
        }
        self.writer
            .write_all(csv_header(&self.outputs.names).as_bytes())
            .map_err(write_error)
    }

    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError> {
        session.get_reals(&self.outputs.value_references, &mut self.values)?;
        let row = csv_row(t, &self.values);
        self.writer.write_all(row.as_bytes()).map_err(write_error)?;
        if self.keep.is_some() && self.count % self.stride == 0 {
            self.series.push(t, &self.values);
        }
        self.count += 1;
        Ok(())
    }
}

/// Records every point in memory (for short runs and tests).
pub struct SeriesRecorder {
    outputs: Outputs,
    values: Vec<f64>,
    /// What was recorded.
    pub series: Series,
}

impl SeriesRecorder {
    /// Records `outputs`.
    pub fn new(outputs: Outputs) -> SeriesRecorder {
        SeriesRecorder {
            values: vec![0.0; outputs.names.len()],
            series: Series::empty(&outputs.names),
            outputs,
        }
    }
}

impl Recorder for SeriesRecorder {
    fn begin(&mut self, steps: u64) -> Result<(), MasterError> {
        let n = usize::try_from(steps + 1)
            .unwrap_or(usize::MAX)
            .min(1 << 24);
        self.series.time.reserve(n);
        for c in &mut self.series.columns {
            c.reserve(n);
        }
        Ok(())
    }

    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError> {
        session.get_reals(&self.outputs.value_references, &mut self.values)?;
        self.series.push(t, &self.values);
        Ok(())
    }
}
