//! The symbolic checks of the paper report: every identity holds with the documented status.

use hopf_panel::TwoModeFlutter;
use hopf_paper::identities::symbolic_checks;
use hopf_paper::Status;
use hopf_poly::Poly;

#[test]
fn every_symbolic_check_has_its_expected_status() {
    let checks = symbolic_checks().unwrap();
    for c in &checks {
        println!("{} {:?} {}", c.id, c.status, c.note);
    }
    let status = |id: &str| {
        checks
            .iter()
            .find(|c| c.id == id)
            .unwrap_or_else(|| panic!("{id}"))
            .status
    };
    for id in ["eq9", "eq22", "eq24", "eq25"] {
        assert_eq!(status(id), Status::Identical, "{id}");
    }
    for id in ["eq25.p1_cr", "eq26", "eq27", "eq28", "eq29", "eq32"] {
        assert_eq!(status(id), Status::Equivalent, "{id}");
    }
    assert_eq!(status("eq26.p1_printed"), Status::Differs);
}

#[test]
fn the_flutter_frequency_is_q_over_two() {
    let f = TwoModeFlutter::derive().unwrap();
    assert_eq!(
        f.omega_squared,
        Poly::parse("17/2*pi^4 - 5/2*pi^2*R_T").unwrap()
    );
    // At R_T = 0, p2 -> 0: p1_cr = 45 pi^4 / 16 (the classic 2-mode value).
    let at_rest = f
        .p1_cr_squared
        .substitute_by("p2", &Poly::parse("0").unwrap())
        .unwrap()
        .substitute_by("R_T", &Poly::parse("0").unwrap())
        .unwrap();
    assert_eq!(at_rest, Poly::parse("(45/16)^2*pi^8").unwrap());
}

/// The reduction is not vacuous: a wrong normalisation of W is caught.
#[test]
fn a_perturbed_eigenvector_normalisation_is_rejected() {
    use hopf_derive::vanishes;
    use hopf_paper::eigenvectors::hopf_rules;
    use hopf_paper::{read, transcription as paper};
    use hopf_poly::RationalFunction;

    let flutter = TwoModeFlutter::derive().unwrap();
    let rules = hopf_rules(&flutter, &flutter.coefficients[0]);
    let dot = |u: &'static str| {
        let defs: &'static [(&'static str, &'static str)] =
            Box::leak(vec![("Q", "17*pi^4 - 5*pi^2*R_T"), ("u", u)].into_boxed_slice());
        let mut wv = RationalFunction::parse("-1").unwrap();
        for (w, v) in paper::EQ28_W.iter().zip(paper::EQ29_V.iter()) {
            let w = read(&paper::Formula {
                text: w.text,
                definitions: defs,
            })
            .unwrap();
            wv = wv.add(&w.mul(&read(v).unwrap()).unwrap()).unwrap();
        }
        vanishes(&wv, &rules).unwrap()
    };
    assert!(dot("8*p1 / (3*p2*(Q - 6*w^2) + 6*I*w*(Q - 2*w^2 + p2^2))"));
    assert!(!dot("7*p1 / (3*p2*(Q - 6*w^2) + 6*I*w*(Q - 2*w^2 + p2^2))"));
    assert!(!dot("8*p1 / (3*p2*(Q - 6*w^2) + 6*I*w*(Q - 3*w^2 + p2^2))"));
}
