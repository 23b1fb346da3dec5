# The tall boxes at C = 26.3 N s/m (0.26 and 0.30 m), which the default did
# not run until 2026-12-14: which grains and step may stand in for the
# paper's model there. At C = 7.6 N s/m the gas setting (E/1000) read M_eff
# 0.057 m_p low at 0.26 m (experiments/gas-tall-check.yaml), so the tall
# boxes there run E/100. The larger dashpot lowers the resonant amplitude
# and the impact speeds, so E/1000 may do here; this checks both against
# the paper's model and time step from two beds, 12-18 Hz, 2 s runs (at this
# dashpot the resonance settles within 2 s: experiments/length-check.yaml).
#
# The base scene, record window and analysis are those of
# experiments/gas-tall-check.yaml (the same beds).
name: gas-tall-c26-check
description: >
  E/1000 and E/100 (2 s) against the paper's model and time step from two
  beds at C = 26.3 N s/m, Lz = 0.26 and 0.30 m, 12-18 Hz.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500, c: 26.3}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 2.0}
  deposition: {seed: 1}
  output: {sample_rate: 4000}
sweep:
  box.lz: [0.26, 0.30]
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
    - {c: 26.3, lz: 0.26, f: 14}
    - {c: 26.3, lz: 0.26, f: 15}
    - {c: 26.3, lz: 0.26, f: 16}
    - {c: 26.3, lz: 0.30, f: 14}
    - {c: 26.3, lz: 0.30, f: 15}
    - {c: 26.3, lz: 0.30, f: 16}
figures: [speed-error]
compare:
  reference: paper
  # the reference's own scatter: the same runs from another bed
  scatter: [paper-seed2]
  settings:
    paper:
      description: the paper's model and time step (8.75e-8 s), 2 s runs, last 1 s analysed
    paper-seed2:
      description: as paper, from the bed of deposition seed 2 (the reference's bed-to-bed scatter)
      scene:
        deposition: {seed: 2}
    soft1000-dt2-gas-c26:
      description: the default's gas setting at C = 26.3 (E/1000 at 2.774e-6 s, 2 s runs, last 1 s analysed)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.5}
    soft100-gas-tall-c26:
      description: the default's gas-tall setting of C = 7.6 (E/100 at its scaled step, 5.521e-7 s), 2 s runs
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.45}
