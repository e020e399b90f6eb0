//! The FMUs of a hermetic refrigerator compressor on four helical springs:
//! the FMI 2.0 export ([`fmi2`], Model Exchange and Co-Simulation) of the
//! blocks of `compressor_physics`, one cdylib serving all four. The master
//! (`suspension_master`, the `suspension` program) is a crate of its own and
//! never linked into this library; it packages the FMUs through [`export`].

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod export;
pub mod fmi2;
