//! Every key of an experiment file, with its unit, default and reason: the
//! one place they are defined for users. [`super::config`] reads them and
//! [`super::resolve`] validates them; `pdlab keys` and `docs/keys.md` print
//! this table ([`crate::keydoc`]); `tests/keys.rs` checks that it holds
//! exactly the keys [`super::config::RawExperiment`] accepts. The keys of
//! an overlay (a fidelity preset, a regime, a comparison setting) are
//! given once, as `<overlay>.…`.

use crate::keydoc::{Key, Table};

pub const TABLE: Table = Table {
    title: "Experiment file (`pdlab run EXP.yaml`)",
    intro: "An experiment is a base scene (the keys above), sweep axes over any of its keys, the part of each run \
            to keep, the analysis, what to publish and draw, and named overlays that run the same study at other \
            fidelities. `<name>` is a name the file chooses; `<overlay>` stands for each of \
            `fidelity.presets.<name>`, `regimes.<name>` and `compare.settings.<name>`, which take the same keys. \
            Units: N s/m for `c`, m for `lz`, Hz for `f`.",
    keys: KEYS,
};

const KEYS: &[Key] = &[
    Key { path: "name", unit: "text: letters, digits, - and _", default: "the file's stem", about: "The results go to `results/<name>/` and `figures/<name>/`; a preset other than the default adds `-<preset>`." },
    Key { path: "description", unit: "text", default: "none", about: "Free text, copied into the manifest." },
    Key { path: "scene", unit: "a scene (the table above)", default: "the paper's scene", about: "The base scene of every point. It sets the fidelity too (`time.dt`, `time.duration`, `output.sample_rate`); `output.window` and `output.snapshot` are set by `record` and `publish` instead." },
    Key { path: "sweep", unit: "scene path → list of values or {from, to, step}", default: "required: at least one axis, `drive.f` for an FRF (one scene alone is `pdlab sim`)", about: "The sweep is the product of its axes (ranges inclusive); any scene path may be swept (`sdof.c`, `box.lz`, `drive.f`, `deposition.seed`, …). Points that differ only in `drive.f` form one FRF curve; curves that differ only in `sdof.c` and `box.lz` one group, and any other swept axis makes a group per value, with its own lines in Figs. 4 and 5 and its own optimum." },
    Key { path: "record.fraction", unit: "fraction of the run", default: "0.5, or the analysis window where that is wider; 1 (the whole run) where the window has a skip", about: "The tail of each run the DEM stage keeps, trimmed to whole periods; the analysis window must lie inside it. Part of the DEM key: keeping half the run lets an analysis change rerun no DEM run. With a skip the whole run is kept, since the tail and the window are trimmed to whole periods from different ends." },
    Key { path: "record.min_periods", unit: "drive periods", default: "2, or the window's where more", about: "The fewest periods the kept tail holds." },
    Key { path: "analysis.window.fraction", unit: "fraction of the run", default: "0.1 (the paper's last 10%)", about: "The steady-state window, trimmed to whole drive periods and ending at the run's end (less `skip`)." },
    Key { path: "analysis.window.min_periods", unit: "drive periods", default: "2", about: "Where the window holds fewer periods (below 1.53 Hz for the paper's 1.312 s) it is widened backwards to this many and marked `widened`; two are the fewest that allow the steadiness check. 1 is allowed: its points are flagged, never dropped." },
    Key { path: "analysis.window.skip", unit: "fraction of the run", default: "0", about: "End the window this fraction before the run's end: windows at several skips of one long run give the window-to-window scatter." },
    Key { path: "analysis.amplitude", unit: "`first-harmonic` | `half-peak-to-peak`", default: "`first-harmonic`", about: "Which X the fit uses (both are published). The paper does not say; the first harmonic is what Eq. 5 describes for a linear system, defines the equivalent linear system of a nonlinear one, is what the added-mass estimator uses, and is insensitive to impact spikes and sampling." },
    Key { path: "analysis.steady_tol", unit: "fraction of X", default: "0.02", about: "A point is `steady` when X over the window's two halves differs by at most this; unsteady points are flagged and still fitted." },
    Key { path: "analysis.min_samples_per_period", unit: "samples", default: "20", about: "A run sampled more coarsely than this per drive period is an error that names `output.sample_rate`." },
    Key { path: "analysis.numerator", unit: "`effective` | `primary`", default: "`effective` (the paper's Eq. 5)", about: "The numerator of Eq. 5 the figures draw; both are fitted and published. The paper prints C_eff there; for base excitation through the primary dashpot C belongs there (`primary`)." },
    Key { path: "analysis.max_iters", unit: "iterations", default: "200", about: "Iteration limit of the Gauss–Newton fit (argmin); the published fits of `experiments/paper.yaml` take 5–10 from the automatic start." },
    Key { path: "analysis.weights", unit: "`uniform` | `spacing`", default: "`uniform` (every point counts the same, as in the paper)", about: "`spacing` weights each residual by the frequency interval its point stands for, so that a grid dense only near the resonance fits as the paper's uniform grid would; on a uniform grid it is the same fit. `experiments/paper.yaml` sets it." },
    Key { path: "publish.timeseries", unit: "list of {c, lz, f[, group]}", default: "none", about: "The points whose recorded tails are published in `timeseries.parquet` (the paper's Fig. 6). `group: {path: value, …}` picks a group's run where the sweep makes groups; without it, the first group that has the point." },
    Key { path: "publish.timeseries_duration", unit: "s", default: "unset: the FRF runs' own tails", about: "The shortest run a published time series comes from: a shorter FRF run (or a continued one) is run again for this long at its own fidelity, for steady periods near resonance. No FRF table reads it." },
    Key { path: "publish.snapshot.c", unit: "N s/m", default: "unset: no snapshot", about: "The dashpot of the point whose final particles are published in `snapshot.parquet` (Fig. 1b); `lz` and `f` give the rest of it." },
    Key { path: "publish.snapshot.lz", unit: "m", default: "unset: no snapshot", about: "The box height of the snapshot's point." },
    Key { path: "publish.snapshot.f", unit: "Hz", default: "unset: no snapshot", about: "The drive frequency of the snapshot's point." },
    Key { path: "publish.snapshot.group", unit: "{path: value, …}", default: "the first group that has the point", about: "Where the sweep makes groups, the group whose run is published (a value for every axis that makes groups, `{deposition.seed: 4}`)." },
    Key { path: "figures", unit: "list of fig1b, fig2, fig3, fig4, fig5, fig6, added-mass, speed-error", default: "none", about: "The figures to draw into `figures/<name>/`. Each is checked for its data before anything runs (Figs. 2, 3 and the added mass: the curves of `figure_curves`; Fig. 6: `publish.timeseries`; Fig. 1b: `publish.snapshot`; Figs. 4, 5: two box heights; speed-error: `compare`)." },
    Key { path: "figure_curves.c", unit: "N s/m", default: "7.6 (the paper's Figs. 2, 3)", about: "The dashpot of the FRF curves that Figs. 2, 3 and the added mass draw." },
    Key { path: "figure_curves.lz", unit: "list of m", default: "[0.057, 0.1225, 0.372] (the paper's)", about: "Their box heights, 1 to 8 of the sweep's." },
    Key { path: "fidelity.default", unit: "a preset's name", default: "`as-written` (the file without an overlay)", about: "The preset a plain `pdlab run` uses; `--fidelity NAME` picks another, which publishes to `results/<name>-<preset>/`." },
    Key { path: "fidelity.presets.<name>", unit: "an overlay (`<overlay>.…`)", default: "none", about: "A named fidelity of the whole study (`fast` in `experiments/paper.yaml`)." },
    Key { path: "regimes.<name>", unit: "an overlay (`<overlay>.…`)", default: "none", about: "The sweep split into parts that run at their own fidelity: each overlay is applied to the experiment on its own and the plan is the union of their sweeps. No point may fall in two; a box height in none is not run; a curve split by frequency must cover the sweep's `drive.f`. The name is published (`regime` column) and in no key." },
    Key { path: "compare.reference", unit: "a setting's name", default: "required with `compare`", about: "A speed-against-error study: the setting the others are measured against (`experiments/speed-vs-error.yaml`)." },
    Key { path: "compare.scatter", unit: "list of settings' names", default: "none", about: "Settings that repeat another (the reference, or their `against`) with another bed or window: their deviation is its own scatter, and a comparison's goal widens to twice it where that exceeds 0.05 m_p or 5%." },
    Key { path: "compare.settings.<name>", unit: "an overlay (`<overlay>.…`)", default: "required with `compare`", about: "A setting under test; every point is tagged with its setting, and the tables of `src/experiment/compare.rs` are published." },
    Key { path: "shortcuts.rigid_below_g", unit: "fraction of g", default: "unset: every point runs the DEM", about: "Skip the DEM where the rigid system's (M + m_p) peak box acceleration ω²X is below this fraction of g: the bed cannot leave the floor, and the point is the rigid added mass exactly. The default study uses 0.8." },
    Key { path: "shortcuts.neighbour_start.duration", unit: "s", default: "unset: every run from rest", about: "Each curve's runs become a chain in frequency order: the first runs `time.duration` from rest, each other this long from its neighbour's end state. Costs accuracy near resonance (README, \"Speed against error\"). Not with `time.steady_stop`." },
    Key { path: "shortcuts.neighbour_start.order", unit: "`ascending` | `descending`", default: "`ascending`", about: "The chain's frequency order." },
    Key { path: "<overlay>.description", unit: "text", default: "none", about: "Free text." },
    Key { path: "<overlay>.scene", unit: "scene keys", default: "none", about: "Merged key by key into the base scene." },
    Key { path: "<overlay>.sweep", unit: "as `sweep`", default: "none", about: "Axes that replace the experiment's (a regime's `box.lz` says which heights it runs)." },
    Key { path: "<overlay>.record.fraction", unit: "as `record.fraction`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.record.min_periods", unit: "as `record.min_periods`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.analysis.window.fraction", unit: "as `analysis.window.fraction`", default: "the experiment's", about: "The only analysis an overlay sets: its window." },
    Key { path: "<overlay>.analysis.window.min_periods", unit: "as `analysis.window.min_periods`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.analysis.window.skip", unit: "as `analysis.window.skip`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.shortcuts.rigid_below_g", unit: "as `shortcuts.rigid_below_g`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.shortcuts.neighbour_start.duration", unit: "as `shortcuts.neighbour_start.duration`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.shortcuts.neighbour_start.order", unit: "as `shortcuts.neighbour_start.order`", default: "the experiment's", about: "Replaces the experiment's." },
    Key { path: "<overlay>.against", unit: "a setting's name", default: "`compare.reference`", about: "Comparison settings only: measure this setting against another (a window of a long run against that run's paper window, say)." },
    Key { path: "<overlay>.own_grid", unit: "bool", default: "false", about: "Comparison settings only: the setting's frequency grid is the shortcut under test, so its fits are compared over each one's own frequencies (`experiments/grid.yaml`); otherwise only over the frequencies both have." },
    Key { path: "<overlay>.regimes", unit: "as `regimes`", default: "the experiment's", about: "Presets and settings only: regimes that replace the experiment's (as the preset `fast` of `experiments/paper.yaml` does)." },
];
