//! Sphere species: beds of several sizes, densities and materials
//! (`particles.species`, a binary mixture or a size distribution in
//! classes). [`Species`] is what a scene declares; [`Sizes`] is what a run
//! derives from it: every sphere's radius, mass and moment of inertia, and
//! the contact constants of every pair of species and of each species
//! against a wall ([`Params::kind_consts`]: materials mixed by
//! [`super::material::mix`], then `contact.pairs`), which the
//! contact loop of [`super::forces`] looks up by species.
//!
//! A bed of one size (the paper's, and every scene without `species`) keeps
//! its own code path with the constants in registers, so adding species
//! changes no bit of a monodisperse run ([`Sizes::mono`] says which path a
//! run takes).
//!
//! Spheres are numbered species by species in the order given: the first
//! `n` of the first species, then the next. Given positions
//! (`particles.positions`) follow that order.

use serde::Serialize;

use super::contact::ContactConsts;
use super::material::Material;
use super::params::Params;

/// One species of spheres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Species {
    /// Number of spheres.
    pub n: usize,
    /// Radius, m.
    pub radius: f64,
    /// Density, kg/m³.
    pub density: f64,
    /// Its own material; None: the scene's `material` (the walls'). Left
    /// out of the serialized scene when None, so the cache keys of beds of
    /// one material stay what they were.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub material: Option<Material>,
}

impl Species {
    /// Mass of one sphere, kg: ρ (4/3) π R³.
    pub fn mass(&self) -> f64 {
        self.density * 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3)
    }

    /// Its material: its own, else `scene` (the scene's, the walls').
    pub fn material_or(&self, scene: &Material) -> Material {
        self.material.unwrap_or(*scene)
    }

    /// Volume of one sphere, m³.
    pub fn volume(&self) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3)
    }
}

/// The reduced mass and radius of a contact between spheres of masses
/// `m_a`, `m_b` (kg) and radii `r_a`, `r_b` (m): (m_a m_b/(m_a + m_b),
/// r_a r_b/(r_a + r_b)). Against a wall (infinite radius and mass) they are
/// the sphere's own, which [`Sizes`] uses directly.
pub fn reduced(m_a: f64, r_a: f64, m_b: f64, r_b: f64) -> (f64, f64) {
    (m_a * m_b / (m_a + m_b), r_a * r_b / (r_a + r_b))
}

/// Per-sphere constants of a run and the contact constants by species.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sizes {
    /// Radius of each sphere, m.
    pub radius: Vec<f64>,
    /// Mass of each sphere, kg.
    pub mass: Vec<f64>,
    /// Moment of inertia of each sphere, (2/5) m R², kg m².
    pub inertia: Vec<f64>,
    /// 1/m and 1/I of each sphere.
    pub inv_m: Vec<f64>,
    pub inv_i: Vec<f64>,
    /// Species of each sphere (an index into the tables below).
    pub kind: Vec<u16>,
    /// Number of species.
    pub ns: usize,
    /// Sphere–sphere constants of species a against b at `a * ns + b`.
    pub pair: Vec<ContactConsts>,
    /// Sphere–wall constants of each species.
    pub wall: Vec<ContactConsts>,
    /// 1/m and 1/I of the first species' spheres: the one size's, which
    /// the one-size loop and kicks hold in registers (set with no sphere too).
    pub inv_m1: f64,
    pub inv_i1: f64,
    /// Smallest radius, m: the R of `checks.max_overlap`.
    pub r_min: f64,
    /// One species: the run takes the monodisperse code path.
    pub mono: bool,
}

impl Sizes {
    /// The sizes `params` declare (one species without `particles.species`).
    pub fn of(params: &Params) -> Self {
        let list = params.species_list();
        let ns = list.len();
        let mut s = Sizes {
            radius: Vec::with_capacity(params.n),
            mass: Vec::with_capacity(params.n),
            inertia: Vec::with_capacity(params.n),
            inv_m: Vec::with_capacity(params.n),
            inv_i: Vec::with_capacity(params.n),
            kind: Vec::with_capacity(params.n),
            ns,
            pair: Vec::with_capacity(ns * ns),
            wall: Vec::with_capacity(ns),
            inv_m1: 0.0,
            inv_i1: 0.0,
            r_min: params.r_min(),
            mono: params.species.is_none(),
        };
        for (k, sp) in list.iter().enumerate() {
            let m = sp.mass();
            let i = 0.4 * m * sp.radius * sp.radius;
            if k == 0 {
                (s.inv_m1, s.inv_i1) = (1.0 / m, 1.0 / i);
            }
            for _ in 0..sp.n {
                s.radius.push(sp.radius);
                s.mass.push(m);
                s.inertia.push(i);
                s.inv_m.push(1.0 / m);
                s.inv_i.push(1.0 / i);
                s.kind.push(k as u16);
            }
        }
        for a in 0..ns {
            s.pair.extend((0..ns).map(|b| params.kind_consts(a, Some(b)).1));
            s.wall.push(params.kind_consts(a, None).1);
        }
        s
    }

    /// The constants of a contact between spheres `i` and `j`.
    #[inline(always)]
    pub fn pair_consts(&self, i: usize, j: usize) -> &ContactConsts {
        &self.pair[self.kind[i] as usize * self.ns + self.kind[j] as usize]
    }

    /// The constants of sphere `i` against a wall.
    #[inline(always)]
    pub fn wall_consts(&self, i: usize) -> &ContactConsts {
        &self.wall[self.kind[i] as usize]
    }

    /// The number of spheres.
    pub fn len(&self) -> usize {
        self.radius.len()
    }

    pub fn is_empty(&self) -> bool {
        self.radius.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::params::Drive;

    #[test]
    fn a_binary_mixture_has_its_constants_by_species() {
        let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
        p.species = Some(vec![Species { n: 2, radius: 0.003, density: 8030.0, material: None }, Species { n: 3, radius: 0.0015, density: 2500.0, material: None }]);
        p.n = 5;
        p.radius = 0.003;
        let s = Sizes::of(&p);
        assert!(!s.mono);
        assert_eq!(s.kind, [0, 0, 1, 1, 1]);
        assert_eq!(s.r_min, 0.0015);
        // R_eff of 3 mm against 1.5 mm is 1 mm; a wall's is the sphere's own
        assert_eq!(s.pair_consts(0, 2).kn, p.stiffness(0.003 * 0.0015 / 0.0045));
        assert_eq!(s.pair_consts(2, 0), s.pair_consts(0, 2));
        assert_eq!(s.wall_consts(4).kn, p.stiffness(0.0015));
        assert!((s.mass[4] - 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.0015f64.powi(3)).abs() < 1e-18);
        assert!((s.inertia[0] - 0.4 * s.mass[0] * 9e-6).abs() < 1e-20);
    }

    #[test]
    fn one_size_keeps_the_monodisperse_constants() {
        let p = Params::paper(0.1225, 7.6, Drive::Fixed);
        let s = Sizes::of(&p);
        assert!(s.mono && s.ns == 1 && s.len() == 250);
        assert_eq!(s.pair[0].kn, p.kn_pair());
        assert_eq!(s.wall[0].kn, p.kn_wall());
        assert_eq!(s.inv_m[7], 1.0 / p.particle_mass());
        assert_eq!((s.inv_m1, s.inv_i1), (s.inv_m[0], s.inv_i[0]));
    }
}
