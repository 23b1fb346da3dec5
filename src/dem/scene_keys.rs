//! Every key of a scene file (`pdlab sim`, and an experiment's `scene`),
//! with its unit, default and reason: the one place they are defined for
//! users. [`super::scene`] reads them; `pdlab keys` and `docs/keys.md`
//! print this table ([`crate::keydoc`]); `tests/keys.rs` checks that it
//! holds exactly the keys [`super::scene::RawScene`] accepts and that each
//! numeric default is the one [`super::scene::RawScene::resolve`] applies.
//! Defaults are the paper's model (Table 1, §3) unless the key is a
//! shortcut, which is off unless given.

use crate::keydoc::{Key, Table};

pub const TABLE: Table = Table {
    title: "Scene file (`pdlab sim SCENE.yaml`, and an experiment's `scene`)",
    intro: "SI units. Every key is optional; an empty file is the paper's scene at its optimal box height, \
            Lz = 0.1225 m, driven at 15 Hz with C = 7.6 N s/m, at the paper's time step and run length. \
            An experiment's `scene`, presets and regimes take exactly these keys, and its sweep may vary any of them \
            by its dotted path.",
    keys: KEYS,
};

const KEYS: &[Key] = &[
    Key { path: "particles.n", unit: "count", default: "250 (the paper, §3)", about: "Number of spheres. With `particles.positions` it must equal their number or be left out." },
    Key { path: "particles.radius", unit: "m", default: "0.003 (Table 1)", about: "Sphere radius R of a bed of one size (the paper's). With `particles.species` each species gives its own, and this key is an error." },
    Key { path: "particles.density", unit: "kg/m³", default: "8030 (Table 1)", about: "Steel; with 250 spheres of 3 mm, m_p = 0.227 kg. With `particles.species`, the density of a species that gives none." },
    Key { path: "particles.species", unit: "list of {n, radius (m), density (kg/m³), material}", default: "unset: N spheres of one size", about: "A bed of several sizes, densities or materials (a binary mixture, or a size distribution in classes): sphere–sphere contacts use the pair's reduced radius and mass, sphere–wall contacts the sphere's own. A species' `material` takes the keys of `material` but `softening` (young, poisson, friction, gamma_n, gamma_s, restitution); each one it leaves out is the scene's (a restitution it inherits holds for its own spheres), and the scene's `softening` applies to it too. Two materials mix as LAMMPS's `pair granular` mixes them: Hertz's 1/E* = (1−ν_a²)/E_a + (1−ν_b²)/E_b for k_n, the geometric mean for μ, γ_n and γ_s; the walls are of the scene's `material`. Spheres are numbered species by species in the order given (`particles.positions` follow it); `particles.n`, if given, must be their sum. Outputs gain `species` and `radius` columns; Fig. 1b draws each sphere at its size. A sweep varies a species' field by its index from 0 (`particles.species.1.radius`, `particles.species.1.material.young`). A bed of one size keeps its own code path and its cache keys, and a species of the scene's own material is no material of its own (the same key and bits). Checks: README, \"Beds of several species\"." },
    Key { path: "particles.positions", unit: "list of [x, y, z], m, box frame", default: "unset: deposit a bed", about: "Given initial centres instead of a deposited bed. They may overlap by at most the static overlap of one contact carrying the whole bed's weight, (N m g/k_n)^(2/3); more is an error naming the pair." },
    Key { path: "material.young", unit: "Pa", default: "2.03e11 (Table 1)", about: "Young's modulus E of the walls and of every sphere whose species gives no material of its own (the paper's walls are of the particles' material)." },
    Key { path: "material.poisson", unit: "—", default: "0.28 (Table 1)", about: "Poisson's ratio ν, in (−1, 0.5)." },
    Key { path: "material.friction", unit: "—", default: "0.3 (Table 1)", about: "Friction coefficient μ: the cap of the tangential force, μ|F_n| (paper Eq. 2)." },
    Key { path: "material.gamma_n", unit: "kg s⁻¹ m⁻¹ᐟ²", default: "3660 (Table 1)", about: "Normal damping γ_n of the Kuwabara–Kono term −γ_n v_n √α (paper Eq. 1). Or state a restitution instead (`material.restitution`; giving both is an error)." },
    Key { path: "material.gamma_s", unit: "kg s⁻¹ m⁻¹ᐟ²", default: "10980 (Table 1); 3 γ_n when γ_n is derived from `material.restitution`", about: "Tangential damping γ_s of the viscous friction −γ_s |v_s| √α (paper Eq. 2). Left out with a stated restitution, it keeps the paper's ratio γ_s/γ_n = 1.098e4/3.660e3 = 3." },
    Key { path: "material.restitution.e", unit: "—, in [0.05, 1]", default: "unset: γ_n as given", about: "Normal damping stated as a coefficient of restitution: γ_n is derived so that the reference collision (`against`) at `speed` has restitution e, by inverting the viscoelastic collision of this law (Schwager & Pöschel 2008, or Ramírez et al. 1999 with `contact.clamp_normal: false`) under the scene's stiffness reading; the softening then scales it as it scales a given γ_n. The reference spheres: the bed's, when it is of one size; with `particles.species`, those that give no material of their own (one radius and density, else an error), and for a species' own `material.restitution` its own. The law's restitution depends on the speed (it falls as v^(1/5) grows) and on the pair, so other speeds and pairs get what that γ_n gives them. `pdlab sim` prints the derived γ_n. Checks: README, \"Stated restitution\"." },
    Key { path: "material.restitution.speed", unit: "m/s", default: "none: required with `e`", about: "The impact speed at which e holds (the paper's steel, γ_n = 3660, gives e = 0.923, 0.896 and 0.881 for two spheres at 0.1, 0.5 and 1 m/s)." },
    Key { path: "material.restitution.against", unit: "`sphere` | `wall`", default: "`sphere`", about: "The reference collision: two spheres of the material head-on, or one of them on a wall of the scene's `material` (a drop test). Against a wall of another material the pair's damping is √(γ_n γ_n,wall) (the mixing rule), which the derivation solves for this material's γ_n." },
    Key { path: "material.softening", unit: "factor s", default: "1 (the given stiffness)", about: "Shortcut: softer grains, E/s with γ_n and γ_s × s^(−3/5), which keeps the restitution of every binary collision; contact times grow by s^(2/5), so δt can too. Its error against the paper's model: README, \"Speed against error\"." },
    Key { path: "contact.stiffness", unit: "`hertz` | `paper-literal`", default: "`hertz`", about: "The paper prints k_n = (2/3) E √(R/2)/(1−ν²) but defines R⁻¹ = R_i⁻¹ + R_j⁻¹, which disagree by √2. `hertz`: k_n = (2/3) E √R_eff/(1−ν²), Hertz's law for two bodies of one material, equal to the printed formula when its R is the particle radius (the usual way to write it for equal spheres); between two materials (`particles.species[k].material`), (4/3) E* √R_eff with 1/E* = (1−ν_a²)/E_a + (1−ν_b²)/E_b. `paper-literal`: √(R_eff/2), √2 softer." },
    Key { path: "contact.clamp_normal", unit: "bool", default: "true", about: "The normal force is never attractive: clamped at zero, so a contact ends when the force vanishes (Schwager & Pöschel 2008). `false`: the unclamped Kuwabara–Kono law." },
    Key { path: "box.lx", unit: "m", default: "0.03675 (§3)", about: "Box width; six flat walls of the scene's `material`." },
    Key { path: "box.ly", unit: "m", default: "0.03675 (§3)", about: "Box depth." },
    Key { path: "box.lz", unit: "m", default: "0.1225 (§3, the paper's optimal height)", about: "Box height: the lid. Below the bed's top it is an error naming the bed's height." },
    Key { path: "sdof.m", unit: "kg", default: "2.37 (§3)", about: "Primary mass M (box included), paper Eq. 3." },
    Key { path: "sdof.k", unit: "N/m", default: "21500 (§3)", about: "Spring K." },
    Key { path: "sdof.c", unit: "N s/m", default: "7.6 (§3; the paper's other dashpot is 26.3)", about: "Dashpot C." },
    Key { path: "drive.mode", unit: "`coupled` | `shaker` | `empty` | `fixed`", default: "`coupled`", about: "`coupled`: the base moves as u = U cos ωt and the box rides the mass–spring–dashpot (paper Eq. 3); `shaker`: the box follows z = A sin ωt, no spring; `empty`: the coupled system with no particles (the linear reference); `fixed`: the box at rest (a static bed)." },
    Key { path: "drive.f", unit: "Hz", default: "15", about: "Drive frequency, near the coupled system's resonance." },
    Key { path: "drive.u", unit: "m", default: "0.0045 (§3)", about: "Base amplitude U (`coupled`, `empty`)." },
    Key { path: "drive.a", unit: "m", default: "0.02", about: "Box amplitude A (`shaker`)." },
    Key { path: "gravity", unit: "m/s²", default: "9.8 (§3)", about: "Along −z." },
    Key { path: "time.dt", unit: "s", default: "8.75e-8 (Table 1)", about: "Time step of velocity Verlet, checked against the Hertz contact time before the run (`time.min_steps_per_contact`). Not with `time.steps_per_contact`." },
    Key { path: "time.duration", unit: "s", default: "13.12 (Table 1)", about: "Run length; with `time.steady_stop`, the upper limit." },
    Key { path: "time.max_impact_speed", unit: "m/s", default: "unset: estimated", about: "The impact speed the time-step check assumes. The estimate: twice the largest box speed of the linear response at M or M + m_p, plus free fall over Lz. An estimate, not a bound: the run-time overlap guard is the safety net." },
    Key { path: "time.min_steps_per_contact", unit: "steps", default: "30", about: "Guard: δt must resolve the Hertz contact time at the expected impact speed with at least this many steps, else the run is refused before it starts. A guard, not an input: no cache key holds it." },
    Key { path: "time.steps_per_contact", unit: "steps", default: "unset", about: "Shortcut: δt = t_c/N from the same contact time, instead of `time.dt` (giving both is an error)." },
    Key { path: "time.steady_stop.rule", unit: "`blocks` | `transient`", default: "`blocks` (kept for its cached runs; use `transient`)", about: "Shortcut: stop the run once the box's motion is steady. `transient` fits the per-cycle first harmonic with a decaying transient Z∞ + B r^j and stops once what is left of it in the analysis window is within `tolerance`; `blocks` compares blocks of per-period amplitudes and stops early on a beat near resonance (README, \"The automatic steady stop\")." },
    Key { path: "time.steady_stop.tolerance", unit: "fraction", default: "0.01", about: "How close to steady a run must be to stop." },
    Key { path: "time.steady_stop.periods", unit: "drive periods", default: "5", about: "`blocks`: periods per block; `transient`: the fewest periods the window must hold." },
    Key { path: "time.steady_stop.min_time", unit: "s", default: "0", about: "No stop before this time." },
    Key { path: "time.steady_stop.window", unit: "fraction of the run so far", default: "the experiment's `analysis.window.fraction`, or 0.5 alone", about: "`transient` only: the window whose remaining transient is judged." },
    Key { path: "time.steady_stop.cycle", unit: "drive periods", default: "2", about: "`transient` only: drive periods per fitted harmonic." },
    Key { path: "time.adaptive.max_factor", unit: "× δt", default: "64 (when `time.adaptive` is given)", about: "Shortcut: while no contact is active, steps of up to this many δt, on the δt grid. `time.adaptive: {}` turns it on with the defaults." },
    Key { path: "time.adaptive.margin", unit: "fraction", default: "0.5", about: "A long step is taken only while no contact can begin within this fraction of the guaranteed contact-free displacement." },
    Key { path: "time.linear_start", unit: "φ, 0–1", default: "unset: start at rest", about: "Shortcut: start the primary mass on the steady orbit of the linear system of mass M + φ m_p, the bed moving with the box (φ = 1 for a bed that rides the floor). Coupled drive only." },
    Key { path: "deposition.seed", unit: "integer", default: "1", about: "Seed of the random dilute arrangement (ChaCha8) the bed settles from." },
    Key { path: "deposition.fill_fraction", unit: "packing fraction", default: "0.15", about: "Packing of the dilute start, in (0, 0.4); the paper's experiments use 0.3. Random sequential addition, with a jittered lattice where that stalls near its jamming limit." },
    Key { path: "deposition.v_rest", unit: "m/s", default: "2e-3", about: "The bed is at rest when its fastest sphere is slower than this at `hold` checks in a row." },
    Key { path: "deposition.check_interval", unit: "s", default: "2e-3", about: "Time between rest checks." },
    Key { path: "deposition.hold", unit: "checks", default: "5", about: "Checks in a row the bed must be at rest." },
    Key { path: "deposition.max_time", unit: "s", default: "3", about: "Settling longer than this is an error." },
    Key { path: "deposition.dt", unit: "s", default: "unset: 1/50 of the contact time at the fill's free-fall speed", about: "Settling step. A settled bed is a static equilibrium, so settling may use a coarser step than the run; the run's δt plays no part, so runs at any δt share one bed." },
    Key { path: "output.sample_rate", unit: "Hz", default: "2000", about: "Rate of the time series, at most one sample per step; F_part is the mean over each interval, so short impacts are not lost." },
    Key { path: "output.window", unit: "[start, end], s", default: "the whole run", about: "The part of the run the time series holds. In an experiment `record` sets it." },
    Key { path: "output.snapshot", unit: "bool", default: "false", about: "Write the final particles (`run.snapshot.parquet`). In an experiment `publish.snapshot` sets it." },
    Key { path: "output.orientations", unit: "bool", default: "false", about: "Track orientations (unit quaternions) and write them in the snapshot. Forces never depend on them: no other output bit changes (tested)." },
    Key { path: "output.frames.interval", unit: "s", default: "0.005 (when `output.frames` is given)", about: "Particle frames for a viewer (OVITO, ParaView, VMD) or an analysis of the bed: every sphere's position, velocity and spin, at the sample nearest each multiple of this time, at least one sample interval. `output.frames: {}` turns them on with the defaults. Not in an experiment (its `publish` keys choose what it keeps)." },
    Key { path: "output.frames.window", unit: "[start, end], s", default: "the whole run", about: "The span of the run the frames cover." },
    Key { path: "output.frames.format", unit: "list of `parquet`, `lammps-dump`", default: "[parquet]", about: "`parquet`: `run.frames.parquet`, one row per sphere and frame (box frame, as `run.snapshot.parquet`, with the floor's `box_z`); `lammps-dump`: `run.lammpstrj`, the LAMMPS `dump custom` text layout (lab frame, SI units, the box as moving bounds), which OVITO, VMD and LAMMPS's `read_dump` open." },
    Key { path: "checks.max_overlap", unit: "fraction of R", default: "0.1", about: "Guard: the run stops with an error when an overlap exceeds it, where Hertz theory no longer holds. Soft grains need more (the default study's E/1000 grains 0.45)." },
    Key { path: "neighbor.skin", unit: "fraction of R", default: "0.1", about: "Verlet-list skin: the lists are rebuilt once a sphere may have moved half of it. It sets the speed; the contact loop sums forces in an order that does not depend on it." },
];
