# The dense beds of the published default on its own grid (README, "The
# linear start"): C = 7.6 N s/m, Lz = 0.042, 0.057 and 0.072 m, E/1000 grains
# at 2.774e-6 s, run 3 s from rest (`rest-3s`: the published runs at 0.057
# and 0.072 m, regime dense) and 2 s from the linear orbit of M + m_p
# (`lin-2s`: the published runs at 0.042 m, regime dense-tight), against the
# same grains, bed and grid run 8 s from rest and analysed over their last
# 4 s (`rest-8s`), where the spring-mass transient (time constant about
# 0.6 s) has decayed to e^(-7). This measures what the start and the run
# length cost on the published fits; what the softening costs at 0.057 m,
# E/1000 against the paper's grains, both run 13.12 s, is 0.011 m_p and 0.8%
# (soft1000-dt2-long-dense in results/speed-vs-error/). The published runs
# are cache hits here. `stop-1pct` (added 2026-12-20) runs from rest until the
# transient stop holds at 1% (time.steady_stop, rule transient; at most 8 s),
# in the regime where the first stop rule (2% over 5 periods) missed C_eff by
# 33% (soft1000-auto in results/speed-vs-error/); `rest-8s-c26`, `rest-3s-c26`
# and `stop-1pct-c26` do the same at C = 26.3 N s/m (regime dense-c26 of the
# default, 0.042 and 0.057 m; added 2026-12-20).
#
# The scene, grid, analysis and rigid points are those of
# experiments/end-to-end.yaml (and so of the preset fast of paper.yaml).
name: dense-check
description: >
  The dense-bed fits (C = 7.6 N s/m, Lz = 0.042-0.072 m, the default's
  25-point grid) from rest (3 s) and from the linear orbit (2 s) against
  8 s runs of the same grains from rest.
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
  box.lz: [0.042, 0.057, 0.072]
  drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml
shortcuts: {rigid_below_g: 0.8}
figures: [speed-error]
compare:
  reference: rest-8s
  settings:
    rest-8s:
      description: the default's grains, step and bed, 8 s runs from rest, last 4 s analysed (the run-length reference)
      scene:
        time: {duration: 8.0}
    lin-2s:
      description: 2 s runs started on the linear orbit of M + m_p (time.linear_start 1), last 1 s analysed; the published runs at 0.042 m (regime dense-tight)
      scene:
        time: {linear_start: 1.0}
    rest-3s:
      description: 3 s runs from rest, last 1.5 s analysed; the published runs at 0.057 and 0.072 m (regime dense), and at 0.042 m until 2026-12-14
      scene:
        time: {duration: 3.0}
    stop-1pct:
      description: runs from rest stopped by the transient rule (the last half's remaining transient plus two standard errors within 1% of the steady first harmonic, at least 10 periods, after 0.5 s; at most 8 s), last half analysed (added 2026-12-20)
      scene:
        time: {duration: 8.0, steady_stop: {rule: transient, tolerance: 0.01, periods: 10, min_time: 0.5}}
    rest-8s-c26:
      description: as rest-8s at C = 26.3 N s/m, Lz = 0.042 and 0.057 m (the default's regime dense-c26), the reference of the two settings below
      against: rest-8s-c26
      scene:
        time: {duration: 8.0}
      sweep: {sdof.c: [26.3], box.lz: [0.042, 0.057]}
    rest-3s-c26:
      description: as rest-3s at C = 26.3 N s/m (the published runs of regime dense-c26), against rest-8s-c26
      against: rest-8s-c26
      scene:
        time: {duration: 3.0}
      sweep: {sdof.c: [26.3], box.lz: [0.042, 0.057]}
    stop-1pct-c26:
      description: as stop-1pct at C = 26.3 N s/m, against rest-8s-c26
      against: rest-8s-c26
      scene:
        time: {duration: 8.0, steady_stop: {rule: transient, tolerance: 0.01, periods: 10, min_time: 0.5}}
      sweep: {sdof.c: [26.3], box.lz: [0.042, 0.057]}
