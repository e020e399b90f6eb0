//! The shell on grommets and the coupled compressor-in-shell system
//! (docs/model.md §11) against closed forms and limits.

use compressor_suspension::model::{presets, Coupled, Model, Param, Parameters, Shell};

fn paper() -> Parameters {
    presets::paper()
}

#[test]
fn coupled_matrices_are_symmetric_and_positive_definite() {
    let c = Coupled::new(&paper()).unwrap();
    for (name, m) in [("mass", &c.mass), ("stiffness", &c.stiffness), ("damping", &c.damping)] {
        let asymmetry = (m - m.transpose()).abs().max();
        // Assembled from transposed blocks: symmetric to rounding of the largest entry.
        assert!(asymmetry <= 1e-12 * m.abs().max(), "{name}: {asymmetry:e}");
    }
    assert!(c.mass.cholesky().is_some());
    assert!(c.stiffness.cholesky().is_some());
    let _ = (Model::new(&paper()).unwrap(), Shell::new(&paper()).unwrap(), Param::ShellMass);
}
