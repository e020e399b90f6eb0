//! Bench records as the calibration reads them: a CSV of time and the three
//! sensor accelerations from a DAQ, uniformly sampled, in m/s^2 or in g
//! (declared in the header, `ax [g]`, or by the caller; never guessed).
//! Every refusal is one line naming the file, the line and the problem.

use std::path::Path;

use super::harmonics::Samples;
use crate::files::{read_text, DATA_LIMIT};
use crate::MasterError;

/// Standard gravity [m/s^2]: one g.
pub const G: f64 = 9.80665;

/// The unit of a record's accelerations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Metres per second squared.
    MetresPerSecondSquared,
    /// Standard gravities (9.80665 m/s^2).
    G,
}

impl Unit {
    /// The unit named `text` (`m/s2`, `m/s^2`, `g`).
    pub fn parse(text: &str) -> Option<Unit> {
        match text.trim() {
            "m/s2" | "m/s^2" | "m s-2" => Some(Unit::MetresPerSecondSquared),
            "g" | "G" => Some(Unit::G),
            _ => None,
        }
    }

    /// Metres per second squared per unit.
    pub fn scale(self) -> f64 {
        match self {
            Unit::MetresPerSecondSquared => 1.0,
            Unit::G => G,
        }
    }

    /// The unit's name.
    pub fn name(self) -> &'static str {
        match self {
            Unit::MetresPerSecondSquared => "m/s2",
            Unit::G => "g",
        }
    }
}

/// The column names that hold each axis.
const AXES: [[&str; 2]; 3] = [
    ["ax", "sensor.ax"],
    ["ay", "sensor.ay"],
    ["az", "sensor.az"],
];

/// A header cell `name [unit]` split in two.
fn split_header(cell: &str) -> (String, Option<String>) {
    let cell = cell.trim().trim_matches('"');
    match cell.split_once('[') {
        Some((name, rest)) => (
            name.trim().to_string(),
            Some(rest.trim_end_matches(']').trim().to_string()),
        ),
        None => (cell.to_string(), None),
    }
}

/// A record read from `path`, its samples from `window` (start and end
/// time [s], inclusive) when given, in m/s^2. `unit` is the caller's
/// declaration; the header's, when it has one, must agree.
pub fn read(
    path: &Path,
    unit: Option<Unit>,
    window: Option<(f64, f64)>,
) -> Result<Samples, MasterError> {
    let refuse = |line: usize, why: String| MasterError::input(path, format!("line {line}: {why}"));
    let text = read_text(path, DATA_LIMIT).map_err(|e| MasterError::input(path, e))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| {
        MasterError::input(path, "the file is empty: expected a header time,ax,ay,az")
    })?;
    let cells: Vec<(String, Option<String>)> = header.split(',').map(split_header).collect();
    let time = cells
        .iter()
        .position(|(n, _)| n == "time" || n == "t")
        .ok_or_else(|| {
            refuse(
                1,
                "no column 'time' (the header needs time, ax, ay, az)".to_string(),
            )
        })?;
    let mut columns = [0usize; 3];
    let mut header_unit = None;
    for (axis, names) in AXES.iter().enumerate() {
        let k = cells
            .iter()
            .position(|(n, _)| names.contains(&n.as_str()))
            .ok_or_else(|| {
                refuse(
                    1,
                    format!(
                        "no column '{}' (the header needs time, ax, ay, az)",
                        names[0]
                    ),
                )
            })?;
        columns[axis] = k;
        if let Some(text) = &cells[k].1 {
            let declared = Unit::parse(text).ok_or_else(|| {
                refuse(
                    1,
                    format!(
                        "unit '{text}' of column '{}' is neither m/s2 nor g",
                        cells[k].0
                    ),
                )
            })?;
            if header_unit.is_some_and(|u| u != declared) {
                return Err(refuse(1, "the axes are in different units".to_string()));
            }
            header_unit = Some(declared);
        }
    }
    let unit = match (unit, header_unit) {
        (Some(a), Some(b)) if a != b => {
            return Err(refuse(
                1,
                format!("the header declares {} but the unit given is {}", b.name(), a.name()),
            ))
        }
        (Some(u), _) | (None, Some(u)) => u,
        (None, None) => {
            return Err(refuse(
                1,
                "the accelerations' unit is not declared: write it in the header (ax [m/s2] or ax [g]) or give it"
                    .to_string(),
            ))
        }
    };
    let width = cells.len();
    let mut times = Vec::new();
    let mut line_of = Vec::new();
    let mut axes: [Vec<f64>; 3] = Default::default();
    let mut numbers = Vec::with_capacity(width);
    for (index, line) in lines {
        let number = index + 1;
        numbers.clear();
        for (k, field) in line.split(',').enumerate() {
            let field = field.trim();
            if field.is_empty() {
                return Err(refuse(
                    number,
                    format!("field {} ({}) is empty", k + 1, column_name(&cells, k)),
                ));
            }
            let value: f64 = field.parse().map_err(|_| {
                refuse(
                    number,
                    format!(
                        "field {} ({}) is not a number: '{field}'",
                        k + 1,
                        column_name(&cells, k)
                    ),
                )
            })?;
            if !value.is_finite() {
                return Err(refuse(
                    number,
                    format!("field {} ({}) is {value}", k + 1, column_name(&cells, k)),
                ));
            }
            numbers.push(value);
        }
        if numbers.len() != width {
            return Err(refuse(
                number,
                format!("{} fields, but the header has {width}", numbers.len()),
            ));
        }
        let t = numbers[time];
        if let Some(previous) = times.last() {
            if t <= *previous {
                return Err(refuse(
                    number,
                    format!("time {t} s is not after the previous {previous} s"),
                ));
            }
        }
        if window.is_some_and(|(a, b)| t < a || t > b) {
            continue;
        }
        times.push(t);
        line_of.push(number);
        for (axis, column) in axes.iter_mut().zip(columns) {
            axis.push(numbers[column] * unit.scale());
        }
    }
    if times.len() < 2 {
        return Err(MasterError::input(
            path,
            "fewer than two samples (in the window)",
        ));
    }
    // Uniform: every time within a hundredth of a period of t0 + k dt.
    let n = times.len();
    let dt = (times[n - 1] - times[0]) / (n - 1) as f64;
    if let Some(k) = (0..n).find(|k| (times[*k] - (times[0] + *k as f64 * dt)).abs() > 0.01 * dt) {
        return Err(refuse(
            line_of[k],
            format!(
                "the sampling is not uniform: time {} s is off the {dt} s grid from {} s",
                times[k], times[0]
            ),
        ));
    }
    Ok(Samples {
        rate: 1.0 / dt,
        axes,
    })
}

fn column_name(cells: &[(String, Option<String>)], k: usize) -> &str {
    cells
        .get(k)
        .map_or("beyond the header", |(n, _)| n.as_str())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> std::path::PathBuf {
        let dir = tempfile::tempdir().unwrap().keep();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    fn refusal(text: &str, unit: Option<Unit>) -> String {
        read(&write("r.csv", text), unit, None)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn each_bad_record_is_refused_with_its_line_and_problem() {
        let good = "time,ax [g],ay [g],az [g]\n0,0,0,0\n0.001,1,2,3\n0.002,1,2,3\n";
        assert!(read(&write("r.csv", good), None, None).is_ok());
        let cases = [
            ("time,ax,ay\n0,1,2\n", None, "line 1: no column 'az'"),
            ("time,ax,ay,az\n0,1,2,3\n", None, "unit is not declared"),
            (
                "time,ax [g],ay [g],az [g]\n0,1,2,3\n",
                Some(Unit::MetresPerSecondSquared),
                "declares g but the unit given is m/s2",
            ),
            (
                "time,ax,ay,az\n0,1,2,3\n0.001,,2,3\n",
                Some(Unit::G),
                "line 3: field 2 (ax) is empty",
            ),
            (
                "time,ax,ay,az\n0,1,2,3\n0.001,NaN,2,3\n",
                Some(Unit::G),
                "line 3: field 2 (ax) is NaN",
            ),
            (
                "time,ax,ay,az\n0,1,2,3\n0.001,x,2,3\n",
                Some(Unit::G),
                "is not a number: 'x'",
            ),
            (
                "time,ax,ay,az\n0,1,2,3\n0.002,1,2,3\n0.001,1,2,3\n",
                Some(Unit::G),
                "line 4: time 0.001 s is not after the previous 0.002 s",
            ),
            (
                "time,ax,ay,az\n0,1,2,3\n0.001,1,2,3\n0.0025,1,2,3\n0.003,1,2,3\n",
                Some(Unit::G),
                "line 4: the sampling is not uniform",
            ),
        ];
        for (text, unit, expected) in cases {
            let message = refusal(text, unit);
            assert!(message.contains(expected), "{expected}: {message}");
            assert!(message.contains("r.csv"), "{message}");
            assert!(!message.contains('\n'), "{message}");
        }
    }

    #[test]
    fn a_record_in_g_reads_as_the_same_in_metres_per_second_squared() {
        let g = read(
            &write("g.csv", "time,ax [g],ay [g],az [g]\n0,1,0,0\n0.5,0,1,0\n"),
            None,
            None,
        )
        .unwrap();
        let si = read(
            &write("s.csv", "time,ax,ay,az\n0,9.80665,0,0\n0.5,0,9.80665,0\n"),
            Some(Unit::MetresPerSecondSquared),
            None,
        )
        .unwrap();
        assert_eq!(g, si);
        assert_eq!(g.rate, 2.0);
    }
}
