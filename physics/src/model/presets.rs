//! Named parameter sets, kept as TOML data embedded in the crate and readable
//! from files, so that a user can read, copy and override them.
//!
//! A preset file has an optional `base = "NAME"` and a `[parameters]` table of
//! structured names to numbers, booleans or enumeration item names. Without a
//! base, every parameter must be given.

use crate::model::error::ModelError;
use crate::model::params::{parse_value, Kind, Param, Parameters};

/// The presets shipped with the crate, as `(name, TOML text)`.
pub const BUILT_IN: &[(&str, &str)] = &[
    ("paper", include_str!("presets/paper.toml")),
    ("paper-design", include_str!("presets/paper-design.toml")),
];

/// The `paper` preset (docs/model.md §10).
pub fn paper() -> Parameters {
    // The embedded preset is covered by tests; failing to read it is a build defect.
    match load("paper") {
        Ok(p) => p,
        Err(e) => panic!("built-in preset 'paper' is invalid: {e}"),
    }
}

impl Default for Parameters {
    /// The `paper` preset.
    fn default() -> Self {
        paper()
    }
}

/// The TOML text of a built-in preset.
pub fn text(name: &str) -> Option<&'static str> {
    BUILT_IN.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// A TOML syntax error as one line: where it is and what is wrong.
fn syntax_error(source: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim().replace('\n', "; ");
    match e.span() {
        Some(span) => {
            let before = &source[..span.start.min(source.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |k| k + 1) + 1;
            format!("line {line} column {column}: {message}")
        }
        None => message,
    }
}

/// Largest preset file read [bytes].
pub const FILE_LIMIT: u64 = 1 << 20;

/// A reader of preset files: the text of the file at a path, or why not.
pub type FileReader<'a> = &'a dyn Fn(&std::path::Path) -> Result<String, String>;

/// Loads a built-in preset by name, or a preset TOML file by path (a
/// regular file of at most [`FILE_LIMIT`] bytes).
pub fn load(name_or_path: &str) -> Result<Parameters, ModelError> {
    load_with(name_or_path, &read_regular)
}

/// [`load`] with the preset files (the preset and its bases) read by `read`.
pub fn load_with(name_or_path: &str, read: FileReader<'_>) -> Result<Parameters, ModelError> {
    load_depth(name_or_path, 0, read)
}

/// The text of `path` when it is a regular file of at most [`FILE_LIMIT`] bytes.
fn read_regular(path: &std::path::Path) -> Result<String, String> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".to_string());
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(FILE_LIMIT + 1).read_to_string(&mut text))
        .map_err(|e| e.to_string())?;
    if text.len() as u64 > FILE_LIMIT {
        return Err(format!("larger than the limit of {FILE_LIMIT} bytes"));
    }
    Ok(text)
}

fn load_depth(
    name_or_path: &str,
    depth: usize,
    read: FileReader<'_>,
) -> Result<Parameters, ModelError> {
    let error = |reason: String| ModelError::Preset {
        preset: name_or_path.to_string(),
        reason,
    };
    if depth > 8 {
        return Err(error("base presets nest more than 8 deep".to_string()));
    }
    let owned;
    let source = match text(name_or_path) {
        Some(t) => t,
        None => {
            owned = read(std::path::Path::new(name_or_path)).map_err(|e| {
                let names: Vec<&str> = BUILT_IN.iter().map(|(n, _)| *n).collect();
                error(format!(
                    "not a built-in preset ({}) and not a readable file: {e}",
                    names.join(", ")
                ))
            })?;
            &owned
        }
    };
    let document: toml::Table =
        toml::from_str(source).map_err(|e| error(syntax_error(source, &e)))?;
    for key in document.keys() {
        if key != "base" && key != "parameters" {
            return Err(error(format!(
                "unknown key '{key}': a preset has 'base' and [parameters]"
            )));
        }
    }
    let mut params = match document.get("base") {
        Some(toml::Value::String(base)) => load_depth(base, depth + 1, read)?,
        Some(other) => return Err(error(format!("base = {other} must be a preset name"))),
        None => Parameters::unfilled(),
    };
    let mut given = [false; Param::COUNT];
    let table = match document.get("parameters") {
        Some(toml::Value::Table(t)) => t.clone(),
        Some(_) => return Err(error("[parameters] must be a table".to_string())),
        None => toml::Table::new(),
    };
    for (name, value) in &table {
        let param: Param = name.parse().map_err(|e: ModelError| error(e.to_string()))?;
        let text = match value {
            toml::Value::String(s) => s.clone(),
            toml::Value::Integer(i) => i.to_string(),
            toml::Value::Float(f) => f.to_string(),
            toml::Value::Boolean(b) => b.to_string(),
            other => return Err(error(format!("{name} = {other} is not a number or a name"))),
        };
        let value = parse_value(param, &text).map_err(|e| error(e.to_string()))?;
        params.set(param, value).map_err(|e| error(e.to_string()))?;
        given[param as usize] = true;
    }
    if !document.contains_key("base") {
        let missing: Vec<&str> = Param::ALL
            .iter()
            .filter(|p| !given[**p as usize])
            .map(|p| p.name())
            .collect();
        if !missing.is_empty() {
            return Err(error(format!(
                "without a base preset every parameter is needed; missing: {}",
                missing.join(", ")
            )));
        }
    }
    Ok(params)
}

/// A preset file that reproduces `params` (every parameter, no base).
pub fn to_toml(params: &Parameters, comment: &str) -> String {
    let mut out = format!("# {comment}\n\n[parameters]\n");
    for param in Param::ALL {
        let value = match param.spec().kind {
            Kind::Enumeration(_) => format!("\"{}\"", params.display(*param)),
            Kind::Boolean => params.display(*param),
            Kind::Integer => format!("{}", params.integer(*param)),
            Kind::Real => format!("{:?}", params[*param]),
        };
        out.push_str(&format!("\"{}\" = {value}\n", param.name()));
    }
    out
}
