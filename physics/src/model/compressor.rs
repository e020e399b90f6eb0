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
        // spring bottom sits on (docs/model.md §11.2). The load on the shell,
        // force k_j t_j^T q per axis and its moment about B, is K_cs^T q.
        let tops = layout.mount_points();
        let bottoms = tops.map(|r| r - base_centre);
        let [top_top, top_bottom, bottom_bottom] = spring_moments(&tops, &bottoms);
        let spring_stiffness = spring_sum(&top_top, &rates);
        let coupling_stiffness = spring_sum(&top_bottom, &rates);
        let shell_stiffness = spring_sum(&bottom_bottom, &rates);
        let base_stiffness = coupling_stiffness.transpose();
        let mut stiffness = spring_stiffness;
        if p.flag(MountGravityStiffness) {
            let geometric = p[BodyMass] * p[Gravity] * layout.d;
            stiffness[(3, 3)] -= geometric;
            stiffness[(4, 4)] -= geometric;
        }
        // Mount dampers c_i = beta k_i assemble to beta K_springs; Rayleigh
        // adds alpha M. The springs carry the stiffness-proportional part to the shell.
        let (alpha, beta) = match p.damping_model() {
            choices::DampingModel::Undamped => (0.0, 0.0),
            choices::DampingModel::Mount => (0.0, p[DampingBeta]),
            choices::DampingModel::Rayleigh => (p[DampingAlpha], p[DampingBeta]),
        };
        let damping = mass * alpha + spring_stiffness * beta;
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

/// `Moments[a][b] = sum_i P_a Q_b` over the springs i with `P = (1, p_x,
/// p_y, p_z)` and `Q` the same of `q`.
type Moments = [[f64; 4]; 4];

/// The moments of (tops, tops), (tops, bottoms) and (bottoms, bottoms). A
/// spring's bottom point lies below its top (B is on the z axis,
/// docs/model.md §2), so the sums without z are the same in all three and
/// are taken once; other points take the three sums in full.
// Index loops over constant bounds, which unroll.
#[allow(clippy::needless_range_loop)]
fn spring_moments(tops: &[Vector3<f64>; 4], bottoms: &[Vector3<f64>; 4]) -> [Moments; 3] {
    let below = (0..4).all(|i| tops[i].x == bottoms[i].x && tops[i].y == bottoms[i].y);
    if !below {
        return [
            moments(tops, tops),
            moments(tops, bottoms),
            moments(bottoms, bottoms),
        ];
    }
    // Sums of the products of (1, x, y, z_top, z_bottom), a symmetric table.
    let mut sums = [[0.0; 5]; 5];
    for i in 0..4 {
        let c = [1.0, tops[i].x, tops[i].y, tops[i].z, bottoms[i].z];
        for a in 0..5 {
            for b in a..5 {
                sums[a][b] += c[a] * c[b];
            }
        }
    }
    for a in 0..5 {
        for b in 0..a {
            sums[a][b] = sums[b][a];
        }
    }
    let table = |p: [usize; 4], q: [usize; 4]| -> Moments {
        let mut m = [[0.0; 4]; 4];
        for a in 0..4 {
            for b in 0..4 {
                m[a][b] = sums[p[a]][q[b]];
            }
        }
        m
    };
    let (top, bottom) = ([0, 1, 2, 3], [0, 1, 2, 4]);
    [table(top, top), table(top, bottom), table(bottom, bottom)]
}

/// The moments of the points `p` and `q`.
// Index loops over constant bounds, which unroll.
#[allow(clippy::needless_range_loop)]
fn moments(p: &[Vector3<f64>; 4], q: &[Vector3<f64>; 4]) -> Moments {
    let mut moments = [[0.0; 4]; 4];
    for i in 0..4 {
        let pp = [1.0, p[i].x, p[i].y, p[i].z];
        let qq = [1.0, q[i].x, q[i].y, q[i].z];
        for a in 0..4 {
            for b in 0..4 {
                moments[a][b] += pp[a] * qq[b];
            }
        }
    }
    moments
}

/// `sum_i sum_j k_j t_j(p_i) t_j(q_i)^T` over the springs i and the rows t_j
/// of their point maps (`k = (k', k', K)`) from the moments of `p` and `q`:
/// each entry is a rate times a sum over the springs of 1, a coordinate or
/// a product of two, so each row pair adds its 3 x 3 entries.
// Index loops over constant bounds, which unroll.
#[allow(clippy::needless_range_loop)]
#[inline]
fn spring_sum(moments: &Moments, rates: &[f64; 3]) -> Matrix6<f64> {
    let mut sum = Matrix6::zeros();
    for j in 0..3 {
        for &(a, sign_a, pa) in &POINT_ROWS[j] {
            for &(b, sign_b, qb) in &POINT_ROWS[j] {
                sum[(a, b)] += sign_a * sign_b * rates[j] * moments[pa][qb];
            }
        }
    }
    sum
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

    /// The moments shared between the tops and the bottoms are those of the
    /// three sums taken in full, bit for bit, for every arrangement.
    #[test]
    fn shared_moments_are_the_full_sums() {
        for arrangement in [
            Arrangement::Explicit,
            Arrangement::Narrow,
            Arrangement::NarrowY,
            Arrangement::NarrowX,
            Arrangement::Initial,
        ] {
            let layout = Layout::new(arrangement, (0.031, 0.047, 0.036), 0.0573);
            let tops = layout.mount_points();
            let bottoms = tops.map(|r| r - layout.base_centre());
            let shared = spring_moments(&tops, &bottoms);
            let full = [
                moments(&tops, &tops),
                moments(&tops, &bottoms),
                moments(&bottoms, &bottoms),
            ];
            let bits = |m: &[Moments; 3]| m.map(|t| t.map(|row| row.map(f64::to_bits)));
            assert_eq!(bits(&shared), bits(&full), "{arrangement:?}");
        }
        // Points whose bottoms are not below their tops take the full sums.
        let tops = Layout::new(Arrangement::Initial, (0.0, 0.0, 0.0), 0.05).mount_points();
        let bottoms = tops.map(|r| r - Vector3::new(0.01, 0.0, -0.05));
        let full = [
            moments(&tops, &tops),
            moments(&tops, &bottoms),
            moments(&bottoms, &bottoms),
        ];
        assert_eq!(spring_moments(&tops, &bottoms), full);
    }
}
