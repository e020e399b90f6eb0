//! Body-point kinematics and the spring layout (docs/model.md §1-2).

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::model::choices::Arrangement;

/// The 3x6 map from generalised coordinates `q = [X, Y, Z, phi, theta, psi]`
/// to the small displacement of a body point.
pub type PointMap = SMatrix<f64, 3, 6>;

/// `T(r) = [ I | -[r]x ]`: the displacement of the body point `r` (relative to
/// the CG) is `T(r) q`, so `u_x = X + z theta - y psi` and so on.
#[inline]
pub fn point_map(r: &Vector3<f64>) -> PointMap {
    let mut t = PointMap::zeros();
    t.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    t.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-r.cross_matrix()));
    t
}

/// Mount distances: springs at x = +a (1, 2) and x = -b (3, 4), y = +-L,
/// z = -d below the CG.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Layout {
    /// X distance to springs 1 and 2 [m].
    pub a: f64,
    /// X distance to springs 3 and 4 [m].
    pub b: f64,
    /// Half spacing in Y [m].
    pub l: f64,
    /// CG height above the spring tops [m].
    pub d: f64,
}

impl Layout {
    /// The layout of `arrangement`; `explicit` (a, b, L) serves
    /// [`Arrangement::Explicit`]. `d` is the CG height above the spring tops.
    pub fn new(arrangement: Arrangement, explicit: (f64, f64, f64), d: f64) -> Layout {
        let (a, b, l) = arrangement.geometry().unwrap_or(explicit);
        Layout { a, b, l, d }
    }

    /// Spring top points 1 (+a,+L), 2 (+a,-L), 3 (-b,-L), 4 (-b,+L) at z = -d.
    pub fn mount_points(&self) -> [Vector3<f64>; 4] {
        let z = -self.d;
        [
            Vector3::new(self.a, self.l, z),
            Vector3::new(self.a, -self.l, z),
            Vector3::new(-self.b, -self.l, z),
            Vector3::new(-self.b, self.l, z),
        ]
    }

    /// The point about which the moment transmitted to the shell is taken:
    /// the centre of the spring-top plane, below the CG.
    pub fn base_centre(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, -self.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_map_matches_model_md_components() {
        let r = Vector3::new(0.3, -0.2, 0.5);
        let q = nalgebra::Vector6::new(1.0, 2.0, 3.0, 0.1, 0.2, 0.3);
        let u = point_map(&r) * q;
        let (x, y, z) = (r.x, r.y, r.z);
        let (phi, theta, psi) = (q[3], q[4], q[5]);
        assert!((u.x - (q[0] + z * theta - y * psi)).abs() < 1e-15);
        assert!((u.y - (q[1] - z * phi + x * psi)).abs() < 1e-15);
        assert!((u.z - (q[2] + y * phi - x * theta)).abs() < 1e-15);
    }
}
