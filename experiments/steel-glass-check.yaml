# The shortcut of `experiments/steel-glass.yaml` (every material 100 times
# softer) against the paper's model for that bed of two materials (README,
# "Beds of several species"): the same 2 s runs from the linear orbit, at
# the box heights of its overshoot (0.057 m) and of its largest damping
# (0.1225 m), 10-20 Hz. The reference is the given materials (the paper's
# steel, the glass-like material at E = 63 GPa) at the paper's time step,
# 8.75e-8 s; its scatter is its own window to window (the halves of the
# analysed second second) and bed to bed (a second deposition). The run
# length (2 s) is not what this checks.
name: steel-glass-check
description: >
  Materials 100 times softer against the given ones for 125 steel and 125
  glass-like spheres of 3 mm, 2 s runs, C = 7.6 N s/m, Lz = 0.057 and
  0.1225 m.
scene:
  particles:
    species:
      - {n: 125, radius: 0.003}
      - {n: 125, radius: 0.003, density: 2500,
         material: {young: 6.3e10, poisson: 0.23, friction: 0.5, gamma_n: 1000, gamma_s: 3000}}
  time: {duration: 2.0, linear_start: 1.0}
sweep:
  sdof.c: [7.6]
  box.lz: [0.057, 0.1225]
  drive.f: {from: 10, to: 20, step: 1}
record: {fraction: 0.5}
analysis: {window: {fraction: 0.5}}
figures: [speed-error]
compare:
  reference: paper
  scatter: [paper-early, paper-late, paper-seed2]
  settings:
    paper:
      description: the given materials at the paper's time step, 8.75e-8 s (the reference)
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
    e100:
      description: every material 100 times softer (the published runs of experiments/steel-glass.yaml)
      scene:
        material: {softening: 100}
        time: {steps_per_contact: 40}
        checks: {max_overlap: 0.3}
