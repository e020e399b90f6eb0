//! The blocks' ports as data: each [`Terminal`] groups the inputs and
//! outputs that connect to one other block as one connection (FMI 3.0
//! writes them as terminals), so that a tool connects the compressor to the
//! shell in one step instead of eighteen signals by hand.
//!
//! A terminal's members are the inputs and outputs whose names start with
//! one of its prefixes (and with none of its exceptions); a member is named by the last part of its name, so
//! the two ends of a connection match member by member (`shell.x` of the
//! compressor, an input, is member `x`; so is `shell.x` of the shell, its
//! output; `base.Fx` of the compressor and `load.Fx` of the shell are both
//! `Fx`).

use crate::blocks::{Causality, Variable};

/// One port of a block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Terminal {
    /// Its name in the block.
    pub name: &'static str,
    /// What it connects to: both ends of a connection share it.
    pub kind: &'static str,
    /// What it is.
    pub description: &'static str,
    /// The variable-name prefixes of its members.
    pub prefixes: &'static [&'static str],
    /// Prefixes of the variables among them that are no members.
    pub except: &'static [&'static str],
}

/// Both ends of the compressor's mount: the shell motion and the spring load.
pub const MOUNT_KIND: &str = "compressor-suspension.mount";
/// The shell's seat in the cabinet: the force and moment into the cabinet.
pub const CABINET_KIND: &str = "compressor-suspension.cabinet";
/// The crank shaft: its speed and the speed's rate.
pub const SHAFT_KIND: &str = "compressor-suspension.shaft";

/// The compressor's mount on the shell: shell motion in, spring load out.
pub const COMPRESSOR_MOUNT: Terminal = Terminal {
    name: "shellMount",
    kind: MOUNT_KIND,
    description: "The four springs' seat on the shell: the shell's motion at B in, the springs' load on the shell at B out",
    prefixes: &["shell.", "base."],
    except: &[],
};

/// The shell's side of the mount: the springs' load in, the shell motion out.
pub const SHELL_MOUNT: Terminal = Terminal {
    name: "compressorMount",
    kind: MOUNT_KIND,
    description: "The four springs' seat on the shell: the springs' load at B in, the shell's motion at B out",
    prefixes: &["shell.", "load."],
    // The shell's accelerations (ax, ay, az, alphaX, ...): the compressor
    // takes the motion and velocity only.
    except: &["shell.a"],
};

/// The shell's grommets on the cabinet: the force and moment into it.
pub const CABINET: Terminal = Terminal {
    name: "cabinetMount",
    kind: CABINET_KIND,
    description:
        "The grommets' seat on the cabinet: the force and moment the shell puts into the cabinet",
    prefixes: &["cabinet."],
    except: &[],
};

/// The crank shaft as a driven block sees it: speed and its rate in.
pub const DRIVEN_SHAFT: Terminal = Terminal {
    name: "shaft",
    kind: SHAFT_KIND,
    description: "The crank shaft: the crank speed and its rate in (from the drive)",
    prefixes: &["crank.speed"],
    except: &[],
};

/// The crank shaft as the drive sees it: speed and its rate out.
pub const DRIVING_SHAFT: Terminal = Terminal {
    name: "shaft",
    kind: SHAFT_KIND,
    description: "The crank shaft: the crank speed and its rate out (to the compressor)",
    prefixes: &["crank.speed"],
    except: &[],
};

impl Terminal {
    /// The members among `variables`: `(variable, member name)`, each an
    /// input or an output whose name starts with one of the prefixes, named
    /// by the last part of its name.
    pub fn members<'a, S>(&self, variables: &'a [Variable<S>]) -> Vec<(&'a Variable<S>, &'a str)> {
        variables
            .iter()
            .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
            .filter(|v| {
                self.prefixes
                    .iter()
                    .any(|prefix| v.name.starts_with(prefix))
            })
            .filter(|v| !self.except.iter().any(|prefix| v.name.starts_with(prefix)))
            .map(|v| (v, v.name.rsplit('.').next().unwrap_or(v.name)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::compressor_shell::CompressorShell;
    use crate::blocks::compressor_suspension::CompressorSuspension;
    use crate::blocks::Block;

    #[test]
    fn the_mount_matches_member_by_member_with_opposite_causality() {
        let compressor = COMPRESSOR_MOUNT.members(&CompressorSuspension::interface().variables);
        let shell = SHELL_MOUNT.members(&CompressorShell::interface().variables);
        assert_eq!(compressor.len(), 18);
        assert_eq!(shell.len(), 18);
        assert!(shell
            .iter()
            .all(|(_, m)| compressor.iter().any(|(_, n)| n == m)));
        for (v, member) in &compressor {
            let (w, _) = shell
                .iter()
                .find(|(_, m)| m == member)
                .unwrap_or_else(|| panic!("the shell has no member {member}"));
            assert_ne!(v.causality, w.causality, "{member}");
            assert_eq!(v.unit, w.unit, "{member}");
        }
    }
}
