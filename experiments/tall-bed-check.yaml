# The tallest box of the regime gas-tall of paper.yaml (C = 7.6 N s/m,
# Lz = 0.335 m) checked from a second bed. experiments/length-check.yaml
# measured the published runs there (E/100 at 5.521e-7 s, 8 s, last 4 s
# analysed) against the paper's model from one bed only (deposition seed 1:
# within 0.0013 m_p and 0.3%), so the paper model's own bed-to-bed scatter
# there, and how E/100 does from another bed, were not known. Here:
# - `paper-8s`, the reference: the paper's grains and time step (8.75e-8 s),
#   8 s runs, last 4 s analysed, from the bed of seed 1 (length-check's
#   `paper-8s` at this height: the same inputs, so the same numbers);
# - `paper-8s-seed2`: the same from the bed of seed 2, against `paper-8s`
#   (the paper model's bed-to-bed scatter, which widens the goals);
# - `rest-8s`: the published runs (regime gas-tall of the preset fast: their
#   cache keys are paper.yaml's; since 2026-12-19 the published runs at 8,
#   10, 12, 22 and 30 Hz are 2 s long, within 0.0001 m_p and 0.002% of
#   these in the fit: experiments/split-check.yaml), against `paper-8s`;
# - `rest-8s-seed2`: the same grains and step from the bed of seed 2, against
#   `paper-8s` (the paper's model from bed 2 is within 0.1% of bed 1's here);
# - `e10-8s`, `e10-8s-seed2`: E/10 at its scaled step (the grains of 0.26 m)
#   from both beds, against `paper-8s`.
# The resonance here (15 Hz) is intermittent in the paper's model itself: a
# 24 s run stays on the branch that meets the lid (X = 0.100 m) for about
# 10 s, then drops for seconds at a time to X = 0.07-0.085 m and comes back.
# So:
# - `paper-wAA-BB` (bed 1) and `paper-wAA-BB-seed2` (bed 2): the paper's
#   model with its 15 Hz point from a 24 s run analysed over the 4 s window
#   [AA, BB] s, every other point the 8 s run of `paper-8s`: the paper model's
#   window-to-window scatter, which widens the goals (`compare.scatter`);
# - `paper-24s`, `paper-24s-seed2`: the same 24 s runs analysed over
#   [4, 24] s, the long-run mean, against `paper-8s`;
# - `rest-24s`, `rest-24s-seed2`, `e10-24s`, `e10-24s-seed2`: E/100 and E/10
#   from both beds with their 15 Hz points from 24 s runs over [4, 24] s, against `paper-24s`: the
#   shortcuts' long-run means against the paper model's.
# The 24 s runs record all of the run (record.fraction 1) so that one run
# serves every window (the windows are analysis keys, not DEM keys).
#
# The base scene, grid, record window, analysis and rigid points are those of
# the preset fast of paper.yaml at this height, as in length-check.yaml.
name: tall-bed-check
description: >
  The published tall-box runs (E/100, 8 s) at C = 7.6 N s/m, Lz = 0.335 m
  against 8 s runs of the paper's model, from the beds of deposition seeds 1
  and 2, the paper model's own bed-to-bed and window-to-window scatter there
  (its 15 Hz resonance is intermittent), and the long-run means at 15 Hz.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980, softening: 100}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 5.521e-7, duration: 8.0}
  checks: {max_overlap: 0.45}
  deposition: {seed: 1, fill_fraction: 0.3}
  output: {sample_rate: 4000}
sweep:
  sdof.c: [7.6]
  box.lz: [0.335]
  drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
record: {fraction: 0.5, min_periods: 2}
analysis:
  window: {fraction: 0.5, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  weights: spacing          # as in experiments/paper.yaml
shortcuts: {rigid_below_g: 0.8}
figures: [speed-error]
compare:
  reference: paper-8s
  scatter: [paper-8s-seed2, paper-w08-12, paper-w12-16, paper-w16-20, paper-w20-24,
            paper-w08-12-seed2, paper-w12-16-seed2, paper-w16-20-seed2, paper-w20-24-seed2]
  settings:
    paper-8s:
      description: the paper's grains and time step (8.75e-8 s), 8 s runs, last 4 s analysed, bed of seed 1 (the reference)
      scene: &paper-grains
        material: {softening: 1}
        time: {dt: 8.75e-8}
    paper-8s-seed2:
      description: as paper-8s, from the bed of deposition seed 2 (the paper model's bed-to-bed scatter)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
    rest-8s:
      description: the published runs (E/100 at 5.521e-7 s, 8 s at every point, bed of seed 1; since 2026-12-19 2 s off the resonance) against the paper's model from the same bed
      against: paper-8s
    rest-8s-seed2:
      description: E/100 at 5.521e-7 s, 8 s, from the bed of seed 2, against the paper's model (bed 1; its bed 2 reads the same within 0.1%)
      against: paper-8s
      scene:
        deposition: {seed: 2}
    e10-8s:
      description: E/10 at its scaled step (2.198e-7 s), 8 s, bed of seed 1, against the paper's model (the grains of 0.26 m, regime gas-tall-low of paper.yaml)
      against: paper-8s
      scene: &e10
        material: {softening: 10}
        time: {dt: 2.198e-7}
    e10-8s-seed2:
      description: as e10-8s, from the bed of seed 2
      against: paper-8s
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        # E/10's seed-2 bed still moves at 2.3 mm/s after the default 3 s
        # (criterion 2 mm/s; experiments/length-check.yaml)
        deposition: {seed: 2, max_time: 6.0}
    paper-w08-12:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run, analysed over [8, 12] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: &steady-f [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15.5, 16, 17, 18, 22, 30]}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.5}}
    paper-w12-16:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run, analysed over [12, 16] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.3333333333333333}}
    paper-w16-20:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run, analysed over [16, 20] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.16666666666666666}}
    paper-w20-24:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run, analysed over [20, 24] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0}}
    paper-w08-12-seed2:
      description: the paper's model, bed of seed 2, as paper-8s-seed2 but its 15 Hz point from a 24 s run, analysed over [8, 12] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.5}}
    paper-w12-16-seed2:
      description: the paper's model, bed of seed 2, as paper-8s-seed2 but its 15 Hz point from a 24 s run, analysed over [12, 16] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.3333333333333333}}
    paper-w16-20-seed2:
      description: the paper's model, bed of seed 2, as paper-8s-seed2 but its 15 Hz point from a 24 s run, analysed over [16, 20] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.16666666666666666}}
    paper-w20-24-seed2:
      description: the paper's model, bed of seed 2, as paper-8s-seed2 but its 15 Hz point from a 24 s run, analysed over [20, 24] s (the window-to-window scatter at the intermittent resonance)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0}}
    paper-24s:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run analysed over [4, 24] s (the long-run mean)
      against: paper-8s
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    paper-24s-seed2:
      description: the paper's model, bed of seed 2, as paper-8s-seed2 but its 15 Hz point from a 24 s run analysed over [4, 24] s (the long-run mean)
      against: paper-8s
      scene:
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    rest-24s:
      description: E/100 as rest-8s (bed of seed 1, the published runs) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1
      against: paper-24s
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    rest-24s-seed2:
      description: E/100 as rest-8s-seed2 (bed of seed 2) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1
      against: paper-24s
      scene:
        deposition: {seed: 2}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    e10-24s:
      description: E/10 as e10-8s (bed of seed 1) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1
      against: paper-24s
      scene: *e10
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    e10-24s-seed2:
      description: E/10 as e10-8s-seed2 (bed of seed 2) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1
      against: paper-24s
      scene:
        material: {softening: 10}
        time: {dt: 2.198e-7}
        deposition: {seed: 2, max_time: 6.0}
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
