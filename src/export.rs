//! What packaging an FMU or a system of them needs of this crate, and no
//! more: the models served (identifier, GUID, generated description, the
//! variable table and units for documentation and SSP connectors) and the
//! library's file name.

pub use compressor_physics::blocks::rows::UNITS;
pub use compressor_physics::blocks::table::base_unit_attributes;
pub use compressor_physics::blocks::{Causality, UnitDefinition, ValueType, Variability, Variable};

pub use crate::generic::machine::Version;
pub use crate::generic::registry::{by_identifier, identifiers, Entry, REGISTRY as MODELS};

/// File name of the FMU library cargo builds.
pub const LIBRARY_FILE: &str = "libcompressor_suspension.so";
