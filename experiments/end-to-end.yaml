# The default against the paper's fidelity end to end (issue 6): the
# published fits of `make figures` (the `fast` preset of
# experiments/paper.yaml: its grains, time steps, run lengths, beds, 25-point
# frequency grid, rigid points and spacing weights) against the paper's model
# and time step on the same 25-point grid, fitted the same way. The
# speed-against-error study measures each regime's fidelity on fits over
# 12-18 Hz; this measures the fits that are published.
#
# Checked curves: C = 7.6 at Lz = 0.1225 m (near the optimum, the thinnest
# margin) and 0.372 m (the gas); C = 26.3 at its optimum, 0.087 m. At
# 0.1225 m both the reference and the default run from a second bed as well
# (`paper-seed2`, `fast-seed2`), and the previous default's chaotic regime
# (E/100 grains, `e100`, `e100-seed2`) is kept: it read M_eff 0.131 m_p low
# here, which is why the default now runs E/10 grains in that regime; and
# `fast-scaled-step`, `fast-scaled-step-seed2`, the default until 2026-12-14,
# whose chaotic regimes ran E/10 at its scaled step (2.198e-7 s), a third of
# the step they run now (experiments/step-check.yaml). The dense
# bed (0.057 m) is left out: there the 2 s reference misses the paper's
# 13.12 s runs by 8.8% in C_eff, and 13.12 s runs at the paper's model cost
# 10-55 core-minutes each (speed-vs-error's paper-long-dense).
#
# The base scene is that of experiments/speed-vs-error.yaml (the reference
# `paper`: E of Table 1, 8.75e-8 s, 2 s runs, the last 1 s analysed, its bed),
# so its 12, 14, 15, 16 and 18 Hz runs are shared with that study. The setting
# `fast` overlays the preset's scene and regimes, so its runs are the
# published results/paper/ runs themselves.
name: end-to-end
description: >
  The published default fits against the paper's model and time step on the
  default's 25-point frequency grid: C = 7.6 at Lz = 0.1225 and 0.372 m,
  C = 26.3 at 0.087 m.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 2.0}
  deposition: {seed: 1}
  output: {sample_rate: 4000}
sweep:
  sdof.c: [7.6]
  box.lz: [0.1225]
  drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml
shortcuts: {rigid_below_g: 0.8}
# the checked curves, each a regime of its own at the paper's fidelity
regimes:
  optimum:
    sweep: {sdof.c: [7.6], box.lz: [0.1225]}
  optimum-c26:
    sweep: {sdof.c: [26.3], box.lz: [0.087]}
  gas:
    sweep: {sdof.c: [7.6], box.lz: [0.372]}
compare:
  reference: paper
  scatter: [paper-seed2]
  settings:
    paper:
      description: the paper's model and time step (8.75e-8 s), 2 s runs, last 1 s analysed, on the default's grid
    # the reference from another bed, at the thinnest margin (C = 7.6,
    # Lz = 0.1225 m): its seed-to-seed scatter on this grid
    paper-seed2:
      description: paper from the bed of deposition seed 2, at C = 7.6, Lz = 0.1225 m (the reference's seed-to-seed scatter on the default's grid)
      scene:
        deposition: {seed: 2}
      regimes:
        optimum:
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
    fast:
      description: the published default (the fast preset of experiments/paper.yaml, results/paper/)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0}
        checks: {max_overlap: 0.45}
        deposition: {fill_fraction: 0.3}
      regimes:
        chaotic:
          scene:
            material: {softening: 10}
            time: {dt: 6.594e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
        chaotic-c26:
          scene:
            material: {softening: 10}
            time: {dt: 6.594e-7}
          sweep: {sdof.c: [26.3], box.lz: [0.087]}
        gas:
          sweep: {sdof.c: [7.6], box.lz: [0.372]}
    fast-seed2:
      description: the default from the bed of deposition seed 2, at C = 7.6, Lz = 0.1225 m (its chaotic regime, E/10 at 6.594e-7 s)
      scene:
        material: {softening: 10}
        time: {dt: 6.594e-7, duration: 2.0}
        checks: {max_overlap: 0.45}
        # this bed of E/10 grains is still creeping (2.3e-3 m/s) after 3 s
        deposition: {seed: 2, fill_fraction: 0.3, max_time: 6.0}
      regimes:
        chaotic:
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
    fast-scaled-step:
      description: the default until 2026-12-14 (its chaotic regimes at E/10's scaled step, 2.198e-7 s, instead of three times it)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0}
        checks: {max_overlap: 0.45}
        deposition: {fill_fraction: 0.3}
      regimes:
        chaotic:
          scene:
            material: {softening: 10}
            time: {dt: 2.198e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
        chaotic-c26:
          scene:
            material: {softening: 10}
            time: {dt: 2.198e-7}
          sweep: {sdof.c: [26.3], box.lz: [0.087]}
        gas:
          sweep: {sdof.c: [7.6], box.lz: [0.372]}
    fast-scaled-step-seed2:
      description: fast-scaled-step from the bed of deposition seed 2, at C = 7.6, Lz = 0.1225 m
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7, duration: 2.0}
        checks: {max_overlap: 0.45}
        # this bed of E/10 grains is still creeping (2.3e-3 m/s) after 3 s
        deposition: {seed: 2, fill_fraction: 0.3, max_time: 6.0}
      regimes:
        chaotic:
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
    # the previous default's chaotic regime: E/100 grains at 5.521e-7 s
    e100:
      description: the previous default at C = 7.6, Lz = 0.1225 m (E/100 grains at 5.521e-7 s in its chaotic regime)
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7, duration: 2.0}
        checks: {max_overlap: 0.45}
        deposition: {fill_fraction: 0.3}
      regimes:
        chaotic:
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
    e100-seed2:
      description: e100 from the bed of deposition seed 2
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7, duration: 2.0}
        checks: {max_overlap: 0.45}
        deposition: {seed: 2, fill_fraction: 0.3}
      regimes:
        chaotic:
          sweep: {sdof.c: [7.6], box.lz: [0.1225]}
