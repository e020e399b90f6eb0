//! A fuzzing harness of our own: 10 000 packages mutated from the committed
//! refrigerator system (seeded, so every case reproduces), run through the
//! co-simulation master, and 1 000 mutated chunk sets through `merge`.
//!
//! Mutations: byte flips in the `.ssd` and the `.ssv` files, truncations,
//! entry sizes that lie in the zip directory, swapped or renamed connectors,
//! and random values in the experiment, the units and the transformations.
//!
//! The property, for each case: the run succeeds with finite output, or is
//! refused with one printable line; no panic; no case longer than 20 s; no
//! more than 100 MiB in the temporary folder; the input files unchanged.
//! The master runs in-process for speed; every 50th case also runs as the
//! `suspension cosim` command, where the property is the exit status and
//! standard error. An accepted system runs at most [`MAX_STEPS`] steps
//! (a long experiment is a long run, not a hang).
//!
//! The cases run in two processes (shards, one per core), each with a
//! temporary folder of its own; case n draws from stream n of the seed, so
//! it reproduces alone. `FUZZ_CASES` and `FUZZ_SEED` change the number of
//! cases and the seed.

mod cli;
#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use suspension_master::cosim::ssd::ConnectorKind;
use suspension_master::cosim::{Algorithm, CoSimulation, CosimOptions, SeriesObserver, SspPackage};
use suspension_master::package::ssp::REFRIGERATOR;

/// Steps an accepted system runs at most.
const MAX_STEPS: f64 = 200.0;
/// Longest case.
const CASE_LIMIT: Duration = Duration::from_secs(20);
/// Most bytes in the temporary folder during a case.
const TEMP_LIMIT: u64 = 100 << 20;
/// Processes the cases are shared among.
const SHARDS: u64 = 2;
/// Every this many cases also run as a command.
const COMMAND_EVERY: usize = 50;

fn env_number(key: &str, default: u64) -> u64 {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The package the mutations start from: its text files and FMUs.
struct Base {
    files: Vec<(String, String)>,
    fmus: Vec<PathBuf>,
    archive: Vec<u8>,
}

impl Base {
    /// Writes the base of shard `shard`: the package as a folder and as an
    /// archive (each shard its own copy, since a shard's cases link its
    /// FMUs). Done by the parent test before the shards start, so that no
    /// two processes write one file.
    fn prepare(shard: u64) {
        common::edited_system(&REFRIGERATOR, &Base::folder_name(shard), str::to_string);
        common::system_package(&REFRIGERATOR, &format!("{}.ssp", Base::folder_name(shard)));
    }

    fn folder_name(shard: u64) -> String {
        format!("fuzz-base-{shard}")
    }

    /// The base [`Base::prepare`] wrote for shard `shard`.
    fn load(shard: u64) -> Base {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let folder = dir.join(Base::folder_name(shard));
        let fmus = REFRIGERATOR
            .components
            .iter()
            .map(|c| folder.join(format!("resources/{}.fmu", c.model)))
            .collect();
        let archive = dir.join(format!("{}.ssp", Base::folder_name(shard)));
        Base {
            files: REFRIGERATOR.files().unwrap(),
            fmus,
            archive: std::fs::read(&archive).unwrap_or_else(|e| {
                panic!("{}: {e}: the parent test writes it", archive.display())
            }),
        }
    }
}

/// One mutated package: its files as a folder, or an archive.
enum Case {
    Folder(Vec<(String, Vec<u8>)>),
    Archive(Vec<u8>),
}

/// Values that break numbers in their own ways.
const VALUES: [&str; 18] = [
    "-1", "0", "-0", "NaN", "inf", "-inf", "1e308", "1e-308", "2.5", "-2", "abc", "", "1e9", "7",
    "0x10", "1e400", " 3 ", "1,5",
];

fn random_value(rng: &mut ChaCha8Rng) -> String {
    if rng.random_bool(0.3) {
        format!("{:e}", rng.random_range(-1e3..1e3))
    } else {
        VALUES[rng.random_range(0..VALUES.len())].to_string()
    }
}

/// `text` with 1 to 4 bytes flipped.
fn flip(rng: &mut ChaCha8Rng, text: &str) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    for _ in 0..rng.random_range(1..=4) {
        let at = rng.random_range(0..bytes.len());
        bytes[at] = if rng.random_bool(0.5) {
            bytes[at] ^ rng.random_range(1..=255u8)
        } else {
            rng.random_range(0x20..0x7f)
        };
    }
    bytes
}

/// The attribute values `key="..."` in `text`: (start, end) of each value.
fn attribute_spans(text: &str, key: &str) -> Vec<(usize, usize)> {
    let pattern = format!(" {key}=\"");
    let mut spans = Vec::new();
    let mut from = 0;
    while let Some(found) = text[from..].find(&pattern) {
        let start = from + found + pattern.len();
        let end = start + text[start..].find('"').unwrap_or(0);
        spans.push((start, end));
        from = end;
    }
    spans
}

/// The value spans of one of the attributes `keys`, picked at random.
fn random_attribute(rng: &mut ChaCha8Rng, text: &str, keys: &[&str]) -> Vec<(usize, usize)> {
    attribute_spans(text, keys[rng.random_range(0..keys.len())])
}

/// `text` with the value at `span` replaced.
fn replaced(text: &str, (start, end): (usize, usize), value: &str) -> String {
    format!("{}{value}{}", &text[..start], &text[end..])
}

/// Connectors swapped between two connections, renamed, or ends swapped.
fn connectors(rng: &mut ChaCha8Rng, ssd: &str) -> String {
    let spans = random_attribute(
        rng,
        ssd,
        &[
            "startConnector",
            "endConnector",
            "startElement",
            "endElement",
        ],
    );
    let a = spans[rng.random_range(0..spans.len())];
    match rng.random_range(0..3) {
        0 => {
            // Two connections' values swapped.
            let b = spans[rng.random_range(0..spans.len())];
            let (first, second) = if a.0 <= b.0 { (a, b) } else { (b, a) };
            if first == second {
                return ssd.to_string();
            }
            let (x, y) = (&ssd[first.0..first.1], &ssd[second.0..second.1]);
            format!(
                "{}{y}{}{x}{}",
                &ssd[..first.0],
                &ssd[first.1..second.0],
                &ssd[second.1..]
            )
        }
        1 => {
            // Renamed: a character more, fewer, or another connector's name.
            let name = &ssd[a.0..a.1];
            let renamed = match rng.random_range(0..3) {
                0 => format!("{name}x"),
                1 => name[..name.len().saturating_sub(1)].to_string(),
                _ => {
                    let other = attribute_spans(ssd, "name");
                    let o = other[rng.random_range(0..other.len())];
                    ssd[o.0..o.1].to_string()
                }
            };
            replaced(ssd, a, &renamed)
        }
        _ => {
            // An output connector declared as an input, or the other way.
            ssd.replacen(
                if rng.random_bool(0.5) {
                    "kind=\"output\""
                } else {
                    "kind=\"input\""
                },
                if rng.random_bool(0.5) {
                    "kind=\"input\""
                } else {
                    "kind=\"output\""
                },
                1 + rng.random_range(0..8),
            )
        }
    }
}

/// One experiment, unit or transformation value replaced.
fn values(rng: &mut ChaCha8Rng, ssd: &str) -> String {
    let keys = [
        "startTime",
        "stopTime",
        "baseStepSize",
        "kg",
        "m",
        "s",
        "factor",
        "offset",
    ];
    let key = keys[rng.random_range(0..keys.len())];
    let spans = attribute_spans(ssd, key);
    if spans.is_empty() {
        // No such attribute yet: a unit gains it.
        return ssd.replacen(
            "<ssc:BaseUnit ",
            &format!("<ssc:BaseUnit {key}=\"{}\" ", random_value(rng)),
            1,
        );
    }
    let at = spans[rng.random_range(0..spans.len())];
    replaced(ssd, at, &random_value(rng))
}

/// `archive` with one entry's declared size (local header and central
/// directory) replaced by a lie.
fn size_lie(rng: &mut ChaCha8Rng, archive: &[u8]) -> Vec<u8> {
    let mut bytes = archive.to_vec();
    let central: Vec<usize> = (0..bytes.len() - 4)
        .filter(|&i| bytes[i..i + 4] == [0x50, 0x4b, 0x01, 0x02])
        .collect();
    let entry = central[rng.random_range(0..central.len())];
    let local_offset = u32::from_le_bytes(bytes[entry + 42..entry + 46].try_into().unwrap());
    let true_size = u32::from_le_bytes(bytes[entry + 24..entry + 28].try_into().unwrap());
    let lie = match rng.random_range(0..5) {
        0 => 0,
        1 => true_size / 2,
        2 => true_size.saturating_add(1),
        3 => true_size.saturating_mul(1000),
        _ => u32::MAX,
    };
    // Uncompressed size (central at 24, local at 22); sometimes the compressed one too.
    bytes[entry + 24..entry + 28].copy_from_slice(&lie.to_le_bytes());
    let local = local_offset as usize;
    if local + 30 <= bytes.len() {
        bytes[local + 22..local + 26].copy_from_slice(&lie.to_le_bytes());
    }
    if rng.random_bool(0.3) {
        bytes[entry + 20..entry + 24].copy_from_slice(&lie.to_le_bytes());
    }
    bytes
}

fn mutate(rng: &mut ChaCha8Rng, base: &Base) -> (String, Case) {
    let mut files: Vec<(String, Vec<u8>)> = base
        .files
        .iter()
        .map(|(p, t)| (p.clone(), t.as_bytes().to_vec()))
        .collect();
    let ssd = 0; // SystemStructure.ssd is the first file of the layout.
    assert!(files[ssd].0.ends_with(".ssd"));
    let text =
        |files: &[(String, Vec<u8>)], k: usize| String::from_utf8(files[k].1.clone()).unwrap();
    let kind = rng.random_range(0..100);
    let what = match kind {
        0..=24 => {
            files[ssd].1 = flip(rng, &text(&files, ssd));
            "ssd byte flips"
        }
        25..=39 => {
            let k = rng.random_range(1..files.len());
            files[k].1 = flip(rng, &text(&files, k));
            "ssv byte flips"
        }
        40..=54 => {
            let k = rng.random_range(0..files.len());
            let cut = rng.random_range(0..files[k].1.len());
            files[k].1.truncate(cut);
            "truncation"
        }
        55..=64 => {
            return (
                "zip size lie".to_string(),
                Case::Archive(size_lie(rng, &base.archive)),
            )
        }
        65..=79 => {
            files[ssd].1 = connectors(rng, &text(&files, ssd)).into_bytes();
            "connectors"
        }
        _ => {
            files[ssd].1 = values(rng, &text(&files, ssd)).into_bytes();
            "values"
        }
    };
    (what.to_string(), Case::Folder(files))
}

/// Writes the case under `dir`: the folder with the base FMUs linked, or the archive.
fn write_case(case: &Case, base: &Base, dir: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    match case {
        Case::Folder(files) => {
            for (path, bytes) in files {
                std::fs::write(dir.join(path), bytes).unwrap();
            }
            for fmu in &base.fmus {
                std::fs::hard_link(fmu, dir.join("resources").join(fmu.file_name().unwrap()))
                    .unwrap();
            }
            dir.to_path_buf()
        }
        Case::Archive(bytes) => {
            let path = dir.join("case.ssp");
            std::fs::write(&path, bytes).unwrap();
            path
        }
    }
}

/// The files of the case at `path` and their bytes.
fn snapshot(path: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    if path.is_file() {
        return vec![(path.to_path_buf(), std::fs::read(path).unwrap())];
    }
    let mut files = Vec::new();
    for entry in std::fs::read_dir(path).unwrap() {
        let entry = entry.unwrap().path();
        if entry.is_dir() {
            files.extend(snapshot(&entry));
        } else {
            files.push((entry.clone(), std::fs::read(&entry).unwrap()));
        }
    }
    files.sort();
    files
}

/// A message that is one printable line.
fn printable_line(message: &str) -> bool {
    !message.is_empty() && !message.chars().any(char::is_control)
}

/// The run of the system at `path` as `suspension cosim` does it, at most
/// [`MAX_STEPS`] steps: `Ok` with every recorded value finite, or the refusal.
fn run_in_process(path: &Path) -> Result<(), String> {
    let package = SspPackage::open(path).map_err(|e| e.to_string())?;
    let system = &package.system;
    let record: Vec<String> = system
        .components
        .iter()
        .flat_map(|c| {
            c.connectors
                .iter()
                .filter(|k| k.kind == ConnectorKind::Output)
                .map(move |k| format!("{}.{}", c.name, k.name))
        })
        .collect();
    let start = system.default_experiment.0.unwrap_or(0.0);
    let step = system.default_step.unwrap_or(1e-3);
    let stop = system
        .default_experiment
        .1
        .unwrap_or(1.0)
        .min(start + MAX_STEPS * step);
    let options = CosimOptions {
        start,
        stop,
        step,
        algorithm: Algorithm::GaussSeidel,
        extrapolate: false,
        record,
        tolerance: suspension_master::cosim::DEFAULT_TOLERANCE,
    };
    let mut master = CoSimulation::new(&package).map_err(|e| e.to_string())?;
    let mut observer = SeriesObserver::default();
    master
        .run(&options, &mut observer)
        .map_err(|e| e.to_string())?;
    let series = observer.series;
    if series.columns.iter().flatten().any(|v| !v.is_finite()) {
        return Err("ACCEPTED WITH A NON-FINITE OUTPUT".to_string());
    }
    Ok(())
}

/// The same through the command: exit 0, or non-zero with one printable line.
fn run_command(path: &Path, temp: &Path) -> Result<(), String> {
    let out = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(["cosim", path.to_str().unwrap(), "-o", "/dev/null"])
        .arg("--stop")
        .arg(format!("{}", MAX_STEPS * 1e-3))
        .env("TMPDIR", temp)
        .output()
        .map_err(|e| {
            format!(
                "BAD SPAWN of {} in {:?}: {e}",
                env!("CARGO_BIN_EXE_suspension"),
                std::env::current_dir()
            )
        })?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    match out.status.code() {
        Some(0) => Ok(()),
        Some(_) => {
            let line = stderr.strip_suffix('\n').unwrap_or(&stderr);
            if line.starts_with("error: ") && printable_line(line) {
                Err(line.to_string())
            } else {
                Err(format!("BAD REFUSAL {stderr:?}"))
            }
        }
        None => Err(format!("KILLED BY A SIGNAL {stderr:?}")),
    }
}

/// Bytes under `dir`.
fn bytes_under(dir: &Path) -> u64 {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .flatten()
        .map(|e| match e.metadata() {
            Ok(m) if m.is_dir() => bytes_under(&e.path()),
            Ok(m) => m.len(),
            Err(_) => 0,
        })
        .sum()
}

/// The harness itself, run in a child process whose temporary folder is
/// `FUZZ_TMPDIR` (so that what the master writes there can be measured).
#[test]
fn fuzz_child() {
    let Some(temp) = std::env::var_os("FUZZ_TMPDIR").map(PathBuf::from) else {
        return;
    };
    let cases = env_number("FUZZ_CASES", 10_000) as usize;
    let seed = env_number("FUZZ_SEED", 20_261_220);
    let (shard, shards) = (env_number("FUZZ_SHARD", 0), env_number("FUZZ_SHARDS", 1));
    let base = Base::load(shard);
    // The cases link these FMUs: held open, each case's open of them shares
    // their extraction (as any second open of an open FMU does).
    let _held: Vec<suspension_master::Fmu> = base
        .fmus
        .iter()
        .map(|p| suspension_master::Fmu::open(p).unwrap())
        .collect();
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("fuzz-cases-{shard}"));
    std::fs::create_dir_all(&work).unwrap();

    // A watchdog for hangs and a sampler of the temporary folder.
    let started_at = Arc::new(AtomicU64::new(0));
    let current = Arc::new(Mutex::new(String::new()));
    let peak = Arc::new(AtomicU64::new(0));
    let done = Arc::new(AtomicBool::new(false));
    let clock = Instant::now();
    let watchdog = {
        let (started_at, current, peak, done, temp) = (
            started_at.clone(),
            current.clone(),
            peak.clone(),
            done.clone(),
            temp.clone(),
        );
        std::thread::spawn(move || {
            while !done.load(Ordering::Relaxed) {
                let since = clock.elapsed().as_millis() as u64 - started_at.load(Ordering::Relaxed);
                if since > CASE_LIMIT.as_millis() as u64 {
                    eprintln!(
                        "fuzz: case {} runs longer than {CASE_LIMIT:?} (seed {seed})",
                        current.lock().unwrap()
                    );
                    std::process::abort();
                }
                peak.fetch_max(bytes_under(&temp), Ordering::Relaxed);
                std::thread::sleep(Duration::from_millis(5));
            }
        })
    };

    let mut failures = Vec::new();
    let mut accepted = 0;
    let mut kinds: std::collections::BTreeMap<String, (usize, usize)> = Default::default();
    for n in (0..cases).filter(|n| *n as u64 % shards == shard) {
        // Each case its own stream of the seed: it reproduces alone.
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(n as u64);
        let (what, case) = mutate(&mut rng, &base);
        let dir = work.join(format!("case-{}", n % 2));
        let path = write_case(&case, &base, &dir);
        let before = snapshot(&path);
        *current.lock().unwrap() = format!("{n} ({what})");
        started_at.store(clock.elapsed().as_millis() as u64, Ordering::Relaxed);
        let outcome = std::panic::catch_unwind(|| run_in_process(&path));
        if std::env::var("FUZZ_VERBOSE").is_ok() {
            eprintln!(
                "case {n} ({what}): {:?}",
                outcome.as_ref().map_err(|_| "panic")
            );
        }
        let mut problem = match &outcome {
            Err(_) => Some("PANIC".to_string()),
            Ok(Ok(())) => None,
            Ok(Err(message)) if message.starts_with("ACCEPTED") => Some(message.clone()),
            Ok(Err(message)) if !printable_line(message) => {
                Some(format!("NOT ONE PRINTABLE LINE: {message:?}"))
            }
            Ok(Err(_)) => None,
        };
        if problem.is_none() && n % COMMAND_EVERY == 0 {
            if let Err(message) = run_command(&path, &temp) {
                if message.starts_with("BAD") || message.starts_with("KILLED") {
                    problem = Some(message);
                }
            }
        }
        if snapshot(&path) != before {
            problem = Some("AN INPUT FILE CHANGED".to_string());
        }
        let entry = kinds.entry(what.clone()).or_default();
        entry.0 += 1;
        if matches!(outcome, Ok(Ok(()))) {
            entry.1 += 1;
            accepted += 1;
        }
        if let Some(problem) = problem {
            failures.push(format!("case {n} ({what}): {problem}"));
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    done.store(true, Ordering::Relaxed);
    watchdog.join().unwrap();
    for base_fmu in &base.fmus {
        assert!(base_fmu.exists(), "{} was removed", base_fmu.display());
    }
    let peak = peak.load(Ordering::Relaxed);
    let run: usize = kinds.values().map(|(count, _)| count).sum();
    eprintln!(
        "fuzz: {run} of {cases} cases (seed {seed}, shard {shard} of {shards}), {accepted} accepted, \
         peak temporary folder {} KiB",
        peak >> 10
    );
    for (what, (count, ok)) in &kinds {
        eprintln!("  {what:16} {count:5} cases, {ok:5} accepted");
    }
    assert!(peak <= TEMP_LIMIT, "the temporary folder held {peak} bytes");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn mutated_packages_run_or_are_refused_with_one_line() {
    // The cases in shards, one process each (both cores), each with a
    // temporary folder of its own to measure.
    for shard in 0..SHARDS {
        Base::prepare(shard);
    }
    let children: Vec<(PathBuf, std::process::Child)> = (0..SHARDS)
        .map(|shard| {
            let temp = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("fuzz-tmp-{shard}"));
            let _ = std::fs::remove_dir_all(&temp);
            std::fs::create_dir_all(&temp).unwrap();
            let child = Command::new(std::env::current_exe().unwrap())
                .args([
                    "--exact",
                    "fuzz_child",
                    "--nocapture",
                    "--test-threads",
                    "1",
                ])
                .env("FUZZ_TMPDIR", &temp)
                .env("TMPDIR", &temp)
                .env("FUZZ_SHARD", shard.to_string())
                .env("FUZZ_SHARDS", SHARDS.to_string())
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap();
            (temp, child)
        })
        .collect();
    let mut ran = 0;
    for (temp, child) in children {
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        eprintln!("{stderr}");
        assert!(out.status.success(), "{stdout}\n{stderr}");
        let summary = stderr
            .lines()
            .find_map(|l| l.strip_prefix("fuzz: "))
            .unwrap_or_else(|| panic!("the harness ran: {stdout}\n{stderr}"));
        ran += summary
            .split_whitespace()
            .next()
            .and_then(|n| n.parse::<usize>().ok())
            .unwrap_or(0);
        // Nothing is left behind in the temporary folder.
        assert_eq!(bytes_under(&temp), 0);
    }
    let cases = env_number("FUZZ_CASES", 10_000) as usize;
    assert_eq!(ran, cases, "every case ran in one shard");
}

#[test]
fn mutated_chunk_files_merge_or_are_refused_with_one_line() {
    let fmu = common::fmu().to_str().unwrap().to_string();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz-chunks");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let chunks: Vec<PathBuf> = (0..2).map(|k| dir.join(format!("chunk{k}.csv"))).collect();
    for (k, path) in chunks.iter().enumerate() {
        cli::ok(&[
            "sweep",
            &fmu,
            "--grid",
            "spring.K=3000:4000:4",
            "--stop",
            "0.01",
            "--chunk",
            &format!("{k}/2"),
            "-o",
            path.to_str().unwrap(),
        ]);
    }
    let originals: Vec<String> = chunks
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(env_number("FUZZ_SEED", 20_261_220));
    let mut failures = Vec::new();
    let mut merged = 0;
    for n in 0..1000 {
        let k = rng.random_range(0..2);
        let mutated = match rng.random_range(0..3) {
            0 => flip(&mut rng, &originals[k]),
            1 => {
                let mut bytes = originals[k].as_bytes().to_vec();
                bytes.truncate(rng.random_range(0..bytes.len()));
                bytes
            }
            _ => {
                // Two lines swapped.
                let mut lines: Vec<&str> = originals[k].lines().collect();
                let (a, b) = (
                    rng.random_range(0..lines.len()),
                    rng.random_range(0..lines.len()),
                );
                lines.swap(a, b);
                (lines.join("\n") + "\n").into_bytes()
            }
        };
        std::fs::write(&chunks[k], &mutated).unwrap();
        std::fs::write(&chunks[1 - k], &originals[1 - k]).unwrap();
        let outcome = std::panic::catch_unwind(|| suspension_master::sweep::merge(&chunks));
        match outcome {
            Err(_) => failures.push(format!("case {n}: PANIC")),
            Ok(Ok(_)) => merged += 1,
            Ok(Err(e)) if !printable_line(&e.to_string()) => {
                failures.push(format!("case {n}: NOT ONE PRINTABLE LINE: {e:?}"))
            }
            Ok(Err(_)) => {}
        }
        if std::fs::read(&chunks[k]).unwrap() != mutated {
            failures.push(format!("case {n}: A CHUNK FILE CHANGED"));
        }
    }
    eprintln!("merge fuzz: 1000 cases, {merged} merged");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
