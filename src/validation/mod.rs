//! Physics validation: each case runs the engine and compares a number with
//! an analytic or independently computed reference, with a stated tolerance.
//! Shared by `cargo test` (at [`Resolution::Quick`]) and `pdlab validate`
//! (at [`Resolution::Full`]); the table it returns is printed by the binary.
//!
//! - [`collisions`]: Hertz contact time and peak overlap, elastic and
//!   viscoelastic restitution (reference from [`theory`]), rolling at 5/7 v₀.
//! - [`system`]: the empty box against Eq. 5, energy conservation and the
//!   driven energy balance, the weight of a static bed.
//! - [`mixtures`]: beds of several species: unequal collisions against
//!   Hertz and the viscoelastic theory with reduced mass and radius, angular
//!   momentum of an oblique collision, energy of a bouncing mixture, the
//!   weight of a binary bed.
//! - [`materials`]: beds of two materials: steel against glass and glass on
//!   the steel walls against Hertz with the two-body modulus and the
//!   viscoelastic theory at the mixed damping, sliding at the mixed
//!   friction, energy and weight of a steel-glass bed.
//! - [`restitution`]: stated restitutions (`material.restitution`), read
//!   by the scene reader and measured in the engine's collisions, under
//!   each option that enters the derivation, and the paper's steel's round
//!   trip.

pub mod collisions;
pub mod materials;
pub mod mixtures;
pub mod restitution;
pub mod system;
pub mod theory;

use crate::dem::deposit::{deposit, Bed, DepositionParams};
use crate::dem::{DemError, Drive, Params};

/// How hard a case works: `Quick` for the test suite, `Full` for `pdlab validate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Resolution {
    Quick,
    Full,
}

/// One compared number.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    pub name: String,
    pub measured: f64,
    pub reference: f64,
    /// Allowed |measured − reference| (absolute) or relative, see `relative`.
    pub tolerance: f64,
    pub relative: bool,
}

impl Check {
    pub fn rel(name: impl Into<String>, measured: f64, reference: f64, tolerance: f64) -> Self {
        Check { name: name.into(), measured, reference, tolerance, relative: true }
    }

    pub fn abs(name: impl Into<String>, measured: f64, reference: f64, tolerance: f64) -> Self {
        Check { name: name.into(), measured, reference, tolerance, relative: false }
    }

    /// The error in the unit of the tolerance.
    pub fn error(&self) -> f64 {
        let d = (self.measured - self.reference).abs();
        if self.relative {
            d / self.reference.abs()
        } else {
            d
        }
    }

    pub fn pass(&self) -> bool {
        self.error() <= self.tolerance
    }
}

/// The deposited bed the bed cases use: 250 spheres settled at δt = 2e-7 s
/// for `Full`, 60 spheres settled at δt = 4e-7 s for `Quick`. A settled bed
/// is a static equilibrium, independent of the settling step; the cases then
/// run at the paper's δt.
pub fn bed(res: Resolution) -> Result<(Params, Bed), DemError> {
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    let mut dp = DepositionParams::default();
    if res == Resolution::Quick {
        p.n = 60;
        dp.dt = Some(4e-7);
    } else {
        dp.dt = Some(2e-7);
    }
    let b = deposit(&p, &dp)?;
    Ok((p, b))
}

/// Every case; a case that fails to run is reported as an error.
pub fn run_all(res: Resolution) -> Result<Vec<Check>, DemError> {
    let cases: Vec<fn(Resolution) -> Result<Vec<Check>, DemError>> = vec![
        system::empty_box,
        collisions::elastic,
        collisions::viscoelastic,
        system::energy,
        system::static_bed,
        collisions::rolling,
        mixtures::unequal_collisions,
        mixtures::oblique,
        mixtures::energy,
        mixtures::static_bed,
        materials::unlike_collisions,
        materials::on_steel,
        materials::sliding,
        materials::energy,
        materials::static_bed,
        restitution::stated,
        restitution::pairs,
    ];
    use rayon::prelude::*;
    let out: Result<Vec<Vec<Check>>, DemError> = cases.par_iter().map(|c| c(res)).collect();
    Ok(out?.into_iter().flatten().collect())
}

/// The table `pdlab validate` prints.
pub fn table(checks: &[Check]) -> String {
    let mut s = format!("{:<58} {:>14} {:>14} {:>10} {:>10}  {}\n", "case", "measured", "reference", "error", "tolerance", "pass");
    for c in checks {
        s += &format!(
            "{:<58} {:>14.8e} {:>14.8e} {:>10.2e} {:>10.1e}{} {}\n",
            c.name,
            c.measured,
            c.reference,
            c.error(),
            c.tolerance,
            if c.relative { "r" } else { "a" },
            if c.pass() { "ok" } else { "FAIL" }
        );
    }
    s
}
