//! A scene file for `pdlab sim`, read in two stages: [`RawScene`] mirrors the
//! YAML (serde, unknown keys rejected, every key optional with the paper's
//! value as default), then [`RawScene::resolve`] validates it into a
//! [`Scene`] of [`Params`], deposition settings and a [`RunSpec`].
//!
//! Every key, with its unit, default and reason, is in
//! [`super::scene_keys`] (printed by `pdlab keys`, and `docs/keys.md`);
//! `tests/keys.rs` checks that table against [`RawScene`] and the defaults
//! [`RawScene::resolve`] applies, so a key added here must be added there.

use serde::Deserialize;

use super::deposit::DepositionParams;
use super::error::DemError;
use super::params::{Adaptive, BoxGeom, ContactLaw, Drive, Guards, Material, Params, Sdof, StiffnessModel};
use super::frames::{FrameFormat, FrameSpec};
use super::record::{RunSpec, SteadyStop, StopRule};
use super::scene_material::{self as materials, Sphere};
pub use super::scene_material::{RawMaterial, RawRestitution};
pub use super::scene_pairs::{RawBody, RawPair};
use super::species::Species;

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScene {
    #[serde(default)]
    pub particles: RawParticles,
    #[serde(default)]
    pub material: RawMaterial,
    #[serde(default)]
    pub contact: RawContact,
    #[serde(default, rename = "box")]
    pub geom: RawBox,
    #[serde(default)]
    pub sdof: RawSdof,
    #[serde(default)]
    pub drive: RawDrive,
    pub gravity: Option<f64>,
    #[serde(default)]
    pub time: RawTime,
    #[serde(default)]
    pub deposition: RawDeposition,
    #[serde(default)]
    pub output: RawOutput,
    #[serde(default)]
    pub checks: RawChecks,
    #[serde(default)]
    pub neighbor: RawNeighbor,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawParticles {
    pub n: Option<usize>,
    pub radius: Option<f64>,
    pub density: Option<f64>,
    pub positions: Option<Vec<[f64; 3]>>,
    pub species: Option<Vec<RawSpecies>>,
}

/// One entry of `particles.species`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpecies {
    pub n: usize,
    pub radius: f64,
    pub density: Option<f64>,
    /// The species' own material: the keys of `material` but `softening`
    /// (each one left out is the scene's; the scene's softening applies).
    pub material: Option<RawMaterial>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawContact {
    pub stiffness: Option<String>,
    pub clamp_normal: Option<bool>,
    pub pairs: Option<Vec<RawPair>>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBox {
    pub lx: Option<f64>,
    pub ly: Option<f64>,
    pub lz: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSdof {
    pub m: Option<f64>,
    pub k: Option<f64>,
    pub c: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDrive {
    pub mode: Option<String>,
    pub f: Option<f64>,
    pub u: Option<f64>,
    pub a: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTime {
    pub dt: Option<f64>,
    pub duration: Option<f64>,
    pub max_impact_speed: Option<f64>,
    pub min_steps_per_contact: Option<f64>,
    pub steps_per_contact: Option<f64>,
    pub steady_stop: Option<RawSteadyStop>,
    pub adaptive: Option<RawAdaptive>,
    pub linear_start: Option<f64>,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAdaptive {
    pub max_factor: Option<u32>,
    pub margin: Option<f64>,
}

impl RawAdaptive {
    fn resolve(self) -> Adaptive {
        let d = Adaptive::default();
        Adaptive { max_factor: self.max_factor.unwrap_or(d.max_factor), margin: self.margin.unwrap_or(d.margin) }
    }
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSteadyStop {
    pub rule: Option<String>,
    pub tolerance: Option<f64>,
    pub periods: Option<u32>,
    pub min_time: Option<f64>,
    pub window: Option<f64>,
    pub cycle: Option<u32>,
}

impl RawSteadyStop {
    fn resolve(self) -> Result<SteadyStop, DemError> {
        let rule = match self.rule.as_deref() {
            None | Some("blocks") => {
                if let Some(w) = self.window {
                    return Err(DemError::invalid("time.steady_stop.window", w, "the window belongs to rule: transient; remove it or set that rule"));
                }
                if let Some(c) = self.cycle {
                    return Err(DemError::invalid("time.steady_stop.cycle", c, "the cycle belongs to rule: transient; remove it or set that rule"));
                }
                StopRule::Blocks
            }
            Some("transient") => {
                if let Some(w) = self.window.filter(|w| !(w.is_finite() && *w > 0.0 && *w <= 1.0)) {
                    return Err(DemError::invalid("time.steady_stop.window", w, "use a fraction of the run in (0, 1], e.g. 0.5"));
                }
                if self.cycle == Some(0) {
                    return Err(DemError::invalid("time.steady_stop.cycle", 0, "use at least 1 drive period per harmonic, e.g. 2"));
                }
                StopRule::Transient { window: self.window, cycle: self.cycle.unwrap_or(crate::dem::steady_stop::DEFAULT_CYCLE) }
            }
            Some(other) => return Err(DemError::invalid("time.steady_stop.rule", other, "use `blocks` or `transient`")),
        };
        let s = SteadyStop { tolerance: self.tolerance.unwrap_or(0.01), periods: self.periods.unwrap_or(5), min_time: self.min_time.unwrap_or(0.0), rule };
        if !(s.tolerance.is_finite() && s.tolerance > 0.0) {
            return Err(DemError::invalid("time.steady_stop.tolerance", s.tolerance, "use a fraction > 0, e.g. 0.01"));
        }
        if s.periods == 0 {
            return Err(DemError::invalid("time.steady_stop.periods", 0, "use at least 1 period per block, e.g. 5"));
        }
        if !(s.min_time.is_finite() && s.min_time >= 0.0) {
            return Err(DemError::invalid("time.steady_stop.min_time", s.min_time, "use a time >= 0 s"));
        }
        Ok(s)
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDeposition {
    pub seed: Option<u64>,
    pub fill_fraction: Option<f64>,
    pub v_rest: Option<f64>,
    pub check_interval: Option<f64>,
    pub hold: Option<u32>,
    pub max_time: Option<f64>,
    pub dt: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawOutput {
    pub sample_rate: Option<f64>,
    pub window: Option<[f64; 2]>,
    pub snapshot: Option<bool>,
    pub orientations: Option<bool>,
    pub frames: Option<RawFrames>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFrames {
    pub interval: Option<f64>,
    pub window: Option<[f64; 2]>,
    pub format: Option<Vec<FrameFormat>>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawChecks {
    pub max_overlap: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNeighbor {
    pub skin: Option<f64>,
}

/// A validated scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub params: Params,
    pub deposition: DepositionParams,
    pub run: RunSpec,
    /// Given initial positions (box frame); `None` = deposit.
    pub positions: Option<Vec<[f64; 3]>>,
    /// The files the frames of `run.frames` go to (empty without frames),
    /// sorted, each once.
    pub frame_formats: Vec<FrameFormat>,
    /// What the reader derived rather than read (each γ_n it derived from a
    /// restitution), one line each, for `pdlab sim` to print.
    pub notes: Vec<String>,
}

/// Scene-file errors: YAML syntax or types (with line and column), or a
/// validation error naming the field.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// serde's message (path, line and column) with the nearest valid key
    /// suggested; kept as text, not as a source, so that an error chain
    /// prints it once
    #[error("{message}")]
    Yaml { message: String },
    #[error(transparent)]
    Invalid(#[from] DemError),
}

impl From<serde_yaml::Error> for SceneError {
    fn from(e: serde_yaml::Error) -> Self {
        SceneError::Yaml { message: crate::suggest::improve(&e.to_string()) }
    }
}

impl RawScene {
    pub fn parse(text: &str) -> Result<Self, SceneError> {
        Ok(serde_yaml::from_str(text)?)
    }

    /// The contact law's options (`contact`).
    fn law(&self) -> Result<ContactLaw, SceneError> {
        let stiffness = match self.contact.stiffness.as_deref() {
            None | Some("hertz") => StiffnessModel::Hertz,
            Some("paper-literal") => StiffnessModel::PaperLiteral,
            Some(other) => return Err(DemError::invalid("contact.stiffness", other, "use `hertz` or `paper-literal`").into()),
        };
        Ok(ContactLaw { stiffness, clamp_normal: self.contact.clamp_normal.unwrap_or(true) })
    }

    /// The scene's material and `particles.species` resolved (materials
    /// before softening; [`super::scene_material`]), with a line for each γ_n
    /// derived from a restitution. Each species' density defaults to
    /// `particles.density` (else the paper's steel); `particles.radius` and
    /// a `particles.n` other than the species' sum are errors.
    fn materials(&self, law: ContactLaw) -> Result<(Material, Option<Vec<Species>>, Vec<String>), SceneError> {
        let paper = Params::paper(0.1225, 7.6, Drive::Fixed);
        let density = self.particles.density.unwrap_or(paper.density);
        let scene_sphere = match &self.particles.species {
            None => Ok(Sphere { radius: self.particles.radius.unwrap_or(paper.radius), density }),
            Some(list) => {
                let plain: Vec<Sphere> = list.iter().filter(|s| s.material.is_none()).map(|s| Sphere { radius: s.radius, density: s.density.unwrap_or(density) }).collect();
                match plain.first() {
                    Some(first) if plain.iter().all(|s| s == first) => Ok(*first),
                    _ => Err(DemError::invalid(
                        "material.restitution",
                        if plain.is_empty() { "no species of this material".to_string() } else { format!("{} species of this material, of different sizes or densities", plain.len()) },
                        "its reference spheres are the species that give no material of their own, of one radius and density: give the walls a material.gamma_n and each species its own particles.species[k].material.restitution",
                    )),
                }
            }
        };
        let (scene, scene_spec) = materials::resolve(&self.material, &Material::paper(), None, None, scene_sphere, None, law, "material")?;
        let mut notes: Vec<String> = scene.note.into_iter().collect();
        let scene = scene.material;
        let Some(list) = &self.particles.species else { return Ok((scene, None, notes)) };
        if let Some(r) = self.particles.radius {
            return Err(DemError::invalid("particles.radius", r, "is each species' own with particles.species: remove it, or give one size without species").into());
        }
        if list.is_empty() {
            return Err(DemError::invalid("particles.species", "[]", "list at least one species, {n, radius, density}, or remove the key for one size").into());
        }
        let mut out = Vec::with_capacity(list.len());
        for (k, s) in list.iter().enumerate() {
            let at = format!("particles.species[{k}].material");
            let density = s.density.unwrap_or(density);
            let material = match &s.material {
                None => None,
                Some(m) => {
                    if let Some(f) = m.softening {
                        return Err(DemError::invalid(&format!("{at}.softening"), f, "softening is the scene's, one factor for every material and the walls: set material.softening instead").into());
                    }
                    let sphere = Ok(Sphere { radius: s.radius, density });
                    let (own, _) = materials::resolve(m, &scene, scene_spec, self.material.gamma_s, sphere, Some(&scene), law, &at)?;
                    notes.extend(own.note);
                    // the scene's own material is no material of its own: the
                    // same constants and the same cache key as leaving it out
                    Some(own.material).filter(|m| *m != scene)
                }
            };
            out.push(Species { n: s.n, radius: s.radius, density, material });
        }
        let total: usize = out.iter().map(|s| s.n).sum();
        if let Some(n) = self.particles.n {
            if n != total {
                return Err(DemError::invalid("particles.n", n, &format!("must equal the sum of particles.species' n ({total}) or be left out")).into());
            }
        }
        for (k, s) in out.iter().enumerate() {
            if s.n == 0 {
                return Err(DemError::invalid(&format!("particles.species[{k}].n"), 0, "give each species at least one sphere, or remove the entry").into());
            }
        }
        Ok((scene, Some(out), notes))
    }

    pub fn resolve(self) -> Result<Scene, SceneError> {
        let d = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
        let law = self.law()?;
        let (material, mut species, notes) = self.materials(law)?;
        let m = self.material;
        let f = self.drive.f.unwrap_or(15.0);
        let mode = self.drive.mode.as_deref().unwrap_or("coupled");
        let mut n = match &species {
            Some(list) => list.iter().map(|s| s.n).sum(),
            None => self.particles.n.unwrap_or(250),
        };
        if let (Some(p), Some(_)) = (&self.particles.positions, &species) {
            if n != p.len() {
                return Err(DemError::invalid(
                    "particles.positions",
                    format!("{} centres", p.len()),
                    &format!("give one centre per sphere of particles.species ({n}), species by species in their order"),
                )
                .into());
            }
        }
        if let Some(p) = &self.particles.positions {
            if self.particles.n.is_some() && n != p.len() {
                return Err(DemError::invalid(
                    "particles.n",
                    n,
                    &format!("must equal the number of particles.positions ({}) or be left out", p.len()),
                )
                .into());
            }
            n = p.len();
        }
        let drive = match mode {
            "coupled" => Drive::Coupled { f, u: self.drive.u.unwrap_or(0.0045) },
            "empty" => {
                if self.particles.n.is_some_and(|n| n > 0) || self.particles.positions.is_some() || species.is_some() {
                    return Err(DemError::invalid(
                        "particles.n",
                        n,
                        "drive.mode `empty` runs the box without particles; remove the particles section (or use mode `coupled`)",
                    )
                    .into());
                }
                n = 0;
                Drive::Coupled { f, u: self.drive.u.unwrap_or(0.0045) }
            }
            "shaker" => Drive::Shaker { f, a: self.drive.a.unwrap_or(0.02) },
            "fixed" => Drive::Fixed,
            other => {
                return Err(DemError::invalid("drive.mode", other, "use `coupled`, `shaker`, `empty` or `fixed`").into())
            }
        };
        let s = m.softening.unwrap_or(1.0);
        if !(s.is_finite() && s > 0.0) {
            return Err(DemError::invalid("material.softening", s, "use a factor > 0 (1 = the given stiffness; 1000 = grains 1000 times softer)").into());
        }
        let damping = s.powf(-0.6);
        let mut notes = notes;
        let mut pairs = Vec::new();
        if let Some(raw) = &self.contact.pairs {
            let list = match &species {
                Some(l) => l.clone(),
                None => vec![Species { n, radius: self.particles.radius.unwrap_or(d.radius), density: self.particles.density.unwrap_or(d.density), material: None }],
            };
            let (p, more) = super::scene_pairs::resolve(raw, &list, &material, law, damping)?;
            pairs = p;
            notes.extend(more);
        }
        for sp in species.iter_mut().flatten() {
            sp.material = sp.material.map(|own| own.softened(s, damping));
        }
        let radius = match &species {
            Some(list) => list.iter().map(|s| s.radius).fold(0.0, f64::max),
            None => self.particles.radius.unwrap_or(d.radius),
        };
        let mut params = Params {
            n,
            radius,
            density: self.particles.density.unwrap_or(d.density),
            material: material.softened(s, damping),
            law,
            geom: BoxGeom {
                lx: self.geom.lx.unwrap_or(d.geom.lx),
                ly: self.geom.ly.unwrap_or(d.geom.ly),
                lz: self.geom.lz.unwrap_or(d.geom.lz),
            },
            sdof: Sdof {
                m: self.sdof.m.unwrap_or(d.sdof.m),
                k: self.sdof.k.unwrap_or(d.sdof.k),
                c: self.sdof.c.unwrap_or(d.sdof.c),
            },
            drive,
            gravity: self.gravity.unwrap_or(9.8),
            dt: self.time.dt.unwrap_or(d.dt),
            skin: self.neighbor.skin.unwrap_or(d.skin),
            orientations: self.output.orientations.unwrap_or(false),
            guards: Guards {
                max_overlap: self.checks.max_overlap.unwrap_or(0.1),
                min_steps_per_contact: self.time.min_steps_per_contact.unwrap_or(30.0),
                max_impact_speed: self.time.max_impact_speed,
            },
            adaptive: self.time.adaptive.map(RawAdaptive::resolve),
            linear_start: self.time.linear_start,
            species,
            pairs,
        };
        if let Some(steps) = self.time.steps_per_contact {
            if self.time.dt.is_some() {
                return Err(DemError::invalid("time.steps_per_contact", steps, "set either time.dt or time.steps_per_contact, not both").into());
            }
            if !(steps.is_finite() && steps > 0.0) {
                return Err(DemError::invalid("time.steps_per_contact", steps, "use a number of steps > 0, e.g. 50").into());
            }
            params.dt = 1.0; // placeholder for validation; set from the contact time below
            params.validate()?;
            params.dt = super::checks::contact_time(&params, 0.0)? / steps;
        }
        params.validate()?;
        let dd = DepositionParams::default();
        let r = self.deposition;
        let deposition = DepositionParams {
            seed: r.seed.unwrap_or(dd.seed),
            fill_fraction: r.fill_fraction.unwrap_or(dd.fill_fraction),
            v_rest: r.v_rest.unwrap_or(dd.v_rest),
            check_interval: r.check_interval.unwrap_or(dd.check_interval),
            hold: r.hold.unwrap_or(dd.hold),
            max_time: r.max_time.unwrap_or(dd.max_time),
            dt: r.dt,
        };
        deposition.validate()?;
        let duration = self.time.duration.unwrap_or(13.12);
        if !(duration.is_finite() && duration > 0.0) {
            return Err(DemError::invalid("time.duration", duration, "use a run length > 0 s, e.g. 13.12 (the paper's)").into());
        }
        let window = self.output.window.unwrap_or([0.0, duration]);
        if !(window[0] >= 0.0 && window[0] <= window[1]) {
            return Err(DemError::invalid("output.window", format!("{window:?}"), "use [start, end] with 0 <= start <= end").into());
        }
        if window[0] >= duration || window[1] > duration {
            return Err(DemError::invalid(
                "output.window",
                format!("{window:?}"),
                &format!("must lie within the run, [0, time.duration = {duration}] s; shorten it or lengthen the run"),
            )
            .into());
        }
        let sample_rate = self.output.sample_rate.unwrap_or(2000.0);
        if !(sample_rate.is_finite() && sample_rate > 0.0 && sample_rate * params.dt <= 1.0 + 1e-9) {
            return Err(DemError::invalid(
                "output.sample_rate",
                sample_rate,
                &format!("use a rate > 0 Hz and at most one sample per time step (1/time.dt = {:.6e} Hz)", 1.0 / params.dt),
            )
            .into());
        }
        let mut run = RunSpec {
            duration,
            sample_rate,
            window: (window[0], window[1]),
            snapshot: self.output.snapshot.unwrap_or(false),
            steady_stop: self.time.steady_stop.map(|s| s.resolve()).transpose()?,
            keep_end: false,
            frames: None,
        };
        let mut frame_formats = Vec::new();
        if let Some(f) = self.output.frames {
            let spec = FrameSpec { interval: f.interval.unwrap_or(0.005), window: f.window.map_or((0.0, duration), |w| (w[0], w[1])) };
            spec.validate(duration, sample_rate, params.n)?;
            frame_formats = f.format.unwrap_or_else(|| vec![FrameFormat::Parquet]);
            if frame_formats.is_empty() {
                return Err(DemError::invalid("output.frames.format", "[]", "name at least one of parquet, lammps-dump, or leave the key out for parquet").into());
            }
            frame_formats.sort();
            frame_formats.dedup();
            run.frames = Some(spec);
        }
        let positions = if n == 0 { Some(Vec::new()) } else { self.particles.positions };
        if let Some(pos) = &positions {
            // given positions are an arrangement, not a settled bed: no more
            // overlap than a static contact can have
            params.validate()?;
            super::start::check_positions_within(&params, pos, super::start::given_overlap_tolerance(&params))?;
        }
        Ok(Scene { params, deposition, run, positions, frame_formats, notes })
    }
}

/// Reads and resolves a scene from YAML text.
pub fn parse_scene(text: &str) -> Result<Scene, SceneError> {
    RawScene::parse(text)?.resolve()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_paper() {
        let s = parse_scene("{}").unwrap();
        assert_eq!(s.params, Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }));
    }

    #[test]
    fn unknown_key_is_rejected_with_location() {
        let e = parse_scene("box:\n  lz: 0.1\n  height: 3\n").unwrap_err().to_string();
        assert!(e.contains("height") && e.contains("line 3"), "{e}");
    }

    #[test]
    fn bad_values_name_the_field() {
        for (y, field) in [
            ("particles: {radius: -1}", "particles.radius"),
            ("material: {poisson: 0.5}", "material.poisson"),
            ("time: {dt: 0}", "time.dt"),
            ("sdof: {m: 0}", "sdof.m"),
            ("contact: {stiffness: soft}", "contact.stiffness"),
            ("time: {adaptive: {max_factor: 0}}", "time.adaptive.max_factor"),
            ("time: {adaptive: {margin: 1.5}}", "time.adaptive.margin"),
            ("time: {adaptive: {margin: 0}}", "time.adaptive.margin"),
            ("time: {min_steps_per_contact: -1}", "time.min_steps_per_contact"),
            ("time: {duration: -1}", "time.duration"),
            ("time: {duration: 0.01}\noutput: {window: [5, 6]}", "within the run"),
            ("time: {duration: 1}\noutput: {window: [0.5, 2]}", "within the run"),
            ("output: {sample_rate: 0}", "output.sample_rate"),
            ("time: {dt: 1.0e-6}\noutput: {sample_rate: 1.0e7}", "one sample per time step"),
            ("drive: {mode: empty}\nparticles: {n: 5}", "mode `empty`"),
        ] {
            let e = parse_scene(y).unwrap_err().to_string();
            assert!(e.contains(field), "{y}: {e}");
        }
        let e = parse_scene("particles: {n: 100000}").unwrap_err().to_string();
        assert!(e.contains("do not fit"), "{e}");
    }
}
