# The paper's model and time step, 2 s at Lz = 0.372 m (the gas), C = 7.6, 15 Hz:
# its summary's contact_free_fraction (0.41) bounds what an adaptive time step could save;
# scene-paper-gas-2s-adaptive.yaml is the same run with one (README, Speed against error).
box: {lz: 0.372}
sdof: {c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
time: {dt: 8.75e-8, duration: 2.0}
deposition: {seed: 1, dt: 4.0e-7}
output: {sample_rate: 4000}
