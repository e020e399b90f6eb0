//! Parameter sets from the command line: a preset, then `--set NAME=VALUE`.

use compressor_physics::model::{presets, ModelError, Param, Parameters};
use suspension_master::files::read_text;

/// Options shared by every command that takes a parameter set.
#[derive(clap::Args, Debug, Clone)]
pub struct ParameterArgs {
    /// Built-in preset (`paper`, `paper-design`) or a preset TOML file.
    #[arg(long, default_value = "paper", value_name = "NAME|FILE")]
    pub preset: String,
    /// Override one parameter, e.g. `--set spring.d=1.8e-3` or
    /// `--set spring.material=chromeSilicon` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub sets: Vec<String>,
}

impl ParameterArgs {
    /// The preset file, when the preset is one (not a built-in name).
    pub fn preset_file(&self) -> Option<&std::path::Path> {
        let path = std::path::Path::new(&self.preset);
        path.exists().then_some(path)
    }

    /// The preset with the overrides applied. An override of a parameter that
    /// the chosen modes ignore is refused, so that no given value is lost.
    pub fn parameters(&self) -> Result<Parameters, String> {
        let read = |path: &std::path::Path| read_text(path, presets::FILE_LIMIT);
        let mut params = presets::load_with(&self.preset, &read).map_err(|e| e.to_string())?;
        let mut given = Vec::new();
        for item in &self.sets {
            let (name, value) = item
                .split_once('=')
                .ok_or_else(|| format!("--set {item}: expected NAME=VALUE"))?;
            let param: Param = name.trim().parse().map_err(|e: ModelError| e.to_string())?;
            params.set_text(param, value).map_err(|e| e.to_string())?;
            given.push(param);
        }
        let unused = params.unused();
        if let Some(param) = given.iter().find(|p| unused.contains(p)) {
            return Err(format!(
                "--set {}: not used with mount.arrangement = {}, spring.mode = {}, damping.model = {}, excitation.type = {}",
                param.name(),
                params.display(Param::MountArrangement),
                params.display(Param::SpringMode),
                params.display(Param::DampingModel),
                params.display(Param::ExcitationType),
            ));
        }
        Ok(params)
    }
}
