//! Resolved, validated simulation parameters (SI units) and the constants the
//! contact loop derives from them. Built by [`super::scene`] from YAML or by
//! code directly; consumed by [`super::engine`] and [`super::deposit`].

use serde::Serialize;
use super::contact::ContactConsts;
use super::error::DemError;
pub use super::material::Material;
use super::material::mix;
use super::pairs::{self, PairOverride};
use super::species::{reduced, Species};

/// One kind of contact a bed can make ([`Params::contact_kinds`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKind {
    /// Reduced mass, kg (the sphere's own against a wall).
    pub m_eff: f64,
    /// A sphere against a wall.
    pub wall: bool,
    /// Its constants: k_n, damping, friction.
    pub consts: ContactConsts,
}

/// How k_n of Eq. 1 is read. The paper prints k_n = (2/3) E √(R/2)/(1−ν²) but
/// defines R by R⁻¹ = R_i⁻¹ + R_j⁻¹; the two disagree by √2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StiffnessModel {
    /// k_n = (2/3) E √R_eff /(1−ν²), R_eff the reduced radius (R_i against a
    /// wall). This is Hertz's law for two bodies of the same material and equals
    /// the paper's printed formula when its R is the particle radius. Default.
    Hertz,
    /// k_n = (2/3) E √(R_eff/2) /(1−ν²): the printed formula with the printed
    /// definition of R taken literally (√2 softer).
    PaperLiteral,
}

impl StiffnessModel {
    /// Normal stiffness k_n, N m⁻³ᐟ², of a contact of plane modulus `e`, Pa,
    /// and reduced radius `r_eff`, m, as this reading of Eq. 1 has it.
    pub fn kn(self, e: f64, r_eff: f64) -> f64 {
        let r = match self {
            StiffnessModel::Hertz => r_eff,
            StiffnessModel::PaperLiteral => r_eff / 2.0,
        };
        2.0 / 3.0 * e * r.sqrt()
    }
}

/// Contact-law options that change results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactLaw {
    pub stiffness: StiffnessModel,
    /// Clamp the normal force at zero (never attractive). Default true; the
    /// unclamped Kuwabara–Kono law pulls the spheres together as they separate.
    pub clamp_normal: bool,
}

impl Default for ContactLaw {
    fn default() -> Self {
        ContactLaw { stiffness: StiffnessModel::Hertz, clamp_normal: true }
    }
}

/// Prismatic box (paper §3): floor at z_box, walls at x = 0, Lx and y = 0, Ly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoxGeom {
    /// Inner side along x, m.
    pub lx: f64,
    /// Inner side along y, m.
    pub ly: f64,
    /// Inner height, m.
    pub lz: f64,
}

/// Primary system (paper Eq. 3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sdof {
    /// Primary mass M, kg (box included).
    pub m: f64,
    /// Spring K, N/m.
    pub k: f64,
    /// Dashpot C, N s/m.
    pub c: f64,
}

impl Sdof {
    pub fn paper(c: f64) -> Self {
        Sdof { m: 2.37, k: 21500.0, c }
    }
}

/// How the box moves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Drive {
    /// Box on the primary mass, base u = U cos ωt (paper Eq. 3). `f` in Hz, `u` in m.
    Coupled { f: f64, u: f64 },
    /// Prescribed box motion z = A sin ωt (shaker test, no spring). `f` Hz, `a` m.
    Shaker { f: f64, a: f64 },
    /// The box does not move.
    Fixed,
}

impl Drive {
    /// Drive angular frequency ω, rad/s (0 for a fixed box).
    pub fn omega(&self) -> f64 {
        match *self {
            Drive::Coupled { f, .. } | Drive::Shaker { f, .. } => 2.0 * std::f64::consts::PI * f,
            Drive::Fixed => 0.0,
        }
    }
}

/// Run-time guards (stated fractions; see [`super::checks`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Guards {
    /// Largest allowed overlap as a fraction of the radius; the run stops above it.
    pub max_overlap: f64,
    /// Minimum steps per Hertz contact time at `max_impact_speed`.
    pub min_steps_per_contact: f64,
    /// Largest expected impact speed, m/s; `None` = estimate from the drive.
    pub max_impact_speed: Option<f64>,
}

impl Default for Guards {
    fn default() -> Self {
        Guards { max_overlap: 0.1, min_steps_per_contact: 30.0, max_impact_speed: None }
    }
}

/// Adaptive time stepping (`time.adaptive`, issue 6): while no contact is
/// active, a step may be a whole multiple of δt as long as no contact can
/// begin during it (see [`super::adaptive`]). Time stays on the δt grid, so
/// samples fall where they would without it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Adaptive {
    /// Longest step, as a multiple of δt (≥ 1; 1 turns it off).
    pub max_factor: u32,
    /// Fraction of the guaranteed contact-free displacement one long step may
    /// use, in (0, 1]: the rest absorbs the change of speeds during the step.
    pub margin: f64,
}

impl Default for Adaptive {
    fn default() -> Self {
        Adaptive { max_factor: 64, margin: 0.5 }
    }
}

/// Everything a run needs, validated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Params {
    /// Number of spheres (with `species`, their sum).
    pub n: usize,
    /// Sphere radius R, m; with `species`, the largest of theirs (the R of
    /// the neighbour lists' skin and cells).
    pub radius: f64,
    /// Sphere density, kg/m³ (with `species`, each species has its own).
    pub density: f64,
    /// Spheres of several sizes or densities (`particles.species`, in
    /// [`super::species`]); None: all N of `radius` and `density`. Left out
    /// of the serialisation when unset, so monodisperse runs keep their
    /// cache keys.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub species: Option<Vec<Species>>,
    pub material: Material,
    pub law: ContactLaw,
    pub geom: BoxGeom,
    pub sdof: Sdof,
    pub drive: Drive,
    /// Gravity g, m/s², acting along −z.
    pub gravity: f64,
    /// Time step δt, s.
    pub dt: f64,
    /// Verlet-list skin as a fraction of R.
    pub skin: f64,
    /// Track orientations (unit quaternions); forces never depend on them.
    pub orientations: bool,
    pub guards: Guards,
    /// Adaptive time steps (None: every step is δt). Left out of the
    /// serialisation when unset, so runs without it keep their cache keys.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<Adaptive>,
    /// Start on the linear steady orbit (`time.linear_start`, issue 6): the
    /// primary mass at t = 0 where the steady response of the linear system
    /// of mass M + φ m_p, dashpot C and spring K puts it, the bed moving
    /// with the box; φ (dimensionless, 0 ≤ φ ≤ 2) is the value. None: from
    /// rest at the static equilibrium (the paper's start). Coupled drive
    /// only; left out of the serialisation when unset, so runs without it
    /// keep their cache keys.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linear_start: Option<f64>,
    /// Contacts whose constants are set apart from the mixing rules
    /// (`contact.pairs`, [`super::pairs`]), at most one per kind of contact.
    /// Left out of the serialisation when empty, so runs without them keep
    /// their cache keys.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pairs: Vec<PairOverride>,
}

impl Params {
    /// The paper's scene (250 spheres, Table 1) with the given box height,
    /// dashpot and drive.
    pub fn paper(lz: f64, c: f64, drive: Drive) -> Self {
        Params {
            n: 250,
            radius: 0.003,
            density: 8030.0,
            material: Material::paper(),
            law: ContactLaw::default(),
            geom: BoxGeom { lx: 0.03675, ly: 0.03675, lz },
            sdof: Sdof::paper(c),
            drive,
            gravity: 9.8,
            dt: 8.75e-8,
            skin: 0.1,
            orientations: false,
            guards: Guards::default(),
            adaptive: None,
            linear_start: None,
            species: None,
            pairs: Vec::new(),
        }
    }

    /// The species of the bed: `species`, or one of N spheres of `radius`
    /// and `density`.
    pub fn species_list(&self) -> Vec<Species> {
        match &self.species {
            Some(s) => s.clone(),
            None => vec![Species { n: self.n, radius: self.radius, density: self.density, material: None }],
        }
    }

    /// The smallest sphere radius, m (`radius` for one size): the R that
    /// `checks.max_overlap` and the overlap tolerances are fractions of.
    pub fn r_min(&self) -> f64 {
        match &self.species {
            Some(s) => s.iter().map(|s| s.radius).fold(f64::INFINITY, f64::min),
            None => self.radius,
        }
    }

    /// Radius of each sphere, m, in index order.
    pub fn radii(&self) -> Vec<f64> {
        self.species_list().iter().flat_map(|s| std::iter::repeat_n(s.radius, s.n)).collect()
    }

    /// The top of a bed at `positions` (box frame), m: the highest centre
    /// plus its radius.
    pub fn bed_top(&self, positions: &[[f64; 3]]) -> f64 {
        match &self.species {
            None => positions.iter().map(|q| q[2]).fold(f64::NEG_INFINITY, f64::max) + self.radius,
            Some(_) => positions.iter().zip(self.radii()).map(|(q, r)| q[2] + r).fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// Every kind of contact the bed can make, with its reduced mass and
    /// constants: sphere–sphere for each pair of species, then sphere–wall
    /// for each species (one size: R/2 and m/2 between spheres, R and m at a
    /// wall). What the time-step checks take the shortest contact time over.
    pub fn contact_kinds(&self) -> Vec<ContactKind> {
        let kind = |a, b: Option<usize>| {
            let (m_eff, consts) = self.kind_consts(a, b);
            ContactKind { m_eff, wall: b.is_none(), consts }
        };
        let ns = self.species.as_ref().map_or(1, Vec::len);
        let mut out: Vec<ContactKind> = (0..ns).flat_map(|a| (a..ns).map(move |b| (a, b))).map(|(a, b)| kind(a, Some(b))).collect();
        out.extend((0..ns).map(|a| kind(a, None)));
        out
    }

    /// The contact of species `a` with species `b` (None: a wall): its
    /// reduced mass, kg, and its constants, the materials mixed and then
    /// `contact.pairs` applied. One size: m/2 and R/2 between spheres, m and
    /// R at a wall; species: [`reduced`] between spheres, the sphere's own
    /// at a wall, of the walls' material. What [`super::species::Sizes`]
    /// tabulates and the time-step checks read.
    pub fn kind_consts(&self, a: usize, b: Option<usize>) -> (f64, ContactConsts) {
        let w = &self.material;
        let (m_eff, r, ma, mb) = match (&self.species, b) {
            (None, Some(_)) => (0.5 * self.particle_mass(), self.radius / 2.0, *w, *w),
            (None, None) => (self.particle_mass(), self.radius, *w, *w),
            (Some(l), Some(b)) => {
                let (sa, sb) = (&l[a], &l[b]);
                let (m, r) = reduced(sa.mass(), sa.radius, sb.mass(), sb.radius);
                (m, r, sa.material_or(w), sb.material_or(w))
            }
            (Some(l), None) => (l[a].mass(), l[a].radius, l[a].material_or(w), *w),
        };
        (m_eff, pairs::apply(&self.pairs, a, b, self.contact(&ma, &mb, r)))
    }

    /// The constants of a contact between bodies of materials `a` and `b`
    /// (mixed by [`mix`]; a wall is of `self.material`) with reduced radius
    /// `r_eff`, m.
    pub fn contact(&self, a: &Material, b: &Material, r_eff: f64) -> ContactConsts {
        let m = mix(a, b);
        ContactConsts { kn: self.stiffness_with(m.plane_modulus, r_eff), gamma_n: m.gamma_n, gamma_s: m.gamma_s, mu: m.friction, clamp: self.law.clamp_normal }
    }

    /// Mass of one sphere, kg (of one size; see [`Self::species_list`]).
    pub fn particle_mass(&self) -> f64 {
        self.density * 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3)
    }

    /// Total particle mass m_p, kg.
    pub fn total_particle_mass(&self) -> f64 {
        match &self.species {
            None => self.n as f64 * self.particle_mass(),
            Some(s) => s.iter().map(|s| s.n as f64 * s.mass()).sum(),
        }
    }

    /// Normal stiffness k_n, N m⁻³ᐟ², for reduced radius `r_eff` (Eq. 1).
    pub fn stiffness(&self, r_eff: f64) -> f64 {
        self.stiffness_with(self.material.plane_modulus(), r_eff)
    }

    /// Normal stiffness k_n, N m⁻³ᐟ², of a contact of plane modulus `e`, Pa
    /// (E/(1−ν²) of one material, [`super::material::Mixed`] of two), and
    /// reduced radius `r_eff`, m (Eq. 1, read as `contact.stiffness` says).
    pub fn stiffness_with(&self, e: f64, r_eff: f64) -> f64 {
        self.law.stiffness.kn(e, r_eff)
    }

    /// Sphere–sphere k_n (R_eff = R/2).
    pub fn kn_pair(&self) -> f64 {
        self.stiffness(self.radius / 2.0)
    }

    /// Sphere–wall k_n (R_eff = R, the infinite-radius limit).
    pub fn kn_wall(&self) -> f64 {
        self.stiffness(self.radius)
    }

    /// Checks every field; the error names the field, the value and the fix.
    pub fn validate(&self) -> Result<(), DemError> {
        let pos = |field: &str, v: f64| -> Result<(), DemError> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(DemError::invalid(field, v, "must be a finite number > 0"))
            }
        };
        let nonneg = |field: &str, v: f64| -> Result<(), DemError> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(DemError::invalid(field, v, "must be a finite number >= 0"))
            }
        };
        pos("particles.radius", self.radius)?;
        pos("particles.density", self.density)?;
        if let Some(list) = &self.species {
            if list.is_empty() {
                return Err(DemError::invalid("particles.species", "[]", "list at least one species, {n, radius, density}, or remove the key for one size"));
            }
            for (k, s) in list.iter().enumerate() {
                pos(&format!("particles.species[{k}].radius"), s.radius)?;
                pos(&format!("particles.species[{k}].density"), s.density)?;
            }
            if list.len() > u16::MAX as usize {
                return Err(DemError::invalid("particles.species", list.len(), "use at most 65535 species"));
            }
            let total: usize = list.iter().map(|s| s.n).sum();
            let rmax = list.iter().map(|s| s.radius).fold(0.0, f64::max);
            if total != self.n || rmax != self.radius {
                return Err(DemError::invalid("particles.n", self.n, &format!("must equal the species' sum {total} (and particles.radius their largest radius {rmax} m): resolve the scene through Scene, or set both")));
            }
        }
        let material = |at: &str, m: &Material| -> Result<(), DemError> {
            pos(&format!("{at}.young"), m.young)?;
            if !(m.poisson > -1.0 && m.poisson < 0.5) {
                return Err(DemError::invalid(&format!("{at}.poisson"), m.poisson, "must lie in (-1, 0.5)"));
            }
            nonneg(&format!("{at}.friction"), m.friction)?;
            nonneg(&format!("{at}.gamma_n"), m.gamma_n)?;
            nonneg(&format!("{at}.gamma_s"), m.gamma_s)
        };
        material("material", &self.material)?;
        for (k, s) in self.species.iter().flatten().enumerate() {
            if let Some(m) = &s.material {
                material(&format!("particles.species[{k}].material"), m)?;
            }
        }
        let ns = self.species.as_ref().map_or(1, Vec::len);
        for (k, p) in self.pairs.iter().enumerate() {
            let at = format!("contact.pairs[{k}]");
            if p.a >= ns || p.b.is_some_and(|b| b >= ns) {
                return Err(DemError::invalid(&format!("{at}.between"), p.name(), &format!("name species by their index, 0 to {} (or `wall`)", ns - 1)));
            }
            if self.pairs[..k].iter().any(|q| q.is(p.a, p.b)) {
                return Err(DemError::invalid(&format!("{at}.between"), p.name(), "each kind of contact once: merge the two entries"));
            }
            for (key, v) in [("friction", p.friction), ("gamma_n", p.gamma_n), ("gamma_s", p.gamma_s)] {
                if let Some(v) = v {
                    nonneg(&format!("{at}.{key}"), v)?;
                }
            }
        }
        pos("box.lx", self.geom.lx)?;
        pos("box.ly", self.geom.ly)?;
        pos("box.lz", self.geom.lz)?;
        pos("sdof.m", self.sdof.m)?;
        pos("sdof.k", self.sdof.k)?;
        nonneg("sdof.c", self.sdof.c)?;
        nonneg("gravity", self.gravity)?;
        pos("time.dt", self.dt)?;
        pos("neighbor.skin", self.skin)?;
        pos("checks.max_overlap", self.guards.max_overlap)?;
        pos("time.min_steps_per_contact", self.guards.min_steps_per_contact)?;
        if let Some(v) = self.guards.max_impact_speed {
            pos("time.max_impact_speed", v)?;
        }
        if let Some(a) = self.adaptive {
            if a.max_factor == 0 {
                return Err(DemError::invalid("time.adaptive.max_factor", 0, "use a whole number of time steps >= 1, e.g. 64 (1 turns adaptive steps off)"));
            }
            if !(a.margin > 0.0 && a.margin <= 1.0) {
                return Err(DemError::invalid("time.adaptive.margin", a.margin, "use a fraction in (0, 1], e.g. 0.5"));
            }
        }
        if let Some(phi) = self.linear_start {
            if !(phi.is_finite() && (0.0..=2.0).contains(&phi)) {
                return Err(DemError::invalid("time.linear_start", phi, "use the share of the bed's mass that moves with the box, in [0, 2]: 1 for a bed that rides the floor (a dense bed), 0 for one that flies free (a gas)"));
            }
            if !matches!(self.drive, Drive::Coupled { .. }) {
                return Err(DemError::invalid("time.linear_start", phi, "applies to the coupled drive (drive.mode coupled or empty) only; remove it for a shaker or a fixed box"));
            }
        }
        match self.drive {
            Drive::Coupled { f, u } => {
                pos("drive.f", f)?;
                nonneg("drive.u", u)?;
            }
            Drive::Shaker { f, a } => {
                pos("drive.f", f)?;
                nonneg("drive.a", a)?;
            }
            Drive::Fixed => {}
        }
        let d = 2.0 * self.radius;
        for (field, l) in [("box.lx", self.geom.lx), ("box.ly", self.geom.ly), ("box.lz", self.geom.lz)] {
            if self.n > 0 && l <= d {
                return Err(DemError::invalid(field, l, &format!("must exceed the sphere diameter {d} m")));
            }
        }
        let capacity = self.capacity(self.geom.lz);
        if self.n > capacity {
            return Err(DemError::TooManyParticles {
                n: self.n,
                radius: self.radius,
                capacity,
                what: format!("box {} x {} x {} m", self.geom.lx, self.geom.ly, self.geom.lz),
            });
        }
        Ok(())
    }

    /// How many spheres fit in a box of height `lz` at random close packing:
    /// φ = 0.64 of the box's volume Lx Ly lz (an upper bound on what a
    /// random bed reaches, as the walls lower the packing near them).
    pub fn capacity(&self, lz: f64) -> usize {
        let v = self.geom.lx * self.geom.ly * lz;
        let vs = match &self.species {
            None => 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3),
            // the mean volume of a sphere of the bed
            Some(s) => s.iter().map(|s| s.n as f64 * s.volume()).sum::<f64>() / self.n.max(1) as f64,
        };
        (0.64 * v / vs).floor() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffness_readings_differ_by_root_two() {
        let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
        let e = p.material.young / (1.0 - p.material.poisson.powi(2));
        // hertz: the printed formula with R the particle radius, for two spheres
        assert!((p.kn_pair() - 2.0 / 3.0 * e * (p.radius / 2.0).sqrt()).abs() < 1e-6 * p.kn_pair());
        assert!((p.kn_wall() / p.kn_pair() - 2f64.sqrt()).abs() < 1e-12);
        let h = (p.kn_pair(), p.kn_wall());
        p.law.stiffness = StiffnessModel::PaperLiteral;
        assert!((h.0 / p.kn_pair() - 2f64.sqrt()).abs() < 1e-12);
        assert!((h.1 / p.kn_wall() - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn paper_particle_mass() {
        let p = Params::paper(0.1225, 7.6, Drive::Fixed);
        // Table 1: m_p = 0.227 kg
        assert!((p.total_particle_mass() - 0.227).abs() < 0.001, "{}", p.total_particle_mass());
    }
}
