# The whole study of Sánchez & Pugnaloni (J. Sound Vib.): both dashpots, the
# box heights of every figure and enough between them for smooth M_eff(Lz)
# and C_eff(Lz) curves, 0.5–30 Hz in steps of 0.5 Hz, at the paper's
# fidelity (Table 1: δt = 8.75e-8 s, 13.12 s per run, the final 10% analysed).
# As written (`--fidelity as-written`) this is ~1100 core-hours here, so a
# plain `pdlab run` (and `make figures`) uses the preset `fidelity.default`,
# which publishes to results/paper/; any other preset publishes to
# results/paper-<preset>/.
name: paper
description: >
  Sánchez & Pugnaloni, Effective mass overshoot in single degree of freedom
  mechanical systems with a particle damper: FRFs of the SDoF system with a
  particle damper for 22 box heights and C = 7.6 and 26.3 N s/m.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 13.12}
  deposition: {seed: 1, dt: 4.0e-7}
  output: {sample_rate: 5000}
sweep:
  sdof.c: [7.6, 26.3]
  box.lz: [0.042, 0.047, 0.052, 0.057, 0.065, 0.072, 0.080, 0.087, 0.095, 0.1025, 0.1095,
           0.1225, 0.135, 0.147, 0.165, 0.185, 0.202, 0.222, 0.26, 0.30, 0.335, 0.372]
  drive.f: {from: 0.5, to: 30.0, step: 0.5}
record: {fraction: 0.1, min_periods: 2}
analysis:
  window: {fraction: 0.1, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
figures: [fig1b, fig2, fig3, fig4, fig5, fig6, added-mass]
publish:
  # Fig. 6 (a)–(g)
  timeseries:
    - {c: 7.6, lz: 0.042, f: 14.5}
    - {c: 7.6, lz: 0.057, f: 14.5}
    - {c: 7.6, lz: 0.087, f: 14.5}
    - {c: 7.6, lz: 0.1095, f: 15.0}
    - {c: 7.6, lz: 0.1225, f: 15.0}
    - {c: 7.6, lz: 0.147, f: 15.5}
    - {c: 7.6, lz: 0.372, f: 15.0}
  # Fig. 1b
  snapshot: {c: 7.6, lz: 0.1225, f: 15.0}
fidelity:
  default: provisional
  presets:
    provisional:
      description: >
        Until the speed-against-error study (issue 6) chooses the default:
        grains 1000 times softer (E/1000, damping x 1000^(-3/5), the same binary
        restitution), dt 15.8 times the paper's, 0.6 s runs analysed over
        their last 30%, 10 box heights and 16 frequencies around the resonance
        (8-25 Hz). Near resonance these grains overlap by up to ~35% of R, so
        the overlap guard is raised to 40%. Its error against paper fidelity
        is not measured yet.
      scene:
        material: {young: 2.03e8, gamma_n: 58.0, gamma_s: 174.0}
        time: {dt: 1.38e-6, duration: 0.6}
        checks: {max_overlap: 0.4}
        deposition: {dt: null, fill_fraction: 0.3}
        output: {sample_rate: 4000}
      sweep:
        box.lz: [0.042, 0.057, 0.072, 0.087, 0.1095, 0.1225, 0.147, 0.185, 0.222, 0.372]
        drive.f: [8, 10, 11, 12, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 19, 22, 25]
      record: {fraction: 0.3, min_periods: 2}
      analysis:
        window: {fraction: 0.3, min_periods: 2}
