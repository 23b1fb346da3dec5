# The default's regime boundary at C = 7.6 N s/m, checked (README "Speed
# against error", "The default"). Lz = 0.087 m was the tallest box that the
# preset `fast` of paper.yaml ran in its `dense` regime (E/1000, 3 s), next
# below the `chaotic` regime's first (0.1095 m, E/10, 2 s). At C = 26.3 the
# height on the fall from the overshoot (0.072 m) had read M_eff 0.23 m_p high
# in the dense setting, so this checks the same risk at C = 7.6: at 0.087 m
# the dense setting reads 0.145 m_p high and 10.4% low in C_eff, E/10 within
# 0.026 m_p and 3.3%, and paper.yaml now runs 0.087 m in `chaotic`. 0.072 m,
# the new tallest box of `dense`, is checked as well.
#
# The base scene, record window and analysis are those of
# speed-vs-error.yaml, so these runs have the keys they would have there (the
# same bed, the same reference). The reference is the paper's model and time
# step, 2 s runs analysed over their last 1 s; `paper-3s` runs 3 s (last
# 1.5 s), as long as the dense setting, to see whether 2 s have relaxed here.
name: regime-check
description: >
  The default's dense and chaotic settings against the paper's model and time
  step at C = 7.6 N s/m, Lz = 0.072 and 0.087 m (the boundary between the two
  regimes), 12-18 Hz.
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
  box.lz: [0.072, 0.087]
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
    - {c: 7.6, lz: 0.072, f: 12}
    - {c: 7.6, lz: 0.072, f: 14}
    - {c: 7.6, lz: 0.072, f: 15}
    - {c: 7.6, lz: 0.072, f: 16}
    - {c: 7.6, lz: 0.072, f: 18}
    - {c: 7.6, lz: 0.087, f: 12}
    - {c: 7.6, lz: 0.087, f: 14}
    - {c: 7.6, lz: 0.087, f: 15}
    - {c: 7.6, lz: 0.087, f: 16}
    - {c: 7.6, lz: 0.087, f: 18}
figures: [speed-error]
compare:
  reference: paper
  settings:
    paper:
      description: the paper's model and time step (8.75e-8 s), 2 s runs, last 1 s analysed
    paper-3s:
      description: the same, 3 s runs, last 1.5 s analysed (as long as the dense setting)
      scene:
        time: {duration: 3.0}
    soft1000-dt2-3s-dense:
      description: the default's dense setting (E/1000 at its step, 3 s runs, last 1.5 s analysed), which ran 0.087 m in the preset fast until 2026-12-14 and runs 0.072 m
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
    soft10:
      description: the default's chaotic setting (E/10 at its step, 2 s runs), which runs 0.087 m since 2026-12-14
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
    lin-2s-dense:
      description: E/1000 at its step started on the linear orbit of M + m_p (time.linear_start 1), 2 s runs, last 1 s analysed, at Lz = 0.072 m; the preset uses it only at 0.042 m (regime dense-tight), since on the published grid it reads C_eff 8.4% low here (experiments/dense-check.yaml)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {box.lz: [0.072]}
    soft1000-dt2-3s-dense-vs-3s:
      description: the dense setting against the 3 s reference, window for window (no new runs)
      against: paper-3s
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
    soft10-vs-3s:
      description: the chaotic setting against the 3 s reference (no new runs)
      against: paper-3s
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
