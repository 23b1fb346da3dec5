# The regime gas-tall of experiments/paper.yaml checked (README "Speed
# against error", "The default"). It ran the gas regime's setting (E/1000 at
# 2.774e-6 s, 2 s runs, the last 1 s analysed), validated at Lz = 0.372 m,
# where the bed never reaches the lid. At 0.26 and 0.30 m it does, near the
# resonance, at up to 7 m/s, and the E/1000 grains overlap by up to 0.44 R
# there: Hertz is stretched, so the setting is checked against the paper's
# model and time step at both heights, 12-18 Hz. This check chose E/100 for
# the regime (soft100-gas-tall); its 2 s runs became 8 s runs later
# (experiments/length-check.yaml), and the C = 26.3 N s/m tall boxes have
# their own check (experiments/gas-tall-c26-check.yaml).
#
# The base scene, record window and analysis are those of
# speed-vs-error.yaml and regime-check.yaml (the same bed).
name: gas-tall-check
description: >
  The default's tall-box settings (E/1000 and E/100, 2 s) against the paper's
  model and time step from three beds at C = 7.6 N s/m, Lz = 0.185 and
  0.222 m (the regime gas) and 0.26 and 0.30 m (the regime gas-tall), 12-18 Hz.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500, c: 7.6}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 2.0}
  deposition: {seed: 1}
  output: {sample_rate: 4000}
sweep:
  # 0.185 and 0.222 m: the gas regime's own tall boxes, where the bed
  # reaches the lid at resonance too (E/1000 overlaps 0.42 R at 0.222 m)
  box.lz: [0.185, 0.222, 0.26, 0.30]
  drive.f: [12, 14, 15, 16, 18]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
publish:
  # the reference runs' recorded tails (their last 1 s): a dataset at the
  # paper's model and time step
  timeseries:
    - {c: 7.6, lz: 0.26, f: 12}
    - {c: 7.6, lz: 0.26, f: 14}
    - {c: 7.6, lz: 0.26, f: 15}
    - {c: 7.6, lz: 0.26, f: 16}
    - {c: 7.6, lz: 0.26, f: 18}
    - {c: 7.6, lz: 0.30, f: 12}
    - {c: 7.6, lz: 0.30, f: 14}
    - {c: 7.6, lz: 0.30, f: 15}
    - {c: 7.6, lz: 0.30, f: 16}
    - {c: 7.6, lz: 0.30, f: 18}
figures: [speed-error]
compare:
  reference: paper
  # the reference's own scatter: the same runs from two other beds
  scatter: [paper-seed2, paper-seed3]
  settings:
    paper:
      description: the paper's model and time step (8.75e-8 s), 2 s runs, last 1 s analysed
    paper-seed2:
      description: as paper, from the bed of deposition seed 2 (the reference's bed-to-bed scatter)
      scene:
        deposition: {seed: 2}
    paper-seed3:
      description: as paper, from the bed of deposition seed 3
      scene:
        deposition: {seed: 3}
    soft1000-dt2-gas-tall:
      description: the default's gas and gas-tall setting (E/1000 at its step, 2 s runs, last 1 s analysed)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        # the default's guard is 0.45 R; here one run reaches 0.452 R
        checks: {max_overlap: 0.5}
    soft100-gas-tall:
      description: E/100 at its scaled step (5.521e-7 s), 2 s runs
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.45}
    soft10-gas-tall:
      description: the default's chaotic setting (E/10 at its scaled step, 2.198e-7 s), 2 s runs
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.45}
