# The runner's scheduling benchmark (bench/schedule.sh): 20 short runs and one
# 20 times longer, last in plan order, so that the order the jobs start in
# decides the wall time at -j 2 (ideal: the long run alone on one core, the
# short ones on the other). The tiny fixture's soft 45-sphere bed.
name: schedule
scene:
  particles: {n: 45}
  material: {young: 2.03e9, gamma_n: 231.0, gamma_s: 693.0}
  time: {dt: 5.0e-7, duration: 0.5}
  output: {sample_rate: 2000}
  deposition: {seed: 3}
sweep:
  box.lz: [0.04]
  drive.f: [10.0, 10.5, 11.0, 11.5, 12.0, 12.5, 13.0, 13.5, 14.0, 14.5, 15.0, 15.5, 16.0, 16.5, 17.0, 17.5, 18.0, 18.5, 19.0, 19.5, 20.0]
regimes:
  short: {sweep: {drive.f: [10.0, 10.5, 11.0, 11.5, 12.0, 12.5, 13.0, 13.5, 14.0, 14.5, 15.0, 15.5, 16.0, 16.5, 17.0, 17.5, 18.0, 18.5, 19.0, 19.5]}}
  long: {sweep: {drive.f: [20.0]}, scene: {time: {duration: 10.0}}}
record: {fraction: 0.5}
analysis:
  window: {fraction: 0.5}
