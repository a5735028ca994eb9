//! Limit cycles of the N-mode panel: the settled amplitude against the normal form near onset
//! (N = 2 and N = 4), the kinds of motion on either side of the flutter point.

use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::lco::{lco_sweep, MotionKind, Onset, DEFAULT_CHUNK_STEPS};
use hopf_panel::{FlutterSolver, Method};

#[test]
fn settled_amplitudes_follow_the_normal_form_near_onset() {
    // The paper's p2 and R_T (Sec. 4.2).
    let (p2, r_t) = (1.25624, 7.0761);
    for modes in [2, 4] {
        let d = PanelDynamics::of_modes(modes).unwrap();
        let flat = FlutterSolver::new(Method::Hurwitz, modes)
            .unwrap()
            .solve(p2, r_t)
            .unwrap();
        let onset = Onset {
            p1_cr: flat.p1_cr,
            form: d.flutter_normal_form(flat.p1_cr, p2, r_t).unwrap(),
        };
        let p1s = [0.98 * flat.p1_cr, 1.005 * flat.p1_cr];
        let points: Vec<_> = lco_sweep(&d, p2, r_t, &p1s, DEFAULT_CHUNK_STEPS, &|| {})
            .unwrap()
            .into_iter()
            .map(Result::unwrap)
            .collect();
        assert_eq!(
            points[0].kind,
            MotionKind::Static,
            "N = {modes}: stable below p1_cr"
        );
        let cycle = &points[1];
        assert_eq!(cycle.kind, MotionKind::Periodic, "N = {modes}");
        let predicted = onset.predicted(p1s[1]).unwrap();
        assert!(
            (cycle.amplitude - predicted).abs() < 0.02 * predicted,
            "N = {modes}: {} vs {predicted}",
            cycle.amplitude
        );
        let period = cycle.period.unwrap();
        let linear = 2.0 * std::f64::consts::PI / flat.omega;
        assert!(
            (period - linear).abs() < 0.01 * linear,
            "{period} vs {linear}"
        );
        // About the flat state: the mean over a chunk (not a whole number of periods) is small.
        assert!(cycle.peak_deflection > 0.0 && cycle.mean_q1.abs() < 0.05 * cycle.amplitude);
    }
}

/// At small damping a transient that dies out slowly closes a section of period 3 or 4 for a
/// while (the settling rule once printed 1.181459 = 4 x 0.2954 here); the settled cycles have
/// period 1. Reference periods: an independent integration of the same equations written afresh
/// (`benches/charts/lco_period.py`: scipy's DOP853 at rtol 1e-12 over tau = 600, the maxima of
/// q1 located as events; the last 200 spacings agree to 1e-9): 0.295401316 at p1 = 200 and
/// 0.258523506 at p1 = 240 (N = 4, p2 = 0.1, R_T = 20). The values of the issue "every printed
/// number right", 0.295396 and 0.258517, are 2e-5 from these. This code agrees to 2e-7; the
/// test allows 1e-6. Reference amplitudes (half the range of q1, its extrema located as events
/// too, the same run; the same to 9 digits over tau = 1200): 0.117853284 and 0.253011472. The
/// rule of `hopf lco` polishes a cycle's range to 1e-8 a chunk; the test allows 1e-6 (the rule
/// without polishing read 0.1178690 at p1 = 200, 1.3e-4 high).
#[test]
fn slowly_settling_cycles_get_their_period_one_and_their_amplitude() {
    let d = PanelDynamics::of_modes(4).unwrap();
    let points = lco_sweep(&d, 0.1, 20.0, &[200.0, 240.0], DEFAULT_CHUNK_STEPS, &|| {}).unwrap();
    let references = [(0.295401316, 0.117853284), (0.258523506, 0.253011472)];
    for (point, (period, amplitude)) in points.into_iter().zip(references) {
        let point = point.unwrap();
        assert!(
            (point.amplitude - amplitude).abs() < 1e-6 * amplitude,
            "p1 = {}: amplitude {} vs {amplitude}",
            point.p1,
            point.amplitude
        );
        assert_eq!(point.kind, MotionKind::Periodic, "p1 = {}", point.p1);
        let found = point.period.unwrap();
        assert!(
            (found - period).abs() < 1e-6 * period,
            "p1 = {}: period {found} vs {period}",
            point.p1
        );
    }
}
