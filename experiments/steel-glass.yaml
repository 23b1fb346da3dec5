# A bed of two materials (README, "Beds of several species"): 125 steel
# spheres of 3 mm (the scene's material, and the walls') and 125 of 3 mm of
# the glass-like test material of `src/validation/materials.rs` (E = 63 GPa,
# ν = 0.23, μ = 0.5, γ_n = 1000, γ_s = 3000, 2500 kg/m³; m_p = 0.149 kg) in
# the paper's box, on the paper's primary system, at the shortcuts of
# `experiments/mixture.yaml`: grains 100 times softer (every material
# alike), 40 steps per contact of the stiffest pair, 2 s runs analysed over
# their second half, started on the steady orbit of the linear system
# M + m_p. `experiments/steel-glass-check.yaml` checks these grains
# against the given materials at the paper's time step for this bed at
# 0.057 and 0.1225 m (within 0.010 m_p and 1.4%); the other shortcuts were
# checked for the paper's bed only: check them for a bed of your own before
# trusting them (README, "Speed against error"). A sweep may vary the
# glass by its index, e.g.
# `particles.species.1.material.young: [6.3e10, 1.0e11]`.
name: steel-glass
description: >
  125 steel and 125 glass-like spheres of 3 mm, three box heights,
  10-20 Hz, C = 7.6 N s/m: a damper of two materials.
scene:
  particles:
    species:
      - {n: 125, radius: 0.003}
      - {n: 125, radius: 0.003, density: 2500,
         material: {young: 6.3e10, poisson: 0.23, friction: 0.5, gamma_n: 1000, gamma_s: 3000}}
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
