# A binary mixture (README, "Beds of several species"): 125 steel spheres
# of 3 mm and 125 of 2 mm (m_p = 0.147 kg) in the paper's box, on the
# paper's primary system, at shortcuts like those of `own-damper.yaml`:
# grains 100 times softer (at 1000 times softer the 2 mm spheres overlapped
# by more than 0.45 of their radius at the resonance) at 40 steps per
# contact of the smallest pair, 2 s runs analysed over their second half,
# started on the steady orbit of the linear system M + m_p. About 115 s at
# -j 2 on machine D from an empty cache. A sweep may vary one species'
# field by its index, e.g. `particles.species.1.radius: [0.0015, 0.002]`
# (each value a curve group of its own); another list of species is
# another file. `experiments/mixture-check.yaml` checks these grains
# against the paper's for this bed at 0.057 and 0.1225 m (within 0.072 m_p
# and 1.4%); the other shortcuts were checked for the paper's bed only:
# check them for a bed of your own before trusting them (README, "Speed
# against error").
name: mixture
description: >
  125 steel spheres of 3 mm and 125 of 2 mm, three box heights, 10-20 Hz,
  C = 7.6 N s/m: a damper of two sizes.
scene:
  particles:
    species:
      - {n: 125, radius: 0.003}
      - {n: 125, radius: 0.002}
  material: {softening: 100}
  time: {steps_per_contact: 40, duration: 2.0, linear_start: 1.0}
  checks: {max_overlap: 0.3}            # soft grains overlap more
sweep:
  sdof.c: [7.6]
  box.lz: [0.057, 0.1225, 0.222]
  drive.f: {from: 10, to: 20, step: 1}
record: {fraction: 0.5}
analysis: {window: {fraction: 0.5}}
figure_curves: {c: 7.6, lz: [0.057, 0.1225, 0.222]}
figures: [fig1b, fig2, fig5, added-mass]
publish:
  snapshot: {c: 7.6, lz: 0.1225, f: 15}
