# A small study of the paper's system that runs in minutes (`make quick`):
# the paper's 250 spheres with a shortcut fidelity — grains 1000 times softer
# (E/1000, γ_n and γ_s × 1000^(-3/5), which keeps every binary restitution),
# so δt can be 1000^(2/5) = 15.8 times the paper's, and 0.6 s runs analysed
# over their last 30%. Impacts near resonance reach ~5 m/s, where these soft
# grains overlap by 15–35% of R, so the overlap guard is raised to 40%. Its
# numbers are a preview: the speed-against-error study
# (results/speed-vs-error/, setting soft1000-0.6s) measures 0.6 s runs off
# by up to 0.31 m_p in M_eff, because the transient has not died out;
# `make figures` uses 2 s runs.
name: quick
description: >
  Quick preview of Sánchez & Pugnaloni's study: both dashpots, four box
  heights (those of Fig. 2 and 0.087 m), 11–19 Hz, soft grains, short runs.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e8, poisson: 0.28, friction: 0.3, gamma_n: 58.0, gamma_s: 174.0}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  time: {dt: 1.38e-6, duration: 0.6}
  deposition: {seed: 1, fill_fraction: 0.3}
  output: {sample_rate: 4000}
  checks: {max_overlap: 0.4}
sweep:
  sdof.c: [7.6, 26.3]
  box.lz: [0.057, 0.087, 0.1225, 0.372]
  drive.f: [11, 13, 14.5, 15, 15.5, 17, 19]
record: {fraction: 0.3, min_periods: 2}
analysis:
  window: {fraction: 0.3, min_periods: 2}
  weights: spacing          # as in experiments/paper.yaml
figures: [fig1b, fig2, fig3, fig4, fig5, fig6, added-mass]
publish:
  timeseries:
    - {c: 7.6, lz: 0.057, f: 14.5}
    - {c: 7.6, lz: 0.087, f: 14.5}
    - {c: 7.6, lz: 0.1225, f: 15.0}
    - {c: 7.6, lz: 0.372, f: 15.0}
  snapshot: {c: 7.6, lz: 0.1225, f: 15.0}
