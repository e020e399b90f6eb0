//! `suspension modes`: natural frequencies and mode labels for a parameter set.

use compressor_physics::model::{modes, Compressor, Coupled, Param, Parameters};
use serde::Serialize;

use crate::settings::ParameterArgs;

/// Which system `report` and `modes` describe.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum System {
    /// The compressor on its springs, the shell rigid ground (6 DoF).
    Compressor,
    /// The compressor in its shell on grommets (12 DoF, docs/model.md §11.4).
    Coupled,
}

impl System {
    /// The parameter set of `args`; a `--set` of a shell parameter is refused
    /// for the compressor alone, whose shell is rigid ground, so that no given
    /// value is lost.
    pub fn parameters(self, args: &ParameterArgs) -> crate::CliResult<Parameters> {
        let params = args.parameters()?;
        let shell_override = args
            .sets
            .iter()
            .filter_map(|item| item.split_once('='))
            .map(|(name, _)| name.trim())
            .find(|name| name.parse::<Param>().is_ok_and(Param::is_shell));
        if let (System::Compressor, Some(name)) = (self, shell_override) {
            return Err(format!(
                "--set {name}: not used with --system compressor (the shell is rigid ground); \
                 use --system coupled"
            )
            .into());
        }
        Ok(params)
    }
}

/// Options of `suspension modes`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    params: ParameterArgs,
    /// The compressor alone (rigid shell) or the compressor in its shell on grommets.
    #[arg(long, value_enum, default_value_t = System::Compressor)]
    system: System,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Row {
    frequency_hz: f64,
    label: &'static str,
    energy_share: [f64; 6],
}

#[derive(Serialize)]
struct CoupledRow {
    frequency_hz: f64,
    label: &'static str,
    compressor_share: f64,
    shell_share: f64,
    energy_share: [f64; 12],
}

/// Runs `suspension modes`.
pub fn run(args: &Args) -> crate::CliResult<()> {
    let params = args.system.parameters(&args.params)?;
    if args.system == System::Coupled {
        let coupled = Coupled::new(&params).map_err(|e| e.to_string())?;
        return run_coupled(&coupled, args.json);
    }
    let model = Compressor::new(&params).map_err(|e| e.to_string())?;
    let found = modes(&model);
    if args.json {
        let rows: Vec<Row> = found
            .iter()
            .map(|m| Row {
                frequency_hz: m.frequency,
                label: m.label,
                energy_share: m.energy_share,
            })
            .collect();
        return print_json(&rows);
    }
    println!("  f [Hz]  dominant   kinetic-energy share by coordinate");
    println!("                     X     Y     Z     phi   theta psi");
    for m in &found {
        let shares: Vec<String> = m.energy_share.iter().map(|s| format!("{s:5.3}")).collect();
        println!("{:8.3}  {:<8}  {}", m.frequency, m.label, shares.join(" "));
    }
    Ok(())
}

/// The twelve coupled modes, labelled by body and direction.
fn run_coupled(coupled: &Coupled, json: bool) -> crate::CliResult<()> {
    let found = modes(coupled);
    if json {
        let rows: Vec<CoupledRow> = found
            .iter()
            .map(|m| CoupledRow {
                frequency_hz: m.frequency,
                label: m.label,
                compressor_share: m.share_of(0..6),
                shell_share: m.share_of(6..12),
                energy_share: m.energy_share,
            })
            .collect();
        return print_json(&rows);
    }
    print!("{}", coupled_table(&found));
    Ok(())
}

/// Prints `rows` as pretty JSON.
fn print_json(rows: &impl Serialize) -> crate::CliResult<()> {
    println!(
        "{}",
        serde_json::to_string_pretty(rows).map_err(|e| e.to_string())?
    );
    Ok(())
}

/// The coupled modes as a table: frequency, dominant coordinate, the
/// kinetic-energy share of each body and of each direction of each body.
pub fn coupled_table(found: &[compressor_physics::model::Mode<12>]) -> String {
    let mut out = String::from(
        "  f [Hz]  dominant          body share         kinetic-energy share by coordinate\n\
         \x20                           compr. shell    X     Y     Z     phi   theta psi   (compressor | shell)\n",
    );
    for m in found {
        let shares: Vec<String> = m.energy_share.iter().map(|s| format!("{s:5.3}")).collect();
        out += &format!(
            "{:8.3}  {:<16}  {:5.3}  {:5.3}   {} | {}\n",
            m.frequency,
            m.label,
            m.share_of(0..6),
            m.share_of(6..12),
            shares[..6].join(" "),
            shares[6..].join(" ")
        );
    }
    out
}
