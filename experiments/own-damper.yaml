# A template for a study of your own damper (README, "Your own study"):
# 100 spheres of 2 mm in the paper's box, on the paper's primary system,
# on shortcuts of the default study: grains 1000 times softer (which keeps
# every binary restitution) at 40 steps per contact, and 2 s runs analysed
# over their second half, started on the steady orbit of the linear system
# M + m_p (`time.linear_start`). This bed is light (m_p = 0.027 kg), so
# that orbit is close to its steady state: every point is steady after 2 s,
# where runs from rest leave points near the resonance unsteady and read
# C_eff about 10% higher. About 40 core-seconds here; `pdlab keys` lists
# every key. Check a shortcut against the paper's model before trusting
# it for another bed (README, "Speed against error").
name: own-damper
description: >
  100 steel spheres of 2 mm, four box heights, 10-20 Hz, C = 7.6 N s/m:
  a template for a study of another damper.
scene:
  particles: {n: 100, radius: 0.002}
  material: {softening: 1000}
  time: {steps_per_contact: 40, duration: 2.0, linear_start: 1.0}
  checks: {max_overlap: 0.4}            # soft grains overlap more
sweep:
  sdof.c: [7.6]
  box.lz: [0.03, 0.045, 0.06, 0.09]
  drive.f: {from: 10, to: 20, step: 1}
record: {fraction: 0.5}
analysis: {window: {fraction: 0.5}}
figure_curves: {c: 7.6, lz: [0.03, 0.09]}
figures: [fig2, fig4, fig5, added-mass]
