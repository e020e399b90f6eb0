//! A hermetic refrigerator compressor on four helical springs: the 6-DoF
//! rigid-body model of the paper (docs/model.md gives the equations and the
//! sources), the shell on its grommets and the coupled system.
//!
//! [`model`] holds the physics, [`optimize`] the generic genetic algorithm and
//! the spring-design problem. This crate knows no FMI: the FMU crate
//! (`compressor_suspension`) and the master (`suspension_master`) build on it.

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod blocks;
pub mod model;
pub mod names;
pub mod optimize;
