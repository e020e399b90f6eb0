//! What a co-simulation run's values go to: memory ([`SeriesObserver`]) or
//! a CSV stream with a thinned copy for plots ([`CsvObserver`]).

use std::io::Write;

use crate::cosim::engine::CosimObserver;
use crate::experiment::{csv_header, csv_row, Series};
use crate::MasterError;

/// Keeps every point in memory.
#[derive(Default)]
pub struct SeriesObserver {
    /// What was recorded.
    pub series: Series,
}

impl CosimObserver for SeriesObserver {
    fn begin(&mut self, names: &[String], _steps: u64) -> Result<(), MasterError> {
        self.series = Series::empty(names);
        Ok(())
    }

    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), MasterError> {
        self.series.push(t, values);
        Ok(())
    }
}

/// Streams every point as a CSV row (`time` and the recorded values) and
/// keeps at most `keep` points in memory, evenly thinned.
pub struct CsvObserver<W: Write> {
    writer: W,
    keep: usize,
    stride: u64,
    count: u64,
    /// The thinned copy.
    pub series: Series,
    /// Called after each step with (done, steps), for a progress bar.
    pub progress: Option<Box<dyn FnMut(u64, u64)>>,
}

impl<W: Write> CsvObserver<W> {
    /// Writes to `writer`, keeping `keep` points for plots.
    pub fn new(writer: W, keep: usize) -> CsvObserver<W> {
        CsvObserver {
            writer,
            keep,
            stride: 1,
            count: 0,
            series: Series::default(),
            progress: None,
        }
    }

    /// The writer, flushed, and the thinned copy.
    pub fn finish(mut self) -> Result<(W, Series), MasterError> {
        self.writer.flush().map_err(write_error)?;
        Ok((self.writer, self.series))
    }
}

fn write_error(e: std::io::Error) -> MasterError {
    MasterError::Write {
        path: "the output".into(),
        source: e,
    }
}

impl<W: Write> CosimObserver for CsvObserver<W> {
    fn begin(&mut self, names: &[String], steps: u64) -> Result<(), MasterError> {
        self.series = Series::empty(names);
        self.stride = (steps + 1).div_ceil(self.keep.max(1) as u64).max(1);
        self.writer
            .write_all(csv_header(names).as_bytes())
            .map_err(write_error)
    }

    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), MasterError> {
        self.writer
            .write_all(csv_row(t, values).as_bytes())
            .map_err(write_error)?;
        if self.count % self.stride == 0 {
            self.series.push(t, values);
        }
        self.count += 1;
        Ok(())
    }

    fn progress(&mut self, done: u64, steps: u64) {
        if let Some(report) = self.progress.as_mut() {
            report(done, steps);
        }
    }
}
