# Off-resonance points of the 8 s regimes run 2 s. The gas and the tall
# boxes at C = 7.6 N s/m (0.185-0.335 m: regimes gas-long, gas-tall-low and
# gas-tall of paper.yaml's preset fast) run 8 s at every DEM point because
# their resonance (13-18 Hz) settles slowly, but away from it the response
# settles within a second: in experiments/length-check.yaml 2 s runs read X
# within 1.5% of 8 s runs at 8, 10, 12, 22 and 30 Hz at these heights, and
# within 27% at 14-16 Hz. Those five frequencies carry half of the 8 s
# regimes' cost (the bed rests on the floor for part of each cycle there,
# with many enduring contacts). Here:
# - `all-8s` (the reference): each height's grains and step, 8 s runs at
#   every DEM point, last 4 s analysed (the published runs until
#   2026-12-19);
# - `split`: the same, but 8, 10, 12, 22 and 30 Hz run 2 s (last 1 s
#   analysed, as the preset's 2 s regimes), against `all-8s`: the run
#   length's error alone (the published runs since 2026-12-19: cache hits of
#   paper.yaml);
# - `paper-8s`, `paper-8s-seed2` (0.335 m): the paper's grains and step,
#   8 s runs, from the beds of seeds 1 and 2 (cache hits of
#   tall-bed-check.yaml); `paper-8s-seed2` is the paper model's bed-to-bed
#   scatter, which widens the goals;
# - `all-8s-vs-paper`, `split-vs-paper` (0.335 m): both against the paper's
#   model: the whole error of each. (At 0.26 and 0.30 m
#   experiments/length-check.yaml has the 8 s runs against the paper's
#   model; the split's error adds to theirs.)
# The base scene, grid, record window, analysis and rigid points are those of
# the preset fast of paper.yaml at these heights, as in length-check.yaml.
name: split-check
description: >
  The 8 s regimes of the default (C = 7.6 N s/m, 0.185-0.335 m) with their
  off-resonance points (8, 10, 12, 22, 30 Hz) run 2 s instead of 8 s (the
  default since 2026-12-19), against 8 s runs at every point and, at 0.335 m, against 8 s runs of the
  paper's model from two beds.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980, softening: 1000}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 2.774e-6, duration: 8.0}
  checks: {max_overlap: 0.45}
  deposition: {seed: 1, fill_fraction: 0.3}
  output: {sample_rate: 4000}
sweep:
  sdof.c: [7.6]
  box.lz: [0.185, 0.222, 0.26, 0.30, 0.335]
  drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml
shortcuts: {rigid_below_g: 0.8}
# the preset's grains at these heights (paper.yaml, fidelity.presets.fast)
regimes:
  gas-long:
    sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222]}
  gas-tall-low:
    scene: &e10
      material: {softening: 10}
      time: {dt: 2.198e-7}
    sweep: {sdof.c: [7.6], box.lz: [0.26]}
  gas-tall:
    scene: &e100
      material: {softening: 100}
      time: {dt: 5.521e-7}
    sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335]}
figures: [speed-error]
compare:
  reference: all-8s
  scatter: [paper-8s-seed2]
  settings:
    all-8s:
      description: each height's grains and step, 8 s runs at every DEM point, last 4 s analysed (the published runs until 2026-12-19)
    split:
      description: as all-8s, but 8, 10, 12, 22 and 30 Hz (and the rigid points below 6 Hz) run 2 s, last 1 s analysed (the published runs since 2026-12-19)
      regimes:
        gas-long:
          sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222], drive.f: &resonance [13, 14, 14.5, 15, 15.5, 16, 17, 18]}
        gas-long-off:
          scene: &short {time: {duration: 2.0}}
          sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222], drive.f: &off [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 22, 30]}
        gas-tall-low:
          scene: *e10
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *resonance}
        gas-tall-low-off:
          scene: &e10-short
            material: {softening: 10}
            time: {dt: 2.198e-7, duration: 2.0}
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *off}
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *resonance}
        gas-tall-off:
          scene: &e100-short
            material: {softening: 100}
            time: {dt: 5.521e-7, duration: 2.0}
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *off}
    paper-8s:
      description: the paper's grains and time step (8.75e-8 s), 8 s runs, last 4 s analysed, bed of seed 1, at 0.335 m, against all-8s
      regimes:
        paper:
          scene: &paper-grains
            material: {softening: 1}
            time: {dt: 8.75e-8}
          sweep: {sdof.c: [7.6], box.lz: &tall [0.335]}
    paper-8s-seed2:
      description: as paper-8s, from the bed of deposition seed 2, against paper-8s (the paper model's bed-to-bed scatter)
      against: paper-8s
      scene:
        deposition: {seed: 2}
      regimes:
        paper:
          scene: *paper-grains
          sweep: {sdof.c: [7.6], box.lz: *tall}
    all-8s-vs-paper:
      description: all-8s at 0.335 m against the paper's model
      against: paper-8s
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.335]}
    split-vs-paper:
      description: the split at 0.335 m against the paper's model
      against: paper-8s
      regimes:
        gas-tall:
          scene: *e100
          sweep: {sdof.c: [7.6], box.lz: [0.335], drive.f: *resonance}
        gas-tall-off:
          scene: *e100-short
          sweep: {sdof.c: [7.6], box.lz: [0.335], drive.f: *off}
