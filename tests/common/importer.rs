//! Runs through the project's importer (`suspension_master::Session`), for
//! what the `fmi` crate lacks: fmi2SetRealInputDerivatives.

use suspension_master::{Assignment, Fmu, Session, Value};

/// An instance initialised from t = 0 with `(name, value)` integer start values.
pub fn initialized<'f>(fmu: &'f Fmu, name: &str, integers: &[(&str, i32)]) -> Session<'f> {
    let mut s = Session::new(fmu, name).unwrap();
    let values: Vec<Assignment> = integers
        .iter()
        .map(|(n, v)| Assignment {
            name: n.to_string(),
            value_reference: fmu.value_reference(n).unwrap(),
            value: Value::Integer(*v),
        })
        .collect();
    s.initialize(0.0, None, &values).unwrap();
    s
}

/// The value references of `names`.
pub fn refs(fmu: &Fmu, names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| fmu.value_reference(n).unwrap())
        .collect()
}

/// Reads reals by value reference.
pub fn read(s: &mut Session, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    s.get_reals(vrs, &mut out).unwrap();
    out
}
