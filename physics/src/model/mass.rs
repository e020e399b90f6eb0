//! The rigid body's mass matrix (docs/model.md §3).

use nalgebra::{Matrix3, Matrix6};

use crate::model::error::ModelError;

/// Mass and inertia of the suspended body about its CG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Mass m [kg].
    pub mass: f64,
    /// Principal-axis moments Ixx, Iyy, Izz [kg m^2].
    pub moments: [f64; 3],
    /// Products of inertia Ixy, Ixz, Iyz as integrals of x y dm etc. [kg m^2].
    pub products: [f64; 3],
}

impl Body {
    /// The inertia tensor about the CG: products enter with a minus sign.
    pub fn inertia_tensor(&self) -> Matrix3<f64> {
        let [ixx, iyy, izz] = self.moments;
        let [ixy, ixz, iyz] = self.products;
        Matrix3::new(ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz)
    }

    /// The inertia tensor, refused unless positive definite; `prefix` names the
    /// parameters in the message (`body` for `body.Ixx` ...).
    pub fn checked_inertia_tensor(&self, prefix: &str) -> Result<Matrix3<f64>, ModelError> {
        let tensor = self.inertia_tensor();
        if tensor.cholesky().is_none() {
            return Err(ModelError::Inconsistent(format!(
                "{prefix}.Ixx, {prefix}.Iyy, {prefix}.Izz = {:?} with products {prefix}.Ixy, \
                 {prefix}.Ixz, {prefix}.Iyz = {:?} do not form a positive definite inertia tensor \
                 (products too large)",
                self.moments, self.products
            )));
        }
        Ok(tensor)
    }

    /// `M = [m I, 0; 0, J]`, refused unless the inertia tensor is positive definite.
    pub fn mass_matrix(&self) -> Result<Matrix6<f64>, ModelError> {
        let tensor = self.checked_inertia_tensor("body")?;
        let mut m = Matrix6::zeros();
        for i in 0..3 {
            m[(i, i)] = self.mass;
        }
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&tensor);
        Ok(m)
    }
}
