//! The model's named choices: spring arrangement, wire material, spring mode,
//! damping model, excitation and start mode. Each is a Rust enum generated
//! with its FMI enumeration (type name, numbers, item names, descriptions)
//! from one list, so the two cannot disagree and every `match` on a choice is
//! exhaustive: a new item is a compile error until every place handles it.

use std::fmt;
use std::str::FromStr;

use crate::model::error::ModelError;
use crate::model::range::Range;

/// A named list of choices, numbered from `first`.
#[derive(Debug, PartialEq, Eq)]
pub struct Enumeration {
    /// Type name, as used in the FMU's `<TypeDefinitions>`.
    pub type_name: &'static str,
    /// Number of the first item.
    pub first: i32,
    /// Items as `(name, description)`, in numeric order.
    pub items: &'static [(&'static str, &'static str)],
}

impl Enumeration {
    /// Item name for a value, if the value is one of the items.
    pub fn name_of(&self, value: i32) -> Option<&'static str> {
        let index = usize::try_from(value.checked_sub(self.first)?).ok()?;
        self.items.get(index).map(|(name, _)| *name)
    }

    /// Value of a named item.
    pub fn value_of(&self, name: &str) -> Option<i32> {
        self.items
            .iter()
            .position(|(item, _)| *item == name)
            .map(|index| self.first + index as i32)
    }

    /// Largest valid value.
    pub const fn last(&self) -> i32 {
        self.first + self.items.len() as i32 - 1
    }

    /// `[first, last]`: the valid numbers.
    pub const fn range(&self) -> Range {
        Range::closed(self.first as f64, self.last() as f64)
    }

    /// The choices as `1 (name), 2 (name)`.
    pub fn listing(&self) -> String {
        self.items
            .iter()
            .enumerate()
            .map(|(i, (name, _))| format!("{} ({name})", self.first + i as i32))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The error for `value` (a number or a name) that is none of the items,
    /// reported under `name` (a parameter or the type).
    pub fn not_a_choice(&self, name: &'static str, value: &str) -> ModelError {
        ModelError::NotAChoice {
            name,
            value: value.to_string(),
            choices: self.listing(),
        }
    }
}

/// What every choice enum offers generically.
pub trait Choice: Copy + TryFrom<i32, Error = ModelError> + Into<f64> + 'static {
    /// The FMI enumeration of the choice.
    const ENUMERATION: &'static Enumeration;
}

/// Defines a choice enum and its [`Enumeration`] from one list of
/// `Variant = "itemName": "description"`, numbered from `first`. With
/// `fn name() -> Type`, each item also carries `=> value` (its data), returned
/// by that `const fn`.
macro_rules! choice {
    (
        $(#[$meta:meta])*
        pub enum $ty:ident as $type_name:literal from $first:literal,
        $(#[$data_meta:meta])*
        fn $data_fn:ident() -> $data_ty:ty {
            $( $variant:ident = $item:literal : $description:literal => $data:expr; )+
        }
    ) => {
        choice! {
            $(#[$meta])*
            pub enum $ty as $type_name from $first {
                $( $variant = $item : $description; )+
            }
        }

        impl $ty {
            $(#[$data_meta])*
            pub const fn $data_fn(self) -> $data_ty {
                match self {
                    $( $ty::$variant => $data, )+
                }
            }
        }
    };
    (
        $(#[$meta:meta])*
        pub enum $ty:ident as $type_name:literal from $first:literal {
            $( $variant:ident = $item:literal : $description:literal; )+
        }
    ) => {
        $(#[$meta])*
        #[derive(
            Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord,
            serde::Serialize, serde::Deserialize,
        )]
        #[serde(into = "i32", try_from = "i32")]
        pub enum $ty {
            $( #[doc = $description] $variant, )+
        }

        impl $ty {
            /// Every item, in numeric order.
            pub const ALL: &'static [$ty] = &[ $( $ty::$variant, )+ ];

            /// The FMI enumeration: type name, first number, items.
            pub const ENUMERATION: &'static Enumeration = &Enumeration {
                type_name: $type_name,
                first: $first,
                items: &[ $( ($item, $description), )+ ],
            };

            /// The item's number.
            pub const fn value(self) -> i32 {
                $first + self as i32
            }

            /// The item's name.
            pub const fn name(self) -> &'static str {
                match self {
                    $( $ty::$variant => $item, )+
                }
            }

            /// What the item means.
            pub const fn description(self) -> &'static str {
                match self {
                    $( $ty::$variant => $description, )+
                }
            }
        }

        impl Choice for $ty {
            const ENUMERATION: &'static Enumeration = $ty::ENUMERATION;
        }

        impl TryFrom<i32> for $ty {
            type Error = ModelError;

            /// The item numbered `value`.
            fn try_from(value: i32) -> Result<$ty, ModelError> {
                value
                    .checked_sub($first)
                    .and_then(|index| usize::try_from(index).ok())
                    .and_then(|index| $ty::ALL.get(index).copied())
                    .ok_or_else(|| {
                        $ty::ENUMERATION.not_a_choice($type_name, &value.to_string())
                    })
            }
        }

        impl From<$ty> for i32 {
            fn from(choice: $ty) -> i32 {
                choice.value()
            }
        }

        impl From<$ty> for f64 {
            /// The item's number, as [`Parameters`](crate::model::params::Parameters) holds it.
            fn from(choice: $ty) -> f64 {
                f64::from(choice.value())
            }
        }

        impl FromStr for $ty {
            type Err = ModelError;

            /// The item named `text` (exactly, as in the FMU).
            fn from_str(text: &str) -> Result<$ty, ModelError> {
                $ty::ALL
                    .iter()
                    .copied()
                    .find(|choice| choice.name() == text)
                    .ok_or_else(|| $ty::ENUMERATION.not_a_choice($type_name, text))
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

/// Mount distances a, b, L [m] of a fixed arrangement.
pub type Geometry = (f64, f64, f64);

choice! {
    /// Spring arrangements (docs/model.md §2). Only No. 4 is given by the
    /// paper (Table 3); Nos. 1-3 are this project's reading of its lost
    /// Fig. 7, with No. 2 narrowing the Y spacing as the paper says.
    pub enum Arrangement as "Arrangement" from 0,
    /// a, b, L [m] of the arrangement; `None` for `explicit`, which takes
    /// them from `mount.a`, `mount.b`, `mount.L`.
    fn geometry() -> Option<Geometry> {
        Explicit = "explicit": "a, b and L as given by mount.a, mount.b, mount.L" => None;
        Narrow = "narrow": "No. 1: a = b = L = 35 mm (assumed)" => Some((35e-3, 35e-3, 35e-3));
        NarrowY = "narrowY": "No. 2: a = b = 41.25 mm, L = 30 mm (assumed)"
            => Some((41.25e-3, 41.25e-3, 30e-3));
        NarrowX = "narrowX": "No. 3: a = b = 30 mm, L = 41.25 mm (assumed)"
            => Some((30e-3, 30e-3, 41.25e-3));
        Initial = "initial": "No. 4: a = b = L = 41.25 mm (the paper's Table 3)"
            => Some((41.25e-3, 41.25e-3, 41.25e-3));
    }
}

/// A wire material's properties (docs/model.md §4.3; Shigley, Tables 10-4
/// to 10-6): `S_ut = A / d^m` with d in mm, `S_sy = f S_ut`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialData {
    /// Shear modulus G [GPa] for wire diameters below 0.8, 0.8-1.6, 1.6-3
    /// and above 3 mm.
    pub shear_modulus_gpa: [f64; 4],
    /// A [MPa mm^m].
    pub strength_coefficient_mpa: f64,
    /// m.
    pub strength_exponent: f64,
    /// f: static torsional yield over tensile strength.
    pub yield_fraction: f64,
}

choice! {
    /// Spring wire materials (docs/model.md §4.3).
    pub enum Material as "Material" from 1,
    /// The material's shear modulus, strength and yield data.
    fn data() -> MaterialData {
        MusicWire = "musicWire": "music wire, ASTM A228" => MaterialData {
            shear_modulus_gpa: [82.7, 81.7, 81.0, 80.0],
            strength_coefficient_mpa: 2211.0,
            strength_exponent: 0.145,
            yield_fraction: 0.45,
        };
        HardDrawn = "hardDrawn": "hard-drawn wire, ASTM A227 (the paper's spring steel)"
            => MaterialData {
            shear_modulus_gpa: [80.7, 80.0, 79.3, 78.6],
            strength_coefficient_mpa: 1783.0,
            strength_exponent: 0.190,
            yield_fraction: 0.45,
        };
        ChromeVanadium = "chromeVanadium": "chrome-vanadium, ASTM A232" => MaterialData {
            shear_modulus_gpa: [77.2; 4],
            strength_coefficient_mpa: 2005.0,
            strength_exponent: 0.168,
            yield_fraction: 0.50,
        };
        ChromeSilicon = "chromeSilicon": "chrome-silicon, ASTM A401" => MaterialData {
            shear_modulus_gpa: [77.2; 4],
            strength_coefficient_mpa: 1974.0,
            strength_exponent: 0.108,
            yield_fraction: 0.50,
        };
    }
}

choice! {
    /// How the spring rates are obtained (docs/model.md §4).
    pub enum SpringMode as "SpringMode" from 1 {
        Design = "design":
            "K, k' and h_s from wire diameter, coil diameter, coils, closing index, material";
        Rates = "rates": "K and k' given directly";
        RatesFromLength = "ratesFromLength":
            "K given, k' from C1, D and the loaded length h_s (the paper's Table 3)";
    }
}

choice! {
    /// Damping models (docs/model.md §5).
    pub enum DampingModel as "DampingModel" from 1 {
        Undamped = "none": "no damping";
        Mount = "mount": "a damper c = beta k in each mount";
        Rayleigh = "rayleigh": "C = alpha M + beta K_springs";
    }
}

choice! {
    /// What drives the body (docs/model.md §6).
    pub enum ExcitationType as "Excitation" from 1 {
        Crank = "crank": "slider-crank piston force plus rotating unbalance";
        Quadrature = "quadrature":
            "the paper's verification test: equal forces in X and Y, pi/2 out of phase";
    }
}

choice! {
    /// Where a run starts.
    pub enum StartMode as "StartMode" from 1 {
        Rest = "rest": "at rest in static equilibrium";
        Periodic = "periodic":
            "on the periodic steady state of the start speed: no start-up transient";
    }
}

/// Every choice's enumeration, in the order of the FMU's `<TypeDefinitions>`.
pub const ENUMERATIONS: [&Enumeration; 6] = [
    Arrangement::ENUMERATION,
    Material::ENUMERATION,
    SpringMode::ENUMERATION,
    DampingModel::ENUMERATION,
    ExcitationType::ENUMERATION,
    StartMode::ENUMERATION,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_names_and_items_round_trip() {
        for (choice, number) in SpringMode::ALL.iter().zip(1..) {
            assert_eq!(choice.value(), number);
            assert_eq!(SpringMode::try_from(number).unwrap(), *choice);
            assert_eq!(choice.name().parse::<SpringMode>().unwrap(), *choice);
            assert_eq!(SpringMode::ENUMERATION.name_of(number), Some(choice.name()));
        }
        assert_eq!(Arrangement::Explicit.value(), 0);
        assert_eq!(Arrangement::try_from(4).unwrap(), Arrangement::Initial);
        assert_eq!(Material::ChromeSilicon.value(), 4);
    }

    #[test]
    fn numbers_and_names_outside_the_list_are_refused_with_the_list() {
        let err = Material::try_from(5).unwrap_err().to_string();
        assert_eq!(
            err,
            "Material = 5 is not one of 1 (musicWire), 2 (hardDrawn), 3 (chromeVanadium), 4 (chromeSilicon)"
        );
        assert!(Arrangement::try_from(-1).is_err());
        assert!(StartMode::try_from(i32::MIN).is_err());
        assert_eq!(SpringMode::ENUMERATION.name_of(i32::MIN), None);
        let err = "Rayleigh".parse::<DampingModel>().unwrap_err().to_string();
        assert!(err.contains("3 (rayleigh)"), "{err}");
    }

    #[test]
    fn ranges_span_the_items() {
        assert_eq!(Arrangement::ENUMERATION.range(), Range::closed(0.0, 4.0));
        assert_eq!(ExcitationType::ENUMERATION.range(), Range::closed(1.0, 2.0));
    }

    #[test]
    fn only_explicit_has_no_fixed_geometry() {
        for arrangement in Arrangement::ALL {
            assert_eq!(
                arrangement.geometry().is_none(),
                *arrangement == Arrangement::Explicit,
                "{arrangement}"
            );
        }
        assert_eq!(
            Arrangement::NarrowY.geometry(),
            Some((41.25e-3, 41.25e-3, 30e-3))
        );
    }

    #[test]
    fn serialises_as_the_fmi_number() {
        let bytes = postcard::to_allocvec(&StartMode::Periodic).unwrap();
        assert_eq!(bytes, postcard::to_allocvec(&2_i32).unwrap());
        assert!(
            postcard::from_bytes::<StartMode>(&postcard::to_allocvec(&3_i32).unwrap()).is_err()
        );
    }
}
