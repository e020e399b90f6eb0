//! Design sets for sweeps: Cartesian grids, Latin hypercubes, CSV files.
//! A design is a list of `NAME=VALUE` texts, checked against the FMU.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Designs in a fixed order, with the names of the varied variables.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignSet {
    /// Varied variable names, in column order.
    pub names: Vec<String>,
    /// One row of value texts per design.
    pub rows: Vec<Vec<String>>,
    /// The grid axes, when the set is a grid: values per name.
    pub axes: Option<Vec<Vec<f64>>>,
}

fn number(text: &str, what: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("{what}: '{text}' is not a finite number"))
}

/// Formats a value; whole numbers without a fraction so integers and
/// enumerations read back.
fn text_of(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{}", x as i64)
    } else {
        x.to_string()
    }
}

/// `NAME=LO:HI:N`: N values from LO to HI inclusive.
pub fn grid_axis(item: &str) -> Result<(String, Vec<f64>), String> {
    let what = format!("--grid {item}");
    let (name, spec) = item
        .split_once('=')
        .ok_or_else(|| format!("{what}: expected NAME=LO:HI:N"))?;
    let parts: Vec<&str> = spec.split(':').collect();
    let [lo, hi, n] = parts.as_slice() else {
        return Err(format!("{what}: expected NAME=LO:HI:N"));
    };
    let (lo, hi) = (number(lo, &what)?, number(hi, &what)?);
    let n: usize = n
        .trim()
        .parse()
        .ok()
        .filter(|n| *n >= 1 && *n <= 100_000)
        .ok_or_else(|| format!("{what}: N = '{n}' must be a whole number from 1 to 100000"))?;
    let values = if n == 1 {
        vec![lo]
    } else {
        // lo (1 - t) + hi t hits both ends exactly, so no value leaves the bounds.
        (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                lo * (1.0 - t) + hi * t
            })
            .collect()
    };
    Ok((name.trim().to_string(), values))
}

/// The Cartesian product of the axes, the first axis varying slowest.
pub fn grid(items: &[String]) -> Result<DesignSet, String> {
    let axes: Vec<(String, Vec<f64>)> = items
        .iter()
        .map(|i| grid_axis(i))
        .collect::<Result<_, _>>()?;
    let total: usize = axes.iter().map(|(_, v)| v.len()).product();
    if total > 10_000_000 {
        return Err(format!("the grid has {total} designs; the limit is 1e7"));
    }
    let mut rows = Vec::with_capacity(total);
    for index in 0..total {
        let mut rest = index;
        let mut row = vec![String::new(); axes.len()];
        for (k, (_, values)) in axes.iter().enumerate().rev() {
            row[k] = text_of(values[rest % values.len()]);
            rest /= values.len();
        }
        rows.push(row);
    }
    Ok(DesignSet {
        names: axes.iter().map(|(n, _)| n.clone()).collect(),
        rows,
        axes: Some(axes.into_iter().map(|(_, v)| v).collect()),
    })
}

/// `NAME=LO:HI`.
fn range(item: &str) -> Result<(String, f64, f64), String> {
    let what = format!("--range {item}");
    let (name, spec) = item
        .split_once('=')
        .ok_or_else(|| format!("{what}: expected NAME=LO:HI"))?;
    let (lo, hi) = spec
        .split_once(':')
        .ok_or_else(|| format!("{what}: expected NAME=LO:HI"))?;
    let (lo, hi) = (number(lo, &what)?, number(hi, &what)?);
    if hi < lo {
        return Err(format!("{what}: HI must not be below LO"));
    }
    Ok((name.trim().to_string(), lo, hi))
}

/// A Latin hypercube of `n` designs over the ranges, reproducible from `seed`.
/// A range of an integer variable is sampled and rounded.
pub fn latin_hypercube(
    n: usize,
    seed: u64,
    ranges: &[String],
    integer: impl Fn(&str) -> bool,
) -> Result<DesignSet, String> {
    if n == 0 || n > 10_000_000 {
        return Err(format!(
            "--lhs {n}: the number of designs must be from 1 to 1e7"
        ));
    }
    if ranges.is_empty() {
        return Err("--lhs needs at least one --range NAME=LO:HI".to_string());
    }
    let ranges: Vec<(String, f64, f64)> =
        ranges.iter().map(|r| range(r)).collect::<Result<_, _>>()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut columns = Vec::with_capacity(ranges.len());
    for (name, lo, hi) in &ranges {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        let column: Vec<String> = strata
            .iter()
            .map(|&k| {
                let u = (k as f64 + rng.random::<f64>()) / n as f64;
                let x = lo + (hi - lo) * u;
                if integer(name) {
                    text_of(x.round().clamp(*lo, *hi))
                } else {
                    x.to_string()
                }
            })
            .collect();
        columns.push(column);
    }
    let rows = (0..n)
        .map(|i| columns.iter().map(|c| c[i].clone()).collect())
        .collect();
    Ok(DesignSet {
        names: ranges.into_iter().map(|(n, _, _)| n).collect(),
        rows,
        axes: None,
    })
}

/// Designs from a CSV file: a header of variable names, one design a row.
pub fn from_csv(path: &str) -> Result<DesignSet, String> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| format!("--designs {path}: {e}"))?;
    let names: Vec<String> = reader
        .headers()
        .map_err(|e| format!("{path}: malformed CSV header: {e}"))?
        .iter()
        .map(|h| h.trim().to_string())
        .collect();
    if names.is_empty() || names.iter().any(String::is_empty) {
        return Err(format!(
            "{path}: the header must name a variable in every column"
        ));
    }
    let mut rows = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| format!("{path}: malformed CSV: {e}"))?;
        if record.len() != names.len() {
            return Err(format!(
                "{path} line {}: {} values for {} columns",
                line + 2,
                record.len(),
                names.len()
            ));
        }
        rows.push(record.iter().map(|c| c.trim().to_string()).collect());
    }
    if rows.is_empty() {
        return Err(format!("{path}: no designs"));
    }
    Ok(DesignSet {
        names,
        rows,
        axes: None,
    })
}

/// `I/N`: the contiguous slice I (0-based) of N of `count` designs.
pub fn chunk(spec: &str, count: usize) -> Result<(usize, usize, std::ops::Range<usize>), String> {
    let parse = |t: &str| t.trim().parse::<usize>().ok();
    let (i, n) = spec
        .split_once('/')
        .and_then(|(i, n)| Some((parse(i)?, parse(n)?)))
        .filter(|(i, n)| *n >= 1 && i < n)
        .ok_or_else(|| format!("--chunk {spec}: expected I/N with 0 <= I < N"))?;
    Ok((i, n, (i * count / n)..((i + 1) * count / n)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_the_cartesian_product_first_axis_slowest() {
        let set = grid(&["a=0:1:2".to_string(), "b=1:3:3".to_string()]).unwrap();
        assert_eq!(
            set.rows,
            [
                ["0", "1"],
                ["0", "2"],
                ["0", "3"],
                ["1", "1"],
                ["1", "2"],
                ["1", "3"]
            ]
        );
        assert!(grid(&["a=0:1".to_string()])
            .unwrap_err()
            .contains("LO:HI:N"));
        // The ends are the bounds exactly, even where lo + (hi - lo) rounds past hi.
        let (_, values) = grid_axis("d=8e-3:20e-3:7").unwrap();
        assert_eq!((values[0], values[6]), (8e-3, 20e-3));
    }

    #[test]
    fn latin_hypercube_fills_every_stratum_and_repeats_with_the_seed() {
        let set = latin_hypercube(10, 7, &["x=0:1".to_string()], |_| false).unwrap();
        let mut strata: Vec<usize> = set
            .rows
            .iter()
            .map(|r| (r[0].parse::<f64>().unwrap() * 10.0) as usize)
            .collect();
        strata.sort_unstable();
        assert_eq!(strata, (0..10).collect::<Vec<_>>());
        assert_eq!(
            set,
            latin_hypercube(10, 7, &["x=0:1".to_string()], |_| false).unwrap()
        );
        assert_ne!(
            set,
            latin_hypercube(10, 8, &["x=0:1".to_string()], |_| false).unwrap()
        );
    }

    #[test]
    fn chunks_cover_every_design_once() {
        let mut covered = Vec::new();
        for i in 0..3 {
            covered.extend(chunk(&format!("{i}/3"), 10).unwrap().2);
        }
        assert_eq!(covered, (0..10).collect::<Vec<_>>());
        assert!(chunk("3/3", 10).is_err());
    }
}
