//! Variable names the model-specific tests use, written out (the interface
//! under test, not read from the tables that define it).

/// The shell motion at B: CompressorSuspension's inputs, the outputs of
/// CompressorShell and CompressorInShell.
pub const SHELL_MOTION: [&str; 12] = [
    "shell.x",
    "shell.y",
    "shell.z",
    "shell.phi",
    "shell.theta",
    "shell.psi",
    "shell.vx",
    "shell.vy",
    "shell.vz",
    "shell.omegaX",
    "shell.omegaY",
    "shell.omegaZ",
];

/// The springs' load on the shell: compressor outputs.
pub const BASE: [&str; 6] = [
    "base.Fx", "base.Fy", "base.Fz", "base.Mx", "base.My", "base.Mz",
];

/// The load at B: CompressorShell's inputs (connected to [`BASE`]).
pub const LOAD: [&str; 6] = [
    "load.Fx", "load.Fy", "load.Fz", "load.Mx", "load.My", "load.Mz",
];

/// The load into the cabinet through the grommets.
pub const CABINET: [&str; 6] = [
    "cabinet.Fx",
    "cabinet.Fy",
    "cabinet.Fz",
    "cabinet.Mx",
    "cabinet.My",
    "cabinet.Mz",
];

/// The compressor's sensor acceleration.
pub const SENSOR: [&str; 3] = ["sensor.ax", "sensor.ay", "sensor.az"];

/// The shell sensor's acceleration.
pub const SHELL_SENSOR: [&str; 3] = ["shellSensor.ax", "shellSensor.ay", "shellSensor.az"];
