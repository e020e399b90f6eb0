//! Design sets for sweeps: Cartesian grids, Latin hypercubes and CSV files,
//! typed against the FMU's variables once, when the set is made.

use std::ops::Range;
use std::path::Path;

use crate::importer::session::{settable, typed_number, typed_value};
use crate::importer::{Fmu, Value, ValueKind};
use crate::MasterError;

/// Most designs one set may hold.
pub const MAX_DESIGNS: usize = 10_000_000;

/// A variable the designs set.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignVariable {
    /// Its name.
    pub name: String,
    /// Its value reference.
    pub value_reference: u32,
    /// Its value type.
    pub kind: ValueKind,
}

impl DesignVariable {
    fn resolve(fmu: &Fmu, name: &str) -> Result<DesignVariable, MasterError> {
        let v = settable(fmu, name)?;
        Ok(DesignVariable {
            name: v.name.clone(),
            value_reference: v.value_reference,
            kind: v.kind,
        })
    }

    /// A number as this variable's value (checked when the set was made).
    fn value(&self, x: f64) -> Value {
        match self.kind {
            ValueKind::Real => Value::Real(x),
            ValueKind::Integer | ValueKind::Enumeration => Value::Integer(x as i32),
            ValueKind::Boolean => Value::Boolean(x != 0.0),
            ValueKind::String => Value::Text(x.to_string()),
        }
    }

    fn is_whole(&self) -> bool {
        matches!(self.kind, ValueKind::Integer | ValueKind::Enumeration)
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Source {
    /// Axis values; design i is the product point, the first axis slowest.
    Grid(Vec<Vec<f64>>),
    /// A Latin hypercube, computed design by design.
    Hypercube(Hypercube),
    /// Typed rows.
    Rows(Vec<Vec<Value>>),
}

/// A Latin hypercube without stored columns: variable k of design i falls
/// in stratum `perm_k(i)` of n, where `perm_k` is a keyed pseudo-random
/// permutation (a Feistel network with cycle walking), at a uniform offset
/// within it from a counter-based generator.
#[derive(Clone, Debug, PartialEq)]
struct Hypercube {
    n: usize,
    seed: u64,
    ranges: Vec<(f64, f64)>,
}

/// SplitMix64's finaliser: a good 64-bit mix.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Hypercube {
    /// A key for variable `k` and a purpose.
    fn key(&self, k: usize, purpose: u64) -> u64 {
        mix(self.seed ^ mix((k as u64) << 8 | purpose))
    }

    /// `perm_k(i)`: a bijection of 0..n.
    fn stratum(&self, k: usize, i: usize) -> usize {
        let n = self.n as u64;
        let bits = (64 - (n.max(2) - 1).leading_zeros()).div_ceil(2).max(1);
        let mask = (1u64 << bits) - 1;
        let key = self.key(k, 1);
        let mut x = i as u64;
        // Cycle walking: a permutation of 0..4^bits restricted to 0..n.
        loop {
            let (mut left, mut right) = (x >> bits, x & mask);
            for round in 0..6u64 {
                let f = mix(key ^ mix(right ^ (round << 56))) & mask;
                (left, right) = (right, left ^ f);
            }
            x = (left << bits) | right;
            if x < n {
                return x as usize;
            }
        }
    }

    /// The sample of variable `k` in design `i`.
    fn sample(&self, k: usize, i: usize) -> f64 {
        let jitter = (mix(self.key(k, 2) ^ i as u64) >> 11) as f64 / (1u64 << 53) as f64;
        let u = (self.stratum(k, i) as f64 + jitter) / self.n as f64;
        let (lo, hi) = self.ranges[k];
        lo + (hi - lo) * u
    }
}

/// Designs in a fixed order over named variables of one FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignSet {
    /// The varied variables, in column order.
    pub variables: Vec<DesignVariable>,
    source: Source,
    /// What made the set, canonically: the generator and its arguments
    /// (for a file, a hash of its bytes); part of a sweep's identity.
    pub identity: String,
}

/// One grid axis: `n` values from `lo` to `hi` inclusive.
#[derive(Clone, Debug, PartialEq)]
pub struct GridAxis {
    /// Variable name.
    pub name: String,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values, 1 to 100000.
    pub n: usize,
}

fn number(text: &str, what: &str) -> Result<f64, MasterError> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| MasterError::Designs(format!("{what}: '{text}' is not a finite number")))
}

impl GridAxis {
    /// Parses `NAME=LO:HI:N`.
    pub fn parse(item: &str) -> Result<GridAxis, MasterError> {
        let bad = || MasterError::Designs(format!("{item}: expected NAME=LO:HI:N"));
        let (name, spec) = item.split_once('=').ok_or_else(bad)?;
        let parts: Vec<&str> = spec.split(':').collect();
        let [lo, hi, n] = parts.as_slice() else {
            return Err(bad());
        };
        let (lo, hi) = (number(lo, item)?, number(hi, item)?);
        let n: usize = n
            .trim()
            .parse()
            .ok()
            .filter(|n| (1..=100_000).contains(n))
            .ok_or_else(|| {
                MasterError::Designs(format!(
                    "{item}: N = '{n}' must be a whole number from 1 to 100000"
                ))
            })?;
        Ok(GridAxis {
            name: name.trim().to_string(),
            lo,
            hi,
            n,
        })
    }

    /// The axis values; both ends exactly, so no value leaves the bounds.
    pub fn values(&self) -> Vec<f64> {
        if self.n == 1 {
            return vec![self.lo];
        }
        (0..self.n)
            .map(|k| {
                let t = k as f64 / (self.n - 1) as f64;
                self.lo * (1.0 - t) + self.hi * t
            })
            .collect()
    }
}

/// A range `NAME=LO:HI` of a Latin hypercube.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleRange {
    /// Variable name.
    pub name: String,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl SampleRange {
    /// Parses `NAME=LO:HI`.
    pub fn parse(item: &str) -> Result<SampleRange, MasterError> {
        let bad = || MasterError::Designs(format!("{item}: expected NAME=LO:HI"));
        let (name, spec) = item.split_once('=').ok_or_else(bad)?;
        let (lo, hi) = spec.split_once(':').ok_or_else(bad)?;
        let (lo, hi) = (number(lo, item)?, number(hi, item)?);
        if hi < lo {
            return Err(MasterError::Designs(format!(
                "{item}: HI must not be below LO"
            )));
        }
        Ok(SampleRange {
            name: name.trim().to_string(),
            lo,
            hi,
        })
    }
}

fn check_numbers(fmu: &Fmu, v: &DesignVariable, values: &[f64]) -> Result<(), MasterError> {
    let info = fmu.variable(&v.name)?;
    // Every distinct value once: a grid axis or a column is checked, not each design.
    let mut seen: Vec<f64> = values.to_vec();
    seen.sort_by(f64::total_cmp);
    seen.dedup();
    for x in seen {
        typed_number(fmu, info, x)?;
    }
    Ok(())
}

impl DesignSet {
    /// The Cartesian product of the axes, the first axis varying slowest.
    pub fn grid(fmu: &Fmu, axes: &[GridAxis]) -> Result<DesignSet, MasterError> {
        if axes.is_empty() {
            return Err(MasterError::Designs(
                "a grid needs at least one axis".to_string(),
            ));
        }
        let total = axes
            .iter()
            .try_fold(1usize, |acc, a| acc.checked_mul(a.n))
            .filter(|t| *t <= MAX_DESIGNS);
        let Some(_) = total else {
            let shown: f64 = axes.iter().map(|a| a.n as f64).product();
            return Err(MasterError::Designs(format!(
                "the grid has {shown} designs; the limit is 1e7"
            )));
        };
        let mut variables = Vec::new();
        let mut values = Vec::new();
        for axis in axes {
            let v = DesignVariable::resolve(fmu, &axis.name)?;
            let axis_values = axis.values();
            check_numbers(fmu, &v, &axis_values)?;
            variables.push(v);
            values.push(axis_values);
        }
        let identity = format!(
            "grid {}",
            axes.iter()
                .map(|a| format!("{}={:?}:{:?}:{}", a.name, a.lo, a.hi, a.n))
                .collect::<Vec<_>>()
                .join(" ")
        );
        Ok(DesignSet {
            variables,
            source: Source::Grid(values),
            identity,
        })
    }

    /// A Latin hypercube of `n` designs over the ranges, reproducible from
    /// `seed`; integer and enumeration variables are sampled and rounded.
    /// Designs are computed when asked for, so the set takes the same small
    /// memory for ten designs or ten million.
    pub fn latin_hypercube(
        fmu: &Fmu,
        n: usize,
        seed: u64,
        ranges: &[SampleRange],
    ) -> Result<DesignSet, MasterError> {
        if n == 0 || n > MAX_DESIGNS {
            return Err(MasterError::Designs(format!(
                "{n} designs: a Latin hypercube holds from 1 to 1e7"
            )));
        }
        if ranges.is_empty() {
            return Err(MasterError::Designs(
                "a Latin hypercube needs at least one range NAME=LO:HI".to_string(),
            ));
        }
        let mut variables = Vec::new();
        for r in ranges {
            let v = DesignVariable::resolve(fmu, &r.name)?;
            // The ends bound every sample: checking them checks the column.
            let ends = if v.is_whole() {
                [
                    r.lo.round().clamp(r.lo, r.hi),
                    r.hi.round().clamp(r.lo, r.hi),
                ]
            } else {
                [r.lo, r.hi]
            };
            check_numbers(fmu, &v, &ends)?;
            if v.is_whole() {
                // Every whole number in between must be accepted too.
                let info = fmu.variable(&v.name)?;
                let (lo, hi) = (ends[0] as i64, ends[1] as i64);
                for x in (lo..=hi).take(4096) {
                    typed_number(fmu, info, x as f64)?;
                }
            }
            variables.push(v);
        }
        let identity = format!(
            "lhs {n} seed {seed} {}",
            ranges
                .iter()
                .map(|r| format!("{}={:?}:{:?}", r.name, r.lo, r.hi))
                .collect::<Vec<_>>()
                .join(" ")
        );
        Ok(DesignSet {
            variables,
            source: Source::Hypercube(Hypercube {
                n,
                seed,
                ranges: ranges.iter().map(|r| (r.lo, r.hi)).collect(),
            }),
            identity,
        })
    }

    /// Designs from a CSV file: a header of variable names, one design a row.
    pub fn from_csv(fmu: &Fmu, path: &Path) -> Result<DesignSet, MasterError> {
        let bad = |reason: String| MasterError::input(path, reason);
        let bytes = crate::files::read_bounded(path, crate::files::DATA_LIMIT).map_err(bad)?;
        let identity = format!("csv {}", digest(&bytes));
        let mut reader = csv::Reader::from_reader(bytes.as_slice());
        let names: Vec<String> = reader
            .headers()
            .map_err(|e| bad(format!("malformed CSV header: {e}")))?
            .iter()
            .map(|h| h.trim().to_string())
            .collect();
        if names.is_empty() || names.iter().any(String::is_empty) {
            return Err(bad(
                "the header must name a variable in every column".to_string()
            ));
        }
        let variables: Vec<DesignVariable> = names
            .iter()
            .map(|n| DesignVariable::resolve(fmu, n))
            .collect::<Result<_, _>>()?;
        let infos: Vec<_> = names
            .iter()
            .map(|n| fmu.variable(n))
            .collect::<Result<_, _>>()?;
        let mut rows = Vec::new();
        for (line, record) in reader.records().enumerate() {
            let line = line + 2;
            let record = record.map_err(|e| bad(format!("malformed CSV: {e}")))?;
            if record.len() != names.len() {
                return Err(bad(format!(
                    "line {line}: {} values for {} columns",
                    record.len(),
                    names.len()
                )));
            }
            if rows.len() == MAX_DESIGNS {
                return Err(bad("more than 1e7 designs".to_string()));
            }
            let row = record
                .iter()
                .zip(&infos)
                .map(|(text, info)| {
                    typed_value(fmu, info, text).map_err(|e| bad(format!("line {line}: {e}")))
                })
                .collect::<Result<Vec<Value>, _>>()?;
            rows.push(row);
        }
        if rows.is_empty() {
            return Err(bad("no designs".to_string()));
        }
        Ok(DesignSet {
            variables,
            source: Source::Rows(rows),
            identity,
        })
    }

    /// Number of designs.
    pub fn len(&self) -> usize {
        match &self.source {
            Source::Grid(axes) => axes.iter().map(Vec::len).product(),
            Source::Hypercube(h) => h.n,
            Source::Rows(rows) => rows.len(),
        }
    }

    /// Whether the set is empty (it never is once made).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Design `index`, one value per variable.
    pub fn design(&self, index: usize) -> Vec<Value> {
        match &self.source {
            Source::Grid(axes) => {
                let mut rest = index;
                let mut values = vec![Value::Real(0.0); axes.len()];
                for (k, axis) in axes.iter().enumerate().rev() {
                    values[k] = self.variables[k].value(axis[rest % axis.len()]);
                    rest /= axis.len();
                }
                values
            }
            Source::Hypercube(h) => self
                .variables
                .iter()
                .enumerate()
                .map(|(k, v)| {
                    let x = h.sample(k, index);
                    let (lo, hi) = h.ranges[k];
                    v.value(if v.is_whole() {
                        x.round().clamp(lo, hi)
                    } else {
                        x
                    })
                })
                .collect(),
            Source::Rows(rows) => rows[index].clone(),
        }
    }

    /// The grid axes, when the set is a grid.
    pub fn axes(&self) -> Option<&[Vec<f64>]> {
        match &self.source {
            Source::Grid(axes) => Some(axes),
            _ => None,
        }
    }
}

/// A slice `index` of `count` (0-based) of a split into contiguous chunks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Chunk {
    /// Which chunk, 0-based.
    pub index: usize,
    /// How many chunks.
    pub count: usize,
}

impl Chunk {
    /// The whole set as one chunk.
    pub const WHOLE: Chunk = Chunk { index: 0, count: 1 };

    /// Chunk `index` of `count`, checked.
    pub fn new(index: usize, count: usize) -> Result<Chunk, MasterError> {
        if count == 0 || index >= count {
            return Err(MasterError::Designs(format!(
                "chunk {index}/{count}: expected I/N with 0 <= I < N"
            )));
        }
        Ok(Chunk { index, count })
    }

    /// Parses `I/N`.
    pub fn parse(spec: &str) -> Result<Chunk, MasterError> {
        let parse = |t: &str| t.trim().parse::<usize>().ok();
        let (i, n) = spec
            .split_once('/')
            .and_then(|(i, n)| Some((parse(i)?, parse(n)?)))
            .ok_or_else(|| {
                MasterError::Designs(format!("chunk {spec}: expected I/N with 0 <= I < N"))
            })?;
        Chunk::new(i, n)
    }

    /// The designs of this chunk among `designs`.
    pub fn range(self, designs: usize) -> Range<usize> {
        (self.index * designs / self.count)..((self.index + 1) * designs / self.count)
    }
}

impl std::fmt::Display for Chunk {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// A short hex digest (SHA-256, first 8 bytes) of `bytes`.
pub fn digest(bytes: &[u8]) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(bytes)[..8]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_axes_end_exactly_on_their_bounds() {
        let axis = GridAxis::parse("d=8e-3:20e-3:7").unwrap();
        let values = axis.values();
        // lo + (hi - lo) k/(n-1) would put the last value past 0.02.
        assert_eq!((values[0], values[6]), (8e-3, 20e-3));
        assert!(GridAxis::parse("a=0:1")
            .unwrap_err()
            .to_string()
            .contains("LO:HI:N"));
        assert!(GridAxis::parse("a=0:1:0").is_err());
    }

    #[test]
    fn the_hypercube_fills_every_stratum_once_and_repeats_with_its_seed() {
        for n in [1, 2, 3, 10, 257, 1000] {
            let h = Hypercube {
                n,
                seed: 7,
                ranges: vec![(0.0, 1.0), (2.0, 4.0)],
            };
            for k in 0..2 {
                let mut strata: Vec<usize> = (0..n).map(|i| h.stratum(k, i)).collect();
                strata.sort_unstable();
                assert_eq!(strata, (0..n).collect::<Vec<_>>(), "n {n}, variable {k}");
                // Each sample lies in its own stratum of the range.
                for i in 0..n {
                    let (lo, hi) = h.ranges[k];
                    let u = (h.sample(k, i) - lo) / (hi - lo);
                    assert_eq!((u * n as f64).floor() as usize, h.stratum(k, i));
                }
            }
            let again = Hypercube {
                seed: 7,
                ..h.clone()
            };
            assert_eq!(h.sample(1, n / 2), again.sample(1, n / 2));
        }
        // Another seed, another design; another variable, another permutation.
        let h = Hypercube {
            n: 1000,
            seed: 7,
            ranges: vec![(0.0, 1.0), (0.0, 1.0)],
        };
        let other = Hypercube {
            seed: 8,
            ..h.clone()
        };
        let differ = |a: &Hypercube, ka: usize, b: &Hypercube, kb: usize| {
            (0..1000)
                .filter(|&i| a.stratum(ka, i) != b.stratum(kb, i))
                .count()
        };
        assert!(differ(&h, 0, &other, 0) > 900);
        assert!(differ(&h, 0, &h, 1) > 900);
    }

    #[test]
    fn chunks_cover_every_design_once() {
        let mut covered = Vec::new();
        for i in 0..3 {
            covered.extend(Chunk::new(i, 3).unwrap().range(10));
        }
        assert_eq!(covered, (0..10).collect::<Vec<_>>());
        assert!(Chunk::parse("3/3").is_err());
        assert_eq!(Chunk::parse("1/4").unwrap(), Chunk { index: 1, count: 4 });
        // More chunks than designs: some chunks are legitimately empty.
        assert!(Chunk::new(0, 5).unwrap().range(2).is_empty());
    }
}
