//! The generic FMI layer: one instance of any block of
//! `compressor_physics::blocks`, for either interface (Model Exchange,
//! Co-Simulation) and either FMI version, in safe Rust. The C functions of
//! both versions (the `ffi` module) are thin shims over it.
//!
//! [`machine`] (the state machines as data), [`clock`] (time),
//! [`instance`] (values, set, get, step, events, states of any block),
//! [`engine`] (a block's dynamics: the linear engine and the explicit one),
//! [`snapshot`] (FMU-state framing), [`status`] and [`registry`] (the models
//! served).

pub mod clock;
pub mod engine;
pub mod instance;
pub mod machine;
pub mod registry;
pub mod snapshot;
pub mod status;
