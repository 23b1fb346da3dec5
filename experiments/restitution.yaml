# The paper's bed with its grains' restitution stated instead of their
# damping (README, "Stated restitution"): e = 0.5, 0.7 and 0.9 for two
# spheres meeting at 0.5 m/s (the paper's steel, gamma_n = 3660, is 0.896
# there), each value a curve group of its own. gamma_s is held at the
# paper's 10980, so that only the normal dissipation changes (left out it
# would follow gamma_n at the paper's ratio 3, and at e = 0.5 its
# relaxation time would call for a step shorter than 40 per contact).
# 2 s runs analysed over their second half, started on the steady orbit
# of the linear system M + m_p, at 40 steps per contact; grains 1000 times
# softer (which keeps every binary collision's restitution), but 10 times
# near the optimal height, where E/1000 reads M_eff 0.150 m_p low at
# e = 0.5 (and 0.09-0.19 m_p at the paper's restitution) and E/10 is
# within the goal (`experiments/restitution-check.yaml`, which also finds
# E/1000 within the goals at 0.057 and 0.222 m, at e = 0.5). In the gas
# 2 s runs are short: there the paper model's two beds differ by 5.8% in
# C_eff, and the default study runs its gas 8 s at the resonance (README,
# "Speed against error").
name: restitution
description: >
  250 steel spheres of 3 mm whose restitution is stated (0.5, 0.7, 0.9 at
  0.5 m/s, two spheres), five box heights, 10-20 Hz, C = 7.6 N s/m: how
  the damper depends on the grains' dissipation.
scene:
  material:
    restitution: {speed: 0.5, against: sphere}
    gamma_s: 10980
  time: {steps_per_contact: 40, duration: 2.0, linear_start: 1.0}
  checks: {max_overlap: 0.45}           # soft grains overlap more
  deposition: {fill_fraction: 0.3, max_time: 10}   # the e = 0.7 bed moved at 4.4e-3 m/s after 3 s
sweep:
  material.restitution.e: [0.5, 0.7, 0.9]
  sdof.c: [7.6]
  box.lz: [0.057, 0.087, 0.1225, 0.172, 0.222]
  drive.f: {from: 10, to: 20, step: 1}
regimes:
  soft:
    description: grains 1000 times softer (the dense bed and the gas)
    scene: {material: {softening: 1000}}
    sweep: {sdof.c: [7.6], box.lz: [0.057, 0.172, 0.222]}
  chaotic:
    description: grains 10 times softer near the optimal height, where E/1000 biases M_eff
    scene: {material: {softening: 10}}
    sweep: {sdof.c: [7.6], box.lz: [0.087, 0.1225]}
record: {fraction: 0.5}
analysis: {window: {fraction: 0.5}}
figure_curves: {c: 7.6, lz: [0.057, 0.1225, 0.222]}
figures: [fig2, fig4, fig5, added-mass]
