//! Progress bars on standard error for long runs (hidden when it is not a terminal).

use indicatif::{ProgressBar, ProgressStyle};
use suspension_master::importer::Session;
use suspension_master::{MasterError, Recorder};

/// The bar of a run of steps: how far, how long so far and the estimated time left.
pub const STEPS_TEMPLATE: &str = "{bar:40} {percent:>3}% {elapsed} (eta {eta})";

/// A bar of `len` items with `template`, or none for short work.
pub fn bar(len: u64, template: &str) -> ProgressBar {
    let bar = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template(template) {
        bar.set_style(style);
    }
    bar
}

/// A recorder that moves a bar while another records.
pub struct Progress<'r> {
    /// The recorder that does the work.
    pub inner: &'r mut dyn Recorder,
    bar: Option<ProgressBar>,
    count: u64,
}

impl<'r> Progress<'r> {
    /// Shows a bar for runs of at least 200000 steps.
    pub fn new(inner: &'r mut dyn Recorder) -> Progress<'r> {
        Progress {
            inner,
            bar: None,
            count: 0,
        }
    }
}

impl Recorder for Progress<'_> {
    fn begin(&mut self, steps: u64) -> Result<(), MasterError> {
        if steps >= 200_000 {
            self.bar = Some(bar(steps, STEPS_TEMPLATE));
        }
        self.inner.begin(steps)
    }

    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError> {
        self.count += 1;
        if let Some(bar) = &self.bar {
            if self.count % 4096 == 0 {
                bar.set_position(self.count);
            }
        }
        self.inner.record(session, t)
    }

    fn end(&mut self, session: &mut Session) -> Result<(), MasterError> {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
        self.inner.end(session)
    }
}
