# The time step of the chaotic regimes (issue 6). The default runs the box
# heights near the optimum (`chaotic`, `chaotic-c26`: about two thirds of
# the study's core-seconds) on E/10 grains at their scaled step, the
# paper's δt × 10^(2/5) = 2.198e-7 s, some 200 steps per contact at 1 m/s.
# Velocity Verlet needs far fewer; E/1000 at twice its scaled step cost
# nothing measurable (README, "Speed against error"). Here E/10 at two and
# three times its scaled step, at the three checked curves of the chaotic
# regimes: C = 7.6, Lz = 0.087 and 0.1225 m (and the gas, 0.372 m), C = 26.3
# at 0.087 m (its optimum) and 0.072 m (the fall from the overshoot).
#
# The base scene, record window and analysis are those of
# speed-vs-error.yaml and regime-check.yaml, so the settings below that
# they also have (soft10, soft10-c26, soft10-c26-dense) get the same keys
# and publish the same rows as there. The paper-fidelity references are the
# archived runs of results/speed-vs-error/ (2 s and 13.12 s runs of the
# paper's model) and results/regime-check/ (2 and 3 s runs at 0.087 m):
# `cargo run --release --example against_archive -- step-check` measures
# every setting here against them. Inside this experiment each setting is
# measured against E/10 at its scaled step.
name: step-check
description: >
  E/10 grains at 2 and 3 times their scaled time step against the scaled
  step and the paper's model, near the optimum at both dashpots (12-18 Hz).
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
  box.lz: [0.057, 0.1225, 0.372]
  drive.f: [12, 14, 15, 16, 18]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
figures: [speed-error]
compare:
  reference: soft10
  settings:
    soft10:
      description: E/10, damping x 10^(-3/5), dt x 10^(2/5) = 2.198e-7 s; 2 s runs (the default's chaotic regime)
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.087, 0.1225, 0.372]
    soft10-dt2:
      description: soft10 at twice its step, 4.396e-7 s
      scene:
        material: {softening: 10}
        time: {dt: 4.396e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.087, 0.1225, 0.372]
    soft10-dt3:
      description: soft10 at three times its step, 6.594e-7 s (four times is under the 30 steps per contact that time.min_steps_per_contact asks at the expected impact speed, 23 m/s)
      scene:
        material: {softening: 10}
        time: {dt: 6.594e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.087, 0.1225]
    soft10-c26:
      description: E/10 at its scaled step (2.198e-7 s), 2 s, at C = 26.3, Lz = 0.087 m (the default's chaotic-c26 regime)
      against: soft10-c26
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft10-dt2-c26:
      description: soft10-c26 at twice its step, 4.396e-7 s
      against: soft10-c26
      scene:
        material: {softening: 10}
        time: {dt: 4.396e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft10-dt3-c26:
      description: soft10-c26 at three times its step, 6.594e-7 s
      against: soft10-c26
      scene:
        material: {softening: 10}
        time: {dt: 6.594e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft10-c26-dense:
      description: E/10 at its scaled step (2.198e-7 s), 2 s, at C = 26.3, Lz = 0.072 m (the default's regime chaotic-c26 there)
      against: soft10-c26-dense
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
    soft10-dt2-c26-dense:
      description: soft10-c26-dense at twice its step, 4.396e-7 s
      against: soft10-c26-dense
      scene:
        material: {softening: 10}
        time: {dt: 4.396e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
    soft10-dt3-c26-dense:
      description: soft10-c26-dense at three times its step, 6.594e-7 s
      against: soft10-c26-dense
      scene:
        material: {softening: 10}
        time: {dt: 6.594e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
