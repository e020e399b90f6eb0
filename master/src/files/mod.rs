//! The one layer through which the master reads what it is given and opens
//! what it writes, for every command:
//!
//! * [`input`]: regular files only (a FIFO, device or socket is refused
//!   without blocking on it), read up to a bound;
//! * [`archive`]: zip archives (FMUs, SSP packages) checked entry by entry
//!   before anything is written, each entry cut at the size it declares;
//! * [`xml`]: XML read as a whole document, so that a truncated or
//!   unbalanced one is refused with its line;
//! * [`output`]: outputs refused when they are an input, lie inside an input
//!   folder, repeat another output or are not regular files;
//! * [`text`]: names from files quoted with their control characters
//!   escaped, so that a message stays one printable line.

pub mod archive;
pub mod input;
pub mod output;
pub mod text;
pub mod xml;

pub use archive::{check_entries, extract, ArchiveLimits};
pub use input::{open_regular, read_bounded, read_text, DATA_LIMIT};
pub use output::{create_regular, Outputs};
pub use text::{printable, quoted};
