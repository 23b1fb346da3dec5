# As scene-paper-gas-2s.yaml (the paper's model and time step, 2 s at
# Lz = 0.372 m, C = 7.6, 15 Hz) with adaptive time steps: up to 64 δt while no
# contact is active or can begin. Run the two side by side to time the saving
# (README, Speed against error); the summary's `adaptive` block counts the steps.
box: {lz: 0.372}
sdof: {c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
time: {dt: 8.75e-8, duration: 2.0, adaptive: {max_factor: 64, margin: 0.5}}
deposition: {seed: 1, dt: 4.0e-7}
output: {sample_rate: 4000}
