//! Each figure, on a small synthetic fixture, writes a PNG and an SVG of the
//! expected size, and data is drawn: the plot holds saturated pixels (the
//! series colours), which the white background, grey grid and black axes
//! and text never are. A figure without its data is a clear error.

use std::path::Path;

use pdlab::analysis::fit::FitResult;
use pdlab::analysis::{Numerator, SteadyPoint};
use pdlab::figures::data::{Constants, Particles, Series};
use pdlab::figures::pareto::SettingPoint;
use pdlab::figures::{self, FigureData, FigureError};
use pdlab::io::analysis::{FitRow, FrfRow};

fn fixture() -> FigureData {
    let consts = Constants { m: 2.37, k: 21500.0, u: 0.0045, mp: 0.227, radius: 0.003, lx: 0.03675, ly: 0.03675 };
    let mut frf = Vec::new();
    let mut fits = Vec::new();
    for c in [7.6, 26.3] {
        for (i, lz) in [0.042, 0.057, 0.087, 0.1225, 0.372].into_iter().enumerate() {
            let (me, ce) = (2.6 - 0.06 * i as f64, c * (1.5 + i as f64));
            let model = consts.model(c, Numerator::Effective);
            for k in 0..=20 {
                let f = 10.0 + 0.5 * k as f64;
                let x = model.amplitude(2.0 * std::f64::consts::PI * f, me, ce) * (1.0 + 0.03 * ((k * 7 % 5) as f64 - 2.0) / 2.0);
                let point = SteadyPoint {
                    f,
                    x,
                    x_pp: x * 1.05,
                    x_h1: x,
                    phase: 1.0,
                    f_h1: 10.0,
                    f_phase: 0.5,
                    m_add: me - consts.m + 0.01 * (k as f64 - 10.0) / 10.0,
                    c_add: ce - c,
                    steady: true,
                    spread: 0.01,
                    n_periods: 10,
                    window_s: 1.0,
                    widened: false,
                };
                frf.push(FrfRow { c, lz, point });
            }
            let fit = FitResult {
                m_eff: me,
                m_eff_se: 0.01,
                c_eff: ce,
                c_eff_se: 0.05 * ce,
                rms_residual: 1e-4,
                n_points: 21,
                iterations: 5,
                termination: "Solver converged".into(),
                converged: true,
                start: (me, ce),
            };
            fits.push(FitRow { c, lz, numerator: "effective".into(), fit });
        }
    }
    let mut series = Vec::new();
    for (lz, f) in [(0.057, 14.5), (0.1225, 15.0)] {
        let t: Vec<f64> = (0..600).map(|i| 1.0 + i as f64 / 2000.0).collect();
        let w = 2.0 * std::f64::consts::PI * f;
        series.push(Series {
            c: 7.6,
            lz,
            f,
            z: t.iter().map(|t| 0.02 * (w * t).cos()).collect(),
            z_low: t.iter().map(|t| 0.003 + 0.01 * (1.0 + (w * t).sin())).collect(),
            z_high: t.iter().map(|t| 0.03 + 0.01 * (1.0 + (w * t).sin())).collect(),
            f_part: t.iter().map(|t| -2.2 + 100.0 * (w * t).sin().max(0.0).powi(8)).collect(),
            t,
            steady: Some((lz > 0.1, 0.03)),
            group: None,
        });
    }
    let n = 60;
    let snapshot = Some(Particles {
        lz: 0.1225,
        f: 15.0,
        group: None,
        x: (0..n).map(|i| 0.004 + 0.006 * (i % 5) as f64).collect(),
        y: (0..n).map(|i| 0.004 + 0.006 * ((i / 5) % 5) as f64).collect(),
        z: (0..n).map(|i| 0.003 + 0.006 * (i / 25) as f64).collect(),
        radius: None,
        species: None,
    });
    let setting = |s: &str, role: &str, cost: f64, dm: f64, dc: f64| SettingPoint {
        setting: s.into(),
        role: role.into(),
        cost,
        dm_mp: dm,
        dc_rel: dc,
        score: (dm / 0.05).max(dc / 0.05),
        full: role != "scatter",
    };
    let comparison = Some(vec![
        setting("paper", "reference", 300.0, 0.0, 0.0),
        setting("paper-seed2", "scatter", 310.0, 0.03, 0.06),
        setting("soft100", "shortcut", 40.0, 0.02, 0.03),
        setting("soft1000", "shortcut", 10.0, 0.04, 0.08),
        setting("soft1000-dt2", "shortcut", 12.0, 0.09, 0.1),
    ]);
    FigureData { consts, frf, fits, group: String::new(), others: Vec::new(), frf_curves: Default::default(), numerator: Numerator::Effective, series, snapshot, comparison }
}

mod common;

use common::tmp;

/// Checks the PNG and SVG of `stem`: size, and saturated pixels inside.
fn check(dir: &Path, stem: &str, size: (u32, u32)) {
    let img = image::open(dir.join(format!("{stem}.png"))).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), size, "{stem}.png size");
    let (w, h) = size;
    let mut coloured = 0;
    for y in h / 10..h * 9 / 10 {
        for x in w / 10..w * 9 / 10 {
            let p = img.get_pixel(x, y).0;
            let (hi, lo) = (p.iter().max().unwrap(), p.iter().min().unwrap());
            if hi - lo > 60 {
                coloured += 1;
            }
        }
    }
    assert!(coloured > 200, "{stem}: only {coloured} data pixels in the plot area");
    let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains(&format!("width=\"{w}\"")) && svg.contains(&format!("height=\"{h}\"")), "{stem}.svg header");
    assert!(svg.contains("<polyline") || svg.contains("<circle") || svg.contains("<polygon"), "{stem}.svg has no drawing");
    // text is drawn as glyph outlines of the embedded font: no <text> element
    // (whose font the viewer would have to find), and glyph paths instead
    assert!(!svg.contains("<text") && !svg.contains("font-family"), "{stem}.svg still asks the viewer for a font");
    assert!(svg.matches("<path d=\"M").count() >= 5, "{stem}.svg has no glyph outlines");
}

#[test]
fn every_figure_writes_png_and_svg_with_data() {
    let d = fixture();
    let dir = tmp("all");
    for (name, stem, size) in [
        ("fig2", "fig2", (900, 650)),
        ("fig3", "fig3", (900, 650)),
        ("fig4", "fig4", (900, 650)),
        ("fig5", "fig5", (900, 650)),
        ("added-mass", "added-mass", (900, 1000)),
        ("fig6", "fig6", (1400, 1036)),
        ("speed-error", "speed-error", (1400, 560)),
    ] {
        let files = figures::draw(&[name.to_string()], &d, &dir).unwrap();
        assert_eq!(files.len(), 2);
        check(&dir, stem, size);
    }
    let files = figures::draw(&["fig1b".to_string()], &d, &dir).unwrap();
    let img = image::open(&files[0]).unwrap();
    check(&dir, "fig1b", (img.width(), img.height()));
    assert_eq!(img.height(), 800);
}

/// The pixels that differ between two renderings of `figure`.
fn changed_pixels(figure: &str, a: &FigureData, b: &FigureData) -> usize {
    let (da, db) = (tmp(&format!("{figure}-a")), tmp(&format!("{figure}-b")));
    let fa = figures::draw(&[figure.to_string()], a, &da).unwrap();
    let fb = figures::draw(&[figure.to_string()], b, &db).unwrap();
    let (ia, ib) = (image::open(&fa[0]).unwrap().to_rgb8(), image::open(&fb[0]).unwrap().to_rgb8());
    assert_eq!(ia.dimensions(), ib.dimensions());
    ia.pixels().zip(ib.pixels()).filter(|(p, q)| p != q).count()
}

#[test]
fn every_figure_draws_its_data() {
    // Each figure twice: from the fixture, and with one curve's (or run's)
    // data moved inside the axes' ranges, so titles, legends, axes and ticks
    // stay the same. Only drawn data can make the images differ; the counts
    // of coloured pixels in `check` would also be met by a legend alone.
    let base = fixture();
    let moved = |edit: &dyn Fn(&mut FigureData)| {
        let mut d = fixture();
        edit(&mut d);
        d
    };
    let cases: Vec<(&str, FigureData)> = vec![
        // the Lz = 0.1225 m curve's amplitudes 20% lower (its peak is below the 0.057 m curve's)
        ("fig2", moved(&|d| d.frf.iter_mut().filter(|r| r.lz == 0.1225).for_each(|r| r.point.x *= 0.8))),
        ("fig3", moved(&|d| d.frf.iter_mut().filter(|r| r.lz == 0.1225).for_each(|r| r.point.x *= 0.8))),
        // one interior height's fit moved between its neighbours
        ("fig4", moved(&|d| d.fits.iter_mut().filter(|f| f.lz == 0.087).for_each(|f| f.fit.c_eff *= 0.9))),
        ("fig5", moved(&|d| d.fits.iter_mut().filter(|f| f.lz == 0.087).for_each(|f| f.fit.m_eff += 0.02))),
        ("added-mass", moved(&|d| d.frf.iter_mut().filter(|r| r.lz == 0.1225).for_each(|r| r.point.m_add += 0.01))),
        // the first run's force a quarter period later (the same values)
        ("fig6", moved(&|d| d.series[0].f_part.rotate_left(34))),
        // half the particles 2 mm along x
        ("fig1b", moved(&|d| d.snapshot.as_mut().unwrap().x.iter_mut().step_by(2).for_each(|x| *x += 0.002))),
        // the same spheres as two species: coloured by species
        ("fig1b", moved(&|d| d.snapshot.as_mut().unwrap().species = Some((0..60).map(|i| i % 2).collect()))),
        ("speed-error", moved(&|d| d.comparison.as_mut().unwrap()[2].dc_rel = 0.045)),
    ];
    for (figure, other) in &cases {
        let n = changed_pixels(figure, &base, other);
        eprintln!("{figure}: {n} pixels change");
        assert!(n > 100, "{figure}: only {n} pixels change when its data moves");
    }
    // and the same data draws the same pixels
    assert_eq!(changed_pixels("fig2", &base, &fixture()), 0);
}

#[test]
fn text_renders_with_the_embedded_font() {
    // the caption row of fig4 holds dark glyph pixels
    let d = fixture();
    let dir = tmp("text");
    figures::draw(&["fig4".to_string()], &d, &dir).unwrap();
    let img = image::open(dir.join("fig4.png")).unwrap().to_rgb8();
    let dark = (200..700).flat_map(|x| (8..34).map(move |y| (x, y))).filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c < 100)).count();
    assert!(dark > 300, "caption glyphs: {dark} dark pixels");
}

#[test]
fn a_figure_without_its_data_says_what_to_add() {
    let mut d = fixture();
    d.frf.retain(|r| r.lz != 0.372);
    let e = figures::draw(&["fig2".to_string()], &d, &tmp("missing")).unwrap_err();
    assert!(matches!(e, FigureError::MissingData { .. }) && e.to_string().contains("0.372"), "{e}");
    d.snapshot = None;
    let e = figures::draw(&["fig1b".to_string()], &d, &tmp("missing")).unwrap_err().to_string();
    assert!(e.contains("publish.snapshot"), "{e}");
}

#[test]
fn every_group_of_curves_gets_its_own_lines_in_figs_4_and_5() {
    // a second group (say, fewer particles): its M_eff 0.1 kg lower, its
    // m_p 0.15 kg; its lines take the colours after the first group's two
    use pdlab::figures::data::GroupFits;
    use pdlab::figures::style::SERIES;
    // the fixture's two dashpots share C_eff/C and M_eff: set them apart
    let apart = |mut d: FigureData| {
        d.fits.iter_mut().filter(|f| f.c > 10.0).for_each(|f| {
            f.fit.m_eff += 0.05;
            f.fit.c_eff *= 1.3;
        });
        d
    };
    let one = apart(fixture());
    let mut two = apart(fixture());
    let mut fits = two.fits.clone();
    fits.iter_mut().for_each(|f| {
        f.fit.m_eff -= 0.1;
        f.fit.c_eff *= 0.7;
    });
    two.group = "particles.n=250".into();
    two.others = vec![GroupFits { name: "particles.n=160".into(), consts: Constants { mp: 0.15, ..two.consts }, fits }];
    let count = |d: &FigureData, stem: &str, colour: [u8; 3]| {
        let dir = tmp(stem);
        figures::draw(&[stem.to_string()], d, &dir).unwrap();
        let img = image::open(dir.join(format!("{stem}.png"))).unwrap().to_rgb8();
        img.pixels().filter(|p| p.0.iter().zip(colour).all(|(a, b)| a.abs_diff(b) <= 8)).count()
    };
    for stem in ["fig4", "fig5"] {
        for (i, c) in SERIES.iter().enumerate().take(4) {
            let (n1, n2) = (count(&one, stem, [c.0, c.1, c.2]), count(&two, stem, [c.0, c.1, c.2]));
            if i < 2 {
                assert!(n1 > 200 && n2 > 200, "{stem}: line {i} of the first group: {n1}, {n2} pixels");
            } else {
                assert!(n1 == 0 && n2 > 200, "{stem}: line {i}, of the second group only: {n1}, {n2} pixels");
            }
        }
    }
    // the figures of single curves draw the first group and name it
    assert_eq!(two.group_note(), " (particles.n=250)");
    assert_eq!(one.group_note(), "");
    let grey = |d: &FigureData| count(d, "fig5", [110, 110, 110]);
    let (g1, g2) = (grey(&one), grey(&two));
    assert!(g2 > g1 + 400, "the second group's M + m_p level, grey: {g1}, {g2} pixels");
}

#[test]
fn the_frf_figures_draw_the_curves_the_experiment_names() {
    // four heights at the second dashpot: the fourth takes the colour after
    // the paper's three
    use pdlab::figures::data::FrfCurves;
    use pdlab::figures::style::SERIES;
    let mut d = fixture();
    d.frf_curves = FrfCurves { c: 26.3, lz: vec![0.042, 0.087, 0.1225, 0.372] };
    let near = |p: &[u8; 3], c: [u8; 3]| p.iter().zip(c).all(|(a, b)| a.abs_diff(b) <= 8);
    for stem in ["fig2", "fig3", "added-mass"] {
        let dir = tmp(stem);
        figures::draw(&[stem.to_string()], &d, &dir).unwrap();
        let img = image::open(dir.join(format!("{stem}.png"))).unwrap().to_rgb8();
        let c = SERIES[3];
        let n = img.pixels().filter(|p| near(&p.0, [c.0, c.1, c.2])).count();
        assert!(n > 100, "{stem}: {n} pixels of the fourth curve's colour");
    }
    // a height the tables do not hold is an error naming it
    d.frf_curves.lz.push(0.5);
    let e = figures::draw(&["fig2".to_string()], &d, &tmp("absent")).unwrap_err().to_string();
    assert!(e.contains("Lz = 0.5 m") && e.contains("C = 26.3"), "{e}");
}

#[test]
fn fig6_draws_every_published_run_in_order() {
    // runs that are not the paper's (Lz, f): one panel each, then M_eff(Lz)
    let mut d = fixture();
    for s in &mut d.series {
        s.lz *= 1.5;
        s.f -= 2.0;
    }
    let third = Series { lz: 0.2, f: 11.0, ..d.series[0].clone() };
    d.series.push(third);
    let dir = tmp("fig6-any");
    figures::draw(&["fig6".to_string()], &d, &dir).unwrap();
    // three run panels and (d): two rows of the 2-column grid
    check(&dir, "fig6", (1400, 1036));
    d.series.clear();
    let e = figures::draw(&["fig6".to_string()], &d, &tmp("fig6-none")).unwrap_err().to_string();
    assert!(e.contains("publish.timeseries"), "{e}");
}

#[test]
fn a_fit_that_did_not_converge_is_drawn_apart() {
    // one fit of Fig. 2's middle curve and of Figs. 4 and 5 marked
    // unconverged: the figures change (a dashed curve, a hollow marker with
    // no error bar, a legend entry), and its error, however absurd, plays
    // no part in them (no bar, no stretched axis)
    let good = fixture();
    let unconverged = |se: f64| {
        let mut d = fixture();
        let f = d.fits.iter_mut().find(|f| f.c == 7.6 && f.lz == 0.1225).expect("the fixture's fit");
        f.fit.converged = false;
        f.fit.termination = "stalled: Solver converged but the gradient is not nil".into();
        f.fit.m_eff_se *= se;
        f.fit.c_eff_se *= se;
        d
    };
    let (bad, absurd) = (unconverged(1.0), unconverged(1e9));
    for stem in ["fig2", "fig4", "fig5"] {
        let draw = |d: &FigureData, tag: &str| {
            let dir = tmp(&format!("{stem}-{tag}"));
            figures::draw(&[stem.to_string()], d, &dir).unwrap();
            dir
        };
        let (a, b, c) = (draw(&good, "good"), draw(&bad, "bad"), draw(&absurd, "absurd"));
        check(&b, stem, image::image_dimensions(a.join(format!("{stem}.png"))).unwrap());
        let png = |d: &Path| std::fs::read(d.join(format!("{stem}.png"))).unwrap();
        assert_ne!(png(&a), png(&b), "{stem}: the unconverged fit is drawn as any other");
        assert_eq!(png(&b), png(&c), "{stem}: the unconverged fit's error shows");
    }
}
