//! Value references are what importers store in their models and scripts:
//! once published they never move. Each model's list is the one its FMU
//! shipped (its modelDescription.xml); new variables are appended after it.
//! Every model of the registry must have its list here.

use compressor_suspension::fmi2::models::REGISTRY;
use compressor_suspension::fmi2::table::value_reference_in;

/// The published variables of each model: name and value reference.
const FROZEN: &[(&str, &[(&str, u32)])] = &[("CompressorSuspension", COMPRESSOR_SUSPENSION)];

/// CompressorSuspension's first release (value references 0..87).
const COMPRESSOR_SUSPENSION: &[(&str, u32)] = &[
    ("time", 0),
    ("body.mass", 1),
    ("body.Ixx", 2),
    ("body.Iyy", 3),
    ("body.Izz", 4),
    ("body.Ixy", 5),
    ("body.Ixz", 6),
    ("body.Iyz", 7),
    ("body.cgHeight", 8),
    ("mount.arrangement", 9),
    ("mount.a", 10),
    ("mount.b", 11),
    ("mount.L", 12),
    ("mount.gravityStiffness", 13),
    ("spring.mode", 14),
    ("spring.d", 15),
    ("spring.D", 16),
    ("spring.Na", 17),
    ("spring.xi", 18),
    ("spring.material", 19),
    ("spring.K", 20),
    ("spring.kLateral", 21),
    ("spring.C1", 22),
    ("spring.loadedLength", 23),
    ("damping.model", 24),
    ("damping.beta", 25),
    ("damping.alpha", 26),
    ("excitation.type", 27),
    ("excitation.amplitude", 28),
    ("piston.mass", 29),
    ("crank.radius", 30),
    ("crank.rodLength", 31),
    ("unbalance.me", 32),
    ("force.height", 33),
    ("sensor.x", 34),
    ("sensor.y", 35),
    ("sensor.z", 36),
    ("crank.speed", 37),
    ("env.gravity", 38),
    ("start.mode", 39),
    ("rms.startTime", 40),
    ("derived.spring.K", 41),
    ("derived.spring.kLateral", 42),
    ("derived.spring.hs", 43),
    ("derived.spring.L0", 44),
    ("derived.spring.C", 45),
    ("derived.spring.safetyFactor", 46),
    ("derived.spring.bucklingMargin", 47),
    ("derived.spring.sag", 48),
    ("derived.mode.f1", 49),
    ("derived.mode.f2", 50),
    ("derived.mode.f3", 51),
    ("derived.mode.f4", 52),
    ("derived.mode.f5", 53),
    ("derived.mode.f6", 54),
    ("sensor.ax", 55),
    ("sensor.ay", 56),
    ("sensor.az", 57),
    ("cg.ax", 58),
    ("cg.ay", 59),
    ("cg.az", 60),
    ("cg.alphaX", 61),
    ("cg.alphaY", 62),
    ("cg.alphaZ", 63),
    ("cg.x", 64),
    ("cg.y", 65),
    ("cg.z", 66),
    ("cg.phi", 67),
    ("cg.theta", 68),
    ("cg.psi", 69),
    ("cg.vx", 70),
    ("cg.vy", 71),
    ("cg.vz", 72),
    ("cg.omegaX", 73),
    ("cg.omegaY", 74),
    ("cg.omegaZ", 75),
    ("base.Fx", 76),
    ("base.Fy", 77),
    ("base.Fz", 78),
    ("base.Mx", 79),
    ("base.My", 80),
    ("base.Mz", 81),
    ("rms.x", 82),
    ("rms.y", 83),
    ("rms.z", 84),
    ("rms.objective", 85),
    ("crank.angle", 86),
    ("mount.excursion", 87),
];

#[test]
fn every_model_has_frozen_value_references() {
    let frozen: Vec<&str> = FROZEN.iter().map(|(id, _)| *id).collect();
    let served: Vec<&str> = REGISTRY.iter().map(|e| e.identifier).collect();
    assert_eq!(frozen, served);
}

#[test]
fn every_published_variable_keeps_its_value_reference() {
    for (entry, (id, list)) in REGISTRY.iter().zip(FROZEN) {
        assert_eq!(entry.identifier, *id);
        let table = (entry.variables)();
        for (name, reference) in *list {
            assert_eq!(
                value_reference_in(&table, name),
                Some(*reference),
                "{id}: {name}"
            );
            let declared = format!("name=\"{name}\" valueReference=\"{reference}\"");
            assert!(entry.description.contains(&declared), "{id}: {declared}");
        }
    }
}

#[test]
fn new_variables_come_after_the_published_ones() {
    for (entry, (id, list)) in REGISTRY.iter().zip(FROZEN) {
        let table = (entry.variables)();
        let names: Vec<&str> = table.iter().map(|v| v.name).collect();
        let frozen: Vec<&str> = list.iter().map(|(name, _)| *name).collect();
        assert!(names.len() >= frozen.len(), "{id}");
        assert_eq!(names[..frozen.len()], frozen[..], "{id}");
        // A list is the table's first variables in order: 0, 1, 2, ...
        assert!(
            list.iter().enumerate().all(|(k, (_, r))| *r == k as u32),
            "{id}"
        );
    }
}
