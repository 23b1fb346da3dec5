# The whole study of Sánchez & Pugnaloni (J. Sound Vib.): both dashpots, the
# box heights of every figure and enough between them for smooth M_eff(Lz)
# and C_eff(Lz) curves, 0.5–30 Hz in steps of 0.5 Hz, at the paper's
# fidelity (Table 1: δt = 8.75e-8 s, 13.12 s per run, the final 10% analysed).
# As written (`--fidelity as-written`) this is ~1100 core-hours here, so a
# plain `pdlab run` (and `make figures`) uses the preset `fidelity.default`,
# which publishes to results/paper/; any other preset publishes to
# results/paper-<preset>/.
name: paper
description: >
  Sánchez & Pugnaloni, Effective mass overshoot in single degree of freedom
  mechanical systems with a particle damper: FRFs of the SDoF system with a
  particle damper for 22 box heights as written (13 at C = 7.6 and 14 at
  C = 26.3 in the default preset `fast`, all 22 in the preset
  `all-heights`) and C = 7.6 and 26.3 N s/m.
scene:
  particles: {n: 250, radius: 0.003, density: 8030}
  material: {young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3660, gamma_s: 10980}
  contact: {stiffness: hertz, clamp_normal: true}
  box: {lx: 0.03675, ly: 0.03675}
  sdof: {m: 2.37, k: 21500}
  drive: {mode: coupled, u: 0.0045}
  gravity: 9.8
  time: {dt: 8.75e-8, duration: 13.12}
  deposition: {seed: 1, dt: 4.0e-7}
  output: {sample_rate: 5000}
sweep:
  sdof.c: [7.6, 26.3]
  box.lz: [0.042, 0.047, 0.052, 0.057, 0.065, 0.072, 0.080, 0.087, 0.095, 0.1025, 0.1095,
           0.1225, 0.135, 0.147, 0.165, 0.185, 0.202, 0.222, 0.26, 0.30, 0.335, 0.372]
  drive.f: {from: 0.5, to: 30.0, step: 0.5}
record: {fraction: 0.1, min_periods: 2}
analysis:
  window: {fraction: 0.1, min_periods: 2}
  amplitude: first-harmonic
  numerator: effective
  # each point weighted by the frequency interval it stands for: the same fit
  # as the paper's on its uniform grid, and on the fast preset's grid (dense
  # only near the resonance) within 0.036 m_p of the uniform grid's
  # (experiments/grid.yaml; unweighted, 0.29 m_p)
  weights: spacing
figures: [fig1b, fig2, fig3, fig4, fig5, fig6, added-mass]
publish:
  # Fig. 6 (a)–(g)
  timeseries:
    - {c: 7.6, lz: 0.042, f: 14.5}
    - {c: 7.6, lz: 0.057, f: 14.5}
    - {c: 7.6, lz: 0.087, f: 14.5}
    - {c: 7.6, lz: 0.1095, f: 15.0}
    - {c: 7.6, lz: 0.1225, f: 15.0}
    - {c: 7.6, lz: 0.147, f: 15.5}
    - {c: 7.6, lz: 0.372, f: 15.0}
  # "over a few periods of excitation in the steady state regime" (paper §5):
  # the FRF runs of the default (2-4 s) have not all settled at resonance, so
  # each of these points is run again for 8 s, at its own fidelity and bed;
  # the FRF tables keep their own runs. At paper fidelity (13.12 s) the FRF
  # runs serve as they are.
  timeseries_duration: 8.0
  # Fig. 1b
  snapshot: {c: 7.6, lz: 0.1225, f: 15.0}
fidelity:
  default: fast
  presets:
    fast:
      description: >
        The default, chosen by the speed-against-error study
        (experiments/speed-vs-error.yaml, results/speed-vs-error/): 13 box
        heights at C = 7.6 (three of them where C_eff falls between 0.222 and
        0.372 m) and 14 at C = 26.3 (whose optimum is bracketed by 0.087 and
        0.095 m), and 25 frequencies over 0.5-30 Hz (fitted with spacing
        weights, so they fit as the paper's uniform grid would); below 6 Hz the box stays
        under 0.8 g, the bed rests on the floor, and those 12 points are the
        rigid added mass (shortcuts.rigid_below_g) with no DEM run. The box
        heights run at the fidelity their regime needs (regimes below): grains
        1000 times softer (material.softening: 1000: E/1000, damping x
        1000^(-3/5), the same binary restitution) at twice the time step that
        softening allows (2.774e-6 s), 2 s runs analysed over their last 1 s;
        except dense beds (runs that stop themselves once steady, at most
        8 s, the last half analysed; the tightest box at C = 7.6 2 s from the
        steady orbit of the linear system of mass M + m_p,
        time.linear_start) and the chaotic beds near the
        optimal height (grains 10 times softer, at three times the step
        that softening allows, 6.594e-7 s) and the tall boxes of C = 7.6
        (8 s runs of grains 100 times softer, at 5.521e-7 s; at 0.26 m 10
        times softer, at 2.198e-7 s). In the gas and the tall boxes at
        C = 7.6 (0.185-0.335 m) only the resonance (13-18 Hz) runs 8 s;
        their other points run 2 s.
      scene: &fast-scene
        material: {softening: 1000}
        time: {dt: 2.774e-6, duration: 2.0}
        # E/1000 grains overlap by up to 0.37 R in the checked runs and 0.42 R
        # at Lz = 0.222 m, 15.5 Hz; Hertz is stretched there (see README)
        checks: {max_overlap: 0.45}
        deposition: {dt: null, fill_fraction: 0.3}
        output: {sample_rate: 4000}
      sweep: &fast-sweep
        drive.f: [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 22, 30]
      record: &fast-record {fraction: 0.5, min_periods: 2}
      analysis: &fast-analysis
        window: {fraction: 0.5, min_periods: 2}
      shortcuts: &fast-shortcuts {rigid_below_g: 0.8}
      regimes:
        # The regime moves with the dashpot: the bed turns chaotic where M_eff
        # falls from the overshoot through M, near 0.09 m for C = 26.3 and
        # near 0.12 m for C = 7.6 (Fig. 5), so the regimes split by (C, Lz).
        dense-tight:
          description: >
            The tightest box at C = 7.6 N s/m, a jammed bed that adds almost
            no damping (C_eff = 1.02 C): each run starts on the steady orbit
            of the linear system of mass M + m_p (time.linear_start: 1), which
            is then nearly the steady state itself, and runs 2 s (last 1 s
            analysed). From rest even 3 s runs read C_eff 4.5% high here on
            this grid against 8 s runs of the same grains
            (experiments/dense-check.yaml) and 7.0% high on 12-18 Hz
            (experiments/linear-start.yaml); started on the orbit, 2 s runs are
            within 0.001 m_p and 0.9%, 0.001 m_p and 1.5%, and within 0.021
            m_p and 2.1% of the paper's model started the same way.
          scene: &dense-tight-scene {time: {linear_start: 1.0}}
          sweep: {sdof.c: [7.6], box.lz: [0.042]}
        dense:
          description: >
            Beds that fill the box to near its lid (the M_eff overshoot): near
            resonance they relax over more than 2 s, so each run goes on
            until the transient stop holds (time.steady_stop, rule transient:
            the last half's remaining transient plus two standard errors
            within 1% of the steady first harmonic; at most 8 s), the last
            half analysed. On this grid, against 8 s runs of the same grains,
            those runs are within 0.002 m_p and 0.5% at 0.057 and 0.072 m, at
            the steps of the 3 s runs they replaced (1.00-1.01 times them),
            which were within 0.009 m_p and 3.5% (stop-1pct and rest-3s of
            experiments/dense-check.yaml; the published runs until
            2026-12-20 were rest-3s). Against the paper's 13.12 s runs at
            Lz = 0.057 m, 2 s runs miss C_eff by 6.8%, 3 s runs come within
            0.020 m_p and 0.04% on 12-18 Hz, 4 s runs within 0.009 m_p and
            0.5% (settings soft1000-dt2-vs-long-dense, soft1000-dt2-3s-dense,
            soft1000-dt2-4s-dense). The linear start does not
            serve here: the bed damps (C_eff = 1.2-1.6 C), so the linear
            orbit of M + m_p with C overshoots the steady response, and 2 s
            runs from it read C_eff 4.7% and 8.4% low.
            It ends below 0.087 m: there, at the onset of the fall from the
            overshoot, E/1000 (3 s) reads M_eff 0.145 m_p high and C_eff 10.4%
            low against the 2 s reference, E/10 (2 s) 0.026 m_p and 3.3%
            (experiments/regime-check.yaml), so 0.087 m is in chaotic-onset (the chaotic grains, 4 s runs).
          scene: &dense-stop-scene {time: {duration: 8.0, steady_stop: {rule: transient, tolerance: 0.01, periods: 10, min_time: 0.5}}}
          sweep: {sdof.c: [7.6], box.lz: [0.057, 0.072]}
        dense-c26:
          description: >
            The dense regime at C = 26.3 N s/m, whose overshoot ends below
            0.072 m. At 0.072 m, where M_eff falls from the overshoot, E/1000
            (3 s) reads M_eff 0.233 m_p high and C_eff 5.2% low against the
            2 s reference (soft1000-dt2-3s-dense-c26 against paper-c26-dense),
            E/10 (2 s) 0.021 m_p and 0.9% (soft10-c26-dense): 0.072 m is in
            chaotic-c26. At 0.057 m E/1000 (3 s) is within 0.031 m_p and 1.5%
            of the 2 s reference (soft1000-dt2-3s-dense057-c26 against
            paper-c26-dense057). The transient decays within 0.15 s at this
            dashpot, so the linear start changes little (within 0.0003 m_p
            and 0.15% at 0.042 m; experiments/linear-start.yaml) and is not used.
            Its runs stop themselves as the dense regime's do: against 8 s
            runs of the same grains they are within 0.007 m_p and 0.35% at
            0.042 and 0.057 m at 0.58 of the steps of the 3 s runs they
            replaced (2026-12-20), which were within 0.003 m_p and 0.17%
            (stop-1pct-c26 and rest-3s-c26 of experiments/dense-check.yaml).
          scene: *dense-stop-scene
          sweep: {sdof.c: [26.3], box.lz: [0.042, 0.057]}
        chaotic:
          description: >
            Near the optimal height the bed is chaotic and softened grains
            bias M_eff: E/1000 by 0.09-0.19 m_p (at C = 7.6, Lz = 0.1225 m:
            soft1000-dt2, soft1000-dt2-4s; at C = 26.3, Lz = 0.087 m:
            soft1000-dt2-c26, soft1000-dt2-4s-c26), E/100 by about 0.07 m_p
            on the published grid (experiments/end-to-end.yaml: two beds,
            0.049 and 0.131 m_p low). E/10 at its scaled step (2.198e-7 s)
            reads 0.023 and 0.045 m_p low from the same two beds, inside the
            goal of 0.05 m_p and inside twice the paper's own bed-to-bed
            scatter (0.036 m_p). 2 s runs suffice here:
            the paper's 2 s and 13.12 s runs agree within 0.001 m_p (C = 7.6,
            0.1225 m) and 0.015 m_p (C = 26.3, 0.087 m). The step is three
            times the scaled one (6.594e-7 s, 38 steps per contact at the
            expected impact speed, 41 at the fastest impact the runs meet,
            16 m/s):
            against the paper's model on 12-18 Hz it is within 0.018 m_p and
            2.1% at 0.087 m and 0.002 m_p and 0.5% at 0.1225 m, where the
            scaled step is within 0.026 m_p and 3.3%, 0.017 m_p and 0.7%
            (experiments/step-check.yaml), at 0.36-0.45 of its cost.
          scene: &chaotic-scene
            material: {softening: 10}
            time: {dt: 6.594e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.1095, 0.1225, 0.147]}
        chaotic-onset:
          description: >
            The chaotic regime's grains and step at C = 7.6 N s/m and 0.087 m,
            where M_eff falls from the overshoot: the bed damps less than near
            the optimum (C_eff = 2.5 C against 4.0 C) and its resonance settles
            more slowly, so 4 s runs, last 2 s analysed. Against 8 s runs of
            the same grains and bed, 2 s runs read C_eff 5.6% high (X at
            14.5 Hz 7.0% low), 3 s runs 1.9%, 4 s runs 0.8% and 0.001 m_p
            (experiments/length-check.yaml).
          scene: &onset-scene
            material: {softening: 10}
            time: {dt: 6.594e-7, duration: 4.0}
          sweep: {sdof.c: [7.6], box.lz: [0.087]}
        chaotic-c26:
          description: >
            The chaotic regime at C = 26.3 N s/m, from its optimal height up.
            At Lz = 0.087 m E/100 still reads M_eff 0.060 m_p high (0.076
            against the 13.12 s runs; soft100-c26, soft100-c26-vs-long), E/10
            at its scaled step (2.198e-7 s) is within 0.020 m_p and 0.4%
            (0.005 m_p and 0.2% against the 13.12 s runs; soft10-c26,
            soft10-c26-vs-long). At three times that step (6.594e-7 s) it is
            within 0.010 m_p and 0.2% there (0.005 m_p and 0.05% against the
            13.12 s runs) and within 0.036 m_p and 0.9% at 0.072 m
            (soft10-dt3-c26, soft10-dt3-c26-dense of
            experiments/step-check.yaml), at 0.41-0.43 of the cost. It starts at
            0.072 m, on the fall from the overshoot (see dense-c26). 0.095 m
            brackets the optimum at C = 26.3: with 0.087 and 0.1095 m alone
            M_eff crossed M within a fifth of a standard error of 0.087 m, and
            the crossing read 0.0902 ± 0.0149 m.
          scene: *chaotic-scene
          sweep: {sdof.c: [26.3], box.lz: [0.072, 0.087, 0.095, 0.1095, 0.1225, 0.147]}
        gas:
          description: >
            Tall boxes where the bed flies as a gas: E/1000 2 s runs are within
            0.002 m_p and 0.9% of the 2 s reference at Lz = 0.372 m, and 0.028
            m_p and 1.5% of the 13.12 s runs (soft1000-dt2, soft1000-dt2-vs-long);
            at C = 26.3 within 0.004 m_p and 0.06% of the 2 s reference there
            (soft1000-dt2-c26-gas against paper-c26-gas).
          sweep: {sdof.c: [7.6, 26.3], box.lz: [0.372]}
        gas-c26:
          description: >
            The gas regime at C = 26.3 N s/m below 0.372 m: E/1000, 2 s runs,
            within 0.005 m_p and 0.5% of 8 s runs of the same grains and bed
            at 0.185 and 0.222 m (experiments/length-check.yaml): at this
            dashpot the resonance settles within 2 s. In the tall boxes
            (0.26-0.335 m) the larger dashpot keeps the impacts on the lid
            slow, and E/1000 is within 0.008 m_p and 0.2% of the paper's
            model at 0.26 and 0.30 m, 12-18 Hz (the paper's model from a
            second bed: 0.003 m_p and 0.06%; E/100 0.008 m_p and 0.07%;
            experiments/gas-tall-c26-check.yaml), so C = 26.3 needs no
            gas-tall.
          sweep: {sdof.c: [26.3], box.lz: [0.185, 0.222, 0.26, 0.30, 0.335]}
        gas-long:
          description: >
            The gas at C = 7.6 N s/m below 0.26 m, E/1000 grains, 8 s runs
            (last 4 s analysed): here the resonance settles slowly, and 2 s
            runs read C_eff 5.3% high at 0.185 m against 8 s runs of the same
            grains and bed (experiments/length-check.yaml), whose own two
            halves differ by at most 0.028 m_p and 1.2%.
          scene: &long-scene {time: {duration: 8.0}}
          sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222], drive.f: &resonance [13, 14, 14.5, 15, 15.5, 16, 17, 18]}
        gas-long-off:
          description: >
            The off-resonance points of gas-long (8, 10, 12, 22 and 30 Hz,
            and the rigid points up to 6 Hz): the preset's 2 s runs (last
            1 s analysed). Away from the resonance the response settles within
            a second: against the 8 s runs at 0.185-0.335 m, 2 s runs read X
            within 1.2% at these five frequencies and move the fits by at most
            0.00006 m_p and 0.002%, for 45% less cost over the three 8 s
            regimes (experiments/split-check.yaml). The same split serves
            gas-tall-low and gas-tall (gas-tall-low-off, gas-tall-off).
          sweep: {sdof.c: [7.6], box.lz: [0.185, 0.222], drive.f: &off-resonance [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 8, 10, 12, 22, 30]}
        gas-tall-low:
          description: >
            The lowest tall box at C = 7.6 N s/m (0.26 m), where the bed hits
            the lid hardest at resonance: grains 10 times softer at their
            scaled step (2.198e-7 s), 8 s runs, last 4 s analysed. Against 8 s
            runs of the paper's model, whose two beds agree within 0.033 m_p
            and 1.9% here, E/100 (gas-tall, the default until 2026-12-15) read
            C_eff 11.9% high and M_eff 0.075 m_p high, outside twice that
            scatter (5% and 0.066 m_p), and high in C_eff from each of three
            beds (6.5-11.9%); E/10 from two beds is within 0.025 m_p and 2.8%
            of it (README, "The tall boxes at 8 s";
            experiments/length-check.yaml), at about twice E/100's cost per
            run.
          scene: &tall-low-scene
            material: {softening: 10}
            time: {dt: 2.198e-7, duration: 8.0}
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *resonance}
        gas-tall-low-off:
          description: gas-tall-low's grains and step, 2 s runs, off the resonance (see gas-long-off).
          scene: &tall-low-off-scene
            material: {softening: 10}
            time: {dt: 2.198e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *off-resonance}
        gas-tall:
          description: >
            Tall boxes at C = 7.6 N s/m above 0.26 m (0.30 and 0.335 m),
            between 0.222 and 0.372 m, where C_eff falls from 2.0 C to 1.1 C
            (Fig. 4): with 0.222 and 0.372 m alone that fall was one straight
            line. Here the bed reaches the lid at resonance, at up to 7 m/s,
            and the gas setting's E/1000 grains overlap by 0.44-0.45 R;
            against the paper's model (2 s runs) it reads C_eff 21.8% high at
            0.26 m and M_eff 0.057 m_p low, just outside twice the paper
            model's own bed-to-bed scatter (three beds: 14% and 0.028 m_p).
            Grains 100 times softer at their scaled step are within 0.014 m_p
            and 10.1% at 0.26 and 0.30 m over 2 s, inside twice that scatter
            (28% and 20%; experiments/gas-tall-check.yaml), at 2.4 times the
            cost. At C = 26.3 E/1000 does (gas-c26). 8 s runs, last 4 s
            analysed: 2 s runs, the default until 2026-12-14, read M_eff 0.114
            m_p low at 0.30 m and C_eff 15.6% high and 6.4% low at 0.30 and
            0.335 m against 8 s runs of the same grains and bed, whose own two
            halves differ by at most 0.012 m_p and 2.7%
            (experiments/length-check.yaml). 4 s runs miss by up to 0.093
            m_p and 19.8%; at 0.30 m 8 s runs are within 0.0025 m_p and 0.4%
            of 16 s runs. Against 8 s runs of the paper's model at 0.30 m
            these read M_eff 0.034 m_p low and C_eff 10.9% high, inside twice
            the paper model's own bed-to-bed scatter there (0.088 m_p and
            37%: at 15 Hz its two beds settle on different shares of lid
            contacts, X 0.098 and 0.069 m; README, "The tall boxes at 8 s").
          scene: &tall-scene
            material: {softening: 100}
            time: {dt: 5.521e-7, duration: 8.0}
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *resonance}
        gas-tall-off:
          description: gas-tall's grains and step, 2 s runs, off the resonance (see gas-long-off).
          scene: &tall-off-scene
            material: {softening: 100}
            time: {dt: 5.521e-7}
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *off-resonance}
    all-heights:
      description: >
        The default preset (fast) at all 22 box heights of the study as
        written, at both C: the heights fast leaves out (0.047, 0.052, 0.065,
        0.080, 0.1025, 0.135, 0.165, 0.202 m, and 0.095 m at C = 7.6) each
        run at the fidelity of the regime whose bed state they share, the
        heights between two regimes at the stiffer or longer of the two
        (0.080 and 0.095 m at C = 7.6 in chaotic-onset, 0.065 m at C = 26.3
        in chaotic-c26, 0.165 m at C = 7.6 in gas-long). Those assignments
        are not checked against the paper's model one by one. Publishes to
        results/paper-all-heights/; the heights fast runs share its cache
        entries, so after `make figures` this preset runs only the added
        heights. What leaving them out costs the default: README, "The box
        heights of the default".
      scene: *fast-scene
      sweep: *fast-sweep
      record: *fast-record
      analysis: *fast-analysis
      shortcuts: *fast-shortcuts
      regimes:
        dense-tight:
          scene: *dense-tight-scene
          sweep: {sdof.c: [7.6], box.lz: [0.042]}
        dense:
          scene: *dense-stop-scene
          sweep: {sdof.c: [7.6], box.lz: [0.047, 0.052, 0.057, 0.065, 0.072]}
        dense-c26:
          scene: *dense-stop-scene
          sweep: {sdof.c: [26.3], box.lz: [0.042, 0.047, 0.052, 0.057]}
        chaotic:
          scene: *chaotic-scene
          sweep: {sdof.c: [7.6], box.lz: [0.1025, 0.1095, 0.1225, 0.135, 0.147]}
        chaotic-onset:
          scene: *onset-scene
          sweep: {sdof.c: [7.6], box.lz: [0.080, 0.087, 0.095]}
        chaotic-c26:
          scene: *chaotic-scene
          sweep: {sdof.c: [26.3], box.lz: [0.065, 0.072, 0.080, 0.087, 0.095, 0.1025, 0.1095, 0.1225, 0.135, 0.147]}
        gas:
          sweep: {sdof.c: [7.6, 26.3], box.lz: [0.372]}
        gas-c26:
          sweep: {sdof.c: [26.3], box.lz: [0.165, 0.185, 0.202, 0.222, 0.26, 0.30, 0.335]}
        gas-long:
          scene: *long-scene
          sweep: {sdof.c: [7.6], box.lz: [0.165, 0.185, 0.202, 0.222], drive.f: *resonance}
        gas-long-off:
          sweep: {sdof.c: [7.6], box.lz: [0.165, 0.185, 0.202, 0.222], drive.f: *off-resonance}
        gas-tall-low:
          scene: *tall-low-scene
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *resonance}
        gas-tall-low-off:
          scene: *tall-low-off-scene
          sweep: {sdof.c: [7.6], box.lz: [0.26], drive.f: *off-resonance}
        gas-tall:
          scene: *tall-scene
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *resonance}
        gas-tall-off:
          scene: *tall-off-scene
          sweep: {sdof.c: [7.6], box.lz: [0.30, 0.335], drive.f: *off-resonance}
