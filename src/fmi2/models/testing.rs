//! Helpers of the bindings' unit tests: an instance of any model called as
//! the C shims call it, by variable name.

use crate::fmi2::binding::Binding;
use crate::fmi2::instance::{Fmu, Instance, LogSink};
use crate::fmi2::table::{value_reference_in, CallKind};

/// A started instance of `M` (setup at 0, initialised with `setup` applied
/// in initialisation mode).
pub fn started<M: Binding>(setup: impl FnOnce(&mut Instance<M>)) -> Instance<M> {
    let log: LogSink = Box::new(|_, _, _| {});
    let mut i = Instance::<M>::new("test", log, false);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    setup(&mut i);
    i.exit_initialization_mode().unwrap();
    i
}

/// The value reference of `name` in `M`'s table.
pub fn vr<M: Binding>(name: &str) -> u32 {
    value_reference_in(M::table(), name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// Sets Real variables by name.
pub fn set_reals<M: Binding>(i: &mut Instance<M>, values: &[(&str, f64)]) {
    let vrs: Vec<u32> = values.iter().map(|(n, _)| vr::<M>(n)).collect();
    i.set("fmi2SetReal", CallKind::Real, &vrs, &|k| values[k].1)
        .unwrap();
}

/// Reads Real variables by name.
pub fn reals<M: Binding>(i: &mut Instance<M>, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| vr::<M>(n)).collect();
    let mut out = vec![0.0; names.len()];
    i.get("fmi2GetReal", CallKind::Real, &vrs, &mut out)
        .unwrap();
    out
}

/// Sets first derivatives of inputs by name.
pub fn set_derivatives<M: Binding>(i: &mut Instance<M>, values: &[(&str, f64)]) {
    let vrs: Vec<u32> = values.iter().map(|(n, _)| vr::<M>(n)).collect();
    let orders = vec![1; values.len()];
    let rates: Vec<f64> = values.iter().map(|(_, r)| *r).collect();
    i.set_input_derivatives(&vrs, &orders, &rates).unwrap();
}
