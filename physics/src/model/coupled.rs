//! The compressor in its shell on grommets: the 12-DoF coupled system of
//! docs/model.md §11.4, `x = [q ; q_s]`,
//!
//! ```text
//! [M  0 ] x'' + [ C      -C_cs      ] x' + [ K      -K_cs      ] x = [T_F^T F(t)]
//! [0  M_s]      [-C_cs^T  C_ss + C_g]      [-K_cs^T  K_ss + K_g]     [    0     ]
//! ```

use nalgebra::{Matrix6, SMatrix, SVector};

use crate::model::compressor::{self, Compressor};
use crate::model::conditioning::{self, Wording};
use crate::model::error::ModelError;
use crate::model::excitation::Excitation;
use crate::model::geometry::PointMap;
use crate::model::params::{Param, Parameters};
use crate::model::second_order::SecondOrder;
use crate::model::shell::{self, Shell, SHELL_DOF_NAMES};

/// Number of coupled coordinates.
pub const COUPLED_DOF: usize = 12;

/// A 12x12 matrix of the coupled system.
pub type Matrix12 = SMatrix<f64, COUPLED_DOF, COUPLED_DOF>;
/// A 12-vector of coupled coordinates `[q ; q_s]`.
pub type Vector12 = SVector<f64, COUPLED_DOF>;

/// Names of the compressor's coordinates in the coupled system.
pub const COMPRESSOR_DOF_NAMES: [&str; 6] = [
    "compressor X",
    "compressor Y",
    "compressor Z",
    "compressor phi",
    "compressor theta",
    "compressor psi",
];

/// Names of the coupled coordinates: body and direction.
pub const COUPLED_DOF_NAMES: [&str; COUPLED_DOF] = join(COMPRESSOR_DOF_NAMES, SHELL_DOF_NAMES);

const fn join(first: [&'static str; 6], second: [&'static str; 6]) -> [&'static str; 12] {
    let mut out = [""; 12];
    let mut i = 0;
    while i < 6 {
        out[i] = first[i];
        out[i + 6] = second[i];
        i += 1;
    }
    out
}

/// The assembled coupled system.
#[derive(Clone, Debug)]
pub struct Coupled {
    /// The compressor on its springs (rigid-shell matrices M, C, K, maps).
    pub compressor: Compressor,
    /// The shell on its grommets (M_s, K_g, C_g, maps).
    pub shell: Shell,
    /// `K_cs = sum_i T(r_i)^T k_i T(rho_i)` (docs/model.md §11.2).
    pub coupling_stiffness: Matrix6<f64>,
    /// `C_cs = beta K_cs`.
    pub coupling_damping: Matrix6<f64>,
    /// `K_ss = sum_i T(rho_i)^T k_i T(rho_i)`.
    pub shell_stiffness: Matrix6<f64>,
    /// `C_ss = beta K_ss`.
    pub shell_damping: Matrix6<f64>,
    /// `blockdiag(M, M_s)`.
    pub mass: Matrix12,
    /// `[C, -C_cs; -C_cs^T, C_ss + C_g]`.
    pub damping: Matrix12,
    /// `[K, -K_cs; -K_cs^T, K_ss + K_g]`.
    pub stiffness: Matrix12,
    /// `[T(r_F)^T ; 0]` restricted to the F_x, F_y columns: the crank force
    /// acts on the compressor rows only.
    pub force_map: SMatrix<f64, COUPLED_DOF, 2>,
    /// `[T(r_P), 0]`: compressor sensor motion from x.
    pub sensor_map: SMatrix<f64, 3, COUPLED_DOF>,
    /// `[0, T(r_S)]`: shell sensor motion from x.
    pub shell_sensor_map: SMatrix<f64, 3, COUPLED_DOF>,
    /// `[0, K_g]`: cabinet force and moment per unit x.
    pub cabinet_stiffness: SMatrix<f64, 6, COUPLED_DOF>,
    /// `[0, C_g]`: cabinet force and moment per unit x'.
    pub cabinet_damping: SMatrix<f64, 6, COUPLED_DOF>,
    /// `[base_stiffness, -K_ss]`: spring load on the shell at B per unit x.
    pub base_stiffness: SMatrix<f64, 6, COUPLED_DOF>,
    /// `[base_damping, -C_ss]`: the same per unit x'.
    pub base_damping: SMatrix<f64, 6, COUPLED_DOF>,
}

impl Coupled {
    /// Builds the compressor ([`Compressor::new`]) and the shell ([`Shell::new`])
    /// from one parameter set, assembles the coupled matrices and checks them
    /// as a whole ([`conditioning::check_matrices`]).
    pub fn new(params: &Parameters) -> Result<Coupled, ModelError> {
        let compressor = Compressor::new(params)?;
        let shell = Shell::new(params)?;
        let coupled = Coupled::assemble(compressor, shell);
        check_assembly(&coupled)?;
        Ok(coupled)
    }

    fn assemble(compressor: Compressor, shell: Shell) -> Coupled {
        let m = &compressor;
        let blocks = |a: &Matrix6<f64>, b: &Matrix6<f64>, d: &Matrix6<f64>| {
            let mut x = Matrix12::zeros();
            x.fixed_view_mut::<6, 6>(0, 0).copy_from(a);
            x.fixed_view_mut::<6, 6>(0, 6).copy_from(&-b);
            x.fixed_view_mut::<6, 6>(6, 0).copy_from(&-b.transpose());
            x.fixed_view_mut::<6, 6>(6, 6).copy_from(d);
            x
        };
        let mass = blocks(&m.mass, &Matrix6::zeros(), &shell.mass);
        let stiffness = blocks(
            &m.stiffness,
            &m.coupling_stiffness,
            &(m.shell_stiffness + shell.stiffness),
        );
        let damping = blocks(
            &m.damping,
            &m.coupling_damping,
            &(m.shell_damping + shell.damping),
        );
        let mut force_map = SMatrix::<f64, COUPLED_DOF, 2>::zeros();
        force_map.fixed_rows_mut::<6>(0).copy_from(&m.force_map);
        let left = |x: &PointMap| {
            let mut out = SMatrix::<f64, 3, COUPLED_DOF>::zeros();
            out.fixed_columns_mut::<6>(0).copy_from(x);
            out
        };
        let right = |x: &PointMap| {
            let mut out = SMatrix::<f64, 3, COUPLED_DOF>::zeros();
            out.fixed_columns_mut::<6>(6).copy_from(x);
            out
        };
        let pair = |a: &Matrix6<f64>, b: &Matrix6<f64>| {
            let mut out = SMatrix::<f64, 6, COUPLED_DOF>::zeros();
            out.fixed_columns_mut::<6>(0).copy_from(a);
            out.fixed_columns_mut::<6>(6).copy_from(b);
            out
        };
        Coupled {
            coupling_stiffness: m.coupling_stiffness,
            coupling_damping: m.coupling_damping,
            shell_stiffness: m.shell_stiffness,
            shell_damping: m.shell_damping,
            mass,
            damping,
            stiffness,
            force_map,
            sensor_map: left(&m.sensor_map),
            shell_sensor_map: right(&shell.sensor_map),
            cabinet_stiffness: pair(&Matrix6::zeros(), &shell.stiffness),
            cabinet_damping: pair(&Matrix6::zeros(), &shell.damping),
            base_stiffness: pair(&m.base_stiffness, &-m.shell_stiffness),
            base_damping: pair(&m.base_damping, &-m.shell_damping),
            compressor,
            shell,
        }
    }

    /// Crank speed [rad/s] from `crank.speed`.
    pub fn omega(&self) -> f64 {
        self.compressor.omega
    }

    /// The same system with another crank speed [rad/s] (no re-assembly).
    pub fn with_omega(&self, omega: f64) -> Coupled {
        Coupled {
            compressor: self.compressor.with_omega(omega),
            ..self.clone()
        }
    }
}

impl SecondOrder<COUPLED_DOF> for Coupled {
    fn mass(&self) -> &Matrix12 {
        &self.mass
    }
    fn damping(&self) -> &Matrix12 {
        &self.damping
    }
    fn stiffness(&self) -> &Matrix12 {
        &self.stiffness
    }
    fn force_map(&self) -> &SMatrix<f64, COUPLED_DOF, 2> {
        &self.force_map
    }
    fn excitation(&self) -> &Excitation {
        &self.compressor.excitation
    }
    fn coordinate_names(&self) -> &'static [&'static str; COUPLED_DOF] {
        &COUPLED_DOF_NAMES
    }
}

/// The whole-model checks of the coupled 12-DoF system (docs/model.md
/// §11.4); its two bodies have passed their own.
fn check_assembly(coupled: &Coupled) -> Result<(), ModelError> {
    let p = &coupled.compressor.params;
    let wording = Wording {
        mounts: "springs and grommets",
        body: "compressor and shell",
        assembly: "compressor in its shell",
        damping: &|| {
            format!(
                "damping.alpha = {}, damping.beta = {} s, grommet.beta = {} s",
                p[Param::DampingAlpha],
                p[Param::DampingBeta],
                p[Param::GrommetBeta]
            )
        },
    };
    conditioning::check_matrices(
        &coupled.mass,
        &coupled.stiffness,
        &coupled.damping,
        &wording,
        |why| {
            let compressor = compressor::refusal(&coupled.compressor, why);
            ModelError::Inconsistent(format!("{compressor}, {}", shell::shell_values(p)))
        },
    )
}
