//! The shell body on four rubber grommets to the cabinet (docs/model.md §11.3):
//! `M_s q_s'' + C_g q_s' + K_g q_s = f_B`, with `q_s = [X_s, Y_s, Z_s, phi_s,
//! theta_s, psi_s]` the motion of the shell point B (the base centre at rest)
//! and `f_B` the force and moment the springs put on the shell at B.

use nalgebra::{Matrix6, Vector3, Vector6};

use crate::model::conditioning::{self, Wording};
use crate::model::error::ModelError;
use crate::model::geometry::{point_map, PointMap};
use crate::model::mass::Body;
use crate::model::modes::{modes_of, Mode};
use crate::model::params::{Param, Parameters};

/// Names of the shell coordinates, in order.
pub const SHELL_DOF_NAMES: [&str; 6] = [
    "shell X",
    "shell Y",
    "shell Z",
    "shell phi",
    "shell theta",
    "shell psi",
];

/// The shell's matrices about B, ready for the solvers.
#[derive(Clone, Debug)]
pub struct Shell {
    /// `M_s = m_s T(c_s)^T T(c_s) + [0, 0; 0, J_s]`
    /// `= [m_s I, -m_s [c_s]x; m_s [c_s]x, J_s - m_s [c_s]x [c_s]x]`: the mass
    /// matrix about B, `c_s` the shell CG relative to B, `J_s` its inertia
    /// tensor about the shell CG.
    pub mass: Matrix6<f64>,
    /// `K_g = sum_j T(g_j)^T k_g T(g_j)`, `k_g = diag(k_gx, k_gy, k_gz)`, `g_j`
    /// the grommet points relative to B.
    pub stiffness: Matrix6<f64>,
    /// `C_g = beta_g K_g` (grommet dampers `c_g = beta_g k_g`).
    pub damping: Matrix6<f64>,
    /// `T(r_S)`: shell sensor-point motion from `q_s` (`r_S` relative to B).
    pub sensor_map: PointMap,
    /// `T(g_j)` of the four grommets.
    pub grommet_maps: [PointMap; 4],
    /// Grommet points `g_j` relative to B: (+x,+y), (+x,-y), (-x,-y), (-x,+y) at height z.
    pub grommet_points: [Vector3<f64>; 4],
    /// Shell CG `c_s` relative to B [m].
    pub cg: Vector3<f64>,
    /// Grommet damping coefficient beta_g [s].
    pub beta: f64,
}

impl Shell {
    /// Assembles the shell from the `shell.*`, `grommet.*` and `shellSensor.*`
    /// parameters; refuses an inertia tensor that is not positive definite and
    /// a shell the solvers cannot handle ([`conditioning::check_matrices`]).
    pub fn new(params: &Parameters) -> Result<Shell, ModelError> {
        use Param::*;
        let p = params;
        let body = Body {
            mass: p[ShellMass],
            moments: [p[ShellIxx], p[ShellIyy], p[ShellIzz]],
            products: [p[ShellIxy], p[ShellIxz], p[ShellIyz]],
        };
        let tensor = body.checked_inertia_tensor("shell")?;
        let cg = Vector3::new(p[ShellCgX], p[ShellCgY], p[ShellCgZ]);
        let to_cg = point_map(&cg);
        let mut mass = to_cg.transpose() * to_cg * body.mass;
        let rotational = mass.fixed_view::<3, 3>(3, 3) + tensor;
        mass.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotational);

        let (x, y, z) = (p[GrommetX], p[GrommetY], p[GrommetZ]);
        let grommet_points = [
            Vector3::new(x, y, z),
            Vector3::new(x, -y, z),
            Vector3::new(-x, -y, z),
            Vector3::new(-x, y, z),
        ];
        let grommet_maps = grommet_points.map(|g| point_map(&g));
        let rates = Matrix6::from_diagonal(&Vector6::new(
            p[GrommetKx],
            p[GrommetKy],
            p[GrommetKz],
            0.0,
            0.0,
            0.0,
        ));
        let rates = rates.fixed_view::<3, 3>(0, 0).into_owned();
        let stiffness = grommet_maps
            .iter()
            .fold(Matrix6::zeros(), |k, t| k + t.transpose() * rates * t);
        let beta = p[GrommetBeta];
        let shell = Shell {
            mass,
            stiffness,
            damping: stiffness * beta,
            sensor_map: point_map(&Vector3::new(
                p[ShellSensorX],
                p[ShellSensorY],
                p[ShellSensorZ],
            )),
            grommet_maps,
            grommet_points,
            cg,
            beta,
        };
        check_assembly(&shell, p)?;
        Ok(shell)
    }

    /// The modes of the shell alone on its grommets (springs removed), by
    /// ascending frequency.
    pub fn modes(&self) -> Vec<Mode> {
        modes_of(&self.mass, &self.stiffness, &SHELL_DOF_NAMES)
    }

    /// Force [N] and moment about B's rest position [N m] into the cabinet,
    /// `f_cab = K_g q_s + C_g q_s'`.
    pub fn cabinet_load(&self, q: &Vector6<f64>, v: &Vector6<f64>) -> Vector6<f64> {
        self.stiffness * q + self.damping * v
    }
}

/// The whole-model checks of the shell on its grommets alone (docs/model.md §11.3).
fn check_assembly(shell: &Shell, params: &Parameters) -> Result<(), ModelError> {
    let matrices = [
        ("shell mass", &shell.mass),
        ("grommet stiffness", &shell.stiffness),
        ("grommet damping", &shell.damping),
    ];
    let finite = shell.sensor_map.iter().all(|x| x.is_finite());
    let refuse = |why: &str| shell_refusal(params, why);
    conditioning::check_all_finite(&matrices, finite, refuse)?;
    let wording = Wording {
        mounts: "grommets",
        body: "shell",
        assembly: "shell on its grommets",
        damping: &|| format!("grommet.beta = {} s", params[Param::GrommetBeta]),
    };
    conditioning::check_matrices(
        &shell.mass,
        &shell.stiffness,
        &shell.damping,
        &wording,
        refuse,
    )
}

/// The refusal for the shell, naming the values that set its mass and grommets.
fn shell_refusal(p: &Parameters, why: &str) -> ModelError {
    ModelError::Inconsistent(format!("{why}; from {}", shell_values(p)))
}

/// The values that set the shell's mass and grommets, for messages.
pub(crate) fn shell_values(p: &Parameters) -> String {
    use Param::*;
    let inertia = [ShellIxx, ShellIxy, ShellIxz, ShellIyy, ShellIyz, ShellIzz].map(|q| p[q]);
    format!(
        "shell.mass = {} kg, shell.Ixx, shell.Ixy, shell.Ixz, shell.Iyy, shell.Iyz, shell.Izz = \
         {inertia:?} kg.m2, shell.cgX, shell.cgY, shell.cgZ = {:?} m, grommet.kx, grommet.ky, grommet.kz = \
         {:?} N/m, grommet.x, grommet.y, grommet.z = {:?} m",
        p[ShellMass],
        [p[ShellCgX], p[ShellCgY], p[ShellCgZ]],
        [p[GrommetKx], p[GrommetKy], p[GrommetKz]],
        [p[GrommetX], p[GrommetY], p[GrommetZ]],
    )
}
