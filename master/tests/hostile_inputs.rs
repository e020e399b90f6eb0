//! Hostile input to `suspension cosim` and the commands that write files,
//! one test per kind of failure the master once had (each fails on the
//! code before the input and output layers of `suspension_master::files`):
//! archive entries that inflate past what they declare, a truncated `.ssd`,
//! a FIFO in place of a file, bad experiment and unit values, control
//! characters in names, and outputs that are inputs in disguise.

mod cli;
#[path = "../../tests/common/mod.rs"]
mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use cli::{fails, p, suspension, tmp};
use suspension_master::cosim::{CoSimulation, SspPackage};
use suspension_master::files::{extract, ArchiveLimits};
use suspension_master::package::ssp::REFRIGERATOR;

/// The refrigerator package's files in a folder, the `.ssd` through `edit`.
fn edited_system(name: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    common::edited_system(&REFRIGERATOR, name, edit)
}

/// The refrigerator package as an archive.
fn package() -> PathBuf {
    common::system_package(&REFRIGERATOR, "hostile-refrigerator.ssp")
}

/// Why the master refuses the system at `path` (open and plan).
fn refusal(path: &Path) -> String {
    match SspPackage::open(path).and_then(|p| CoSimulation::new(&p).map(|_| ())) {
        Ok(()) => panic!("{} was accepted", path.display()),
        Err(e) => e.to_string(),
    }
}

/// A zip archive of `entries`, deflated.
fn zip_of(entries: &[(&str, &[u8])]) -> Vec<u8> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(*name, options).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap().into_inner()
}

/// `archive` with the uncompressed size of `name` declared as `declared`
/// in both its local header and the central directory.
fn lie_about_size(mut archive: Vec<u8>, name: &str, declared: u32) -> Vec<u8> {
    let find = |bytes: &[u8], signature: [u8; 4], name_at: usize, size_at: usize| {
        let mut spots = Vec::new();
        for i in 0..bytes.len().saturating_sub(name_at + name.len()) {
            if bytes[i..i + 4] == signature && bytes[i + name_at..].starts_with(name.as_bytes()) {
                spots.push(i + size_at);
            }
        }
        spots
    };
    let local = find(&archive, [0x50, 0x4b, 0x03, 0x04], 30, 22);
    let central = find(&archive, [0x50, 0x4b, 0x01, 0x02], 46, 24);
    assert!(
        !local.is_empty() && !central.is_empty(),
        "{name} is in the archive"
    );
    for at in local.into_iter().chain(central) {
        archive[at..at + 4].copy_from_slice(&declared.to_le_bytes());
    }
    archive
}

/// Bytes under `dir`, all files.
fn bytes_under(dir: &Path) -> u64 {
    let mut total = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let entry = entry.unwrap();
        let meta = entry.metadata().unwrap();
        total += if meta.is_dir() {
            bytes_under(&entry.path())
        } else {
            meta.len()
        };
    }
    total
}

#[test]
fn an_entry_that_inflates_past_its_declared_size_is_cut_at_that_size() {
    let zeros = vec![0u8; 64 << 20];
    let archive = lie_about_size(
        zip_of(&[("SystemStructure.ssd", &zeros), ("resources/a.fmu", b"x")]),
        "SystemStructure.ssd",
        1000,
    );
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(archive.clone())).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let err = extract(&mut zip, dir.path(), ArchiveLimits::default()).unwrap_err();
    assert!(
        err.contains("unpacks to more than the 1000 bytes its header declares"),
        "{err}"
    );
    // Cut at the declared size (and the byte that showed the lie), not at the global limit.
    assert!(
        bytes_under(dir.path()) <= 1001,
        "{} bytes written",
        bytes_under(dir.path())
    );

    // Through the command: one line, and the temporary folder keeps nothing.
    let path = tmp("lying-entry.ssp");
    std::fs::write(&path, &archive).unwrap();
    let temp = tmp("lying-entry-tmp");
    let _ = std::fs::remove_dir_all(&temp);
    std::fs::create_dir_all(&temp).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(["cosim", p(&path)])
        .env("TMPDIR", &temp)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && text.lines().count() == 1, "{text}");
    assert!(text.contains("its header declares"), "{text}");
    assert_eq!(bytes_under(&temp), 0);
}

#[test]
fn an_entry_that_yields_less_than_it_declares_is_refused() {
    let archive = lie_about_size(
        zip_of(&[("SystemStructure.ssd", b"<a/>")]),
        "SystemStructure.ssd",
        100,
    );
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(archive)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let err = extract(&mut zip, dir.path(), ArchiveLimits::default()).unwrap_err();
    assert!(err.contains("SystemStructure.ssd"), "{err}");
}

#[test]
fn a_truncated_ssd_is_refused_with_its_line() {
    let cut = edited_system("hostile-truncated", |ssd| {
        // After the 7th connection, every end tag missing.
        let mut at = 0;
        for _ in 0..7 {
            at += ssd[at..].find("<ssd:Connection ").unwrap();
            at += ssd[at..].find("/>").unwrap() + 2;
        }
        ssd[..at].to_string()
    });
    let message = refusal(&cut);
    assert!(
        message.contains("ends inside the element 'ssd:Connections'")
            && message.contains("it is truncated"),
        "{message}"
    );
    let line = fails(&["cosim", p(&cut), "--stop", "0.01"]);
    assert!(line.contains("truncated"), "{line}");
}

#[test]
fn a_fifo_in_place_of_the_ssd_is_refused_at_once() {
    let dir = edited_system("hostile-fifo", str::to_string);
    let ssd = dir.join("SystemStructure.ssd");
    std::fs::remove_file(&ssd).unwrap();
    assert!(Command::new("mkfifo").arg(&ssd).status().unwrap().success());
    let mut child = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(["cosim", p(&dir)])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > Duration::from_secs(20) {
            child.kill().ok();
            panic!("the master hangs on a FIFO");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{text}");
    assert!(text.contains("is a FIFO, not a regular file"), "{text}");
}

#[test]
fn bad_experiment_and_unit_values_are_refused() {
    for step in ["-1", "0", "NaN", "inf"] {
        let dir = edited_system(&format!("hostile-step{step}"), |ssd| {
            ssd.replace(
                r#"baseStepSize="0.001""#,
                &format!(r#"baseStepSize="{step}""#),
            )
        });
        let message = refusal(&dir);
        assert!(
            message.contains("baseStepSize") && message.contains("finite"),
            "{step}: {message}"
        );
    }
    for (start, stop) in [("0", "NaN"), ("inf", "9"), ("5", "5"), ("9", "1")] {
        let dir = edited_system(&format!("hostile-times{start}-{stop}"), |ssd| {
            ssd.replace(
                r#"<ssd:DefaultExperiment startTime="0" stopTime="9">"#,
                &format!(r#"<ssd:DefaultExperiment startTime="{start}" stopTime="{stop}">"#),
            )
        });
        let message = refusal(&dir);
        assert!(
            message.contains("the experiment's"),
            "{start} {stop}: {message}"
        );
    }
    let fractional = edited_system("hostile-exponent", |ssd| {
        ssd.replace(r#"<ssc:BaseUnit s="-1"/>"#, r#"<ssc:BaseUnit s="-1.5"/>"#)
    });
    let message = refusal(&fractional);
    assert!(
        message.contains("unit 'Hz': s = '-1.5' is not an integer exponent"),
        "{message}"
    );
    // The .ssd's N.m as kg m s-2: not the FMUs' torque.
    let redefined = edited_system("hostile-redefined", |ssd| {
        ssd.replace(
            r#"<ssc:BaseUnit kg="1" m="2" s="-2"/>"#,
            r#"<ssc:BaseUnit kg="1" m="1" s="-2"/>"#,
        )
    });
    let message = refusal(&redefined);
    assert!(
        message
            .contains("unit 'N.m' is kg m s-2 in the .ssd but kg m2 s-2 in the FMU of component"),
        "{message}"
    );
    let nan_factor = edited_system("hostile-factor", |ssd| {
        ssd.replace(
            r#"<ssc:BaseUnit s="-1"/>"#,
            r#"<ssc:BaseUnit s="-1" factor="NaN"/>"#,
        )
    });
    assert!(refusal(&nan_factor).contains("factor = 'NaN' is not a finite number"));
}

#[test]
fn control_characters_in_names_stay_escaped_on_one_line() {
    let newline = edited_system("hostile-newline", |ssd| {
        ssd.replacen(
            r#"endConnector="crank.speed""#,
            "endConnector=\"crank&#10;speed\"",
            1,
        )
    });
    let line = fails(&["cosim", p(&newline), "--stop", "0.01"]);
    assert!(line.contains(r"crank\nspeed"), "{line}");
    let escape = edited_system("hostile-escape", |ssd| {
        ssd.replacen(
            r#"<ssd:Connector name="crank.speed""#,
            "<ssd:Connector name=\"crank.speed\u{1b}[31m\"",
            1,
        )
    });
    let out = suspension(&["cosim", p(&escape), "--stop", "0.01"]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{text}");
    assert!(!text.contains('\u{1b}'), "{text:?}");
    assert!(text.contains(r"\u{1b}[31m"), "{text}");
    assert_eq!(text.lines().count(), 1, "{text}");
}

#[test]
fn no_output_is_an_input_in_disguise() {
    let package = package();
    let copy = tmp("hostile-input.ssp");
    std::fs::copy(&package, &copy).unwrap();
    let before = std::fs::read(&copy).unwrap();
    let hard = tmp("hostile-hard-link.csv");
    let _ = std::fs::remove_file(&hard);
    std::fs::hard_link(&copy, &hard).unwrap();
    let line = fails(&["cosim", p(&copy), "--stop", "0.01", "-o", p(&hard)]);
    assert!(line.contains("is the same file as the input"), "{line}");
    assert_eq!(std::fs::read(&copy).unwrap(), before);

    let folder = edited_system("hostile-folder", str::to_string);
    let ssd = folder.join("SystemStructure.ssd");
    let before = std::fs::read(&ssd).unwrap();
    for inside in [
        ssd.clone(),
        folder.join("resources/compressor.ssv"),
        folder.join("resources/new.csv"),
    ] {
        let line = fails(&["cosim", p(&folder), "--stop", "0.01", "-o", p(&inside)]);
        assert!(line.contains("lies inside the input folder"), "{line}");
    }
    assert_eq!(std::fs::read(&ssd).unwrap(), before);

    let same = tmp("hostile-same.svg");
    let line = fails(&[
        "cosim",
        p(&copy),
        "--stop",
        "0.01",
        "-o",
        p(&same),
        "--plot",
        p(&same),
    ]);
    assert!(line.contains("is also this command's output"), "{line}");

    let chunk = tmp("hostile-chunk.csv");
    cli::sweep_chunk(p(common::fmu()), &chunk);
    let before = std::fs::read(&chunk).unwrap();
    let linked = tmp("hostile-merged.csv");
    let _ = std::fs::remove_file(&linked);
    std::fs::hard_link(&chunk, &linked).unwrap();
    let line = fails(&["merge", p(&chunk), "-o", p(&linked)]);
    assert!(line.contains("is the same file as the input"), "{line}");
    assert_eq!(std::fs::read(&chunk).unwrap(), before);

    // A FIFO would block the run at its first row; the null device discards.
    let fifo = tmp("hostile-output-fifo");
    let _ = std::fs::remove_file(&fifo);
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let line = fails(&["cosim", p(&copy), "--stop", "0.01", "-o", p(&fifo)]);
    assert!(line.contains("is a FIFO, not a regular file"), "{line}");
    let out = suspension(&["cosim", p(&copy), "--stop", "0.01", "-o", "/dev/null"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_failed_run_removes_only_the_file_it_made() {
    use std::os::unix::fs::FileTypeExt;
    let package = package();
    // The run fails after its output is open (the recorded name is checked
    // by the run): a cut-short file goes; the null device stays (it was
    // once removed here).
    let made = tmp("hostile-cut-short.csv");
    for output in [p(&made), "/dev/null"] {
        let line = fails(&[
            "cosim",
            p(&package),
            "--stop",
            "0.01",
            "--record",
            "compressor.nothing",
            "-o",
            output,
        ]);
        assert!(line.contains("nothing"), "{line}");
    }
    assert!(!made.exists());
    let null = std::fs::metadata("/dev/null").unwrap();
    assert!(null.file_type().is_char_device(), "/dev/null is gone");
}
