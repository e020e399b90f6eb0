//! The FMUs of a hermetic refrigerator compressor on four helical springs:
//! the FMI 2.0 and 3.0 export (Model Exchange and Co-Simulation) of the
//! blocks of `compressor_physics`, one cdylib serving all four models in
//! both versions: the [`generic`] layer (one instance of any block) under
//! the C functions of each version (the `ffi` module). The master
//! (`suspension_master`, the `suspension` program) is a crate of its own and
//! never linked into this library; it packages the FMUs through [`export`].

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod export;
mod ffi;
pub mod generic;
