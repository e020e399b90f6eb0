//! The FMU archives and their model descriptions, for every model of the
//! registry.

mod common;

use std::io::Read;
use std::process::Command;

use compressor_suspension::export::MODELS as REGISTRY;
use sha2::{Digest, Sha256};

/// What build.rs hashes in place of the GUID.
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// The GUID as the documented fingerprint: the first 128 bits of the
/// SHA-256 of the description with the placeholder, as `{8-4-4-4-12}`.
fn guid_of(text: &str) -> String {
    let hex: String = Sha256::digest(text.as_bytes())[..16]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

fn entries(model: &common::Model) -> Vec<(String, Vec<u8>)> {
    entries_of(model.path())
}

fn entries_of(path: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let bytes = std::fs::read(path).unwrap();
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut file = archive.by_index(i).unwrap();
            let mut content = Vec::new();
            file.read_to_end(&mut content).unwrap();
            (file.name().to_string(), content)
        })
        .collect()
}

#[test]
fn committed_model_descriptions_are_not_stale() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for model in REGISTRY {
        model
            .check_committed_description(&dir)
            .unwrap_or_else(|why| panic!("{why}"));
    }
    assert_eq!(REGISTRY[0].identifier, "CompressorSuspension");
}

#[test]
fn model_description_folder_holds_exactly_the_registry_models() {
    // tests/fmpy/conftest.py takes its list of models from these files.
    let dir = format!("{}/modelDescription", env!("CARGO_MANIFEST_DIR"));
    let mut found: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name != "fmi3")
        .collect();
    found.sort();
    let mut expected: Vec<String> = REGISTRY
        .iter()
        .map(|m| format!("{}.xml", m.identifier))
        .collect();
    expected.sort();
    assert_eq!(found, expected);
}

#[test]
fn every_model_has_its_own_guid_and_identifier() {
    for (k, a) in REGISTRY.iter().enumerate() {
        assert_eq!(a.description.matches(a.guid).count(), 1, "{}", a.identifier);
        let text = a.description.replacen(a.guid, GUID_PLACEHOLDER, 1);
        assert_eq!(guid_of(&text), a.guid, "{}", a.identifier);
        assert!(a
            .description
            .contains(&format!("modelIdentifier=\"{}\"", a.identifier)));
        // The FMI 3.0 description: its own token, the fingerprint of its text.
        let token = a.instantiation_token;
        assert_eq!(
            a.fmi3_description.matches(token).count(),
            1,
            "{}",
            a.identifier
        );
        let text = a.fmi3_description.replacen(token, GUID_PLACEHOLDER, 1);
        assert_eq!(guid_of(&text), token, "{}", a.identifier);
        assert_ne!(token, a.guid);
        for b in &REGISTRY[k + 1..] {
            assert_ne!(a.guid, b.guid);
            assert_ne!(token, b.instantiation_token);
            assert_ne!(a.identifier, b.identifier);
        }
    }
}

#[test]
fn guid_is_the_fingerprint_of_the_description() {
    let (description, guid) = (REGISTRY[0].description, REGISTRY[0].guid);
    let text = description.replacen(guid, GUID_PLACEHOLDER, 1);
    assert_eq!(guid, guid_of(&text));
    assert_eq!(description.matches(guid).count(), 1);
    // One more character anywhere gives another GUID.
    assert_ne!(guid_of(&text.replacen("spring.d", "spring.dd", 1)), guid);
}

#[test]
fn archive_holds_description_binary_and_documentation() {
    for model in common::models() {
        let entries = entries(model);
        let names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
        let binary = format!("binaries/linux64/{}.so", model.id());
        assert_eq!(
            names,
            ["modelDescription.xml", &binary, "documentation/index.html"]
        );
        assert!(names.iter().all(|n| !n.contains('\\')));
        assert_eq!(entries[0].1, model.entry.description.as_bytes());
        let html = String::from_utf8(entries[2].1.clone()).unwrap();
        for v in &model.variables {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{}: {} undocumented",
                model.id(),
                v.name
            );
        }
        // How to run it: the FMPy example the first FMU's page has.
        assert!(
            html.contains("simulate_fmu") && html.contains(&format!("{}.fmu", model.id())),
            "{}: documentation/index.html has no FMPy example (simulate_fmu('{}.fmu', ...))",
            model.id(),
            model.id()
        );
    }
}

#[test]
fn the_fmi3_archive_holds_its_description_binary_terminals_and_documentation() {
    for model in common::models() {
        let three = entries_of(model.path3());
        let names: Vec<&str> = three.iter().map(|(n, _)| n.as_str()).collect();
        let binary = format!("binaries/x86_64-linux/{}.so", model.id());
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                &binary,
                "terminalsAndIcons/terminalsAndIcons.xml",
                "documentation/index.html"
            ]
        );
        assert_eq!(three[0].1, model.entry.fmi3_description.as_bytes());
        assert_eq!(three[2].1, model.entry.terminals.as_bytes());
        // One library serves both versions: the same bytes as the 2.0 archive's.
        assert_eq!(three[1].1, entries(model)[1].1, "{}", model.id());
        // The page names its version and identity.
        let html = String::from_utf8(three[3].1.clone()).unwrap();
        assert!(
            html.contains("FMI 3.0 FMU") && html.contains(model.entry.instantiation_token),
            "{}: the 3.0 page does not say it is FMI 3.0",
            model.id()
        );
        let html2 = String::from_utf8(entries(model)[2].1.clone()).unwrap();
        assert!(html2.contains("FMI 2.0 FMU") && html2.contains(model.entry.guid));
    }
}

#[test]
fn library_exports_only_fmi_functions_and_needs_only_system_libraries() {
    // Every archive carries the same library under its model's name.
    let entries = entries(&common::models()[0]);
    for model in common::models() {
        assert_eq!(
            self::entries(model)[1].1,
            entries[1].1,
            "{}: another library",
            model.id()
        );
    }
    let path =
        std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("CompressorSuspension.so");
    std::fs::write(&path, &entries[1].1).unwrap();
    let nm = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&path)
        .output()
        .unwrap();
    let symbols: Vec<String> = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    assert!(!symbols.is_empty());
    let foreign: Vec<&String> = symbols
        .iter()
        .filter(|s| !s.starts_with("fmi2") && !s.starts_with("fmi3"))
        .collect();
    assert!(
        foreign.is_empty(),
        "exported beyond fmi2* and fmi3*: {foreign:?}"
    );
    // FMI 2.0: 25 common functions and 9 co-simulation functions.
    let mut expected = vec![
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
        // Model Exchange.
        "fmi2EnterEventMode",
        "fmi2NewDiscreteStates",
        "fmi2EnterContinuousTimeMode",
        "fmi2CompletedIntegratorStep",
        "fmi2SetTime",
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2GetEventIndicators",
        "fmi2GetContinuousStates",
        "fmi2GetNominalsOfContinuousStates",
    ];
    // FMI 3.0: every function of fmi3FunctionTypes.h (3.0.2), those of
    // Scheduled Execution, clocks and configuration included (they refuse).
    expected.extend([
        "fmi3ActivateModelPartition",
        "fmi3CompletedIntegratorStep",
        "fmi3DeserializeFMUState",
        "fmi3DoStep",
        "fmi3EnterConfigurationMode",
        "fmi3EnterContinuousTimeMode",
        "fmi3EnterEventMode",
        "fmi3EnterInitializationMode",
        "fmi3EnterStepMode",
        "fmi3EvaluateDiscreteStates",
        "fmi3ExitConfigurationMode",
        "fmi3ExitInitializationMode",
        "fmi3FreeFMUState",
        "fmi3FreeInstance",
        "fmi3GetAdjointDerivative",
        "fmi3GetBinary",
        "fmi3GetBoolean",
        "fmi3GetClock",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetContinuousStates",
        "fmi3GetDirectionalDerivative",
        "fmi3GetEventIndicators",
        "fmi3GetFMUState",
        "fmi3GetFloat32",
        "fmi3GetFloat64",
        "fmi3GetInt16",
        "fmi3GetInt32",
        "fmi3GetInt64",
        "fmi3GetInt8",
        "fmi3GetIntervalDecimal",
        "fmi3GetIntervalFraction",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3GetNumberOfContinuousStates",
        "fmi3GetNumberOfEventIndicators",
        "fmi3GetNumberOfVariableDependencies",
        "fmi3GetOutputDerivatives",
        "fmi3GetShiftDecimal",
        "fmi3GetShiftFraction",
        "fmi3GetString",
        "fmi3GetUInt16",
        "fmi3GetUInt32",
        "fmi3GetUInt64",
        "fmi3GetUInt8",
        "fmi3GetVariableDependencies",
        "fmi3GetVersion",
        "fmi3InstantiateCoSimulation",
        "fmi3InstantiateModelExchange",
        "fmi3InstantiateScheduledExecution",
        "fmi3Reset",
        "fmi3SerializeFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SetBinary",
        "fmi3SetBoolean",
        "fmi3SetClock",
        "fmi3SetContinuousStates",
        "fmi3SetDebugLogging",
        "fmi3SetFMUState",
        "fmi3SetFloat32",
        "fmi3SetFloat64",
        "fmi3SetInt16",
        "fmi3SetInt32",
        "fmi3SetInt64",
        "fmi3SetInt8",
        "fmi3SetIntervalDecimal",
        "fmi3SetIntervalFraction",
        "fmi3SetShiftDecimal",
        "fmi3SetShiftFraction",
        "fmi3SetString",
        "fmi3SetTime",
        "fmi3SetUInt16",
        "fmi3SetUInt32",
        "fmi3SetUInt64",
        "fmi3SetUInt8",
        "fmi3Terminate",
        "fmi3UpdateDiscreteStates",
    ]);
    assert_eq!(expected.len(), 44 + 75);
    expected.sort_unstable();
    let mut found: Vec<&str> = symbols.iter().map(String::as_str).collect();
    found.sort_unstable();
    assert_eq!(found, expected);
    let readelf = Command::new("readelf")
        .arg("-d")
        .arg(&path)
        .output()
        .unwrap();
    let needed: Vec<String> = String::from_utf8_lossy(&readelf.stdout)
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| {
            l.split('[')
                .nth(1)
                .map(|s| s.trim_end_matches(']').to_string())
        })
        .collect();
    let base = [
        "libc.so.6",
        "libm.so.6",
        "libgcc_s.so.1",
        "ld-linux-x86-64.so.2",
        "libpthread.so.0",
        "libdl.so.2",
    ];
    assert!(
        needed.iter().all(|n| base.contains(&n.as_str())),
        "{needed:?}"
    );
}

#[test]
fn packaging_is_deterministic() {
    let library = suspension_master::package::default_library().unwrap();
    for model in common::models() {
        let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("again-{}.fmu", model.id()));
        suspension_master::package::build_model_fmu(
            (model.id(), suspension_master::package::Version::Fmi2),
            &library,
            &out,
        )
        .unwrap();
        assert_eq!(
            std::fs::read(&out).unwrap(),
            std::fs::read(model.path()).unwrap(),
            "{}",
            model.id()
        );
    }
}

#[test]
fn nothing_of_the_master_is_linked_into_the_fmu_library() {
    // Panic locations and type names keep the source paths of every crate
    // compiled in, even in a stripped library: none of the master's may appear.
    let library = suspension_master::package::default_library().unwrap();
    let bytes = std::fs::read(library).unwrap();
    let found = |needle: &str| bytes.windows(needle.len()).any(|w| w == needle.as_bytes());
    for crate_path in [
        "suspension_master",
        "master/src/",
        "/fmi-0.",
        "/clap",
        "/plotters",
        "/indicatif",
        "/csv-",
        "/zip-",
        "/tempfile-",
    ] {
        assert!(!found(crate_path), "the FMU library contains {crate_path}");
    }
    // The model's own code is there (a sanity check of the search itself).
    assert!(found("src/model/"));
}
