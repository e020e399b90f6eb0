//! The one "did you mean" rule for names people type: parameter names and
//! FMU variable names.

/// The candidate nearest to `name` by case-insensitive edit distance, if at
/// most half of `name`'s length (and at least two edits) away. Ties go to the
/// earlier candidate.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let wanted = name.to_lowercase();
    candidates
        .into_iter()
        .map(|candidate| {
            (
                strsim::levenshtein(&wanted, &candidate.to_lowercase()),
                candidate,
            )
        })
        .min_by_key(|(distance, _)| *distance)
        .filter(|(distance, _)| *distance <= name.len().max(4) / 2)
        .map(|(_, best)| best)
}

/// `", did you mean 'x'?"` with the [`closest`] candidate, or an empty string.
pub fn hint<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    closest(name, candidates)
        .map(|best| format!(", did you mean '{best}'?"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: [&str; 3] = ["spring.d", "spring.D", "spring.Na"];

    #[test]
    fn a_near_typo_finds_its_name_case_insensitively() {
        assert_eq!(closest("sprng.na", NAMES), Some("spring.Na"));
        // Equal distance: the earlier candidate wins.
        assert_eq!(closest("spring.x", NAMES), Some("spring.d"));
    }

    #[test]
    fn a_far_name_finds_nothing() {
        // "mass" is at least 4 edits from every name; 4 / 2 = 2 are allowed.
        assert_eq!(closest("mass", NAMES), None);
        assert_eq!(hint("mass", NAMES), "");
        assert_eq!(hint("spring.Nb", NAMES), ", did you mean 'spring.Na'?");
    }
}
