//! Intervals of valid values, as the parameter table and its errors state them.

use std::fmt;

/// A closed or open interval of valid values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower bound.
    pub min: f64,
    /// Whether the lower bound itself is excluded.
    pub min_open: bool,
    /// Upper bound.
    pub max: f64,
}

impl Range {
    /// `min <= v <= max`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Range {
            min,
            min_open: false,
            max,
        }
    }

    /// `min < v <= max`.
    pub const fn above(min: f64, max: f64) -> Self {
        Range {
            min,
            min_open: true,
            max,
        }
    }

    /// Whether `value` lies inside.
    pub fn contains(&self, value: f64) -> bool {
        let above_min = if self.min_open {
            value > self.min
        } else {
            value >= self.min
        };
        above_min && value <= self.max
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_open { '(' } else { '[' };
        write!(f, "{open}{}, {}]", self.min, self.max)
    }
}
