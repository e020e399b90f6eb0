//! Helical compression spring design (docs/model.md §4): rates, lengths, stress,
//! safety and buckling from wire diameter, coil diameter, coils, closing index
//! and material; or rates given directly.

use crate::model::error::ModelError;

pub use crate::model::choices::{Material, MaterialData};

/// The material properties of docs/model.md §4.3, from [`Material::data`].
impl Material {
    /// Shear modulus G [Pa] for a wire diameter `d` [m], by Shigley's
    /// wire-diameter bands (< 0.8, 0.8-1.6, 1.6-3, > 3 mm).
    pub fn shear_modulus(self, d: f64) -> f64 {
        let d_mm = d * 1e3;
        let band = if d_mm < 0.8 {
            0
        } else if d_mm < 1.6 {
            1
        } else if d_mm <= 3.0 {
            2
        } else {
            3
        };
        let gpa = self.data().shear_modulus_gpa[band];
        gpa * 1e9
    }

    /// Minimum tensile strength S_ut = A / d^m [Pa], d in mm.
    pub fn tensile_strength(self, d: f64) -> f64 {
        let data = self.data();
        let (a_mpa, m) = (data.strength_coefficient_mpa, data.strength_exponent);
        a_mpa / (d * 1e3).powf(m) * 1e6
    }

    /// Static torsional yield strength S_sy = f S_ut [Pa].
    pub fn torsional_yield(self, d: f64) -> f64 {
        let f = self.data().yield_fraction;
        f * self.tensile_strength(d)
    }
}

/// A spring designed from its geometry and material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringDesign {
    /// Wire diameter d [m].
    pub wire_diameter: f64,
    /// Mean coil diameter D [m].
    pub coil_diameter: f64,
    /// Active coils Na.
    pub active_coils: f64,
    /// Closing index xi: solid force = (1 + xi) x working load.
    pub closing_index: f64,
    /// Wire material.
    pub material: Material,
    /// Lateral-rate chart coefficient C1.
    pub chart_coefficient: f64,
}

/// End-fixity constant alpha for buckling with parallel (flat, guided) ends.
pub const BUCKLING_END_CONSTANT: f64 = 0.5;
/// Shigley's absolute-stability constant for steel: L0 < 2.63 D / alpha.
const BUCKLING_STEEL_CONSTANT: f64 = 2.63;

/// Axial rate K = G d^4 / (8 D^3 Na) [N/m].
pub fn axial_rate(shear_modulus: f64, d: f64, coil_diameter: f64, active_coils: f64) -> f64 {
    shear_modulus * d.powi(4) / (8.0 * coil_diameter.powi(3) * active_coils)
}

/// Lateral rate k' = K / (C1 (0.204 (h_s/D)^2 + 0.265)) [N/m] (Harris and Crede).
pub fn lateral_rate(axial: f64, loaded_length: f64, coil_diameter: f64, c1: f64) -> f64 {
    let slenderness = loaded_length / coil_diameter;
    axial / (c1 * (0.204 * slenderness * slenderness + 0.265))
}

/// What is known about the springs once their rates are fixed. Fields that a
/// mode does not determine are `None`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SpringSummary {
    /// Axial rate K [N/m].
    #[serde(rename = "K")]
    pub axial_rate: f64,
    /// Lateral rate k' [N/m].
    #[serde(rename = "kLateral")]
    pub lateral_rate: f64,
    /// Length under the static load h_s [m].
    #[serde(rename = "hs")]
    pub loaded_length: Option<f64>,
    /// Working load per spring F_max = m g (the whole weight, docs/model.md §4.4) [N].
    #[serde(rename = "load")]
    pub working_load: f64,
    /// Static sag under the working load [m].
    #[serde(rename = "sag")]
    pub static_sag: f64,
    /// Details available in design mode.
    #[serde(flatten)]
    pub design: Option<DesignDetails>,
}

/// Derived values of a designed spring.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct DesignDetails {
    /// Shear modulus G [Pa].
    #[serde(rename = "G")]
    pub shear_modulus: f64,
    /// Spring index C = D/d.
    #[serde(rename = "C")]
    pub index: f64,
    /// Bergstraesser factor K_B = (4C + 2)/(4C - 3).
    #[serde(rename = "KB")]
    pub bergstraesser: f64,
    /// Total coils N_t = Na + 2 (squared ends).
    #[serde(rename = "Nt")]
    pub total_coils: f64,
    /// Solid length L_s = d (N_t + 1) [m].
    #[serde(rename = "Ls")]
    pub solid_length: f64,
    /// Free length L0 [m].
    #[serde(rename = "L0")]
    pub free_length: f64,
    /// Force at solid F_s = (1 + xi) F_max [N].
    #[serde(rename = "Fs")]
    pub solid_force: f64,
    /// Shear stress at solid tau_s [Pa].
    #[serde(rename = "tauSolid")]
    pub solid_stress: f64,
    /// Static torsional yield strength S_sy [Pa].
    #[serde(rename = "Ssy")]
    pub yield_strength: f64,
    /// Static safety factor at solid n_s = S_sy / tau_s.
    #[serde(rename = "safetyFactor")]
    pub safety_factor: f64,
    /// Longest stable free length 2.63 D / alpha [m].
    #[serde(rename = "L0Critical")]
    pub buckling_length: f64,
    /// Buckling margin 1 - L0 / L0_critical (negative: may buckle).
    #[serde(rename = "bucklingMargin")]
    pub buckling_margin: f64,
}

impl SpringDesign {
    /// Checks the geometry that each parameter range cannot check alone.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.wire_diameter >= self.coil_diameter {
            return Err(ModelError::Inconsistent(format!(
                "spring.d = {} m must be smaller than spring.D = {} m (spring index D/d > 1)",
                self.wire_diameter, self.coil_diameter
            )));
        }
        Ok(())
    }

    /// Rates, lengths, stress and margins with the working load `load` [N].
    pub fn summarize(&self, load: f64) -> Result<SpringSummary, ModelError> {
        self.validate()?;
        let d = self.wire_diameter;
        let coil = self.coil_diameter;
        let g = self.material.shear_modulus(d);
        let axial = axial_rate(g, d, coil, self.active_coils);
        let index = coil / d;
        let bergstraesser = (4.0 * index + 2.0) / (4.0 * index - 3.0);
        let total_coils = self.active_coils + 2.0;
        let solid_length = d * (total_coils + 1.0);
        let solid_force = (1.0 + self.closing_index) * load;
        let free_length = solid_length + solid_force / axial;
        let loaded_length = free_length - load / axial;
        let solid_stress =
            bergstraesser * 8.0 * solid_force * coil / (std::f64::consts::PI * d.powi(3));
        let yield_strength = self.material.torsional_yield(d);
        let buckling_length = BUCKLING_STEEL_CONSTANT * coil / BUCKLING_END_CONSTANT;
        Ok(SpringSummary {
            axial_rate: axial,
            lateral_rate: lateral_rate(axial, loaded_length, coil, self.chart_coefficient),
            loaded_length: Some(loaded_length),
            working_load: load,
            static_sag: load / (4.0 * axial),
            design: Some(DesignDetails {
                shear_modulus: g,
                index,
                bergstraesser,
                total_coils,
                solid_length,
                free_length,
                solid_force,
                solid_stress,
                yield_strength,
                safety_factor: yield_strength / solid_stress,
                buckling_length,
                buckling_margin: 1.0 - free_length / buckling_length,
            }),
        })
    }
}

/// Summary for rates given directly (no geometry).
pub fn rates_summary(
    axial: f64,
    lateral: f64,
    loaded_length: Option<f64>,
    load: f64,
) -> SpringSummary {
    SpringSummary {
        axial_rate: axial,
        lateral_rate: lateral,
        loaded_length,
        working_load: load,
        static_sag: load / (4.0 * axial),
        design: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::paper::table3::Table3;
    use crate::model::paper::table5::{self, Design};

    /// A Table 5 design with Table 3's chart coefficient.
    fn spring_of(design: &Design) -> SpringDesign {
        SpringDesign {
            wire_diameter: design.wire_diameter,
            coil_diameter: design.coil_diameter,
            active_coils: design.active_coils,
            closing_index: design.closing_index,
            material: design.material,
            chart_coefficient: Table3::of_preset().chart_coefficient,
        }
    }

    #[test]
    fn axial_rate_hand_value() {
        // 79.3e9 * (1.8e-3)^4 / (8 * (13.9e-3)^3 * 8) = 4843.3 N/m
        let k = axial_rate(79.3e9, 1.8e-3, 13.9e-3, 8.0);
        assert!((k - 4843.3).abs() < 0.05, "{k}");
        assert_eq!(Material::HardDrawn.shear_modulus(1.8e-3), 79.3e9);
    }

    #[test]
    fn lateral_rate_table_3() {
        // k'/K = 1 / (1.25 (0.204 (33/12.2)^2 + 0.265)) = 0.45517
        let t = Table3::of_preset();
        let k = lateral_rate(
            t.axial_rate,
            t.loaded_length,
            t.coil_diameter,
            t.chart_coefficient,
        );
        assert!((k - 2202.1).abs() < 0.05, "{k}");
    }

    #[test]
    fn loaded_length_hand_value() {
        // Squared ends: L_s = d (Na + 3) = 18.7 mm; h_s = L_s + xi F / K with
        // F = 5.49 kg * 9.80665 m/s2 = 53.838 N: 18.7 + 1.28 * 53.838 / 4838 m
        // = 32.944 mm, which rounds to docs/model.md's 32.95 mm within 0.01 mm.
        let load: f64 = 5.49 * 9.80665;
        let ls: f64 = 1.7e-3 * 11.0;
        let hs: f64 = ls + 1.28 * load / 4838.0;
        assert!((hs - 32.944e-3).abs() < 1e-6);
        assert!((hs - 32.95e-3).abs() < 1e-5);
        // The same rule as the design summary applies it, with K imposed.
        let s = spring_of(&table5::INITIAL).summarize(load).unwrap();
        let details = s.design.unwrap();
        let expected = details.solid_length + 1.28 * load / s.axial_rate;
        assert!((s.loaded_length.unwrap() - expected).abs() < 1e-12);
        assert!((details.solid_length - ls).abs() < 1e-15);
    }

    #[test]
    fn hard_drawn_initial_spring_is_softer_than_table_3() {
        // docs/model.md §10: d 1.7, D 13.9, Na 8 with hard-drawn wire gives 3853 N/m.
        let d = table5::INITIAL;
        assert_eq!(d.material, Material::HardDrawn);
        let k = axial_rate(
            d.material.shear_modulus(d.wire_diameter),
            d.wire_diameter,
            d.coil_diameter,
            d.active_coils,
        );
        assert!((k - 3853.0).abs() < 1.0, "{k}");
        assert!(k < Table3::of_preset().axial_rate);
    }

    #[test]
    fn paper_optimum_sits_on_the_buckling_limit() {
        // docs/model.md §4.4: L0 = 88.7 mm against the limit 88.4 mm; safety below 1.
        let load = Table3::of_preset().mass * 9.80665;
        let details = spring_of(&table5::OPTIMUM)
            .summarize(load)
            .unwrap()
            .design
            .unwrap();
        assert!((details.buckling_length - 88.37e-3).abs() < 0.01e-3);
        assert!(
            (details.free_length - 88.7e-3).abs() < 0.1e-3,
            "{}",
            details.free_length
        );
        assert!(details.safety_factor < 1.0);
    }

    #[test]
    fn wire_thicker_than_coil_is_refused() {
        let spring = SpringDesign {
            wire_diameter: 2e-3,
            coil_diameter: 2e-3,
            active_coils: 8.0,
            closing_index: 1.0,
            material: Material::MusicWire,
            chart_coefficient: 1.25,
        };
        let err = spring.summarize(50.0).unwrap_err().to_string();
        assert!(
            err.contains("spring.d") && err.contains("spring.D"),
            "{err}"
        );
    }
}
