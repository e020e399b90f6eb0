//! Reads an SSP 1.0 parameter set (`.ssv`): named values, each typed.

use crate::files::xml::Document;
use quick_xml::events::Event;

use crate::importer::description::{attributes, get};

/// One value of a parameter set.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValue {
    /// `ssv:Real`, with its unit if given.
    Real(f64, Option<String>),
    /// `ssv:Integer`.
    Integer(i32),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:Enumeration` (the item's name).
    Enumeration(String),
    /// `ssv:String`.
    String(String),
}

/// A parameter set: `(name, value)` in file order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParameterSet {
    /// The set's name.
    pub name: String,
    /// Its values.
    pub parameters: Vec<(String, ParameterValue)>,
}

impl ParameterSet {
    /// Reads an `.ssv` document.
    pub fn parse(xml: &str) -> Result<ParameterSet, String> {
        let mut document = Document::new(xml, "the .ssv");
        let mut set = ParameterSet::default();
        let mut current: Option<String> = None;
        let mut seen_root = false;
        loop {
            let event = document.next_event()?;
            let e = match &event {
                Event::Start(e) | Event::Empty(e) => e.clone(),
                Event::End(e) if e.local_name().as_ref() == b"Parameter" => {
                    current = None;
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attrs = attributes(&e)?;
            let attr = |key: &str| -> Result<Option<String>, String> { Ok(get(&attrs, key)) };
            match e.local_name().as_ref() {
                b"ParameterSet" => {
                    seen_root = true;
                    set.name = attr("name")?.unwrap_or_default();
                }
                b"Parameter" => {
                    current = Some(attr("name")?.ok_or("an ssv:Parameter has no name attribute")?);
                }
                kind @ (b"Real" | b"Integer" | b"Boolean" | b"Enumeration" | b"String") => {
                    let Some(name) = current.clone() else {
                        continue;
                    };
                    let text = attr("value")?
                        .ok_or_else(|| format!("parameter '{name}' has no value attribute"))?;
                    let bad = |what: &str| format!("parameter '{name}' = '{text}' is not {what}");
                    let value = match kind {
                        b"Real" => ParameterValue::Real(
                            text.trim().parse().map_err(|_| bad("a number"))?,
                            attr("unit")?,
                        ),
                        b"Integer" => ParameterValue::Integer(
                            text.trim().parse().map_err(|_| bad("an integer"))?,
                        ),
                        b"Boolean" => ParameterValue::Boolean(match text.trim() {
                            "true" | "1" => true,
                            "false" | "0" => false,
                            _ => return Err(bad("true or false")),
                        }),
                        b"Enumeration" => ParameterValue::Enumeration(text),
                        _ => ParameterValue::String(text),
                    };
                    set.parameters.push((name, value));
                }
                _ => {}
            }
        }
        if !seen_root {
            return Err("the .ssv has no ssv:ParameterSet element".to_string());
        }
        Ok(set)
    }
}
