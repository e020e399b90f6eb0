//! The paper's published numbers, in one place and in SI units: Tables 2, 3,
//! 5, 6, 7 and 9 and the settings of its genetic algorithm (docs/model.md §9).
//! The library's code, its tests and the `suspension` master read them here.
//!
//! Table 3 lists the model's inputs. They are not repeated here: the `paper`
//! preset holds them (each marked `[P]` there) and is their one source;
//! [`table3::Table3::of_preset`] reads them back under Table 3's names.

/// Table 2: peak frequencies [Hz] of the CG acceleration spectra in X and
/// theta, under a 20 N, 50 Hz quadrature force from rest.
pub mod table2 {
    /// Amplitude of each test force [N].
    pub const FORCE_AMPLITUDE: f64 = 20.0;
    /// First, second and third peak of the ADAMS model [Hz].
    pub const ADAMS: [f64; 3] = [4.295, 10.0, 50.0];
    /// First, second and third peak of the Simulink model [Hz].
    pub const SIMULINK: [f64; 3] = [4.301, 10.0, 50.0];
}

/// Table 3: the initial physical parameters, read from the `paper` preset.
pub mod table3 {
    use crate::model::params::{Param, Parameters};

    /// Table 3's quantities, in SI units.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Table3 {
        /// K: axial rate of one spring [N/m].
        pub axial_rate: f64,
        /// a, b, L: mount distances [m] (arrangement No. 4).
        pub a: f64,
        /// b [m].
        pub b: f64,
        /// L [m].
        pub l: f64,
        /// M: body mass [kg].
        pub mass: f64,
        /// I_phi, I_theta, I_psi [kg m^2]. The paper prints 126.6, 116.5 and
        /// 96.69 "kg.mm2"; they are kg.cm2 (docs/model.md §3).
        pub moments: [f64; 3],
        /// C1: chart coefficient of the lateral rate.
        pub chart_coefficient: f64,
        /// D: coil diameter [m].
        pub coil_diameter: f64,
        /// h_s: loaded spring length [m].
        pub loaded_length: f64,
    }

    impl Table3 {
        /// Table 3 as `params` holds it (the `paper` preset holds it exactly);
        /// a, b, L those of the arrangement `params` selects.
        pub fn of(params: &Parameters) -> Table3 {
            use Param::*;
            let explicit = (params[MountA], params[MountB], params[MountL]);
            let (a, b, l) = params.arrangement().geometry().unwrap_or(explicit);
            Table3 {
                axial_rate: params[SpringAxialRate],
                a,
                b,
                l,
                mass: params[BodyMass],
                moments: [params[BodyIxx], params[BodyIyy], params[BodyIzz]],
                chart_coefficient: params[SpringChartCoefficient],
                coil_diameter: params[SpringCoilDiameter],
                loaded_length: params[SpringLoadedLength],
            }
        }

        /// Table 3 from the `paper` preset.
        pub fn of_preset() -> Table3 {
            Table3::of(&crate::model::presets::paper())
        }
    }
}

/// Table 5: the initial and optimal spring designs and arrangements.
pub mod table5 {
    use crate::model::choices::{Arrangement, Material, SpringMode};
    use crate::model::error::ModelError;
    use crate::model::params::{Param, Parameters};

    /// One design as Table 5 lists it.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Design {
        /// d: wire diameter [m].
        pub wire_diameter: f64,
        /// D: coil diameter [m].
        pub coil_diameter: f64,
        /// Na: active coils.
        pub active_coils: f64,
        /// zeta: closing index.
        pub closing_index: f64,
        /// Wire material.
        pub material: Material,
        /// Arrangement No.
        pub arrangement: Arrangement,
    }

    /// The initial design: d 1.7 mm, D 13.9 mm, Na 8, zeta 1.28, spring steel
    /// (hard-drawn), arrangement 4.
    pub const INITIAL: Design = Design {
        wire_diameter: 1.7e-3,
        coil_diameter: 13.9e-3,
        active_coils: 8.0,
        closing_index: 1.28,
        material: Material::HardDrawn,
        arrangement: Arrangement::Initial,
    };

    /// The optimum: d 1.8 mm, D 16.8 mm, Na 4, zeta 6.55, chrome-silicon,
    /// arrangement 2.
    pub const OPTIMUM: Design = Design {
        wire_diameter: 1.8e-3,
        coil_diameter: 16.8e-3,
        active_coils: 4.0,
        closing_index: 6.55,
        material: Material::ChromeSilicon,
        arrangement: Arrangement::NarrowY,
    };

    impl Design {
        /// The parameters a design sets, in the GA's gene order (d, D, Na,
        /// zeta, material, arrangement), with their values.
        pub const fn genes(&self) -> [(Param, f64); 6] {
            [
                (Param::SpringWireDiameter, self.wire_diameter),
                (Param::SpringCoilDiameter, self.coil_diameter),
                (Param::SpringActiveCoils, self.active_coils),
                (Param::SpringClosingIndex, self.closing_index),
                (Param::SpringMaterial, self.material.value() as f64),
                (Param::MountArrangement, self.arrangement.value() as f64),
            ]
        }

        /// The gene values alone: d, D, Na, zeta, material and arrangement numbers.
        pub const fn values(&self) -> [f64; 6] {
            let genes = self.genes();
            [
                genes[0].1, genes[1].1, genes[2].1, genes[3].1, genes[4].1, genes[5].1,
            ]
        }

        /// `params` with this design: `spring.mode = design` and the genes.
        pub fn apply(&self, params: &Parameters) -> Result<Parameters, ModelError> {
            let mut designed = params.clone();
            designed.set_spring_mode(SpringMode::Design);
            for (param, value) in self.genes() {
                designed.set(param, value)?;
            }
            Ok(designed)
        }

        /// The design as `NAME=VALUE` assignments, items by name.
        pub fn assignments(&self) -> Vec<String> {
            let mut out = vec![format!("spring.mode={}", SpringMode::Design)];
            for (param, value) in self.genes() {
                out.push(format!(
                    "{}={}",
                    param.name(),
                    crate::model::params::format_value(param, value)
                ));
            }
            out
        }
    }
}

/// Table 6: RMS of the sensor acceleration in the paper's model [m/s^2],
/// as `[X, Y, Z, total]` (total: the Eq. 17 objective).
pub mod table6 {
    /// The initial design.
    pub const INITIAL: [f64; 4] = [4.02, 6.42, 1.72, 7.77];
    /// The optimum.
    pub const OPTIMUM: [f64; 4] = [3.04, 5.78, 1.70, 6.75];
    /// The reductions the paper prints [%].
    pub const REDUCTION_PERCENT: [f64; 4] = [24.44, 9.8, 1.02, 13.07];
}

/// Table 7: the initial design's acceleration RMS [m/s^2], simulation against
/// experiment, as `[X, Y, Z, objective]`. As printed; the "experimental"
/// column equals Table 6's model values, so the headings may be swapped.
pub mod table7 {
    /// The column headed "Simulation".
    pub const SIMULATION: [f64; 4] = [4.12, 6.61, 1.47, 7.92];
    /// The column headed "Experimental".
    pub const EXPERIMENT: [f64; 4] = [4.02, 6.42, 1.72, 7.76];
    /// The errors the paper prints [%].
    pub const ERROR_PERCENT: [f64; 4] = [2.43, 2.87, 14.0, 2.02];
}

/// Table 9: power of the sensor acceleration at 50 Hz [(m/s^2)^2], as
/// `[X, Y, Z]`. Its scaling fits no standard spectrum, and its Z reduction
/// (4.9 %) contradicts its own numbers (28.5 %).
pub mod table9 {
    /// The initial design.
    pub const INITIAL: [f64; 3] = [6309.6, 11389.0, 1983.8];
    /// The optimum.
    pub const OPTIMUM: [f64; 3] = [4639.8, 9817.5, 1419.1];
    /// The reductions the paper prints [%].
    pub const REDUCTION_PERCENT: [f64; 3] = [26.4, 13.8, 4.9];
}

/// The genetic algorithm's settings. The paper gives the population, the
/// generation limit, the tolerances and the generation it converged at; the
/// stall length, elite count and crossover fraction are the defaults of the
/// MATLAB `ga` it used.
pub mod ga {
    /// Population size.
    pub const POPULATION: usize = 50;
    /// Generation limit per optimisation variable (100 x number of variables).
    pub const GENERATIONS_PER_VARIABLE: usize = 100;
    /// Function tolerance of the stall test.
    pub const FUNCTION_TOLERANCE: f64 = 1e-7;
    /// Constraint tolerance.
    pub const CONSTRAINT_TOLERANCE: f64 = 1e-7;
    /// Generations over which the stall test averages.
    pub const STALL_GENERATIONS: usize = 50;
    /// Individuals kept unchanged each generation.
    pub const ELITES: usize = 3;
    /// Share of the non-elite children made by crossover.
    pub const CROSSOVER_FRACTION: f64 = 0.8;
    /// The generation at which the paper's run converged.
    pub const CONVERGED_AT: usize = 136;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Param;

    /// Relative agreement to the printed digits.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs()
    }

    #[test]
    fn the_paper_preset_holds_table3_as_printed() {
        let t = table3::Table3::of_preset();
        let printed = [
            (t.axial_rate, 4838.0),
            (t.a, 41.25e-3),
            (t.b, 41.25e-3),
            (t.l, 41.25e-3),
            (t.mass, 5.49),
            (t.moments[0], 126.6e-4),
            (t.moments[1], 116.5e-4),
            (t.moments[2], 96.69e-4),
            (t.chart_coefficient, 1.25),
            (t.coil_diameter, 12.2e-3),
            (t.loaded_length, 33e-3),
        ];
        for (k, (ours, paper)) in printed.iter().enumerate() {
            assert!(close(*ours, *paper), "entry {k}: {ours} vs {paper}");
        }
    }

    #[test]
    fn table5_designs_are_valid_parameters_in_gene_order() {
        let base = crate::model::presets::paper();
        let optimum = table5::OPTIMUM.apply(&base).unwrap();
        assert_eq!(optimum.display(Param::SpringMaterial), "chromeSilicon");
        assert_eq!(optimum.display(Param::MountArrangement), "narrowY");
        // Usable in constants, as the optimiser's gene vectors.
        const INITIAL_GENES: [f64; 6] = table5::INITIAL.values();
        assert_eq!(INITIAL_GENES, [1.7e-3, 13.9e-3, 8.0, 1.28, 2.0, 4.0]);
        assert_eq!(
            table5::OPTIMUM.values(),
            [1.8e-3, 16.8e-3, 4.0, 6.55, 4.0, 2.0]
        );
        assert_eq!(
            table5::OPTIMUM.assignments(),
            [
                "spring.mode=design",
                "spring.d=0.0018",
                "spring.D=0.0168",
                "spring.Na=4",
                "spring.xi=6.55",
                "spring.material=chromeSilicon",
                "mount.arrangement=narrowY"
            ]
        );
    }

    #[test]
    fn printed_reductions_follow_from_the_printed_values_except_table9_z() {
        let reduction = |a: f64, b: f64| 100.0 * (1.0 - b / a);
        for k in 0..4 {
            let ours = reduction(table6::INITIAL[k], table6::OPTIMUM[k]);
            // Computed by the paper from unrounded values: within 0.2 points.
            assert!(
                (ours - table6::REDUCTION_PERCENT[k]).abs() < 0.2,
                "{k}: {ours}"
            );
        }
        for k in 0..2 {
            let ours = reduction(table9::INITIAL[k], table9::OPTIMUM[k]);
            assert!(
                (ours - table9::REDUCTION_PERCENT[k]).abs() < 0.1,
                "{k}: {ours}"
            );
        }
        let z = reduction(table9::INITIAL[2], table9::OPTIMUM[2]);
        assert!((z - 28.5).abs() < 0.05, "{z}");
    }
}
