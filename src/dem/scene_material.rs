//! The material keys of a scene (`material`, and a species' own
//! `particles.species[k].material`), read raw and resolved into the
//! [`Material`]s that [`super::scene`] puts into [`super::params::Params`]
//! (before `material.softening`, which the scene applies to all alike).
//!
//! Normal damping is given as γ_n (paper Eq. 1) or as a coefficient of
//! restitution at an impact speed (`restitution: {e, speed, against}`),
//! from which γ_n is derived for the material's reference collision by
//! inverting the viscoelastic collision of [`super::restitution`]:
//! `against: sphere` (the default) two spheres of the material head-on,
//! `against: wall` one of them on a wall of the scene's material. The
//! reference spheres are a species' own (for its own material) or, for the
//! scene's material, the bed's when it is of one size, or else the species
//! that give no material of their own, which must then share a radius and
//! density. The law's restitution depends on the speed and the pair, so the
//! stated e holds at that speed for that pair; other speeds and pairs get
//! what the derived γ_n gives them (e.g. a sphere on a wall of its own
//! material bounces higher than two spheres: D is 2^0.7 = 1.62 times
//! smaller). The stiffness reading (`contact.stiffness`) and the contact
//! end (`contact.clamp_normal`) enter the derivation, so a stated
//! restitution holds under either. A γ_s left out follows a derived γ_n at
//! the paper's ratio γ_s/γ_n = 1.098e4/3.660e3 = 3 (Table 1).

use serde::Deserialize;

use super::error::DemError;
use super::material::Material;
use super::params::ContactLaw;
use super::restitution::{damping_for, gamma_n_of, MIN_RESTITUTION};

/// The paper's ratio γ_s/γ_n (Table 1), which a γ_s left out keeps when
/// γ_n is derived from a restitution.
pub const GAMMA_RATIO: f64 = 1.098e4 / 3.660e3;

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    pub young: Option<f64>,
    pub poisson: Option<f64>,
    pub friction: Option<f64>,
    pub gamma_n: Option<f64>,
    pub gamma_s: Option<f64>,
    pub restitution: Option<RawRestitution>,
    pub softening: Option<f64>,
}

/// `material.restitution`: a coefficient of restitution at an impact speed.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRestitution {
    pub e: Option<f64>,
    pub speed: Option<f64>,
    pub against: Option<String>,
}

/// The reference collision of a stated restitution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Against {
    /// Two spheres of the material, head-on.
    Sphere,
    /// One sphere on a wall of the scene's material.
    Wall,
}

/// A validated `restitution`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restitution {
    /// Coefficient of restitution, in [0.05, 1].
    pub e: f64,
    /// Impact speed at which it holds, m/s.
    pub speed: f64,
    pub against: Against,
}

impl RawRestitution {
    pub(super) fn resolve(&self, at: &str) -> Result<Restitution, DemError> {
        let e = self.e.ok_or_else(|| DemError::invalid(&format!("{at}.e"), "missing", "give the coefficient of restitution, e.g. e: 0.9"))?;
        if !(MIN_RESTITUTION..=1.0).contains(&e) {
            return Err(DemError::invalid(&format!("{at}.e"), e, &format!("use a coefficient in [{MIN_RESTITUTION}, 1], e.g. 0.9 (1: no normal damping)")));
        }
        let speed = self.speed.ok_or_else(|| {
            DemError::invalid(&format!("{at}.speed"), "missing", "give the impact speed at which e holds, m/s, e.g. speed: 0.5 (this law's restitution falls as the speed grows)")
        })?;
        if !(speed.is_finite() && speed > 0.0) {
            return Err(DemError::invalid(&format!("{at}.speed"), speed, "use an impact speed > 0 m/s, e.g. 0.5"));
        }
        let against = match self.against.as_deref() {
            None | Some("sphere") => Against::Sphere,
            Some("wall") => Against::Wall,
            Some(other) => return Err(DemError::invalid(&format!("{at}.against"), other, "use `sphere` (two spheres of the material) or `wall` (one on a wall)")),
        };
        Ok(Restitution { e, speed, against })
    }
}

/// A sphere of a reference collision: radius, m, and density, kg/m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    pub radius: f64,
    pub density: f64,
}

impl Sphere {
    fn mass(&self) -> f64 {
        self.density * 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3)
    }
}

/// One material resolved: its constants (γ_n derived where a restitution
/// gives it) and, then, a line saying what was derived.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    pub material: Material,
    pub note: Option<String>,
}

/// The γ_n, kg s⁻¹ m⁻¹ᐟ², of material `own` (its γ_n unused) whose
/// reference collision `r` of spheres `sphere` has restitution `r.e` at
/// `r.speed`, under `law`. `wall`: the walls' material (γ_n known), None
/// when `own` is it (the scene's material).
pub fn derive_gamma_n(r: &Restitution, own: &Material, wall: Option<&Material>, sphere: Sphere, law: ContactLaw, at: &str) -> Result<f64, DemError> {
    let d = damping_for(r.e, law.clamp_normal);
    let m = sphere.mass();
    match (r.against, wall) {
        (Against::Sphere, _) => {
            let kn = law.stiffness.kn(own.plane_modulus(), 0.5 * sphere.radius);
            Ok(gamma_n_of(d, kn, 0.5 * m, r.speed))
        }
        (Against::Wall, None) => Ok(gamma_n_of(d, law.stiffness.kn(own.plane_modulus(), sphere.radius), m, r.speed)),
        (Against::Wall, Some(w)) => {
            let plane = 2.0 / (1.0 / own.plane_modulus() + 1.0 / w.plane_modulus());
            let pair = gamma_n_of(d, law.stiffness.kn(plane, sphere.radius), m, r.speed);
            // the pair's damping is √(γ_own γ_wall) (material::mix)
            if w.gamma_n <= 0.0 {
                return Err(DemError::invalid(
                    &format!("{at}.restitution.against"),
                    "wall",
                    "the walls' material has gamma_n = 0, so no γ_n of this one damps a wall contact: state the restitution against: sphere, or give the walls a gamma_n",
                ));
            }
            Ok(pair * pair / w.gamma_n)
        }
    }
}

/// Resolves one material's keys over `base`: `inherited` is the restitution
/// `base`'s γ_n came from (a species inherits it with the base's other
/// keys), `base_gamma_s` the γ_s the base was given explicitly; `sphere` the
/// reference spheres, if any, `wall` the walls' material (for the scene's
/// own material, None: it is the walls').
#[allow(clippy::too_many_arguments)]
pub fn resolve(
    raw: &RawMaterial,
    base: &Material,
    inherited: Option<Restitution>,
    base_gamma_s: Option<f64>,
    sphere: Result<Sphere, DemError>,
    wall: Option<&Material>,
    law: ContactLaw,
    at: &str,
) -> Result<(Resolved, Option<Restitution>), DemError> {
    let own = raw.restitution.as_ref().map(|r| r.resolve(&format!("{at}.restitution"))).transpose()?;
    if let (Some(g), Some(_)) = (raw.gamma_n, &own) {
        return Err(DemError::invalid(&format!("{at}.gamma_n"), g, &format!("set either {at}.gamma_n or {at}.restitution, not both")));
    }
    let mut m = Material {
        young: raw.young.unwrap_or(base.young),
        poisson: raw.poisson.unwrap_or(base.poisson),
        friction: raw.friction.unwrap_or(base.friction),
        gamma_n: raw.gamma_n.unwrap_or(base.gamma_n),
        gamma_s: raw.gamma_s.unwrap_or(base.gamma_s),
    };
    let spec = if raw.gamma_n.is_some() { None } else { own.or(inherited) };
    let Some(r) = spec else { return Ok((Resolved { material: m, note: None }, None)) };
    let sphere = sphere?;
    let gamma_n = derive_gamma_n(&r, &m, wall, sphere, law, at)?;
    m.gamma_n = gamma_n;
    m.gamma_s = raw.gamma_s.or(base_gamma_s).unwrap_or(GAMMA_RATIO * gamma_n);
    let what = match r.against {
        Against::Sphere => "two spheres",
        Against::Wall => "a sphere on a wall",
    };
    let from = if own.is_some() { format!("{at}.restitution") } else { "material.restitution".to_string() };
    let note = format!(
        "{at}: gamma_n = {:.6e} kg s^-1 m^-1/2, gamma_s = {:.6e}, from {from} (e = {} at {} m/s, {what} of R = {} m, {} kg/m^3, D = {:.6})",
        m.gamma_n,
        m.gamma_s,
        r.e,
        r.speed,
        sphere.radius,
        sphere.density,
        damping_for(r.e, law.clamp_normal)
    );
    Ok((Resolved { material: m, note: Some(note) }, Some(r)))
}
