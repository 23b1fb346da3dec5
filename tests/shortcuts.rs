//! Hard cases of the speed shortcuts (issue 6), each against an independent
//! result: the rigid-bed shortcut against the DEM below g; softened grains
//! (`material.softening`) in the tightest box (a jammed bed), the tallest (a
//! gas) and at the resonance where impacts are fastest, with the energy
//! balance and the impact-speed bound checked; and a time step
//! (`time.steps_per_contact`) just under and just over the stability limit;
//! the linear start (`time.linear_start`) on the linear system it assumes.

use std::sync::OnceLock;

use pdlab::analysis::rigid::{rigid_point, RigidSystem};
use pdlab::analysis::{steady_point, SteadyOptions, WindowSpec};
use pdlab::dem::checks::{contact_time, expected_impact_speed};
use pdlab::dem::deposit::{deposit, Bed};
use pdlab::dem::record::{run_scene, RunOutput, RunSpec};
use pdlab::dem::scene::{parse_scene, Scene};
use pdlab::dem::{DemError, Drive};

/// The paper's scene with grains 1000 times softer at the scaled time step
/// (the provisional default fidelity), `extra` YAML lines added.
fn scene(n: usize, lz: f64, c: f64, f: f64, extra: &str) -> Scene {
    parse_scene(&format!(
        "particles: {{n: {n}}}\nmaterial: {{softening: 1000}}\nbox: {{lz: {lz}}}\nsdof: {{c: {c}}}\ndrive: {{f: {f}}}\n\
         checks: {{max_overlap: 0.4}}\n{extra}"
    ))
    .unwrap()
}

fn soft_bed() -> &'static Bed {
    static B: OnceLock<Bed> = OnceLock::new();
    B.get_or_init(|| {
        let s = scene(250, 0.372, 7.6, 15.0, "time: {dt: 1.387e-6}\n");
        deposit(&s.params, &s.deposition).unwrap()
    })
}

fn run(s: &Scene, bed: &Bed, duration: f64) -> Result<RunOutput, DemError> {
    run_scene(&s.params, &bed.positions, &RunSpec { duration, sample_rate: 4000.0, window: (0.0, duration), snapshot: false, steady_stop: None, keep_end: false, frames: None }, |_| {})
}

/// The energy balance of a driven run: |ΔE + dissipated − work| ≤ 1e-3 of the work.
fn balanced(out: &RunOutput, what: &str) {
    let s = &out.summary;
    assert!(s.w_drive.abs() > 0.0, "{what}: the drive did no work");
    assert!(s.energy_residual.abs() <= 1e-3 * s.w_drive.abs(), "{what}: residual {} J of {} J", s.energy_residual, s.w_drive);
}

/// Below g the bed rests on the floor: the DEM's steady amplitude equals the
/// rigid added mass's (M + m_p) within 2e-4, and its added mass is m_p within
/// 0.5% (measured: 1.5e-5 and 0.03%).
#[test]
fn rigid_shortcut_matches_the_dem_below_g() {
    // 100 spheres, C = 26.3 (transient time 2M/C = 0.18 s), 4 Hz: ω²X = 0.29 g
    let s = scene(100, 0.057, 26.3, 4.0, "time: {dt: 1.387e-6}\n");
    let bed = deposit(&s.params, &s.deposition).unwrap();
    let out = run(&s, &bed, 1.2).unwrap();
    let opts = SteadyOptions { window: WindowSpec::last(0.4, 2), ..SteadyOptions::default() };
    let dem = steady_point(&out.series, 1.2, 4.0, &opts).unwrap();
    let p = &s.params;
    let Drive::Coupled { u, .. } = p.drive else { panic!("coupled") };
    let sys = RigidSystem { m: p.sdof.m, m_p: p.total_particle_mass(), k: p.sdof.k, c: p.sdof.c, u };
    assert!(sys.peak_acceleration(4.0) < 0.35 * p.gravity);
    let rigid = rigid_point(&sys, 4.0);
    eprintln!("rigid shortcut at 4 Hz: X DEM {:.6e} rigid {:.6e} ({:+.2e}); m_add DEM {:.5} m_p {:.5}", dem.x, rigid.x, dem.x / rigid.x - 1.0, dem.m_add, sys.m_p);
    assert!((dem.x - rigid.x).abs() <= 2e-4 * rigid.x, "X: DEM {} vs rigid {}", dem.x, rigid.x);
    assert!((dem.m_add - sys.m_p).abs() <= 5e-3 * sys.m_p, "m_add: DEM {} vs m_p {}", dem.m_add, sys.m_p);
}

/// At the default's edge the bed still rests on the floor: at 6 Hz and
/// C = 7.6 the rigid system's peak box acceleration is 0.79 g, just under
/// the default's `shortcuts.rigid_below_g` = 0.8. Started on the rigid orbit
/// (`time.linear_start: 1`, so no start-up transient tosses it), the DEM of
/// 250 spheres at the default's E/1000 and step keeps the rigid added mass's
/// X and m_add.
#[test]
fn rigid_shortcut_holds_at_the_defaults_edge() {
    let s = scene(250, 0.1225, 7.6, 6.0, "time: {dt: 2.774e-6, linear_start: 1.0}\n");
    let p = &s.params;
    let Drive::Coupled { u, .. } = p.drive else { panic!("coupled") };
    let sys = RigidSystem { m: p.sdof.m, m_p: p.total_particle_mass(), k: p.sdof.k, c: p.sdof.c, u };
    let a = sys.peak_acceleration(6.0) / p.gravity;
    assert!(a > 0.75 && a < 0.8, "peak box acceleration {a} g");
    let out = run(&s, soft_bed(), 1.0).unwrap();
    let dem = steady_point(&out.series, 1.0, 6.0, &SteadyOptions { window: WindowSpec::last(0.5, 2), ..SteadyOptions::default() }).unwrap();
    let rigid = rigid_point(&sys, 6.0);
    eprintln!("rigid shortcut at 6 Hz ({a:.3} g): X DEM {:.6e} rigid {:.6e} ({:+.2e}); m_add DEM {:.5} m_p {:.5}", dem.x, rigid.x, dem.x / rigid.x - 1.0, dem.m_add, sys.m_p);
    // measured: X +1.05e-4, m_add 0.47% high (the soft bed's own compliance)
    assert!((dem.x - rigid.x).abs() <= 5e-4 * rigid.x, "X: DEM {} vs rigid {}", dem.x, rigid.x);
    assert!((dem.m_add - sys.m_p).abs() <= 1e-2 * sys.m_p, "m_add: DEM {} vs m_p {}", dem.m_add, sys.m_p);
}

/// The tightest box of the paper (Lz = 0.042 m): the lid presses on the bed
/// (a jammed bed); the run is stable and balances its energy, at E/1000's
/// scaled step and at the default's (`dense-tight`: twice that step, started
/// on the linear orbit).
#[test]
fn tightest_box_jammed_bed() {
    for time in ["time: {dt: 1.387e-6}\n", "time: {dt: 2.774e-6, linear_start: 1.0}\n"] {
        let s = scene(250, 0.042, 7.6, 14.5, time);
        let out = run(&s, soft_bed(), 0.1).unwrap();
        balanced(&out, &format!("Lz 0.042, {time}"));
        // at least one contact per sphere on average: the bed never comes apart
        assert!(out.summary.contacts_per_step > 250.0, "{time}: a jammed bed keeps its contacts: {}", out.summary.contacts_per_step);
    }
}

/// The tallest box (Lz = 0.372 m) at the resonance: a gas that spreads far
/// above the bed's resting height, with the energy balanced, at E/1000's
/// scaled step and at the default's (`gas`: twice that step).
#[test]
fn tallest_box_gas() {
    for time in ["time: {dt: 1.387e-6}\n", "time: {dt: 2.774e-6}\n"] {
        let s = scene(250, 0.372, 7.6, 15.0, time);
        let out = run(&s, soft_bed(), 0.3).unwrap();
        balanced(&out, &format!("Lz 0.372, {time}"));
        let top = out.series.z_high.iter().copied().fold(f64::MIN, f64::max);
        assert!(top > 2.0 * soft_bed().top, "{time}: the bed flew to {top} m (rests at {} m)", soft_bed().top);
    }
}

/// At the resonance of C = 7.6 the impacts are fastest: here (Lz = 0.1225 m)
/// the measured largest impact speed stays below the expected speed the time
/// step is checked against, so the contact is resolved by at least the
/// required steps. That speed is an estimate, not a bound (README: in the
/// default's gas at 0.222 m a run met 26.65 m/s against 17.45 m/s
/// expected); there the run-time guards, tested below, are the safety net.
#[test]
fn resonance_impacts_stay_inside_the_time_step_bound() {
    let s = scene(250, 0.1225, 7.6, 14.5, "time: {dt: 1.387e-6}\n");
    let out = run(&s, soft_bed(), 0.3).unwrap();
    balanced(&out, "resonance");
    let bound = expected_impact_speed(&s.params, 0.0);
    let v = out.summary.max_impact_speed;
    assert!(v > 0.1 && v <= bound, "impact speed {v} m/s, bound {bound} m/s");
    assert!(out.summary.max_overlap_rel < 0.4);
}

/// `time.steps_per_contact` just above the 30-step limit runs; just below it
/// is refused before running, naming the field and a step that works; and a
/// step far past the limit with the check switched off stops the run with an
/// error instead of producing numbers.
#[test]
fn time_step_just_under_and_over_the_stability_limit() {
    let ok = scene(250, 0.1225, 7.6, 14.5, "time: {steps_per_contact: 30.5}\n");
    let tc = contact_time(&ok.params, 0.0).unwrap();
    assert!((ok.params.dt - tc / 30.5).abs() <= 1e-12 * ok.params.dt);
    run(&ok, soft_bed(), 0.002).unwrap();
    let over = scene(250, 0.1225, 7.6, 14.5, "time: {steps_per_contact: 29.5}\n");
    match run(&over, soft_bed(), 0.002) {
        Err(e @ DemError::TimeStepTooLarge { .. }) => {
            let m = e.to_string();
            assert!(m.contains("time.dt") && m.contains("e-"), "{m}");
        }
        other => panic!("expected a refused time step, got {:?}", other.map(|o| o.summary)),
    }
    // far over the limit with the contact-time check off: the friction check
    // or the run-time guards stop it with an error, never numbers
    let wild = scene(250, 0.1225, 7.6, 14.5, "time: {steps_per_contact: 1.5, min_steps_per_contact: 1}\n");
    let e = run(&wild, soft_bed(), 0.3).unwrap_err();
    assert!(
        matches!(e, DemError::FrictionStepTooLarge { .. } | DemError::OverlapTooLarge { .. } | DemError::NonFinite { .. } | DemError::ParticleEscaped { .. }),
        "{e}"
    );
    // both keys at once is a clear error
    let both = parse_scene("time: {dt: 1.0e-7, steps_per_contact: 50}\n").unwrap_err().to_string();
    assert!(both.contains("time.steps_per_contact") && both.contains("not both"), "{both}");
}

/// Softening keeps the binary restitution: E/s and γ × s^(−3/5) give the
/// same D = (γ_n/k_n)(k_n/m_eff)^{2/5} v^{1/5} (the only parameter of ε).
#[test]
fn softening_keeps_the_restitution_parameter() {
    let d = |s: &Scene| {
        let p = &s.params;
        let m = 0.5 * p.particle_mass();
        let k = p.kn_pair();
        p.material.gamma_n / k * (k / m).powf(0.4)
    };
    let hard = parse_scene("{}").unwrap();
    for s in [10.0, 1000.0] {
        let soft = parse_scene(&format!("material: {{softening: {s}}}\n")).unwrap();
        assert!((d(&soft) / d(&hard) - 1.0).abs() < 1e-12, "s = {s}");
        assert!((soft.params.material.young * s / hard.params.material.young - 1.0).abs() < 1e-12);
    }
    let e = parse_scene("material: {softening: 0}\n").unwrap_err().to_string();
    assert!(e.contains("material.softening"), "{e}");
}

/// The automatic steady stop on the empty box (the linear system, whose
/// transient decays as e^(−Ct/2M)): it stops well before the duration limit
/// with the amplitude at the analytic steady state (paper Eq. 5).
#[test]
fn steady_stop_ends_the_run_at_the_steady_state() {
    let s = parse_scene(
        "drive: {mode: empty, f: 10}\nsdof: {c: 26.3}\ntime: {dt: 1.0e-5, duration: 5.0, steady_stop: {tolerance: 1.0e-3, periods: 5}}\n\
         output: {sample_rate: 4000}\n",
    )
    .unwrap();
    let spec = RunSpec { window: (2.5, 5.0), ..s.run };
    let out = run_scene(&s.params, &[], &spec, |_| {}).unwrap();
    let t_end = out.summary.t_end;
    assert!(t_end < 2.5, "stopped at {t_end} s");
    // the recorded tail keeps the planned window's length, 2.5 s (all of this run)
    assert!(out.series.t[0] <= (t_end - 2.5).max(0.0) + 1e-3, "tail from {} s", out.series.t[0]);
    let opts = SteadyOptions { window: WindowSpec::last(0.4, 2), ..SteadyOptions::default() };
    let x = steady_point(&out.series, t_end, 10.0, &opts).unwrap().x;
    let w = 2.0 * std::f64::consts::PI * 10.0;
    let want = 0.0045 * pdlab::dem::checks::sdof_transmissibility(2.37, 21500.0, 26.3, w);
    assert!((x / want - 1.0).abs() < 5e-3, "X {x} vs {want}");
    let e = parse_scene("time: {steady_stop: {periods: 0}}\n").unwrap_err().to_string();
    assert!(e.contains("time.steady_stop.periods"), "{e}");
}

/// The `transient` stop rule on the empty box at C = 7.6 N s/m, the lightest
/// damping of the paper (τ = 2M/C = 0.62 s), around its resonance
/// (15.16 Hz), where the free oscillation beats against the drive: X over
/// the judged window (the last half of the run) is within the tolerance (1%)
/// of paper Eq. 5, with a margin of half of it, at every frequency, and the
/// run stops before its 10 s limit (measured: 14, 15, 15.5, 16 Hz stop at
/// 3.29, 4.40, 4.00, 3.50 s, X off by −0.42, +0.65, −0.41, +0.28%). The
/// `blocks` rule at 2% over 5 periods stops on a beat at 15.5 Hz after 1.42 s
/// and misses by 10.6% (the reason for the second rule); that miss is
/// asserted too (> 5%), so that this test notices if the comparison it
/// documents stops holding.
#[test]
fn transient_stop_ends_a_lightly_damped_run_at_its_steady_state() {
    let w_of = |f: f64| 2.0 * std::f64::consts::PI * f;
    let run = |f: f64, stop: &str| {
        let s = parse_scene(&format!(
            "drive: {{mode: empty, f: {f}}}\nsdof: {{c: 7.6}}\ntime: {{dt: 2.0e-5, duration: 10.0, steady_stop: {stop}}}\noutput: {{sample_rate: 4000}}\n"
        ))
        .unwrap();
        let out = run_scene(&s.params, &[], &s.run, |_| {}).unwrap();
        let t_end = out.summary.t_end;
        let x = steady_point(&out.series, t_end, f, &SteadyOptions { window: WindowSpec::last(0.5, 1), ..SteadyOptions::default() }).unwrap().x;
        let want = 0.0045 * pdlab::dem::checks::sdof_transmissibility(2.37, 21500.0, 7.6, w_of(f));
        (t_end, x / want - 1.0)
    };
    for f in [14.0, 15.0, 15.5, 16.0] {
        let (t_end, err) = run(f, "{rule: transient, tolerance: 0.01, periods: 10, window: 0.5}");
        assert!(t_end < 9.9, "{f} Hz: ran to {t_end} s");
        assert!(err.abs() < 0.015, "{f} Hz: X off by {:.3}% (stopped at {t_end:.2} s)", 100.0 * err);
    }
    let blocks = [15.0, 15.5].map(|f| run(f, "{tolerance: 0.02, periods: 5, min_time: 0.3}"));
    let worst = blocks.iter().map(|b| b.1.abs()).fold(0.0, f64::max);
    assert!(worst > 0.05, "the blocks rule erred by {:.3}% at most", 100.0 * worst);
    let e = parse_scene("time: {steady_stop: {rule: transient, window: 1.5}}\n").unwrap_err().to_string();
    assert!(e.contains("time.steady_stop.window") && e.contains("(0, 1]"), "{e}");
    let e = parse_scene("time: {steady_stop: {window: 0.5}}\n").unwrap_err().to_string();
    assert!(e.contains("time.steady_stop.window") && e.contains("rule: transient"), "{e}");
    let e = parse_scene("time: {steady_stop: {rule: linear}}\n").unwrap_err().to_string();
    assert!(e.contains("time.steady_stop.rule") && e.contains("transient"), "{e}");
}

/// `time.linear_start` on the empty box (the linear system itself): started
/// on the orbit the run stays on it from the first step, within 1e-6 of the
/// amplitude at 14.5 Hz near the resonance, where from rest the transient is
/// of the order of the response itself. The orbit is the analysis module's
/// rigid steady point (`RigidSystem` with m_p = 0: X and the phase lag);
/// it shares the response H with the start, and a wrong H would show as a
/// transient, since the integrator solves Eq. 3 itself.
#[test]
fn linear_start_puts_the_empty_box_on_its_steady_orbit() {
    let f = 14.5;
    let w = 2.0 * std::f64::consts::PI * f;
    let sp = rigid_point(&RigidSystem { m: 2.37, m_p: 0.0, k: 21500.0, c: 7.6, u: 0.0045 }, f);
    let worst = |extra: &str| {
        let s = parse_scene(&format!("drive: {{mode: empty, f: {f}}}\nsdof: {{c: 7.6}}\ntime: {{dt: 1.0e-6, duration: 0.5{extra}}}\noutput: {{sample_rate: 8000}}\n")).unwrap();
        let out = run_scene(&s.params, &[], &RunSpec { window: (0.0, 0.5), ..s.run }, |_| {}).unwrap();
        let ser = &out.series;
        (0..ser.t.len()).map(|i| (ser.z[i] - sp.x * (w * ser.t[i] - sp.phase).cos()).abs()).fold(0.0f64, f64::max) / sp.x
    };
    let on = worst(", linear_start: 1.0");
    let rest = worst("");
    assert!(on < 1e-6, "linear start: max |z − orbit| = {on:e} X");
    assert!(rest > 0.3, "from rest the transient is of the order of X: {rest}");
    // bad values and drives name the key
    for bad in ["time: {linear_start: -0.5}\n", "time: {linear_start: .nan}\n", "drive: {mode: shaker}\ntime: {linear_start: 1.0}\n"] {
        let e = parse_scene(bad).unwrap_err().to_string();
        assert!(e.contains("time.linear_start"), "{bad}: {e}");
    }
}
