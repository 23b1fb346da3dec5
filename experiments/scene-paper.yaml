# One run of the paper's scene (Sánchez & Pugnaloni, Table 1 and §3):
# 250 steel spheres, Lz = 0.1225 m (the optimal box), C = 7.6 N s/m,
# base driven at 15 Hz with U = 4.5 mm, dt = 8.75e-8 s for 13.12 s.
# 1.5e8 steps: at the 1.4-2.0 us per step `make bench` measures for this scene
# (its case "coupled, 15 Hz, C = 7.6") this is 3.5-5 min of one core, after
# about a minute of deposition;
# experiments/scene-short.yaml runs the same scene for 0.2 s.
particles: {n: 250, radius: 0.003, density: 8030}
material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
contact: {stiffness: hertz, clamp_normal: true}
box: {lx: 0.03675, ly: 0.03675, lz: 0.1225}
sdof: {m: 2.37, k: 21500, c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
gravity: 9.8
time: {dt: 8.75e-8, duration: 13.12}
deposition: {seed: 1, dt: 4.0e-7}
output:
  sample_rate: 5000
  window: [11.808, 13.12]   # the paper's final 10%
  snapshot: true
