//! The FMI 2.0 Co-Simulation export: one generic layer and one binding per
//! model, in one cdylib that serves every model (the GUID given to
//! `fmi2Instantiate` selects it).
//!
//! Generic: [`machine`] (state machine), [`table`] (variable-table types),
//! [`clock`] (time), [`instance`] (values, set, step, states of any model),
//! [`snapshot`] (FMU-state framing), [`status`], [`uri`], [`fingerprint`],
//! `description.rs` (build script only: writes a model's description), and
//! the C functions in `ffi`. Per model: [`models`] ([`binding::Binding`]
//! implementations and their tables, and the registry).

pub mod binding;
pub mod clock;
pub mod fingerprint;
pub mod instance;
pub mod machine;
pub mod models;
pub mod snapshot;
pub mod status;
pub mod table;
pub mod uri;

mod ffi;

/// The CompressorSuspension variable table (its value references are frozen).
pub use models::compressor_variables as variables;

/// The generated `modelDescription.xml` of CompressorSuspension.
pub const MODEL_DESCRIPTION: &str = crate::generated_description!("CompressorSuspension");

/// The GUID of [`MODEL_DESCRIPTION`].
pub const GUID: &str = crate::generated_guid!("CompressorSuspension");
