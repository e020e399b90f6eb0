//! The FMI 2.0 export, Model Exchange and Co-Simulation: one generic layer
//! that serves the blocks of `compressor_physics::blocks`, in one cdylib for
//! every model (the GUID given to `fmi2Instantiate` selects it).
//!
//! [`machine`] (the two state machines as data), [`clock`] (time),
//! [`instance`] (values, set, get, step, events, states of any block),
//! [`engine`] (a block's dynamics: the linear engine and the explicit one),
//! [`snapshot`] (FMU-state framing), [`status`], [`uri`], [`registry`] (the
//! models served) and the C functions in `ffi`.

pub mod clock;
pub mod engine;
pub mod instance;
pub mod machine;
pub mod registry;
pub mod snapshot;
pub mod status;
pub mod uri;

mod ffi;
