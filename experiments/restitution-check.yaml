# The shortcuts of `experiments/restitution.yaml` (grains 1000 times
# softer, or 10 times near the optimal height, at 40 steps per contact)
# against the paper's model at its most dissipative grains, e = 0.5 for
# two spheres at 0.5 m/s (README, "Stated restitution"; the paper's own
# restitution is checked by `experiments/speed-vs-error.yaml`): the same
# 2 s runs from the linear orbit, at the box heights of the overshoot
# (0.057 m), of the largest damping (0.1225 m) and of the gas (0.222 m),
# 10-20 Hz. The reference is the paper's stiffness at its time step,
# 8.75e-8 s, with the same stated restitution (the derived gamma_n
# softens with the grains, so both have the same binary restitution); its
# scatter is its own window to window (the halves of the analysed second
# second) and bed to bed (a second deposition). The run length (2 s) is
# not what this checks.
name: restitution-check
description: >
  Grains 1000 times softer against the paper's stiffness for 250 steel
  spheres of 3 mm whose restitution is stated as 0.5 at 0.5 m/s, 2 s runs,
  C = 7.6 N s/m, Lz = 0.057, 0.1225 and 0.222 m.
scene:
  material:
    restitution: {e: 0.5, speed: 0.5, against: sphere}
    gamma_s: 10980
  time: {duration: 2.0, linear_start: 1.0}
  deposition: {fill_fraction: 0.3, max_time: 10}
sweep:
  sdof.c: [7.6]
  box.lz: [0.057, 0.1225, 0.222]
  drive.f: {from: 10, to: 20, step: 1}
record: {fraction: 0.5}
analysis: {window: {fraction: 0.5}}
figures: [speed-error]
compare:
  reference: paper
  scatter: [paper-early, paper-late, paper-seed2]
  settings:
    paper:
      description: the paper's stiffness at its time step, 8.75e-8 s (the reference)
      scene: &paper
        time: {dt: 8.75e-8}
    paper-early:
      description: the reference's runs analysed over 1-1.5 s only (its window-to-window scatter)
      scene: *paper
      analysis:
        window: {fraction: 0.25, skip: 0.25}
    paper-late:
      description: the reference's runs analysed over 1.5-2 s only (its window-to-window scatter)
      scene: *paper
      analysis:
        window: {fraction: 0.25}
    paper-seed2:
      description: the reference from a second bed (deposition seed 2; its bed-to-bed scatter)
      scene:
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
    e1000:
      description: grains 1000 times softer at 40 steps per contact (the published runs of experiments/restitution.yaml at e = 0.5)
      scene:
        material: {softening: 1000}
        time: {steps_per_contact: 40}
        checks: {max_overlap: 0.45}
    e10:
      description: grains 10 times softer at 40 steps per contact (the example's grains at its chaotic heights)
      scene:
        material: {softening: 10}
        time: {steps_per_contact: 40}
