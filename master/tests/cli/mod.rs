//! Running the built `suspension` program in the tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the program with `args`.
pub fn suspension(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(args)
        .output()
        .expect("suspension runs")
}

/// Standard output of a command that must succeed.
pub fn ok(args: &[&str]) -> String {
    let out = suspension(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The single error line of a failing command.
pub fn fails(args: &[&str]) -> String {
    let out = suspension(args);
    assert!(!out.status.success(), "{args:?} should fail");
    let text = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        text.lines().count(),
        1,
        "{args:?}: one line expected: {text}"
    );
    assert!(text.starts_with("error: "), "{text}");
    text
}

/// A path in the tests' temporary folder.
pub fn tmp(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

/// A path as text.
pub fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Writes the one chunk of a small sweep of `fmu` to `path` (a file `merge` takes).
pub fn sweep_chunk(fmu: &str, path: &Path) {
    ok(&[
        "sweep",
        fmu,
        "--grid",
        "spring.K=3000:4000:2",
        "--stop",
        "0.01",
        "--chunk",
        "0/1",
        "-o",
        p(path),
    ]);
}
