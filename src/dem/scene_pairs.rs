//! `contact.pairs`, read raw and resolved into the
//! [`PairOverride`]s of [`super::params::Params`]: the constants of one
//! kind of contact — two species, or a species and the walls — set apart
//! from the mixing rules. A pair's normal damping is given (`gamma_n`) or
//! stated as the pair's own restitution at an impact speed, derived, as
//! for a material ([`super::scene_material`]), by inverting the
//! viscoelastic collision of [`super::restitution`] with the pair's own
//! reduced mass, reduced radius and Hertz stiffness (the reference
//! collision is the pair itself, so there is no `against`). Softening
//! scales the given and the derived damping alike, as it scales a
//! material's.

use serde::Deserialize;

use super::error::DemError;
use super::material::{mix, Material};
use super::pairs::PairOverride;
use super::params::ContactLaw;
use super::restitution::{damping_for, gamma_n_of};
use super::scene_material::{RawRestitution, GAMMA_RATIO};
use super::species::{reduced, Species};

/// One entry of `contact.pairs`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPair {
    pub between: Option<Vec<RawBody>>,
    pub friction: Option<f64>,
    pub gamma_n: Option<f64>,
    pub gamma_s: Option<f64>,
    pub restitution: Option<RawRestitution>,
}

/// One end of a pair: a species index, or `wall`.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum RawBody {
    Index(usize),
    Name(String),
}

/// The two ends of entry `at`, species first: (a, b), b None for the walls.
fn ends(between: Option<&[RawBody]>, at: &str) -> Result<(usize, Option<usize>), DemError> {
    let field = format!("{at}.between");
    let fix = "name the contact's two bodies, e.g. between: [0, 1] (species 0 with species 1) or [1, wall]";
    let Some(list) = between else { return Err(DemError::invalid(&field, "missing", fix)) };
    let body = |b: &RawBody| -> Result<Option<usize>, DemError> {
        match b {
            RawBody::Index(k) => Ok(Some(*k)),
            RawBody::Name(n) if n == "wall" => Ok(None),
            RawBody::Name(n) => Err(DemError::invalid(&field, n, "a body is a species index from 0 or `wall`")),
        }
    };
    match list {
        [x, y] => match (body(x)?, body(y)?) {
            (Some(a), Some(b)) => Ok((a.min(b), Some(a.max(b)))),
            (Some(a), None) | (None, Some(a)) => Ok((a, None)),
            (None, None) => Err(DemError::invalid(&field, "[wall, wall]", "a wall touches only spheres: name a species")),
        },
        _ => Err(DemError::invalid(&field, format!("{} bodies", list.len()), fix)),
    }
}

/// The overrides `raw` declares for a bed of `species` (its list, one
/// entry for a bed of one size; materials before softening) in walls of
/// `scene`, under `law`, softened by `damping` (= s^(−3/5)); with a line for
/// each γ_n derived from a restitution.
pub fn resolve(raw: &[RawPair], species: &[Species], scene: &Material, law: ContactLaw, damping: f64) -> Result<(Vec<PairOverride>, Vec<String>), DemError> {
    let mut out = Vec::with_capacity(raw.len());
    let mut notes = Vec::new();
    for (k, r) in raw.iter().enumerate() {
        let at = format!("contact.pairs[{k}]");
        let (a, b) = ends(r.between.as_deref(), &at)?;
        let ns = species.len();
        if a >= ns || b.is_some_and(|b| b >= ns) {
            let what = if ns == 1 { "a bed of one size has species 0 only".to_string() } else { format!("the bed's species are 0 to {}", ns - 1) };
            return Err(DemError::invalid(&format!("{at}.between"), format!("{:?}", r.between.as_deref().unwrap_or_default()), &format!("{what} (or `wall`)")));
        }
        if r.friction.is_none() && r.gamma_n.is_none() && r.gamma_s.is_none() && r.restitution.is_none() {
            return Err(DemError::invalid(&at, "no constant", "give at least one of friction, gamma_n, gamma_s, restitution, or remove the entry"));
        }
        if let (Some(g), Some(_)) = (r.gamma_n, &r.restitution) {
            return Err(DemError::invalid(&format!("{at}.gamma_n"), g, &format!("set either {at}.gamma_n or {at}.restitution, not both")));
        }
        let mut gamma_n = r.gamma_n;
        let mut gamma_s = r.gamma_s;
        if let Some(raw_e) = &r.restitution {
            if let Some(w) = &raw_e.against {
                return Err(DemError::invalid(&format!("{at}.restitution.against"), w, "a pair's restitution is of the pair itself: remove against"));
            }
            let e = raw_e.resolve(&format!("{at}.restitution"))?;
            let sa = &species[a];
            let (ma, (m_eff, r_eff), mb) = match b {
                Some(b) => (sa.material_or(scene), reduced(sa.mass(), sa.radius, species[b].mass(), species[b].radius), species[b].material_or(scene)),
                None => (sa.material_or(scene), (sa.mass(), sa.radius), *scene),
            };
            let kn = law.stiffness.kn(mix(&ma, &mb).plane_modulus, r_eff);
            let d = damping_for(e.e, law.clamp_normal);
            let g = gamma_n_of(d, kn, m_eff, e.speed);
            gamma_n = Some(g);
            gamma_s = gamma_s.or(Some(GAMMA_RATIO * g));
            let name = PairOverride { a, b, friction: None, gamma_n: None, gamma_s: None }.name();
            notes.push(format!(
                "{at} {name}: gamma_n = {g:.6e} kg s^-1 m^-1/2, gamma_s = {:.6e}, from its restitution (e = {} at {} m/s, m_eff = {m_eff:.6e} kg, R_eff = {r_eff:.6e} m, D = {d:.6})",
                gamma_s.unwrap_or(g),
                e.e,
                e.speed
            ));
        }
        out.push(PairOverride { a, b, friction: r.friction, gamma_n: gamma_n.map(|g| g * damping), gamma_s: gamma_s.map(|g| g * damping) });
    }
    Ok((out, notes))
}
