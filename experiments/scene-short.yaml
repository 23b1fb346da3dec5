# The paper's scene for 0.2 s (a few drive periods): a quick look at the
# engine. Same parameters as scene-paper.yaml otherwise.
box: {lz: 0.1225}
sdof: {c: 7.6}
drive: {mode: coupled, f: 15.0, u: 0.0045}
time: {duration: 0.2}
deposition: {seed: 1, dt: 4.0e-7}
output: {sample_rate: 5000, snapshot: true}
