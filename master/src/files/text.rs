//! Text from files made safe to print: a name with a newline or an escape
//! sequence must not split a message or drive the terminal.

use std::fmt::Write;

/// `name` in single quotes, each control character written as its Rust
/// escape (`\n`, `\t`, `\u{1b}`): one printable token.
pub fn quoted(name: &str) -> String {
    format!("'{}'", printable(name))
}

/// `text` with every control character written as its Rust escape.
pub fn printable(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c.is_control() {
            let _ = write!(out, "{}", c.escape_debug());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_the_rest_kept() {
        assert_eq!(quoted("body\nmass"), "'body\\nmass'");
        assert_eq!(quoted("a\u{1b}[31mb"), "'a\\u{1b}[31mb'");
        assert_eq!(quoted("crank.speed Ω"), "'crank.speed Ω'");
        assert!(!printable("x\r\ty\u{7f}").chars().any(char::is_control));
    }
}
