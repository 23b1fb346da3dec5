# The frequency-grid shortcut (issue 6): the default's 25 frequencies, dense
# only near the resonance (`fast` in experiments/paper.yaml), against the
# paper's grid of 60 (0.5-30 Hz in steps of 0.5 Hz), both at the default's
# fidelity, at the four checked curves of the speed-against-error study
# (C = 7.6: Lz = 0.057, 0.1225, 0.372 m; C = 26.3: 0.087 m), each in its
# regime. The scenes were exactly those of the `fast` preset, so the setting
# `fast` was the published default's runs (cache hits) and `paper-grid` adds
# the 35 frequencies per curve the default leaves out. Both grids take the
# rigid added mass below 0.8 g (shortcuts.rigid_below_g, checked on its own
# in tests/shortcuts.rs), so what is measured is the grid alone.
#
# The fidelity here is the previous default's (4 s runs in the dense bed,
# E/100 grains near the optimum at C = 7.6), at which this study was run; the
# default has since moved to 3 s runs in the dense bed, E/10 at 6.594e-7 s
# near the optimum and 8 s runs in the gas at C = 7.6 (experiments/paper.yaml,
# experiments/end-to-end.yaml, experiments/length-check.yaml). The grid's
# error depends on the shape of the FRF, which those changes move by a few
# per cent in X, so it is kept as measured rather than rerun (145 more runs).
name: grid
description: >
  The default's frequency grid (25 points over 0.5-30 Hz, dense near the
  resonance) against the paper's 60-point grid, at the default fidelity, on
  the four checked curves.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980, softening: 1000}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 2.774e-6, duration: 2.0}
  checks: {max_overlap: 0.45}
  deposition: {seed: 1, fill_fraction: 0.3}
  output: {sample_rate: 4000}
sweep:
  sdof.c: [7.6]
  box.lz: [0.057]
  drive.f: {from: 0.5, to: 30.0, step: 0.5}
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml (on the uniform grid, the same fit as uniform)
shortcuts: {rigid_below_g: 0.8}
# as in experiments/paper.yaml, so that its run (which keeps the final
# particles) is the published one
publish:
  snapshot: {c: 7.6, lz: 0.1225, f: 15.0}
# the regimes of the `fast` preset, at the checked heights
regimes:
  dense:
    scene: {time: {duration: 4.0}}
    sweep: {sdof.c: [7.6], box.lz: [0.057]}
  chaotic:
    scene:
      material: {softening: 100}
      time: {dt: 5.521e-7}
    sweep: {sdof.c: [7.6], box.lz: [0.1225]}
  chaotic-c26:
    scene:
      material: {softening: 10}
      time: {dt: 2.198e-7}
    sweep: {sdof.c: [26.3], box.lz: [0.087]}
  gas:
    sweep: {sdof.c: [7.6], box.lz: [0.372]}
compare:
  reference: paper-grid
  settings:
    paper-grid:
      description: the paper's grid, 0.5-30 Hz in steps of 0.5 Hz (60 points), at the default fidelity
    fast:
      description: the default's grid, 25 points, 1 or 0.5 Hz apart from 12 to 16 Hz, then 17 and 18 Hz (the previous default's runs)
      own_grid: true
      sweep:
        drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
