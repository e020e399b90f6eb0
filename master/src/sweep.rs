//! Sweeps: many designs through an FMU on the [`pool`](crate::pool), each
//! run to the same experiment, its [`Metrics`] streamed in design order; the
//! results CSV, its chunks and their merge.

use std::io::Write;
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::designs::{digest, Chunk, DesignSet};
use crate::experiment::{run, Experiment, Recorder};
use crate::importer::{Assignment, Fmu, Session, Value};
use crate::pool;
use crate::MasterError;

/// What a sweep measures of one design, over the samples after `from`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Metrics {
    /// RMS of `sensor.ax` [m/s^2].
    pub rms_x: f64,
    /// RMS of `sensor.ay` [m/s^2].
    pub rms_y: f64,
    /// RMS of `sensor.az` [m/s^2].
    pub rms_z: f64,
    /// The paper's Eq. 17: the root of the sum of the three squares [m/s^2].
    pub objective: f64,
    /// RMS of `base.Fx` [N].
    pub force_rms_x: f64,
    /// RMS of `base.Fy` [N].
    pub force_rms_y: f64,
    /// RMS of `base.Fz` [N].
    pub force_rms_z: f64,
    /// Largest `mount.excursion` [m].
    pub peak_excursion: f64,
}

impl Metrics {
    /// Column names, in CSV order.
    pub const NAMES: [&'static str; 8] = [
        "rms_x",
        "rms_y",
        "rms_z",
        "objective",
        "force_rms_x",
        "force_rms_y",
        "force_rms_z",
        "peak_excursion",
    ];

    /// The values in [`Metrics::NAMES`] order.
    pub fn values(&self) -> [f64; 8] {
        [
            self.rms_x,
            self.rms_y,
            self.rms_z,
            self.objective,
            self.force_rms_x,
            self.force_rms_y,
            self.force_rms_z,
            self.peak_excursion,
        ]
    }

    /// The metric named `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        Metrics::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|k| self.values()[k])
    }
}

/// The outputs the metrics are computed from, in this order.
pub const SIGNALS: [&str; 7] = [
    "sensor.ax",
    "sensor.ay",
    "sensor.az",
    "base.Fx",
    "base.Fy",
    "base.Fz",
    "mount.excursion",
];

/// Sums the metric signals over the points after a time.
pub struct MetricsRecorder {
    signals: [u32; 7],
    after: f64,
    values: [f64; 7],
    sums: [f64; 6],
    count: usize,
    peak: f64,
}

impl MetricsRecorder {
    /// Counts the points later than `from` (by more than a millionth of a step).
    pub fn new(signals: [u32; 7], from: f64, step: f64) -> MetricsRecorder {
        MetricsRecorder {
            signals,
            after: from + 1e-6 * step,
            values: [0.0; 7],
            sums: [0.0; 6],
            count: 0,
            peak: 0.0,
        }
    }

    /// The metrics of what was recorded.
    pub fn metrics(&self) -> Metrics {
        let rms = |k: usize| (self.sums[k] / self.count.max(1) as f64).sqrt();
        Metrics {
            rms_x: rms(0),
            rms_y: rms(1),
            rms_z: rms(2),
            objective: (rms(0).powi(2) + rms(1).powi(2) + rms(2).powi(2)).sqrt(),
            force_rms_x: rms(3),
            force_rms_y: rms(4),
            force_rms_z: rms(5),
            peak_excursion: self.peak,
        }
    }
}

impl Recorder for MetricsRecorder {
    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError> {
        if t <= self.after {
            return Ok(());
        }
        session.get_reals(&self.signals, &mut self.values)?;
        for (s, v) in self.sums.iter_mut().zip(&self.values[..6]) {
            *s += v * v;
        }
        self.peak = self.peak.max(self.values[6]);
        self.count += 1;
        Ok(())
    }
}

/// A sweep: designs through one FMU, each run to the same experiment.
pub struct Sweep<'a> {
    /// The FMU.
    pub fmu: &'a Fmu,
    /// The experiment every design runs (its assignments come first, the
    /// design's after them).
    pub experiment: &'a Experiment,
    /// The designs.
    pub designs: &'a DesignSet,
    /// Metrics use the points after this time [s].
    pub from: f64,
    /// Worker threads.
    pub threads: usize,
}

impl Sweep<'_> {
    /// The value references of [`SIGNALS`].
    fn signals(&self) -> Result<[u32; 7], MasterError> {
        let mut vrs = [0; 7];
        for (vr, name) in vrs.iter_mut().zip(SIGNALS) {
            *vr = self
                .fmu
                .info
                .variable(name)
                .map(|v| v.value_reference)
                .ok_or_else(|| {
                    MasterError::Variable(format!(
                        "sweep metrics need the output {name}, which {} lacks",
                        self.fmu.path.display()
                    ))
                })?;
        }
        Ok(vrs)
    }

    /// The experiment of design `index`.
    pub fn experiment_of(&self, index: usize) -> Experiment {
        let mut e = self.experiment.clone();
        let values = self.designs.design(index);
        e.assignments
            .extend(
                self.designs
                    .variables
                    .iter()
                    .zip(values)
                    .map(|(v, value)| Assignment {
                        name: v.name.clone(),
                        value_reference: v.value_reference,
                        value,
                    }),
            );
        e
    }

    /// Runs the designs in `range`, handing `sink` each design's index and
    /// metrics (or why it failed) in design order, as they complete.
    pub fn run(
        &self,
        range: Range<usize>,
        mut sink: impl FnMut(usize, Result<Metrics, MasterError>),
    ) -> Result<(), MasterError> {
        let signals = self.signals()?;
        self.experiment.steps()?;
        // Fail once, here, when the FMU cannot be instantiated at all.
        drop(Session::new(self.fmu, "sweep-check")?);
        let (from, step) = (self.from, self.experiment.step);
        let threads = self.threads.min(range.len().max(1));
        let start = range.start;
        pool::with_sessions(
            self.fmu,
            "sweep",
            threads,
            |session, index: usize| {
                let mut recorder = MetricsRecorder::new(signals, from, step);
                run(session, &self.experiment_of(index), &mut recorder)?;
                Ok(recorder.metrics())
            },
            |pool| pool.map(range, |k, r| sink(start + k, r)),
        );
        Ok(())
    }
}

impl Sweep<'_> {
    /// The sweep's identity: a digest of the FMU's GUID, the experiment, the
    /// design generator with its arguments and seed, and the metric window.
    /// Chunk files carry it so that `merge` joins only chunks of one sweep.
    pub fn fingerprint(&self) -> String {
        let e = self.experiment;
        let mut text = format!(
            "guid {}\nexperiment {:?} {:?} {:?}\nfrom {:?}\ndesigns {}\n",
            self.fmu.info.guid, e.start, e.stop, e.step, self.from, self.designs.identity
        );
        for a in &e.assignments {
            text += &format!("set {}={:?}\n", a.name, a.value);
        }
        for input in &e.inputs {
            text += &format!("input {} {:?} {:?}\n", input.name, input.time, input.value);
        }
        text += &format!("interpolate {}\n", e.interpolate_inputs);
        digest(text.as_bytes())
    }
}

/// The last line of a chunk file: which sweep, which chunk, which designs,
/// and that the file is complete.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChunkTrailer {
    /// The sweep's fingerprint.
    pub sweep: String,
    /// The chunk.
    pub chunk: Chunk,
    /// Its designs.
    pub designs: Range<usize>,
}

impl ChunkTrailer {
    /// `# sweep=<fp> chunk=<i>/<n> designs=<a>..<b> complete`.
    pub fn line(&self) -> String {
        format!(
            "# sweep={} chunk={} designs={}..{} complete",
            self.sweep, self.chunk, self.designs.start, self.designs.end
        )
    }

    /// Reads a trailer line.
    pub fn parse(line: &str) -> Option<ChunkTrailer> {
        let rest = line.strip_prefix("# sweep=")?;
        let (sweep, rest) = rest.split_once(" chunk=")?;
        let (chunk, rest) = rest.split_once(" designs=")?;
        let (designs, rest) = rest.split_once("..")?;
        let end = rest.strip_suffix(" complete")?;
        Some(ChunkTrailer {
            sweep: sweep.to_string(),
            chunk: Chunk::parse(chunk).ok()?,
            designs: designs.parse().ok()?..end.parse().ok()?,
        })
    }
}

/// Writes a sweep's results as CSV: `index,<variables>,<metrics>,error`;
/// a chunk of a split sweep ends with its [`ChunkTrailer`].
pub struct ResultsWriter<W: Write> {
    writer: W,
    trailer: Option<ChunkTrailer>,
    failures: usize,
    rows: usize,
}

impl<W: Write> ResultsWriter<W> {
    /// Writes the header; `trailer` is written by [`ResultsWriter::finish`]
    /// (for chunks of a split sweep).
    pub fn new(
        mut writer: W,
        designs: &DesignSet,
        trailer: Option<ChunkTrailer>,
    ) -> std::io::Result<Self> {
        let names: Vec<&str> = designs.variables.iter().map(|v| v.name.as_str()).collect();
        writeln!(
            writer,
            "index,{},{},error",
            names.join(","),
            Metrics::NAMES.join(",")
        )?;
        Ok(ResultsWriter {
            writer,
            trailer,
            failures: 0,
            rows: 0,
        })
    }

    /// Writes one design's row.
    pub fn row(
        &mut self,
        index: usize,
        design: &[Value],
        result: &Result<Metrics, MasterError>,
    ) -> std::io::Result<()> {
        let values: Vec<String> = design.iter().map(Value::to_string).collect();
        write!(self.writer, "{index},{}", values.join(","))?;
        match result {
            Ok(m) => {
                for v in m.values() {
                    write!(self.writer, ",{v}")?;
                }
                writeln!(self.writer, ",")?;
            }
            Err(e) => {
                self.failures += 1;
                let message = e.to_string().replace('"', "'");
                writeln!(
                    self.writer,
                    "{},\"{message}\"",
                    ",".repeat(Metrics::NAMES.len())
                )?;
            }
        }
        self.rows += 1;
        Ok(())
    }

    /// Writes the trailer; rows written and how many of them failed; the
    /// writer, flushed.
    pub fn finish(mut self) -> std::io::Result<(W, usize, usize)> {
        if let Some(trailer) = &self.trailer {
            writeln!(self.writer, "{}", trailer.line())?;
        }
        self.writer.flush()?;
        Ok((self.writer, self.rows, self.failures))
    }
}

/// One chunk file, read.
struct ChunkFile {
    header: String,
    trailer: ChunkTrailer,
    rows: Vec<String>,
}

fn read_chunk(path: &Path) -> Result<ChunkFile, MasterError> {
    let text = crate::files::read_text(path, crate::files::DATA_LIMIT)
        .map_err(|e| MasterError::input(path, e))?;
    let mut lines = text.lines();
    let header = lines
        .next()
        .ok_or_else(|| MasterError::input(path, "empty"))?
        .to_string();
    let mut rows: Vec<String> = lines.map(str::to_string).collect();
    let trailer = rows
        .pop()
        .and_then(|l| ChunkTrailer::parse(&l))
        .ok_or_else(|| {
            MasterError::input(
                path,
                "cut short: its last line is not the '# sweep=... complete' line a finished chunk ends with",
            )
        })?;
    if rows.len() != trailer.designs.len() {
        return Err(MasterError::input(
            path,
            format!(
                "cut short: {} rows for the {} designs {}..{}",
                rows.len(),
                trailer.designs.len(),
                trailer.designs.start,
                trailer.designs.end
            ),
        ));
    }
    for (k, (row, index)) in rows.iter().zip(trailer.designs.clone()).enumerate() {
        let first = row.split(',').next().and_then(|c| c.parse::<usize>().ok());
        if first != Some(index) {
            return Err(MasterError::input(
                path,
                format!("line {}: expected the row of design {index}", k + 2),
            ));
        }
    }
    Ok(ChunkFile {
        header,
        trailer,
        rows,
    })
}

/// Joins the chunk files of one split sweep in design order. Refuses files
/// of other sweeps or splits, a chunk given twice, a missing chunk and a
/// chunk that was cut short; a chunk that holds no designs (more chunks
/// than designs) is complete with its trailer alone. The result is the same
/// bytes as the sweep run whole.
pub fn merge(files: &[PathBuf]) -> Result<String, MasterError> {
    let mut chunks: Vec<(PathBuf, ChunkFile)> = Vec::new();
    for path in files {
        let file = read_chunk(path)?;
        if let Some((first_path, first)) = chunks.first() {
            let differs = |what: &str| {
                MasterError::Merge(format!(
                    "{} and {} are {what}",
                    first_path.display(),
                    path.display()
                ))
            };
            if file.trailer.sweep != first.trailer.sweep {
                return Err(differs("chunks of different sweeps"));
            }
            if file.trailer.chunk.count != first.trailer.chunk.count {
                return Err(differs("from splits into different numbers of chunks"));
            }
            if file.header != first.header {
                return Err(differs("chunks with different columns"));
            }
        }
        if let Some((twin, _)) = chunks
            .iter()
            .find(|(_, c)| c.trailer.chunk == file.trailer.chunk)
        {
            return Err(MasterError::Merge(format!(
                "chunk {} is given twice: {} and {}",
                file.trailer.chunk,
                twin.display(),
                path.display()
            )));
        }
        chunks.push((path.clone(), file));
    }
    let Some((_, first)) = chunks.first() else {
        return Err(MasterError::Merge("no chunk files".to_string()));
    };
    let (count, header) = (first.trailer.chunk.count, first.header.clone());
    let missing: Vec<String> = (0..count)
        .filter(|i| !chunks.iter().any(|(_, c)| c.trailer.chunk.index == *i))
        .map(|i| format!("{i}/{count}"))
        .collect();
    if !missing.is_empty() {
        return Err(MasterError::Merge(format!(
            "missing chunks: {}",
            missing.join(", ")
        )));
    }
    chunks.sort_by_key(|(_, c)| c.trailer.chunk.index);
    // Chunk i covers designs i*K/N..(i+1)*K/N: consecutive and from 0.
    let mut next = 0;
    for (path, c) in &chunks {
        if c.trailer.designs.start != next {
            return Err(MasterError::input(
                path,
                format!(
                    "chunk {} holds designs {}..{}, not from {next}",
                    c.trailer.chunk, c.trailer.designs.start, c.trailer.designs.end
                ),
            ));
        }
        next = c.trailer.designs.end;
    }
    let mut out = header + "\n";
    for (_, c) in &chunks {
        for row in &c.rows {
            out += row;
            out.push('\n');
        }
    }
    Ok(out)
}
