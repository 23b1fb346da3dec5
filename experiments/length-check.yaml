# The run length of the published default (`fast` preset of paper.yaml) where
# it was not checked against long runs: C = 7.6 N s/m, the chaotic beds at
# Lz = 0.087 m (M_eff falling from the overshoot), 0.1095 m (below the
# optimum) and 0.147 m (past it), the gas at 0.185 and 0.222 m and the tall
# boxes at 0.26, 0.30 and 0.335 m, and at C = 26.3 N s/m the gas at 0.185,
# 0.222, 0.26, 0.30 and 0.335 m (the last three run since 2026-12-14,
# experiments/gas-tall-c26-check.yaml), each at its
# regime's grains and step, run 2 s from rest and
# analysed over their last 1 s (`rest-2s`: the published runs until
# 2026-12-14, cache hits here), against the same grains, bed and grid run 8 s
# from rest and analysed over their last 4 s (`rest-8s`).
#
# Why: the chaotic regime's run length had been checked against the paper's
# 13.12 s runs only at 0.1225 m, where the bed damps most (C_eff = 4.0 C) and
# settles fastest, and the gas's only at 0.372 m. A probe run of 8 s at
# 0.087 m, 14.5 Hz (2026-12-14) found the resonant amplitude still growing by
# 7% between the 1-2 s window and the steady state. At 0.087 m `rest-3s` and
# `rest-4s` measure the longer runs that replace the 2 s ones there (regime
# `chaotic-onset` of the preset, 4 s). `rest-4s-gas` asks whether 4 s runs
# would do in the gas and the tall boxes (they do not), `rest-16s` and
# `rest-8s-vs-16s` whether 8 s runs do at 0.30 m, where the 2 s runs missed
# most. `rest-4s` at 0.1095 m asks what 4 s runs would gain there, where
# 2 s runs pass with the thinnest margin, and `e10-8s` whether the tall
# boxes' softening (E/100), chosen on 2 s runs, holds at 8 s; `paper-8s`
# and `paper-8s-seed2` measure it against the paper's model from two beds
# (at 0.335 m from one, since 2026-12-15),
# and `e10-8s-seed2-vs-paper`, `e10-8s-early` and `e10-8s-late` check E/10
# at 0.26 m, where it replaced E/100 (2026-12-15: E/100 read C_eff 11.9%
# above the paper's model there, whose own beds agree within 1.9%).
#
# The dense beds' run length is experiments/dense-check.yaml's; the scene,
# grid, analysis and rigid points are those of the preset fast of paper.yaml.
name: length-check
description: >
  The default's 2 s runs against 8 s runs of the same grains and bed at
  C = 7.6 N s/m and the heights whose run length was unchecked: the chaotic
  beds at 0.087, 0.1095 and 0.147 m, the gas at 0.185 and 0.222 m, the tall
  boxes at 0.26, 0.30 and 0.335 m; the gas at 0.185-0.335 m at
  C = 26.3 N s/m; and 3 s and 4 s runs at 0.087 m.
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
  box.lz: [0.087, 0.1095, 0.147, 0.185, 0.222, 0.26, 0.30, 0.335]
  drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml
shortcuts: {rigid_below_g: 0.8}
# the preset's regimes at these heights (paper.yaml, fidelity.presets.fast)
regimes:
  chaotic:
    scene: &e10-dt3
      material: {softening: 10}
      time: {dt: 6.594e-7}
    sweep: {sdof.c: [7.6], box.lz: [0.087, 0.1095, 0.147]}
  gas:
    sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222]}
  gas-c26:
    sweep: {sdof.c: [26.3], box.lz: [0.185, 0.222, 0.26, 0.30, 0.335]}
  gas-tall:
    # the E/100 grains at their scaled step, reused by the settings below
    scene: &e100
      material: {softening: 100}
      time: {dt: 5.521e-7}
    sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30, 0.335]}
figures: [speed-error]
compare:
  reference: rest-8s
  # the reference's window-to-window scatter (its two halves analysed apart)
  # and, at 0.26 and 0.30 m, its bed-to-bed scatter (two more beds) and the
  # paper's model's (a second bed against paper-8s), and the halves of E/10's
  # runs at 0.26 m (the published runs there at 13-18 Hz)
  scatter: [rest-8s-early, rest-8s-late, rest-8s-seed2, rest-8s-seed3, paper-8s-seed2, e10-8s-early, e10-8s-late]
  settings:
    rest-8s:
      description: each regime's grains, step and bed, 8 s runs from rest, last 4 s analysed (the run-length reference)
      scene:
        time: {duration: 8.0}
    rest-8s-early:
      description: the reference's runs analysed over 4-6 s only (its window-to-window scatter)
      scene:
        time: {duration: 8.0}
      analysis:
        window: {fraction: 0.25, skip: 0.25}
    rest-8s-late:
      description: the reference's runs analysed over 6-8 s only (its window-to-window scatter)
      scene:
        time: {duration: 8.0}
      analysis:
        window: {fraction: 0.25}
    rest-2s:
      description: 2 s runs from rest, last 1 s analysed; the published runs at 0.1095 and 0.147 m (chaotic), at C = 26.3 (gas-c26) and, since 2026-12-19, at 0.185, 0.222, 0.30 and 0.335 m and C = 7.6 off the resonance (8, 10, 12, 22, 30 Hz; regimes gas-long-off and gas-tall-off; at 0.26 m the published runs are E/10's, these E/100's), and at every height until 2026-12-14
    rest-3s:
      description: 3 s runs from rest, last 1.5 s analysed, at 0.087 m
      scene:
        time: {duration: 3.0}
      regimes:
        chaotic:
          scene: *e10-dt3
          sweep: {sdof.c: [7.6], box.lz: [0.087]}
    rest-4s:
      description: 4 s runs from rest, last 2 s analysed, at 0.087 m (the published runs there, regime chaotic-onset) and 0.1095 m
      scene:
        time: {duration: 4.0}
      regimes:
        chaotic:
          scene: *e10-dt3
          sweep: {sdof.c: [7.6], box.lz: [0.087, 0.1095]}
    rest-4s-gas:
      description: 4 s runs from rest, last 2 s analysed, in the gas and the tall boxes at C = 7.6 (0.185-0.335 m)
      scene:
        time: {duration: 4.0}
      regimes:
        gas:
          sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222]}
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30, 0.335]}
    rest-16s:
      description: 16 s runs from rest, last 8 s analysed, at 0.30 m (is 8 s long enough in the tall boxes?)
      scene:
        time: {duration: 16.0}
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.30]}
    rest-8s-vs-16s:
      description: the reference's 8 s runs at 0.30 m measured against the 16 s runs
      against: rest-16s
      scene:
        time: {duration: 8.0}
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.30]}
    e10-8s:
      description: E/10 at its scaled step (2.198e-7 s), 8 s runs, at 0.26 and 0.30 m, measured against the reference (E/100, 8 s); is the tall boxes' softening, chosen on 2 s runs, still good at 8 s?
      scene:
        time: {duration: 8.0}
      regimes:
        gas-tall:
          scene: &e10-tall
            material: {softening: 10}
            time: {dt: 2.198e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30]}
    paper-8s:
      description: the paper's grains and time step (8.75e-8 s), 8 s runs, last 4 s analysed, at 0.26, 0.30 and 0.335 m (measured against the reference, E/100)
      scene:
        time: {duration: 8.0}
      regimes:
        gas-tall:
          scene: &paper-grains
            material: {softening: 1}
            time: {dt: 8.75e-8}
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30, 0.335]}
    paper-8s-seed2:
      description: as paper-8s, from the bed of deposition seed 2, measured against paper-8s (the paper's model's own bed-to-bed scatter at 8 s)
      against: paper-8s
      scene:
        time: {duration: 8.0}
        deposition: {seed: 2}
      regimes:
        gas-tall:
          scene: *paper-grains
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30]}
    rest-8s-vs-paper:
      description: the reference's 8 s runs (E/100, regime gas-tall of paper.yaml; the published runs at 0.30 and 0.335 m, since 2026-12-19 at 13-18 Hz only) at 0.26, 0.30 and 0.335 m measured against the paper's model, 8 s
      against: paper-8s
      scene:
        time: {duration: 8.0}
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30, 0.335]}
    e10-8s-vs-paper:
      description: E/10 at its scaled step, 8 s runs, at 0.26 and 0.30 m measured against the paper's model, 8 s
      against: paper-8s
      scene:
        time: {duration: 8.0}
      regimes:
        gas-tall:
          scene: *e10-tall
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30]}
    e10-8s-early:
      description: e10-8s's runs at 0.26 m (regime gas-tall-low of paper.yaml; the published runs there since 2026-12-15, since 2026-12-19 at 13-18 Hz only) analysed over 4-6 s only, against their 4-8 s window (their window-to-window scatter)
      against: e10-8s
      scene:
        time: {duration: 8.0}
      analysis:
        window: {fraction: 0.25, skip: 0.25}
      regimes:
        gas-tall:
          scene: *e10-tall
          sweep: {sdof.c: [7.6], box.lz: [0.26]}
    e10-8s-late:
      description: as e10-8s-early, over 6-8 s only
      against: e10-8s
      scene:
        time: {duration: 8.0}
      analysis:
        window: {fraction: 0.25}
      regimes:
        gas-tall:
          scene: *e10-tall
          sweep: {sdof.c: [7.6], box.lz: [0.26]}
    e10-8s-seed2-vs-paper:
      description: as e10-8s-vs-paper at 0.26 m, from the bed of deposition seed 2 (does E/10 there hold from another bed?)
      against: paper-8s
      scene:
        time: {duration: 8.0}
        # E/10's seed-2 bed still moves at 2.3 mm/s after the default 3 s
        # (criterion 2 mm/s)
        deposition: {seed: 2, max_time: 6.0}
      regimes:
        gas-tall:
          scene: *e10-tall
          sweep: {sdof.c: [7.6], box.lz: [0.26]}
    rest-8s-seed2:
      description: as rest-8s at 0.26 and 0.30 m (E/100, 8 s), from the bed of deposition seed 2 (the 8 s runs' bed-to-bed scatter)
      scene:
        time: {duration: 8.0}
        deposition: {seed: 2}
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30]}
    rest-8s-seed3:
      description: as rest-8s-seed2, from the bed of deposition seed 3
      scene:
        time: {duration: 8.0}
        deposition: {seed: 3}
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.26, 0.30]}
    stop-1pct:
      description: each regime's grains, step and bed from rest, stopped by the transient rule (the last half's remaining transient plus two standard errors within 1% of the steady first harmonic, at least 10 periods, after 0.5 s; at most 8 s), its last half analysed, against the reference's 8 s runs (added 2026-12-20)
      scene:
        time: {duration: 8.0, steady_stop: {rule: transient, tolerance: 0.01, periods: 10, min_time: 0.5}}
