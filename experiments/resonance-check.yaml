# The intermittent resonance of the tall boxes at C = 7.6 N s/m, at
# Lz = 0.26 and 0.30 m as experiments/tall-bed-check.yaml measured it at
# 0.335 m. At 0.30 m the paper's model's 8 s runs from two beds disagree by
# 0.088 m_p and 37% in the fit (experiments/length-check.yaml), all of it
# from the 15 Hz resonance, which meets the lid on some cycles and not on
# others. Is that bed-to-bed scatter, or the window-to-window scatter of an
# intermittent resonance that long windows would average out? At 0.26 m
# (added 2026-12-20) the two beds agree within 0.033 m_p and 1.9% over 8 s:
# does that hold for the long-run mean, and does E/10, the published grains
# there (regime gas-tall-low of paper.yaml), hold against it? Here, at
# 0.26 and 0.30 m (and 0.335 m, whose runs are tall-bed-check's, cache
# hits, and which lends its lid-free runs to 0.30 m; the 8 s runs at
# 0.26 and 0.30 m are length-check's, cache hits):
# - `paper-8s` (the reference), `paper-8s-seed2`: the paper's grains and
#   step, 8 s runs, last 4 s analysed, beds of seeds 1 and 2;
# - `paper-wAA-BB`, `paper-wAA-BB-seed2`: their 15 Hz points from 24 s runs
#   analysed over the 4 s window [AA, BB] s (the window-to-window scatter,
#   which with the second bed widens the goals);
# - `paper-24s`, `paper-24s-seed2`: the same 24 s runs over [4, 24] s (the
#   long-run mean);
# - `rest-8s`, `rest-8s-seed2`: E/100 (regime gas-tall of paper.yaml at 0.30
#   and 0.335 m), 8 s at every point, from both beds, against `paper-8s`
#   (the published runs since 2026-12-19 run 8, 10, 12, 22 and 30 Hz for
#   2 s, within 0.0001 m_p and 0.002% of these: experiments/split-check.yaml);
# - `rest-24s`, `rest-24s-seed2`: E/100 with its 15 Hz point from a 24 s run
#   over [4, 24] s, against `paper-24s`;
# - `e10-8s`, `e10-8s-seed2`, `e10-24s`, `e10-24s-seed2`: at 0.26 m only,
#   E/10 at its scaled step (the published grains there) as rest-8s and
#   rest-24s;
# - `paper-24s-seedN`, `paper-w04-08-seedN` (N = 3, 5; added 2026-12-20):
#   at 0.30 m only, where the long-run means of beds 1 and 2 differ by 15%,
#   two more beds of the paper's model, split by frequency as the published
#   regimes are (8 s at 13-18 Hz, 2 s elsewhere) with their 15 Hz point from
#   a 24 s run, over [4, 24] s (against paper-24s) and over [4, 8] s (what
#   an 8 s run gives, against paper-8s). With paper-24s-seed2 they are the
#   long-run bed-to-bed scatter (`scatter`); `paper-w04-08` is bed 1's
#   [4, 8] s window of its 24 s run, which must read what its 8 s run does;
# - `rest-seedN`: E/100 as published at 0.30 m from beds 3 and 5, each
#   against the paper's model from its own bed over [4, 8] s (the error of
#   the shortcut with the bed held fixed), and `rest-24s-seedN`, its 15 Hz
#   point from a 24 s run over [4, 24] s (E/100's four-bed long-run mean
#   with rest-24s and rest-24s-seed2).
# (Seed 4 placed no dilute bed at fill_fraction 0.3 when these were added,
# before the deposition's jittered-lattice fallback, so the fourth bed is
# seed 5.)
# The base scene, grid, record window, analysis and rigid points are those of
# the preset fast of paper.yaml at these heights, as in tall-bed-check.yaml.
name: resonance-check
description: >
  The tall boxes 0.26, 0.30 and 0.335 m at C = 7.6 N s/m: the paper's model
  from two beds over 8 s and, at the intermittent 15 Hz resonance, over 4 s
  windows of 24 s runs and their long-run mean, and against each E/100 (the
  published grains at 0.30 and 0.335 m) and, at 0.26 m, E/10 (the published
  grains there); at 0.30 m two more beds of the paper's model and of E/100.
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
  box.lz: [0.26, 0.30, 0.335]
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
            paper-w08-12-seed2, paper-w12-16-seed2, paper-w16-20-seed2, paper-w20-24-seed2,
            paper-24s-seed2, paper-24s-seed3, paper-24s-seed5, paper-w04-08-seed3, paper-w04-08-seed5]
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
      description: E/100 at 5.521e-7 s (the grains of regime gas-tall of paper.yaml), 8 s at every point, bed of seed 1, against the paper's model from the same bed
      against: paper-8s
    rest-8s-seed2:
      description: E/100 at 5.521e-7 s, 8 s, from the bed of seed 2, against the paper's model (bed 1; its bed 2 reads the same within 0.1%)
      against: paper-8s
      scene:
        deposition: {seed: 2}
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
    paper-w04-08:
      description: the paper's model, bed of seed 1, as paper-8s but its 15 Hz point from a 24 s run, analysed over [4, 8] s (the window of an 8 s run; checks that the 24 s runs' [4, 8] s windows read what 8 s runs do)
      against: paper-8s
      sweep: {box.lz: [0.30]}
      scene: *paper-grains
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.6666666666666666}}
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
    e10-8s:
      description: E/10 at its scaled step (2.198e-7 s; the grains of regime gas-tall-low of paper.yaml, published at 0.26 m), 8 s at every point, bed of seed 1, at 0.26 m, against the paper's model from the same bed
      against: paper-8s
      sweep: {box.lz: [0.26]}
      scene: &e10
        material: {softening: 10}
        time: {dt: 2.198e-7}
    e10-8s-seed2:
      description: as e10-8s, from the bed of seed 2, against the paper's model (bed 1)
      against: paper-8s
      sweep: {box.lz: [0.26]}
      scene: &e10-seed2
        material: {softening: 10}
        time: {dt: 2.198e-7}
        # E/10's seed-2 bed still moves at 2.3 mm/s after the default 3 s
        # (criterion 2 mm/s; experiments/length-check.yaml)
        deposition: {seed: 2, max_time: 6.0}
    e10-24s:
      description: E/10 as e10-8s (bed of seed 1) but its 15 Hz point from a 24 s run analysed over [4, 24] s, at 0.26 m, against the paper model's long-run mean from bed 1
      against: paper-24s
      sweep: {box.lz: [0.26]}
      scene: *e10
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    e10-24s-seed2:
      description: E/10 as e10-8s-seed2 (bed of seed 2) but its 15 Hz point from a 24 s run analysed over [4, 24] s, at 0.26 m, against the paper model's long-run mean from bed 1
      against: paper-24s
      sweep: {box.lz: [0.26]}
      scene: *e10-seed2
      regimes:
        steady: {sweep: {drive.f: *steady-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    paper-24s-seed3:
      description: the paper's model at 0.30 m, bed of seed 3, 8 s runs at 13-18 Hz and 2 s runs (last 1 s analysed) at 8, 10, 12, 22 and 30 Hz as the published regimes split them, its 15 Hz point from a 24 s run analysed over [4, 24] s (the long-run mean), against that of bed 1
      against: paper-24s
      sweep: {box.lz: [0.30]}
      scene: &paper-seed3
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 3}
      regimes:
        off: {sweep: {drive.f: &off-f [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 22, 30]}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: &near-f [13, 14, 14.5, 15.5, 16, 17, 18]}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    paper-w04-08-seed3:
      description: as paper-24s-seed3, its 15 Hz point analysed over [4, 8] s of the same 24 s run (what an 8 s run gives), against paper-8s
      against: paper-8s
      sweep: {box.lz: [0.30]}
      scene: *paper-seed3
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: *near-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.6666666666666666}}
    rest-seed3:
      description: E/100 at 5.521e-7 s as published at 0.30 m (8 s runs at 13-18 Hz, 2 s elsewhere), bed of seed 3, against the paper's model from the same bed over [4, 8] s of its 24 s 15 Hz run (paper-w04-08-seed3)
      against: paper-w04-08-seed3
      sweep: {box.lz: [0.30]}
      scene:
        deposition: {seed: 3}
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: [13, 14, 14.5, 15, 15.5, 16, 17, 18]}}
    paper-24s-seed5:
      description: the paper's model at 0.30 m, bed of seed 5, 8 s runs at 13-18 Hz and 2 s runs (last 1 s analysed) at 8, 10, 12, 22 and 30 Hz as the published regimes split them, its 15 Hz point from a 24 s run analysed over [4, 24] s (the long-run mean), against that of bed 1
      against: paper-24s
      sweep: {box.lz: [0.30]}
      scene: &paper-seed5
        material: {softening: 1}
        time: {dt: 8.75e-8}
        deposition: {seed: 5}
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: *near-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    paper-w04-08-seed5:
      description: as paper-24s-seed5, its 15 Hz point analysed over [4, 8] s of the same 24 s run (what an 8 s run gives), against paper-8s
      against: paper-8s
      sweep: {box.lz: [0.30]}
      scene: *paper-seed5
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: *near-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.16666666666666666, min_periods: 2, skip: 0.6666666666666666}}
    rest-seed5:
      description: E/100 at 5.521e-7 s as published at 0.30 m (8 s runs at 13-18 Hz, 2 s elsewhere), bed of seed 5, against the paper's model from the same bed over [4, 8] s of its 24 s 15 Hz run (paper-w04-08-seed5)
      against: paper-w04-08-seed5
      sweep: {box.lz: [0.30]}
      scene:
        deposition: {seed: 5}
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: [13, 14, 14.5, 15, 15.5, 16, 17, 18]}}
    rest-24s-seed3:
      description: E/100 as rest-seed3 (bed of seed 3) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1 (with rest-24s and rest-24s-seed2, E/100's four-bed long-run mean against the paper model's)
      against: paper-24s
      sweep: {box.lz: [0.30]}
      scene:
        deposition: {seed: 3}
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: *near-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
    rest-24s-seed5:
      description: E/100 as rest-seed5 (bed of seed 5) but its 15 Hz point from a 24 s run analysed over [4, 24] s, against the paper model's long-run mean from bed 1 (with rest-24s and rest-24s-seed2, E/100's four-bed long-run mean against the paper model's)
      against: paper-24s
      sweep: {box.lz: [0.30]}
      scene:
        deposition: {seed: 5}
      regimes:
        off: {sweep: {drive.f: *off-f}, scene: {time: {duration: 2.0}}}
        near: {sweep: {drive.f: *near-f}}
        resonance:
          sweep: {drive.f: [15]}
          scene: {time: {duration: 24.0}}
          record: {fraction: 1.0, min_periods: 2}
          analysis: {window: {fraction: 0.8333333333333334, min_periods: 2, skip: 0}}
