# Speed against error (issue 6): every shortcut measured against runs at the
# paper's model and time step. Each setting is an overlay on the experiment
# below (like a fidelity preset); all of them run the same checked points:
# C = 7.6, Lz = 0.057 (dense, near the lid), 0.1225 (near the optimum,
# chaotic) and 0.372 m (a gas), at the frequencies that decide the fit.
#
# The reference is the paper's model (E, γ_n, γ_s of Table 1) and time step
# (8.75e-8 s), run for 2 s and analysed over the last 1 s (15 periods at
# 15 Hz). `paper-long` (Lz = 0.1225 and 0.372 m) and `paper-long-dense`
# (0.057 m) run the paper's 13.12 s, final 10% analysed; `paper-vs-long` and
# `paper-long-dense` measure the 2 s reference against them. The reference's own scatter, against which each
# shortcut's error is judged: other beds (`paper-seed2`, `paper-seed3`) and
# other windows of the 13.12 s runs (`long-w10-s*`, `long-dense-w10-s*`). Settings named
# `…-vs-long` repeat a shortcut against the 13.12 s runs (no new runs);
# `…-adaptive` add adaptive time steps (time.adaptive) to a setting.
name: speed-vs-error
description: >
  Error against cost of pdlab's shortcuts (softer grains, larger time steps,
  shorter runs), measured against the paper's model and time step on
  C = 7.6 N s/m, Lz = 0.057, 0.1225, 0.372 m near the resonance.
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
  box.lz: [0.057, 0.1225, 0.372]
  drive.f: [12, 14, 15, 16, 18]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
publish:
  # recorded tails of paper-fidelity runs: a dataset at the paper's model and
  # time step. A (c, lz, f) selects the first setting in name order that has
  # the point: the 13.12 s runs (`long-…`), whose recorded tails are their
  # last 6.56 s, trimmed to whole periods
  timeseries:
    - {c: 7.6, lz: 0.057, f: 12}
    - {c: 7.6, lz: 0.057, f: 14}
    - {c: 7.6, lz: 0.057, f: 15}
    - {c: 7.6, lz: 0.057, f: 16}
    - {c: 7.6, lz: 0.057, f: 18}
    - {c: 7.6, lz: 0.1225, f: 12}
    - {c: 7.6, lz: 0.1225, f: 14}
    - {c: 7.6, lz: 0.1225, f: 15}
    - {c: 7.6, lz: 0.1225, f: 16}
    - {c: 7.6, lz: 0.1225, f: 18}
    - {c: 7.6, lz: 0.372, f: 12}
    - {c: 7.6, lz: 0.372, f: 14}
    - {c: 7.6, lz: 0.372, f: 15}
    - {c: 7.6, lz: 0.372, f: 16}
    - {c: 7.6, lz: 0.372, f: 18}
figures: [speed-error]
compare:
  reference: paper
  # the reference's own scatter: other beds (2 s runs) and, in the paper's
  # 13.12 s runs, other windows of the paper's length (10% of the run)
  scatter: [paper-seed2, paper-seed3, long-w10-s10, long-w10-s20, long-w10-s30, long-w10-s40,
            long-dense-w10-s10, long-dense-w10-s20, long-dense-w10-s30, long-dense-w10-s40,
            paper-c26-seed2, paper-c26-seed3]
  settings:
    paper:
      description: the paper's model and time step (8.75e-8 s), 2 s runs, last 1 s analysed
    paper-seed2:
      description: as paper at Lz = 0.1225 m (the chaotic regime) and 0.372 m (the gas), from the bed of deposition seed 2
      scene:
        deposition: {seed: 2}
      sweep:
        box.lz: [0.1225, 0.372]
    paper-seed3:
      description: as paper at Lz = 0.1225 m (the chaotic regime) and 0.372 m (the gas), from the bed of deposition seed 3
      scene:
        deposition: {seed: 3}
      sweep:
        box.lz: [0.1225, 0.372]
    # --- the paper's run length: 13.12 s, its final 10% analysed (Table 1).
    # The dense bed near the lid is a setting of its own (paper-long-dense):
    # its 13.12 s runs near resonance cost up to an hour of one core here.
    paper-long:
      description: the paper's model, time step and run length (13.12 s, final 10% analysed); Lz = 0.1225 and 0.372 m
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2}}
    paper-long-dense:
      description: the paper's 13.12 s runs in the dense bed (Lz = 0.057 m), 10 to 55 core-minutes each
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2}}
    long-w10-s10:
      description: paper-long analysed over the 10% of the run before its final 10% (window-to-window scatter)
      against: paper-long
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.1}}
    long-w10-s20:
      description: paper-long analysed over 10% of the run ending 20% before its end
      against: paper-long
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.2}}
    long-w10-s30:
      description: paper-long analysed over 10% of the run ending 30% before its end
      against: paper-long
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.3}}
    long-w10-s40:
      description: paper-long analysed over 10% of the run ending 39% before its end
      against: paper-long
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.39}}
    long-dense-w10-s10:
      description: paper-long-dense analysed over 10% of the run ending 10% before its end (window-to-window scatter of the dense bed)
      against: paper-long-dense
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.1}}
    long-dense-w10-s20:
      description: paper-long-dense analysed over 10% of the run ending 20% before its end (window-to-window scatter of the dense bed)
      against: paper-long-dense
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.2}}
    long-dense-w10-s30:
      description: paper-long-dense analysed over 10% of the run ending 30% before its end (window-to-window scatter of the dense bed)
      against: paper-long-dense
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.3}}
    long-dense-w10-s40:
      description: paper-long-dense analysed over 10% of the run ending 39% before its end (window-to-window scatter of the dense bed)
      against: paper-long-dense
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2, skip: 0.39}}
    long-w25:
      description: paper-long analysed over its final 25% (3.28 s)
      against: paper-long
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.25, min_periods: 2}}
    long-w25-s25:
      description: paper-long over 24% of the run ending 25% before its end, against long-w25 (the scatter of 3.2 s windows)
      against: long-w25
      scene:
        time: {duration: 13.12}
      sweep:
        box.lz: [0.1225, 0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.24, min_periods: 2, skip: 0.25}}
    paper-vs-long:
      description: the 2 s reference (paper) against the paper's 13.12 s runs
      against: paper-long
      sweep:
        box.lz: [0.1225, 0.372]
    soft10:
      description: E/10, damping x 10^(-3/5), dt x 10^(2/5); 2 s runs; near the optimum (the default's chaotic regime) and in the gas
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.1225, 0.372]
    soft10-vs-long:
      description: soft10 against the paper's 13.12 s runs
      against: paper-long
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.1225, 0.372]
    soft100:
      description: E/100, dt x 100^(2/5); 2 s runs
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.4}
    soft1000:
      description: E/1000, dt x 1000^(2/5); 2 s runs
      scene:
        material: {softening: 1000}
        time: {dt: 1.387e-6}
        checks: {max_overlap: 0.4}
    soft1000-dt2:
      description: E/1000 at twice its scaled time step; 2 s runs
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
    soft1000-1s:
      description: E/1000, 1 s runs, last 0.5 s analysed
      scene:
        material: {softening: 1000}
        time: {dt: 1.387e-6, duration: 1.0}
        checks: {max_overlap: 0.4}
    soft1000-0.6s:
      description: E/1000, 0.6 s runs, last 0.18 s analysed (the provisional default)
      scene:
        material: {softening: 1000}
        time: {dt: 1.387e-6, duration: 0.6}
        checks: {max_overlap: 0.4}
      record: {fraction: 0.3, min_periods: 2}
      analysis: {window: {fraction: 0.3, min_periods: 2}}
    soft100-1s:
      description: E/100, 1 s runs, last 0.5 s analysed
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7, duration: 1.0}
        checks: {max_overlap: 0.4}
    soft1000-spc50:
      description: E/1000 at 50 steps per contact time at the expected impact speed (dt per point, about 4x soft1000's)
      scene:
        material: {softening: 1000}
        time: {dt: null, steps_per_contact: 50}
        checks: {max_overlap: 0.4}
    soft1000-auto:
      description: E/1000, stopped when the per-period amplitude is steady (2% over 5 periods, after 0.3 s; at most 2 s)
      scene:
        material: {softening: 1000}
        time: {dt: 1.387e-6, steady_stop: {tolerance: 0.02, periods: 5, min_time: 0.3}}
        checks: {max_overlap: 0.4}
    # --- neighbour start: each curve's runs in a chain, each from the end
    # state of the one before; the first (12 Hz, or 18 Hz descending) 2 s
    # from rest, the others shorter
    soft1000-dt2-nb1s:
      description: soft1000-dt2, each frequency from its lower neighbour's end state, 1 s runs (the first 2 s)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      shortcuts: {neighbour_start: {duration: 1.0}}
    soft1000-dt2-nb1s-down:
      description: as soft1000-dt2-nb1s in descending frequency (the first, 18 Hz, 2 s)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      shortcuts: {neighbour_start: {duration: 1.0, order: descending}}
    soft1000-dt2-nb0.5s:
      description: as soft1000-dt2-nb1s with 0.5 s runs after the first
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      shortcuts: {neighbour_start: {duration: 0.5}}
    soft100-nb1s:
      description: E/100 at its scaled step, each frequency from its lower neighbour, 1 s runs (the first 2 s)
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.4}
      shortcuts: {neighbour_start: {duration: 1.0}}
    # --- the same shortcuts against the paper's 13.12 s runs (no new runs)
    soft1000-dt2-vs-long:
      description: soft1000-dt2 (the default fast) against the paper's 13.12 s runs
      against: paper-long
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.1225, 0.372]
    soft1000-dt2-vs-long-dense:
      description: soft1000-dt2 (the default fast) against the paper's 13.12 s runs in the dense bed (Lz = 0.057 m)
      against: paper-long-dense
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.057]
    soft1000-dt2-long-dense:
      description: soft1000-dt2 run for the paper's 13.12 s (final 10% analysed) in the dense bed, against paper-long-dense
      against: paper-long-dense
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 13.12}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.057]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2}}
    soft1000-dt2-4s-dense:
      description: soft1000-dt2 with 4 s runs (last 2 s analysed) in the dense bed, against paper-long-dense
      against: paper-long-dense
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 4.0}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.057]
    soft1000-dt2-3s-dense:
      description: soft1000-dt2 with 3 s runs (last 1.5 s analysed) in the dense bed, against paper-long-dense
      against: paper-long-dense
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.057]
    soft1000-dt2-4s:
      description: soft1000-dt2 with 4 s runs (last 2 s analysed), the default fast since it was chosen over 2 s runs; Lz = 0.057 m shares soft1000-dt2-4s-dense's runs
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 4.0}
        checks: {max_overlap: 0.45}
    soft1000-dt2-4s-vs-long:
      description: soft1000-dt2-4s (the default fast) against the paper's 13.12 s runs
      against: paper-long
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 4.0}
        checks: {max_overlap: 0.45}
      sweep:
        box.lz: [0.1225, 0.372]
    # --- C = 26.3 N s/m at its optimal height (0.087 m), which the default
    # runs in its regime chaotic-c26 (E/10): the reference and the candidate
    # settings there
    paper-c26:
      description: the reference at C = 26.3 N s/m, Lz = 0.087 m (its optimum; the default's regime chaotic-c26)
      # the reference of the settings at C = 26.3 (`paper` has no such curve)
      against: paper-c26
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    paper-c26-seed2:
      description: paper-c26 from the bed of deposition seed 2 (seed-to-seed scatter at C = 26.3)
      against: paper-c26
      scene:
        deposition: {seed: 2}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    paper-c26-seed3:
      description: paper-c26 from the bed of deposition seed 3
      against: paper-c26
      scene:
        deposition: {seed: 3}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    paper-long-c26:
      description: the paper's 13.12 s runs (final 10% analysed) at C = 26.3, Lz = 0.087 m, against the 2 s paper-c26
      against: paper-c26
      scene:
        time: {duration: 13.12}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2}}
    # --- C = 26.3 N s/m at 0.072 m, on the fall of its overshoot, which the
    # default ran in its regime dense-c26 (E/1000, 3 s) until this check
    # failed there, and now runs in chaotic-c26 (E/10, 2 s)
    paper-c26-dense:
      description: the reference at C = 26.3 N s/m, Lz = 0.072 m (where M_eff falls from the overshoot; the default's regime chaotic-c26)
      against: paper-c26-dense
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
    soft1000-dt2-3s-dense-c26:
      description: the dense-c26 regime's setting (E/1000 at its step, 3 s runs, last 1.5 s analysed) at C = 26.3, Lz = 0.072 m, where it failed the check and the default no longer uses it
      against: paper-c26-dense
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
    soft10-c26-dense:
      description: E/10 at its scaled step (2.198e-7 s), 2 s, at C = 26.3, Lz = 0.072 m (the default's regime chaotic-c26 there)
      against: paper-c26-dense
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.072]}
    # --- C = 26.3 N s/m at 0.057 m, a dense bed near the lid, which the
    # default runs in its regime dense-c26 (E/1000, 3 s)
    paper-c26-dense057:
      description: the reference at C = 26.3 N s/m, Lz = 0.057 m (a dense bed; the default's regime dense-c26)
      against: paper-c26-dense057
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    soft1000-dt2-3s-dense057-c26:
      description: the default's dense-c26 setting (E/1000 at its step, 3 s runs, last 1.5 s analysed) at C = 26.3, Lz = 0.057 m
      against: paper-c26-dense057
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 3.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.057]}
    # --- C = 26.3 N s/m in the tallest box, a gas, which the default runs in
    # its regime gas (E/1000, 2 s) as at C = 7.6
    paper-c26-gas:
      description: the reference at C = 26.3 N s/m, Lz = 0.372 m (a gas; the default's regime gas)
      against: paper-c26-gas
      sweep: {sdof.c: [26.3], box.lz: [0.372]}
    soft1000-dt2-c26-gas:
      description: the default's gas setting (E/1000 at its step, 2 s) at C = 26.3, Lz = 0.372 m
      against: paper-c26-gas
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.372]}
    soft1000-dt2-4s-c26:
      description: the dense regime's setting (E/1000, 4 s runs, last 2 s analysed) at C = 26.3, Lz = 0.087 m, where the default does not use it
      against: paper-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 4.0}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft1000-dt2-c26:
      description: soft1000-dt2 (E/1000, 2 s) at C = 26.3, Lz = 0.087 m
      against: paper-c26
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.45}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft100-c26:
      description: the chaotic regime's setting at C = 7.6 (E/100, 2 s) at C = 26.3, Lz = 0.087 m, where the default does not use it
      against: paper-c26
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft10-c26:
      description: E/10 at its scaled step (2.198e-7 s), 2 s, at C = 26.3, Lz = 0.087 m (the default's chaotic-c26 regime)
      against: paper-c26
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft10-c26-vs-long:
      description: soft10-c26 against the paper's 13.12 s runs
      against: paper-long-c26
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft100-c26-vs-long:
      description: soft100-c26 against the paper's 13.12 s runs
      against: paper-long-c26
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.4}
      sweep: {sdof.c: [26.3], box.lz: [0.087]}
    soft1000-dt2-nb1s-vs-long:
      description: soft1000-dt2-nb1s against the paper's 13.12 s runs
      against: paper-long
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6}
        checks: {max_overlap: 0.4}
      shortcuts: {neighbour_start: {duration: 1.0}}
      sweep:
        box.lz: [0.1225, 0.372]
    soft100-vs-long:
      description: soft100 against the paper's 13.12 s runs
      against: paper-long
      scene:
        material: {softening: 100}
        time: {dt: 5.521e-7}
        checks: {max_overlap: 0.4}
      sweep:
        box.lz: [0.1225, 0.372]
    # --- adaptive time steps (time.adaptive): steps of up to max_factor δt
    # while no contact is active or can begin; they save only where the bed
    # spends time without contacts (none in the dense bed, whose runs'
    # contact_free_fraction is 0, so it is left out for cost)
    paper-adaptive:
      description: the paper's model and time step with time.adaptive (up to 64 dt while contact-free); 2 s runs; Lz = 0.1225 and 0.372 m
      scene:
        time: {adaptive: {max_factor: 64, margin: 0.5}}
      sweep:
        box.lz: [0.1225, 0.372]
    paper-adaptive-256:
      description: as paper-adaptive with steps of up to 256 dt; the gas (Lz = 0.372 m) only
      scene:
        time: {adaptive: {max_factor: 256, margin: 0.5}}
      sweep:
        box.lz: [0.372]
    paper-long-adaptive:
      description: the paper's 13.12 s runs with time.adaptive (up to 64 dt) in the gas (Lz = 0.372 m), against paper-long
      against: paper-long
      scene:
        time: {duration: 13.12, adaptive: {max_factor: 64, margin: 0.5}}
      sweep:
        box.lz: [0.372]
      record: {fraction: 0.5, min_periods: 2}
      analysis: {window: {fraction: 0.1, min_periods: 2}}
    soft1000-dt2-adaptive:
      description: soft1000-dt2 (the default fast) with time.adaptive (up to 64 dt)
      scene:
        material: {softening: 1000}
        time: {dt: 2.774e-6, adaptive: {max_factor: 64, margin: 0.5}}
        checks: {max_overlap: 0.4}
