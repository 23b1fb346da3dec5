# The linear start (time.linear_start, issue 6) in the dense bed, where the
# default's runs are longest (3 s) because the spring-mass transient decays
# slowly near resonance (time constant 2 M_eff / C_eff, about 0.6 s at
# C = 7.6 N s/m). Started on the steady orbit of the linear system of mass
# M + m_p (a bed that rides the floor), the run begins near its steady state
# instead of at rest.
#
# The base scene, record window and analysis are those of
# speed-vs-error.yaml, so the settings below that it also has
# (soft1000-dt2-3s-dense, soft1000-dt2-3s-dense057-c26) get the same keys and
# publish the same rows as there. The paper-fidelity references are the
# archived runs of results/speed-vs-error/ (paper-long-dense: the paper's
# 13.12 s runs at C = 7.6, Lz = 0.057 m; paper-c26-dense057: 2 s runs at
# C = 26.3): `cargo run --release --example against_archive` measures every
# setting here against them. Inside this experiment each setting is measured
# against the default's dense setting from rest (3 s).
name: linear-start
description: >
  Dense beds (Lz = 0.042 and 0.057 m, C = 7.6 and 26.3 N s/m, 12-18 Hz)
  started on the linear steady orbit against the default's runs from rest.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500, c: 7.6}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 2.0}
  deposition: {seed: 1}
  output: {sample_rate: 4000}
sweep:
  box.lz: [0.057]
  drive.f: [12, 14, 15, 16, 18]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
figures: [speed-error]
compare:
  reference: soft1000-dt2-3s-dense
  settings:
    soft1000-dt2-3s-dense:
      description: the default's dense setting (E/1000 at its step, 3 s runs from rest, last 1.5 s analysed)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.4}
    lin-1.5s-dense:
      description: the same grains and step started on the linear orbit of M + m_p, 1.5 s runs (last 0.75 s analysed)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 1.5, linear_start: 1.0}
        checks: {max_overlap: 0.4}
    lin-2s-dense:
      description: the same, 2 s runs (last 1 s analysed)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.4}
    lin-3s-dense:
      description: the same, 3 s runs (last 1.5 s analysed), as long as the default's
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0, linear_start: 1.0}
        checks: {max_overlap: 0.4}
    # --- the tightest box, a jammed bed: no paper-fidelity reference, so
    # the run-length reference of the same grains, 8 s from rest (last 4 s)
    rest-8s-dense042:
      description: the default's grains and step at Lz = 0.042 m, 8 s runs from rest (last 4 s analysed), the reference of the rows below
      against: rest-8s-dense042
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 8.0}
        checks: {max_overlap: 0.45}
      sweep: {box.lz: [0.042]}
    rest-3s-dense042:
      description: the default's dense setting (3 s from rest) at Lz = 0.042 m
      against: rest-8s-dense042
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
      sweep: {box.lz: [0.042]}
    lin-1.5s-dense042:
      description: started on the linear orbit, 1.5 s runs, at Lz = 0.042 m
      against: rest-8s-dense042
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 1.5, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {box.lz: [0.042]}
    lin-2s-dense042:
      description: started on the linear orbit, 2 s runs, at Lz = 0.042 m
      against: rest-8s-dense042
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {box.lz: [0.042]}
    # --- C = 26.3 N s/m, Lz = 0.057 m (the default's dense-c26 regime)
    soft1000-dt2-3s-dense057-c26:
      description: the default's dense-c26 setting (E/1000, 3 s from rest) at C = 26.3, Lz = 0.057 m
      against: soft1000-dt2-3s-dense057-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    lin-1.5s-dense057-c26:
      description: started on the linear orbit, 1.5 s runs, at C = 26.3, Lz = 0.057 m
      against: soft1000-dt2-3s-dense057-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 1.5, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    lin-2s-dense057-c26:
      description: started on the linear orbit, 2 s runs, at C = 26.3, Lz = 0.057 m
      against: soft1000-dt2-3s-dense057-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    rest-1.5s-dense057-c26:
      description: 1.5 s runs from rest at C = 26.3, Lz = 0.057 m, where the transient decays within 0.15 s (the window's share of the difference)
      against: soft1000-dt2-3s-dense057-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 1.5}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    # --- C = 26.3 N s/m in the tightest box (the dense-c26 regime's other
    # height), where the transient decays within 0.15 s: against 3 s from rest
    rest-3s-dense042-c26:
      description: the default's dense-c26 setting (3 s from rest) at C = 26.3, Lz = 0.042 m, the reference of the row below
      against: rest-3s-dense042-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.042]}
    lin-2s-dense042-c26:
      description: started on the linear orbit, 2 s runs, at C = 26.3, Lz = 0.042 m
      against: rest-3s-dense042-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.042]}
    # --- the paper's model in the tightest box (never checked before):
    # its grains and time step, started on the linear orbit, 2 s. Its bed
    # of the base deposition (seed 1, fill fraction 0.15) reaches 0.04213 m,
    # above this lid, so both rows deposit as the preset fast does (fill
    # fraction 0.3)
    paper-lin-2s-dense042:
      description: the paper's model and time step (8.75e-8 s) at Lz = 0.042 m, started on the linear orbit, 2 s runs (last 1 s analysed), bed of fill fraction 0.3
      against: paper-lin-2s-dense042
      scene:
        time: {duration: 2.0, linear_start: 1.0}
        deposition: {fill_fraction: 0.3}
      sweep: {box.lz: [0.042]}
    lin-2s-dense042-fill03:
      description: lin-2s-dense042 from a bed of fill fraction 0.3 (as the preset fast deposits), against the paper's model started the same way
      against: paper-lin-2s-dense042
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0, linear_start: 1.0}
        checks: {max_overlap: 0.45}
        deposition: {fill_fraction: 0.3}
      sweep: {box.lz: [0.042]}
