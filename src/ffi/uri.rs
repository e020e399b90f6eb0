//! The resource-location URI that importers pass to `fmi2Instantiate`.
//!
//! Importers write it in several forms: `file:/path`, `file:///path`,
//! `file://localhost/path`, percent-encoded, with or without a trailing slash.
//! This FMU needs no resources, so the location is only reported, never
//! required; a form that is not a local file URI is accepted too.

use std::path::PathBuf;

/// The local directory a resource URI names, if it names one.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let parsed = url::Url::parse(uri.trim()).ok()?;
    if parsed.scheme() != "file" {
        return None;
    }
    parsed.to_file_path().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_forms_seen_in_practice() {
        let want = PathBuf::from("/tmp/fmu dir/resources");
        for uri in [
            "file:/tmp/fmu%20dir/resources",
            "file:///tmp/fmu%20dir/resources",
            "file://localhost/tmp/fmu%20dir/resources",
            "file:///tmp/fmu%20dir/resources/",
        ] {
            let got = resource_path(uri).unwrap_or_else(|| panic!("{uri}"));
            assert_eq!(
                got.components().collect::<Vec<_>>(),
                want.components().collect::<Vec<_>>(),
                "{uri}"
            );
        }
        assert_eq!(resource_path("http://example.org/x"), None);
        assert_eq!(resource_path("not a uri"), None);
    }
}
