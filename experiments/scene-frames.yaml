# The paper's scene (Lz = 0.1225 m, C = 7.6 N s/m, 15 Hz, paper fidelity)
# for 1 s, with particle frames every 2 ms over its last 0.4 s (201 frames,
# six drive periods) as a Parquet table and as a LAMMPS text dump, to watch
# the bed in OVITO, VMD or ParaView:
#   pdlab sim experiments/scene-frames.yaml --out movie/run.parquet
# writes movie/run.frames.parquet and movie/run.lammpstrj (about 10 MB)
# beside the time series. On machine E (README, Speed) about 75 s of
# deposition, then 26 s of stepping.
box: {lz: 0.1225}
sdof: {c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
time: {duration: 1.0}
deposition: {seed: 1, dt: 4.0e-7}
output:
  sample_rate: 5000
  frames: {interval: 0.002, window: [0.6, 1.0], format: [parquet, lammps-dump]}
