# One run at the default fidelity (preset fast of paper.yaml: E/1000, dt 2.774e-6 s, 2 s),
# C = 7.6, 15 Hz, Lz = 0.372 m. Its summary's contact_free_fraction bounds what an
# adaptive time step could save (README, Speed against error).
box: {lz: 0.372}
sdof: {c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
material: {softening: 1000}
checks: {max_overlap: 0.45}
time: {dt: 2.774e-6, duration: 2.0}
deposition: {seed: 1}
output: {sample_rate: 4000}
