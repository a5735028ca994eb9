//! Two-parameter Hopf curves and their codimension-2 points against closed forms: the
//! Brusselator, the Bogdanov-Takens and Bautin normal forms, a zero-Hopf block system and a
//! double-Hopf system (tests/data/models; each file derives its closed form).

use hopf_eval::HopfKind;
use hopf_model::{hopf_curves, CurveDiagram, CurveRequest, SpecialKind};

use crate::read_model;

fn diagram(dir: &str, file: &str, x: &str, y: &str) -> CurveDiagram {
    let model = read_model(dir, file);
    let request = CurveRequest {
        x,
        y,
        assignments: &[],
        max_terms: f64::INFINITY,
        axis_place: "the box",
        assignment_place: "the values",
    };
    hopf_curves(&model, &request).expect("a diagram")
}

fn of_kind(d: &CurveDiagram, kind: SpecialKind) -> Vec<&hopf_model::SpecialPoint> {
    d.points.iter().filter(|p| p.kind == kind).collect()
}

#[test]
fn the_brusselator_hopf_curve_is_b_equals_one_plus_a_squared() {
    // Strogatz 8.3: b = 1 + a^2 with omega = a, supercritical; no fold (a2 = a^2 > 0).
    let d = diagram("examples/models", "brusselator.toml", "a=0.5:2", "b=1:6");
    assert_eq!(d.hopf.len(), 1);
    let s = &d.hopf[0];
    assert_eq!(s.unstable_roots, 0);
    assert!(s.points.len() > 20);
    for p in &s.points {
        assert!((p.y - 1.0 - p.x * p.x).abs() < 1e-9, "{p:?}");
        assert!((p.omega - p.x).abs() < 1e-6, "{p:?}");
        assert_eq!(p.kind, HopfKind::Supercritical);
    }
    // It runs from the edge a = 0.5 (b = 1.25) to the edge b = 5 ... at a = 2, b = 5.
    let ends = [s.points[0], s.points[s.points.len() - 1]];
    let mut xs: Vec<f64> = ends.iter().map(|p| p.x).collect();
    xs.sort_by(f64::total_cmp);
    assert!(
        (xs[0] - 0.5).abs() < 1e-12 && (xs[1] - 2.0).abs() < 1e-12,
        "{xs:?}"
    );
    assert!(d.fold.is_empty());
    assert!(d.points.is_empty(), "{:?}", d.points);
}

#[test]
fn the_bogdanov_takens_normal_form_has_its_hopf_and_fold_lines() {
    let d = diagram(
        "tests/data/models",
        "bt-normal-form.toml",
        "b1=-1:1",
        "b2=-0.5:0.5",
    );
    // Hopf: b2 = 0 for b1 < 0 only (b1 > 0 is a neutral saddle), omega = sqrt(-b1).
    assert_eq!(d.hopf.len(), 1, "{:?}", d.hopf);
    let s = &d.hopf[0];
    for p in &s.points {
        assert!(p.y.abs() < 1e-12 && p.x < 1e-9, "{p:?}");
        assert!((p.omega - (-p.x).sqrt()).abs() < 1e-6, "{p:?}");
    }
    let end = s.points.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    assert!(end.abs() < 1e-9, "the segment ends at the BT point: {end}");
    // Fold: b1 = 0.
    assert_eq!(d.fold.len(), 1);
    assert!(d.fold[0].iter().all(|p| p[0].abs() < 1e-12));
    // BT at (0, 0), exactly: the root of b1 in an interval about 0.
    assert_eq!(d.points.len(), 1, "{:?}", d.points);
    let bt = &d.points[0];
    assert_eq!(bt.kind, SpecialKind::BogdanovTakens);
    assert_eq!((bt.x, bt.y), (0.0, 0.0));
    let exact = bt.exact.as_ref().unwrap();
    assert_eq!(exact.polynomial, "b1");
}

#[test]
fn the_bautin_normal_form_turns_subcritical_at_its_gh_point() {
    // b1 = 0 with omega = 1 and l1 = 2 b2: supercritical below b2 = 0, subcritical above.
    let d = diagram(
        "tests/data/models",
        "bautin-normal-form.toml",
        "b1=-1:1",
        "b2=-1:1.3",
    );
    assert_eq!(d.hopf.len(), 1);
    for p in &d.hopf[0].points {
        assert!(p.x.abs() < 1e-12, "{p:?}");
        assert!((p.omega - 1.0).abs() < 1e-9);
        assert!((p.l1 - 2.0 * p.y).abs() < 1e-9, "{p:?}");
    }
    let gh = of_kind(&d, SpecialKind::Bautin);
    assert_eq!(gh.len(), 1, "{:?}", d.points);
    assert!(
        gh[0].x.abs() < 1e-12 && gh[0].y.abs() < 1e-10,
        "{:?}",
        gh[0]
    );
    assert!((gh[0].l2.unwrap() + 4.0).abs() < 1e-8, "{:?}", gh[0]);
}

#[test]
fn a_gh_point_is_kept_where_l1_is_almost_zero_at_a_sample_beside_it() {
    // l1 = 2 h(b2) (the file's comment): its refined bracket ends hold |l1| ~ 1e-13, above the
    // 1e-14 at the sample, yet far below l1's size along the curve: a zero, not a pole.
    let d = diagram(
        "tests/data/models",
        "bautin-flat-l1.toml",
        "b1=-1:1",
        "b2=-1:1.3",
    );
    let gh = of_kind(&d, SpecialKind::Bautin);
    assert_eq!(gh.len(), 1, "{:?} {:?}", d.points, d.notes);
    assert!(
        gh[0].x.abs() < 1e-12 && (gh[0].y - 0.455).abs() < 1e-9,
        "{:?}",
        gh[0]
    );
    assert!((gh[0].l2.unwrap() + 4.0).abs() < 1e-6, "{:?}", gh[0]);
}

#[test]
fn l2_is_unchanged_by_a_change_of_coordinates_with_quadratic_terms() {
    let d = diagram(
        "tests/data/models",
        "bautin-sheared.toml",
        "b1=-1:1",
        "b2=-1:1.3",
    );
    let gh = of_kind(&d, SpecialKind::Bautin);
    assert_eq!(gh.len(), 1, "{:?}", d.points);
    assert!(
        gh[0].x.abs() < 1e-10 && gh[0].y.abs() < 1e-10,
        "{:?}",
        gh[0]
    );
    assert!((gh[0].l2.unwrap() + 4.0).abs() < 1e-7, "{:?}", gh[0]);
}

#[test]
fn the_zero_hopf_block_system_has_hopf_segments_on_both_sides_of_the_fold() {
    let d = diagram(
        "tests/data/models",
        "zero-hopf-block.toml",
        "a=-1:1",
        "b=-0.7:0.6",
    );
    // b = 0: stable beside the pair for a < 0, one unstable root for a > 0.
    let mut roots: Vec<usize> = d.hopf.iter().map(|s| s.unstable_roots).collect();
    roots.sort();
    assert_eq!(roots, [0, 1], "{:?}", d.hopf);
    for s in &d.hopf {
        for p in &s.points {
            // Next to the ZH point (0, 0) Liu's omega^2 = a3/Delta_1 is 0/0 to rounding.
            let tolerance = if p.x.abs() < 1e-6 { 1e-5 } else { 1e-9 };
            assert!(
                p.y.abs() < 1e-12 && (p.omega - 1.0).abs() < tolerance,
                "{p:?}"
            );
            assert_eq!(p.kind, HopfKind::Supercritical);
            if p.x.abs() > 1e-9 {
                assert_eq!(s.unstable_roots == 1, p.x > 0.0, "{p:?}");
            }
        }
    }
    // ZH at (0, 0) with omega = 1: a3 = -a (b^2 + 1) = 0 and Delta_2 = 0 there, a2 = 1 + 2ab + b^2 != 0.
    let zh = of_kind(&d, SpecialKind::ZeroHopf);
    assert_eq!(d.points.len(), 1, "{:?}", d.points);
    assert_eq!((zh[0].x, zh[0].y), (0.0, 0.0));
    assert!((zh[0].omegas[0] - 1.0).abs() < 1e-12);
    assert_eq!(zh[0].exact.as_ref().unwrap().polynomial, "a");
}

#[test]
fn the_double_hopf_system_has_two_crossing_hopf_lines() {
    let d = diagram(
        "tests/data/models",
        "double-hopf.toml",
        "a=-1:0.7",
        "b=-0.8:1",
    );
    // a = 0 (omega 1) and b = 0 (omega 2), each split at the crossing (0, 0).
    let mut omegas: Vec<(i64, usize)> = d
        .hopf
        .iter()
        .map(|s| ((s.points[0].omega * 1e6).round() as i64, s.unstable_roots))
        .collect();
    omegas.sort();
    assert_eq!(
        omegas,
        [
            (1_000_000, 0),
            (1_000_000, 2),
            (2_000_000, 0),
            (2_000_000, 2)
        ],
        "{:?}",
        d.hopf
    );
    // HH at (0, 0), the crossing of the lines a = 0 and b = 0, with omega 1 and 2.
    let hh = of_kind(&d, SpecialKind::DoubleHopf);
    assert_eq!(hh.len(), 1, "{:?}", d.points);
    assert_eq!((hh[0].x, hh[0].y), (0.0, 0.0));
    assert!((hh[0].omegas[0] - 1.0).abs() < 1e-12 && (hh[0].omegas[1] - 2.0).abs() < 1e-12);
}

#[test]
fn a_small_closed_hopf_curve_between_grid_lines_is_found_from_its_extremal_points() {
    // x' = m x - y - x r^2, y' = x + m y - y r^2 with m = 1e-6 - (a - 0.3)^2 - (b - 0.3)^2:
    // Delta_1 = -2 m, a Hopf circle of radius 1e-3 about (0.3, 0.3), far inside one cell of
    // the 64-cell grid of the box.
    let model = hopf_model::Model::from_toml(
        "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n[equations]\n\
         x = \"(1e-6 - (a - 0.3)^2 - (b - 0.3)^2)*x - y - x*(x^2 + y^2)\"\n\
         y = \"x + (1e-6 - (a - 0.3)^2 - (b - 0.3)^2)*y - y*(x^2 + y^2)\"\n\
         [equilibrium]\nx = \"0\"\ny = \"0\"\n",
    )
    .unwrap();
    let request = CurveRequest {
        x: "a=0.29:0.61",
        y: "b=0.29:0.61",
        assignments: &[],
        max_terms: f64::INFINITY,
        axis_place: "the box",
        assignment_place: "the values",
    };
    let d = hopf_curves(&model, &request).unwrap();
    assert_eq!(d.hopf.len(), 1, "{:?}", d.hopf);
    for p in &d.hopf[0].points {
        let r = (p.x - 0.3).hypot(p.y - 0.3);
        assert!((r - 1e-3).abs() < 1e-9, "{p:?}");
    }
}

#[test]
fn the_rosenzweig_macarthur_hopf_curve_is_rosenzweigs_closed_form() {
    // Rosenzweig (1971), Science 171: 385: the Hopf point K = (e + m h) / (a h (e - m h)), here
    // with a = h = e = 1, K = (1 + m) / (1 - m); supercritical (Kuznetsov, Elements, Sec. 3.5).
    let d = diagram(
        "examples/models",
        "rosenzweig-macarthur.toml",
        "K=0.5:10",
        "m=0.05:1",
    );
    assert_eq!(d.hopf.len(), 1, "{:?}", d.hopf);
    for p in &d.hopf[0].points {
        assert!(
            (p.x - (1.0 + p.y) / (1.0 - p.y)).abs() < 1e-9 * p.x,
            "{p:?}"
        );
        assert_eq!(p.kind, HopfKind::Supercritical);
    }
    // The factor m that Delta_1 shares with a_2 does not vanish in the box: no note.
    assert!(d.notes.is_empty(), "{:?}", d.notes);
}

#[test]
fn the_lorenz_hopf_curve_is_subcritical_at_sparrows_closed_form() {
    // Lorenz (1963); Sparrow (1982), The Lorenz Equations, Sec. 2.2: the equilibria C+- lose
    // stability at r = sigma (sigma + beta + 3) / (sigma - beta - 1), subcritically.
    let d = diagram("examples/models", "lorenz.toml", "r=1:40", "sigma=1:20");
    assert_eq!(d.hopf.len(), 1, "{:?}", d.hopf);
    let beta = 8.0 / 3.0;
    for p in &d.hopf[0].points {
        let sigma = p.y;
        let r = sigma * (sigma + beta + 3.0) / (sigma - beta - 1.0);
        assert!((p.x - r).abs() < 1e-9 * r, "{p:?}");
        assert_eq!(p.kind, HopfKind::Subcritical);
    }
}

#[test]
fn a_hopf_curve_that_touches_an_edge_of_the_box_is_noted() {
    // The Bautin normal form's Hopf line b1 = 0 is the box's edge b1 = 0.
    let d = diagram(
        "tests/data/models",
        "bautin-normal-form.toml",
        "b1=0:1",
        "b2=-1:1",
    );
    assert!(
        d.notes
            .iter()
            .any(|n| n.contains("runs along the edge b1 = 0")),
        "{:?}",
        d.notes
    );
    // Delta_1 = 2 (b1^2 + b2^2 - 1/4) for x' = -(b1^2 + b2^2 - 1/4) x - y, y' = x - (..) y
    // touches the edge b2 = 1/2 at b1 = 0 (a tangent circle).
    let model = hopf_model::Model::from_toml(
        "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n[equations]\n\
         x = \"(1/4 - a^2 - b^2)*x - y - x*(x^2 + y^2)\"\n\
         y = \"x + (1/4 - a^2 - b^2)*y - y*(x^2 + y^2)\"\n\
         [equilibrium]\nx = \"0\"\ny = \"0\"\n",
    )
    .unwrap();
    let request = CurveRequest {
        x: "a=-1:1",
        y: "b=-1:0.5",
        assignments: &[],
        max_terms: f64::INFINITY,
        axis_place: "the box",
        assignment_place: "the values",
    };
    let d = hopf_curves(&model, &request).unwrap();
    assert!(
        d.notes
            .iter()
            .any(|n| n.contains("touches the edge b = 0.5 of the box at a = 0 without crossing it")),
        "{:?}",
        d.notes
    );
}

#[test]
fn the_two_mode_panel_flutter_curve_ends_at_a_bogdanov_takens_point() {
    // The heated panel of Cao & Yao (2019), Eq. 10 (examples/models/panel-2mode.toml), p2 = 1:
    // the flutter curve p1_cr(R_T) meets the divergence curve a_4 = 0 where a_3 = 0 too, at the
    // root near 33.56 of 25 pi^2 R_T^2 - (170 pi^4 + 10) R_T + 289 pi^6 + 34 pi^2 (found exactly;
    // here the quadratic formula in f64).
    let model = read_model("examples/models", "panel-2mode.toml");
    let set = ["p2=1".to_string()];
    let request = CurveRequest {
        x: "R_T=0:80",
        y: "p1=0:600",
        assignments: &set,
        max_terms: f64::INFINITY,
        axis_place: "the box",
        assignment_place: "the values",
    };
    let d = hopf_curves(&model, &request).unwrap();
    let bt = of_kind(&d, SpecialKind::BogdanovTakens);
    assert_eq!(d.points.len(), 1, "{:?}", d.points);
    let pi = std::f64::consts::PI;
    let (a, b, c) = (
        25.0 * pi * pi,
        -(170.0 * pi.powi(4) + 10.0),
        289.0 * pi.powi(6) + 34.0 * pi * pi,
    );
    let r_t = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    assert!((bt[0].x - r_t).abs() < 1e-9, "{:?} {r_t}", bt[0]);
    assert_eq!(
        bt[0].exact.as_ref().unwrap().polynomial,
        "25*R_T^2*pi^2 - 170*R_T*pi^4 - 10*R_T + 289*pi^6 + 34*pi^2"
    );
    // The flutter segment ends there, omega -> 0.
    let s = &d.hopf[0];
    let end = s
        .points
        .iter()
        .min_by(|p, q| p.omega.total_cmp(&q.omega))
        .unwrap();
    assert!(
        (end.x - bt[0].x).abs() < 1e-6 && end.omega < 1e-3,
        "{end:?}"
    );
}
