//! Assembly of the equations of motion `M q'' + C q' + K q = f(t)`
//! (docs/model.md §5-7) from a checked parameter set.

use nalgebra::{Matrix6, SMatrix, Vector3, Vector6};

use crate::model::choices;
use crate::model::conditioning::{self, Wording};
use crate::model::error::ModelError;
use crate::model::excitation::Excitation;
use crate::model::geometry::{point_map, Layout, PointMap};
use crate::model::mass::Body;
use crate::model::params::{Param, Parameters};
use crate::model::second_order::SecondOrder;
use crate::model::spring::{self, SpringDesign, SpringSummary};

/// Names of the generalised coordinates, in order.
pub const DOF_NAMES: [&str; 6] = ["X", "Y", "Z", "phi", "theta", "psi"];

/// The assembled linear model, ready for the solvers.
#[derive(Clone, Debug)]
pub struct Compressor {
    /// The parameters it was built from.
    pub params: Parameters,
    /// Mount distances.
    pub layout: Layout,
    /// Spring rates and derived spring values.
    pub spring: SpringSummary,
    /// Mass matrix M.
    pub mass: Matrix6<f64>,
    /// Stiffness matrix K.
    pub stiffness: Matrix6<f64>,
    /// Damping matrix C.
    pub damping: Matrix6<f64>,
    /// The force law.
    pub excitation: Excitation,
    /// `T(r_F)^T` restricted to the F_x, F_y columns: generalised force per unit force.
    pub force_map: SMatrix<f64, 6, 2>,
    /// `T(r_P)`: sensor-point motion from the generalised coordinates.
    pub sensor_map: PointMap,
    /// Force [N] and moment about the base centre [N m] on the shell per unit q.
    pub base_stiffness: Matrix6<f64>,
    /// Force and moment on the shell per unit q' (= `beta` x `base_stiffness`).
    pub base_damping: Matrix6<f64>,
    /// Stiffness-proportional damping coefficient of the springs [s].
    pub beta: f64,
    /// Crank speed [rad/s] from `crank.speed`.
    pub omega: f64,
    /// `T(r_i)` of the four spring tops.
    pub mount_maps: [PointMap; 4],
    /// `K_cs = sum_i T(r_i)^T k_i T(rho_i)` (docs/model.md §11.2): the spring
    /// force on the compressor per unit shell motion q_s at B, so that
    /// `M q'' + C q' + K q = f(t) + K_cs q_s + C_cs q_s'`. Equals `base_stiffness^T`.
    pub coupling_stiffness: Matrix6<f64>,
    /// `C_cs = beta K_cs`: the same for the shell velocity (mount dampers only;
    /// Rayleigh's `alpha M` stays absolute, docs/model.md §11.2).
    pub coupling_damping: Matrix6<f64>,
    /// `K_ss = sum_i T(rho_i)^T k_i T(rho_i)`: the springs' load on the shell at
    /// B per unit q_s, entering with a minus sign:
    /// `f_B = base_stiffness q + base_damping q' - K_ss q_s - C_ss q_s'`.
    pub shell_stiffness: Matrix6<f64>,
    /// `C_ss = beta K_ss`.
    pub shell_damping: Matrix6<f64>,
}

impl Compressor {
    /// Checks the parameters together, assembles the matrices and checks the
    /// assembled model as a whole ([`conditioning::check_matrices`]).
    pub fn new(params: &Parameters) -> Result<Compressor, ModelError> {
        use Param::*;
        let p = params;
        let body = Body {
            mass: p[BodyMass],
            moments: [p[BodyIxx], p[BodyIyy], p[BodyIzz]],
            products: [p[BodyIxy], p[BodyIxz], p[BodyIyz]],
        };
        let mass = body.mass_matrix()?;
        let layout = Layout::new(
            p.arrangement(),
            (p[MountA], p[MountB], p[MountL]),
            p[BodyCgHeight],
        );
        let spring = spring_summary(p)?;

        let rates = [spring.lateral_rate, spring.lateral_rate, spring.axial_rate];
        let base_centre = layout.base_centre();
        // K = sum_i T_i^T k_i T_i with k_i diagonal; the shell's K_ss and the
        // coupling K_cs the same with rho_i = r_i - r_B, the shell point the
        // spring bottom sits on (docs/model.md §11.2); the load on the shell,
        // force k_j t_j^T q per axis and its moment about B, is K_cs^T q.
        let tops = layout.mount_points();
        let bottoms = tops.map(|r| r - base_centre);
        let [spring_stiffness, coupling_stiffness, shell_stiffness, base_stiffness] =
            spring_matrices(&tops, &bottoms, &rates);
        // Mount dampers c_i = beta k_i assemble to beta K_springs; Rayleigh
        // adds alpha M. The springs carry the stiffness-proportional part to the shell.
        let (alpha, beta) = match p.damping_model() {
            choices::DampingModel::Undamped => (0.0, 0.0),
            choices::DampingModel::Mount => (0.0, p[DampingBeta]),
            choices::DampingModel::Rayleigh => (p[DampingAlpha], p[DampingBeta]),
        };
        let damping = mass * alpha + spring_stiffness * beta;
        let mut stiffness = spring_stiffness;
        if p.flag(MountGravityStiffness) {
            let geometric = p[BodyMass] * p[Gravity] * layout.d;
            stiffness[(3, 3)] -= geometric;
            stiffness[(4, 4)] -= geometric;
        }
        let base_damping = base_stiffness * beta;
        let force_point = Vector3::new(0.0, 0.0, p[ForceHeight]);
        let force_map = point_map(&force_point)
            .transpose()
            .fixed_columns::<2>(0)
            .into_owned();
        let sensor_map = point_map(&Vector3::new(p[SensorX], p[SensorY], p[SensorZ]));
        // A design that passes these quick sufficient tests passes the
        // stability check and the whole-model checks below; any other takes
        // them, with their refusals, in their order. (Every entry of M, K
        // and C is zero or enters an elimination of the quick test, whose
        // pivots are then finite: only the rest is checked for finiteness.)
        let passes = all_finite(&spring, &[&base_stiffness])
            && force_map
                .iter()
                .chain(sensor_map.iter())
                .all(|x| x.is_finite())
            && conditioning::passes_quickly(&mass, &stiffness, &damping);
        if !passes && stiffness.cholesky().is_none() {
            return Err(ModelError::Inconsistent(format!(
                "the suspension is unstable: the stiffness matrix is not positive definite \
                 (mount.gravityStiffness with body.cgHeight = {} m outweighs the spring tilt stiffness)",
                layout.d
            )));
        }

        let excitation = match p.excitation_type() {
            choices::ExcitationType::Crank => {
                if p[CrankRodLength] <= p[CrankRadius] {
                    return Err(ModelError::Inconsistent(format!(
                        "crank.rodLength = {} m must exceed crank.radius = {} m",
                        p[CrankRodLength], p[CrankRadius]
                    )));
                }
                Excitation::Crank {
                    piston_mass: p[PistonMass],
                    radius: p[CrankRadius],
                    lambda: p[CrankRadius] / p[CrankRodLength],
                    unbalance: p[UnbalanceMoment],
                }
            }
            choices::ExcitationType::Quadrature => Excitation::Quadrature {
                amplitude: p[ExcitationAmplitude],
            },
        };

        let points = layout.mount_points();
        let mount_maps = [
            point_map(&points[0]),
            point_map(&points[1]),
            point_map(&points[2]),
            point_map(&points[3]),
        ];
        // The model, written where it is returned when no check needs it.
        macro_rules! model {
            () => {
                Compressor {
                    params: p.clone(),
                    layout,
                    spring,
                    mass,
                    stiffness,
                    damping,
                    excitation,
                    force_map,
                    sensor_map,
                    base_stiffness,
                    base_damping,
                    beta,
                    omega: 2.0 * std::f64::consts::PI * p[CrankSpeed],
                    mount_maps,
                    coupling_stiffness,
                    coupling_damping: coupling_stiffness * beta,
                    shell_stiffness,
                    shell_damping: shell_stiffness * beta,
                }
            };
        }
        if passes {
            return Ok(model!());
        }
        let model = model!();
        check_assembly(&model)?;
        Ok(model)
    }

    /// The largest displacement of a spring top from equilibrium for `q` [m]:
    /// what must stay below the clearance to the shell.
    pub fn mount_excursion(&self, q: &nalgebra::Vector6<f64>) -> f64 {
        self.mount_maps
            .iter()
            .map(|t| (t * q).norm())
            .fold(0.0, f64::max)
    }

    /// The generalised force and moment on the shell at B through the springs,
    /// `f_B = base_stiffness q + base_damping q' - K_ss q_s - C_ss q_s'`
    /// (docs/model.md §11.2); with `q_s = 0` it is today's `base.*` load.
    pub fn shell_load(
        &self,
        q: &Vector6<f64>,
        v: &Vector6<f64>,
        shell_q: &Vector6<f64>,
        shell_v: &Vector6<f64>,
    ) -> Vector6<f64> {
        self.base_stiffness * q + self.base_damping * v
            - self.shell_stiffness * shell_q
            - self.shell_damping * shell_v
    }

    /// The same model with another crank speed [rad/s] (no re-assembly).
    pub fn with_omega(&self, omega: f64) -> Compressor {
        Compressor {
            omega,
            ..self.clone()
        }
    }
}

impl SecondOrder<6> for Compressor {
    fn mass(&self) -> &Matrix6<f64> {
        &self.mass
    }
    fn damping(&self) -> &Matrix6<f64> {
        &self.damping
    }
    fn stiffness(&self) -> &Matrix6<f64> {
        &self.stiffness
    }
    fn force_map(&self) -> &SMatrix<f64, 6, 2> {
        &self.force_map
    }
    fn excitation(&self) -> &Excitation {
        &self.excitation
    }
    fn coordinate_names(&self) -> &'static [&'static str; 6] {
        &DOF_NAMES
    }
}

/// The rows of `T(r)` (docs/model.md §1) by their three entries that are
/// not zero, `(column, sign, coordinate)` with the coordinate 0 for a
/// constant 1, 1 to 3 for x, y, z: `u_x = X + z theta - y psi`,
/// `u_y = Y - z phi + x psi`, `u_z = Z + y phi - x theta`.
const POINT_ROWS: [[(usize, f64, usize); 3]; 3] = [
    [(0, 1.0, 0), (4, 1.0, 3), (5, -1.0, 2)],
    [(1, 1.0, 0), (3, -1.0, 3), (5, 1.0, 1)],
    [(2, 1.0, 0), (3, 1.0, 2), (4, -1.0, 1)],
];

/// The springs' matrices `[K, K_cs, K_ss, base load]` from the spring tops
/// `r_i` and bottoms `rho_i` and the rates `(k', k', K)` per axis j:
/// `K = sum_i sum_j k_j t_j(r_i) t_j(r_i)^T` over the rows t_j of the point
/// maps, K_cs with `t_j(rho_i)` on the right, K_ss with it on both sides, and
/// the load on the shell `sum_i sum_j (k_j s_j(rho_i)) t_j(r_i)^T`: the force
/// and moment of each spring (K_cs^T but for the order of the products).
///
/// The sums are those of the dense outer products, term by term and in their
/// order (spring by spring, axis by axis; their other terms are zeros), so
/// the matrices are the outer products' bit for bit (up to the sign of
/// zeros). With the bottoms the tops' x and y at z = 0 (B, at the height
/// of the tops on the z axis, docs/model.md §2) and `k'` on both lateral axes,
/// a sum serves several entries and matrices and the terms of a zero vanish
/// ([`plane_spring_sums`]); other points take every term ([`spring_terms`]).
fn spring_matrices(
    tops: &[Vector3<f64>; 4],
    bottoms: &[Vector3<f64>; 4],
    rates: &[f64; 3],
) -> [Matrix6<f64>; 4] {
    let in_plane = (0..4).all(|i| bottoms[i] == Vector3::new(tops[i].x, tops[i].y, 0.0));
    if in_plane && rates[0] == rates[1] {
        plane_spring_sums(tops, rates[0], rates[2])
    } else {
        spring_terms(tops, bottoms, rates)
    }
}

/// [`spring_matrices`] term by term.
fn spring_terms(
    tops: &[Vector3<f64>; 4],
    bottoms: &[Vector3<f64>; 4],
    rates: &[f64; 3],
) -> [Matrix6<f64>; 4] {
    let mut m = [Matrix6::zeros(); 4];
    let rows = |r: &Vector3<f64>| {
        let c = [1.0, r.x, r.y, r.z];
        POINT_ROWS.map(|row| row.map(|(column, sign, k)| (column, sign * c[k])))
    };
    for (top, bottom) in tops.iter().zip(bottoms) {
        let (t, s) = (rows(top), rows(bottom));
        for j in 0..3 {
            let k = rates[j];
            for &(a, ta) in &t[j] {
                for &(b, tb) in &t[j] {
                    m[0][(a, b)] += ta * tb * k;
                }
                for &(b, sb) in &s[j] {
                    m[1][(a, b)] += ta * sb * k;
                    m[3][(b, a)] += sb * k * ta;
                }
            }
            for &(a, sa) in &s[j] {
                for &(b, sb) in &s[j] {
                    m[2][(a, b)] += sa * sb * k;
                }
            }
        }
    }
    m
}

/// [`spring_matrices`] for bottoms `(x, y, 0)` below tops `(x, y, z)` and
/// the rates `l = k'` (both lateral axes) and `k = K`. Each entry but (3, 3),
/// (4, 4) and (5, 5) is one axis's terms (a row of POINT_ROWS): a sign times
/// a sum over the springs of `(c_a c_b) r` with r the axis's rate (`(c_b r)
/// c_a` in the load's rotation block) and `c` one of 1, x, y, z; a term with
/// the bottoms' z is a zero, which leaves a sum as it is. The three diagonal
/// entries add their two axes' terms in turn. Where a factor is 1 the load's
/// terms are K_cs's: the load is K_cs^T but for its rotation block.
fn plane_spring_sums(tops: &[Vector3<f64>; 4], l: f64, k: f64) -> [Matrix6<f64>; 4] {
    let c = tops.map(|r| [r.x, r.y, r.z]);
    let sum = |term: fn(&[f64; 3], f64, f64) -> f64| over_springs(&c, |c| term(c, l, k));
    let twice = |first: fn(&[f64; 3], f64, f64) -> f64, second: fn(&[f64; 3], f64, f64) -> f64| {
        over_springs_twice(&c, |c| (first(c, l, k), second(c, l, k)))
    };
    let (rate_l, rate_k) = (sum(|_, l, _| l), sum(|_, _, k| k));
    let (xl, yl, zl) = (
        sum(|c, l, _| c[0] * l),
        sum(|c, l, _| c[1] * l),
        sum(|c, l, _| c[2] * l),
    );
    let (xk, yk) = (sum(|c, _, k| c[0] * k), sum(|c, _, k| c[1] * k));
    let (xy_k, zy_l, zx_l) = (
        sum(|c, _, k| c[0] * c[1] * k),
        sum(|c, l, _| c[2] * c[1] * l),
        sum(|c, l, _| c[2] * c[0] * l),
    );
    // (3, 3): axes 1 (z) then 2 (y); (4, 4): axes 0 (z) then 2 (x);
    // (5, 5): axes 0 (y) then 1 (x). Where z is a bottom's, its term is zero.
    let zz_l = |c: &[f64; 3], l: f64, _: f64| c[2] * c[2] * l;
    let spring_33 = twice(zz_l, |c, _, k| c[1] * c[1] * k);
    let spring_44 = twice(zz_l, |c, _, k| c[0] * c[0] * k);
    let spring_55 = twice(|c, l, _| c[1] * c[1] * l, |c, l, _| c[0] * c[0] * l);
    let (yy_k, xx_k) = (
        sum(|c, _, k| c[1] * c[1] * k),
        sum(|c, _, k| c[0] * c[0] * k),
    );
    // The sides' sums: the rows' and the columns' z times k', (z y) k', (z x) k'.
    let matrix = |zp: [f64; 3], zq: [f64; 3], diagonal: [f64; 3]| {
        let mut m = Matrix6::zeros();
        // Axis x: rows 1, z theta, -y psi.
        m[(0, 0)] = rate_l;
        m[(0, 4)] = zq[0];
        m[(0, 5)] = -yl;
        m[(4, 0)] = zp[0];
        m[(4, 5)] = -zp[1];
        m[(5, 0)] = -yl;
        m[(5, 4)] = -zq[1];
        // Axis y: rows 1, -z phi, x psi.
        m[(1, 1)] = rate_l;
        m[(1, 3)] = -zq[0];
        m[(1, 5)] = xl;
        m[(3, 1)] = -zp[0];
        m[(3, 5)] = -zp[2];
        m[(5, 1)] = xl;
        m[(5, 3)] = -zq[2];
        // Axis z: rows 1, y phi, -x theta.
        m[(2, 2)] = rate_k;
        m[(2, 3)] = yk;
        m[(2, 4)] = -xk;
        m[(3, 2)] = yk;
        m[(3, 4)] = -xy_k;
        m[(4, 2)] = -xk;
        m[(4, 3)] = -xy_k;
        m[(3, 3)] = diagonal[0];
        m[(4, 4)] = diagonal[1];
        m[(5, 5)] = diagonal[2];
        m
    };
    let (top, bottom) = ([zl, zy_l, zx_l], [0.0; 3]);
    let spring = matrix(top, top, [spring_33, spring_44, spring_55]);
    let coupling = matrix(top, bottom, [yy_k, xx_k, spring_55]);
    let shell = matrix(bottom, bottom, [yy_k, xx_k, spring_55]);
    let mut load = coupling.transpose();
    load[(5, 4)] = -sum(|c, l, _| c[1] * l * c[2]);
    load[(4, 5)] = 0.0;
    load[(5, 3)] = -sum(|c, l, _| c[0] * l * c[2]);
    load[(3, 5)] = 0.0;
    load[(4, 3)] = -sum(|c, _, k| c[0] * k * c[1]);
    load[(3, 4)] = -sum(|c, _, k| c[1] * k * c[0]);
    load[(3, 3)] = sum(|c, _, k| c[1] * k * c[1]);
    load[(4, 4)] = sum(|c, _, k| c[0] * k * c[0]);
    load[(5, 5)] = twice(|c, l, _| c[1] * l * c[1], |c, l, _| c[0] * l * c[0]);
    [spring, coupling, shell, load]
}

/// The sum over the springs of `term`, in their order.
#[inline(always)]
fn over_springs(c: &[[f64; 3]; 4], term: impl Fn(&[f64; 3]) -> f64) -> f64 {
    c.iter().fold(0.0, |s, c| s + term(c))
}

/// The sum over the springs of the two terms of `term`, in turn.
#[inline(always)]
fn over_springs_twice(c: &[[f64; 3]; 4], term: impl Fn(&[f64; 3]) -> (f64, f64)) -> f64 {
    c.iter().fold(0.0, |s, c| {
        let (first, second) = term(c);
        s + first + second
    })
}

/// Whether the derived spring values and `matrices` that [`check_finite`]
/// looks at are all finite: `x * 0` is zero for a finite `x` and NaN for
/// any other, so one sum tells.
fn all_finite(spring: &SpringSummary, matrices: &[&Matrix6<f64>]) -> bool {
    let d = spring.design.as_ref();
    let derived = [
        spring.axial_rate,
        spring.lateral_rate,
        spring.static_sag,
        spring.loaded_length.unwrap_or(0.0),
        d.map_or(0.0, |d| d.free_length),
        d.map_or(0.0, |d| d.index),
        d.map_or(0.0, |d| d.safety_factor),
        d.map_or(0.0, |d| d.buckling_margin),
    ];
    let mut zero = derived.iter().map(|x| x * 0.0).sum::<f64>();
    for m in matrices {
        // Four partial sums, which the compiler keeps in vector registers.
        let mut lanes = [0.0; 4];
        for chunk in m.as_slice().chunks_exact(4) {
            for (lane, x) in lanes.iter_mut().zip(chunk) {
                *lane += x * 0.0;
            }
        }
        zero += lanes.iter().sum::<f64>();
    }
    zero == 0.0
}

/// Spring rates by `spring.mode`, with the working load m g.
fn spring_summary(p: &Parameters) -> Result<SpringSummary, ModelError> {
    use Param::*;
    let load = p[BodyMass] * p[Gravity];
    match p.spring_mode() {
        choices::SpringMode::Design => {
            let design = SpringDesign {
                wire_diameter: p[SpringWireDiameter],
                coil_diameter: p[SpringCoilDiameter],
                active_coils: p[SpringActiveCoils],
                closing_index: p[SpringClosingIndex],
                material: p.material(),
                chart_coefficient: p[SpringChartCoefficient],
            };
            design.summarize(load)
        }
        choices::SpringMode::Rates => Ok(spring::rates_summary(
            p[SpringAxialRate],
            p[SpringLateralRate],
            None,
            load,
        )),
        choices::SpringMode::RatesFromLength => {
            let axial = p[SpringAxialRate];
            let length = p[SpringLoadedLength];
            let lateral = spring::lateral_rate(
                axial,
                length,
                p[SpringCoilDiameter],
                p[SpringChartCoefficient],
            );
            Ok(spring::rates_summary(axial, lateral, Some(length), load))
        }
    }
}

/// The whole-model checks of the compressor on its springs.
fn check_assembly(model: &Compressor) -> Result<(), ModelError> {
    check_finite(model)?;
    let wording = Wording {
        mounts: "springs",
        body: "body",
        assembly: "suspension",
        damping: &|| {
            format!(
                "damping.alpha = {}, damping.beta = {} s",
                model.params[Param::DampingAlpha],
                model.params[Param::DampingBeta]
            )
        },
    };
    conditioning::check_matrices(
        &model.mass,
        &model.stiffness,
        &model.damping,
        &wording,
        |why| refusal(model, why),
    )
}

fn check_finite(model: &Compressor) -> Result<(), ModelError> {
    let s = &model.spring;
    let d = s.design.as_ref();
    let derived = [
        ("derived.spring.K", s.axial_rate),
        ("derived.spring.kLateral", s.lateral_rate),
        ("derived.spring.sag", s.static_sag),
        ("derived.spring.hs", s.loaded_length.unwrap_or(0.0)),
        ("derived.spring.L0", d.map_or(0.0, |d| d.free_length)),
        ("derived.spring.C", d.map_or(0.0, |d| d.index)),
        (
            "derived.spring.safetyFactor",
            d.map_or(0.0, |d| d.safety_factor),
        ),
        (
            "derived.spring.bucklingMargin",
            d.map_or(0.0, |d| d.buckling_margin),
        ),
    ];
    if let Some((name, value)) = derived.iter().find(|(_, v)| !v.is_finite()) {
        return Err(refusal(model, &format!("{name} = {value} is not finite")));
    }
    let matrices = [
        ("mass", &model.mass),
        ("stiffness", &model.stiffness),
        ("damping", &model.damping),
        ("base load", &model.base_stiffness),
    ];
    let maps_finite = model.force_map.iter().all(|x| x.is_finite())
        && model.sensor_map.iter().all(|x| x.is_finite());
    conditioning::check_all_finite(&matrices, maps_finite, |why| refusal(model, why))
}

/// The refusal, naming the values that set masses and stiffnesses.
pub(crate) fn refusal(model: &Compressor, why: &str) -> ModelError {
    let p = &model.params;
    let inertia = [
        Param::BodyIxx,
        Param::BodyIxy,
        Param::BodyIxz,
        Param::BodyIyy,
        Param::BodyIyz,
        Param::BodyIzz,
    ]
    .map(|q| p[q]);
    let l = &model.layout;
    ModelError::Inconsistent(format!(
        "{why}; from body.mass = {} kg, body.Ixx, body.Ixy, body.Ixz, body.Iyy, body.Iyz, body.Izz = \
         {:?} kg.m2, spring rates K = {} N/m and k' = {} N/m (derived.spring.K, derived.spring.kLateral), \
         mount a, b, L = {}, {}, {} m, body.cgHeight = {} m",
        p[Param::BodyMass],
        inertia,
        model.spring.axial_rate,
        model.spring.lateral_rate,
        l.a,
        l.b,
        l.l,
        l.d
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::choices::Arrangement;

    /// The sums in the plane are the terms taken one by one, bit for bit (up
    /// to the sign of zeros), for every arrangement and other CG heights.
    #[test]
    fn plane_spring_sums_are_the_terms_one_by_one() {
        let rates = [2202.1, 2202.1, 4838.0];
        for arrangement in [
            Arrangement::Explicit,
            Arrangement::Narrow,
            Arrangement::NarrowY,
            Arrangement::NarrowX,
            Arrangement::Initial,
        ] {
            for d in [0.0, 0.0173, 0.0573, 0.31] {
                let layout = Layout::new(arrangement, (0.031, 0.047, 0.036), d);
                let tops = layout.mount_points();
                let bottoms = tops.map(|r| r - layout.base_centre());
                let shared = plane_spring_sums(&tops, rates[0], rates[2]);
                let terms = spring_terms(&tops, &bottoms, &rates);
                for (k, (a, b)) in shared.iter().zip(&terms).enumerate() {
                    assert!(
                        a.iter().zip(b.iter()).all(|(x, y)| x == y),
                        "{arrangement:?} d {d} matrix {k}: {a} {b}"
                    );
                }
            }
        }
    }
}
