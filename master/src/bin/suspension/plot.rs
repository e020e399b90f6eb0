//! Plots with `plotters`, as SVG or PNG by the file's extension. Text uses
//! DejaVu Sans from the system (Debian's fonts-dejavu-core, which
//! `scripts/setup` installs).

use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

const FONT_PATHS: [&str; 2] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

fn register_font() -> Result<(), String> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let bytes = FONT_PATHS
            .iter()
            .find_map(|p| std::fs::read(p).ok())
            .ok_or_else(|| {
                "plotting needs DejaVu Sans (apt-get install fonts-dejavu-core)".to_string()
            })?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| "the DejaVu Sans font file is unreadable".to_string())
    })
    .clone()
}

/// One curve: a label and its points.
pub struct Curve<'a> {
    /// Legend text.
    pub label: String,
    /// x values.
    pub x: &'a [f64],
    /// y values.
    pub y: &'a [f64],
}

/// Text placed at a point (for example a labelled peak).
pub struct Note {
    /// Where.
    pub x: f64,
    /// Where.
    pub y: f64,
    /// What.
    pub text: String,
}

/// A line chart.
pub struct Chart<'a> {
    /// Title above the chart.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve<'a>>,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Labelled points.
    pub notes: Vec<Note>,
}

/// One panel per recorded column of `series` over time (at most 12), each
/// labelled with its name and the unit `unit` gives it (empty: none).
pub fn time_panels<'a>(
    series: &'a suspension_master::Series,
    unit: impl Fn(&str) -> String,
) -> Vec<Chart<'a>> {
    series
        .names
        .iter()
        .zip(&series.columns)
        .take(12)
        .map(|(n, c)| {
            let unit = unit(n);
            Chart {
                title: n.clone(),
                x_label: "time [s]".to_string(),
                y_label: if unit.is_empty() {
                    n.clone()
                } else {
                    format!("{n} [{unit}]")
                },
                curves: vec![Curve {
                    label: n.clone(),
                    x: &series.time,
                    y: c,
                }],
                log_y: false,
                notes: Vec::new(),
            }
        })
        .collect()
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        return (lo - 0.5, hi + 0.5);
    }
    (lo, hi)
}

/// Draws into the file at `path` (`.svg` or `.png`).
fn with_backend(
    path: &Path,
    size: (u32, u32),
    draw: impl Fn(DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
    draw_png: impl Fn(DrawingArea<BitMapBackend, Shift>) -> Result<(), String>,
) -> Result<(), String> {
    register_font()?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => draw(SVGBackend::new(path, size).into_drawing_area()),
        Some("png") => draw_png(BitMapBackend::new(path, size).into_drawing_area()),
        _ => Err(format!(
            "{}: a plot is written as .svg or .png",
            path.display()
        )),
    }
}

fn draw_charts<DB: DrawingBackend>(
    area: DrawingArea<DB, Shift>,
    charts: &[Chart],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("cannot draw the plot: {e}");
    area.fill(&WHITE).map_err(e)?;
    for (panel, chart) in area
        .split_evenly((charts.len().max(1), 1))
        .into_iter()
        .zip(charts)
    {
        draw_chart(&panel, chart)?;
    }
    area.present().map_err(e)
}

/// The curves, notes and legend of `chart`; on a log axis (`floor` set) only
/// positive values are drawn and notes are held above the floor.
fn draw_curves<'a, DB, Y>(
    ctx: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y>>,
    chart: &Chart,
    floor: Option<f64>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    DB: DrawingBackend + 'a,
    Y: Ranged<ValueType = f64>,
{
    let palette = [&BLUE, &RED, &GREEN, &MAGENTA, &CYAN, &BLACK];
    let lift = |y: f64| floor.map_or(y, |lo| y.max(lo));
    for (k, c) in chart.curves.iter().enumerate() {
        let color = palette[k % palette.len()];
        let points =
            c.x.iter()
                .zip(c.y)
                .filter(|(_, y)| floor.is_none() || **y > 0.0);
        ctx.draw_series(LineSeries::new(points.map(|(x, y)| (*x, lift(*y))), color))?
            .label(c.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    for n in &chart.notes {
        ctx.draw_series(std::iter::once(Text::new(
            n.text.clone(),
            (n.x, lift(n.y)),
            ("sans-serif", 13),
        )))?;
    }
    ctx.configure_series_labels()
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
}

fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("cannot draw the plot: {e}");
    let (x0, x1) = bounds(chart.curves.iter().flat_map(|c| c.x.iter().copied()));
    let ys = chart.curves.iter().flat_map(|c| c.y.iter().copied());
    if chart.log_y {
        let positive: Vec<f64> = ys.filter(|v| *v > 0.0).collect();
        let (lo, hi) = bounds(positive.iter().copied());
        let lo = lo.max(hi * 1e-16);
        let mut ctx = ChartBuilder::on(area)
            .caption(&chart.title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (lo..hi * 2.0).log_scale())
            .map_err(e)?;
        ctx.configure_mesh()
            .x_desc(&chart.x_label)
            .y_desc(&chart.y_label)
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(e)?;
        draw_curves(&mut ctx, chart, Some(lo)).map_err(e)?;
    } else {
        let (lo, hi) = bounds(ys);
        let pad = 0.05 * (hi - lo);
        let mut ctx = ChartBuilder::on(area)
            .caption(&chart.title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (lo - pad)..(hi + pad))
            .map_err(e)?;
        // Small or large magnitudes read better in scientific notation.
        let magnitude = lo.abs().max(hi.abs());
        let scientific = !(1e-2..1e5).contains(&magnitude);
        ctx.configure_mesh()
            .x_desc(&chart.x_label)
            .y_desc(&chart.y_label)
            .y_label_formatter(&|v| {
                if scientific {
                    format!("{v:.2e}")
                } else {
                    format!("{v:.3}")
                }
            })
            .draw()
            .map_err(e)?;
        draw_curves(&mut ctx, chart, None).map_err(e)?;
    }
    Ok(())
}

/// Writes charts stacked one above the other, each with its own axes.
pub fn charts(path: &Path, charts: &[Chart]) -> Result<(), String> {
    let height = 220 * charts.len().clamp(1, 12) as u32 + 160;
    with_backend(
        path,
        (1000, height),
        |a| draw_charts(a, charts),
        |a| draw_charts(a, charts),
    )
}

/// A heat map of `z[i][j]` over `x[j]`, `y[i]`.
pub struct HeatMap<'a> {
    /// Title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// x grid values.
    pub x: &'a [f64],
    /// y grid values.
    pub y: &'a [f64],
    /// Values by row (y) and column (x).
    pub z: Vec<Vec<f64>>,
}

fn draw_heat<DB: DrawingBackend>(area: DrawingArea<DB, Shift>, map: &HeatMap) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("cannot draw the plot: {e}");
    area.fill(&WHITE).map_err(e)?;
    let (nx, ny) = (map.x.len(), map.y.len());
    let (zlo, zhi) = bounds(map.z.iter().flatten().copied());
    let mut ctx = ChartBuilder::on(&area)
        .caption(
            format!("{} (min {zlo:.4}, max {zhi:.4})", map.title),
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0..nx, 0..ny)
        .map_err(e)?;
    let xs = map.x.to_vec();
    let ys = map.y.to_vec();
    ctx.configure_mesh()
        .disable_mesh()
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .x_label_formatter(&|i| xs.get(*i).map_or(String::new(), |v| format!("{v:.4}")))
        .y_label_formatter(&|i| ys.get(*i).map_or(String::new(), |v| format!("{v:.4}")))
        .draw()
        .map_err(e)?;
    ctx.draw_series((0..ny).flat_map(|i| {
        let row = &map.z[i];
        (0..nx).map(move |j| {
            let t = if zhi > zlo {
                (row[j] - zlo) / (zhi - zlo)
            } else {
                0.5
            };
            let color = ViridisRGB::get_color(t);
            Rectangle::new([(j, i), (j + 1, i + 1)], color.filled())
        })
    }))
    .map_err(e)?;
    area.present().map_err(e)
}

/// Writes a heat map.
pub fn heat_map(path: &Path, map: &HeatMap) -> Result<(), String> {
    with_backend(
        path,
        (900, 700),
        |a| draw_heat(a, map),
        |a| draw_heat(a, map),
    )
}
