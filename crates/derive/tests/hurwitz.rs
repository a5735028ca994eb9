//! Characteristic polynomials and Hurwitz minors against textbook formulas, and the paper's
//! Eq. 22 -> Eq. 24, 25 (transcribed here, independently of the model code).

use hopf_derive::{
    analyse, characteristic_coefficients, hopf_conditions, hurwitz_minors, Error, PanelModel,
    Relation,
};
use hopf_poly::{Poly, PolyMatrix, VarMap};

fn p(text: &str) -> Poly {
    Poly::parse(text).unwrap()
}

fn matrix(text: &str) -> PolyMatrix {
    PolyMatrix::parse_text(text, &[]).unwrap()
}

/// The companion matrix of `lambda^n + c1 lambda^(n-1) + ... + cn` with symbolic `c_k`.
fn companion(n: usize) -> PolyMatrix {
    let names: Vec<String> = (1..=n).map(|k| format!("c{k}")).collect();
    let vars = VarMap::new(&names);
    let zero = Poly::zero_in(&vars);
    PolyMatrix::from_fn(n, &vars, |r, c| {
        if r + 1 < n {
            if c == r + 1 {
                zero.integer(1)
            } else {
                zero.clone()
            }
        } else {
            -Poly::var_in(&vars, n - 1 - c)
        }
    })
}

#[test]
fn companion_matrix_has_its_coefficients_and_textbook_minors() {
    for n in 2..=5 {
        let a = characteristic_coefficients(&companion(n)).unwrap();
        assert_eq!(a[0], p("1"));
        for (k, ak) in a.iter().enumerate().skip(1) {
            assert_eq!(ak, &p(&format!("c{k}")), "n = {n}, a{k}");
        }
    }
    let a = characteristic_coefficients(&companion(4)).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    assert_eq!(d[0], p("c1"));
    assert_eq!(d[1], p("c1*c2 - c3"));
    assert_eq!(d[2], p("c1*c2*c3 - c1^2*c4 - c3^2"));
    assert_eq!(d[3], p("c4*(c1*c2*c3 - c1^2*c4 - c3^2)"));
}

/// Orlando: for a monic polynomial with roots r_i, Delta_{n-1} = (-1)^(n(n-1)/2) prod (r_i + r_j).
#[test]
fn triangular_matrix_with_known_eigenvalues_obeys_orlando() {
    for n in 2..=5 {
        let roots: Vec<String> = (1..=n).map(|i| format!("r{i}")).collect();
        let rows: Vec<String> = (0..n)
            .map(|r| {
                (0..n)
                    .map(|c| match r.cmp(&c) {
                        std::cmp::Ordering::Equal => roots[r].clone(),
                        std::cmp::Ordering::Less => format!("{}", r + 2 * c + 1),
                        std::cmp::Ordering::Greater => "0".into(),
                    })
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        let a = characteristic_coefficients(&matrix(&rows.join("\n"))).unwrap();
        let minors = hurwitz_minors(&a).unwrap();
        let mut product = p("1");
        for i in 0..n {
            for j in i + 1..n {
                product = &product * &p(&format!("{} + {}", roots[i], roots[j]));
            }
        }
        if (n * (n - 1) / 2) % 2 == 1 {
            product = -product;
        }
        assert_eq!(minors[n - 2], product, "n = {n}");
        // And Delta_n = a_n Delta_{n-1}.
        assert_eq!(minors[n - 1], &a[n] * &minors[n - 2]);
    }
}

#[test]
fn theorem_two_lists_the_right_conditions() {
    let a = characteristic_coefficients(&companion(6)).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    let labels: Vec<(String, Relation)> = hopf_conditions(&a, &d)
        .into_iter()
        .map(|c| (c.label, c.relation))
        .collect();
    let expected: Vec<(String, Relation)> = ["a1", "a2", "a3", "a4", "a5", "a6"]
        .iter()
        .map(|l| (l.to_string(), Relation::Positive))
        .chain([
            ("Delta_5".to_string(), Relation::Zero),
            ("Delta_3".to_string(), Relation::Positive),
            ("Delta_1".to_string(), Relation::Positive),
        ])
        .collect();
    assert_eq!(labels, expected);
}

#[test]
fn lambda_is_reserved() {
    let a = matrix("lambda, 1\n0, 2");
    assert_eq!(
        characteristic_coefficients(&a),
        Err(Error::ReservedVariable("lambda".into()))
    );
}

const EQ22: &str = "
0, 0, 1, 0
0, 0, 0, 1
-(pi^4 - R_T*pi^2), 8/3*p1, -p2, 0
-8/3*p1, -(16*pi^4 - 4*R_T*pi^2), 0, -p2
";

#[test]
fn eq22_gives_the_papers_eq24_and_eq25() {
    let analysis = analyse(&matrix(EQ22)).unwrap();
    let a = &analysis.coefficients;
    // Eq. 24 as printed.
    assert_eq!(a[0], p("1"));
    assert_eq!(a[1], p("2*p2"));
    assert_eq!(a[2], p("17*pi^4 - 5*pi^2*R_T + p2^2"));
    assert_eq!(a[3], p("(17*pi^4 - 5*pi^2*R_T)*p2"));
    assert_eq!(a[4], p("16*pi^8 - 20*pi^6*R_T + 4*pi^4*R_T^2 + 64/9*p1^2"));
    // Eq. 25 as printed.
    let d = &analysis.minors;
    assert_eq!(d[0], p("2*p2"));
    assert_eq!(d[1], p("p2*(17*pi^4 - 5*pi^2*R_T) + 2*p2^3"));
    assert_eq!(
        d[2],
        p("p2^2*(225*pi^8 - 90*pi^6*R_T + 9*pi^4*R_T^2 + 34*pi^4*p2^2 - 10*pi^2*R_T*p2^2 - 256/9*p1^2)")
    );
    // Theorem 3 for n = 4: omega^2 = Delta_1 / Delta_2 * a4.
    let w = analysis.omega_squared.unwrap();
    assert_eq!(w.numerator(), &(&d[0] * &a[4]));
    assert_eq!(w.denominator(), &d[1]);
}

#[test]
fn two_mode_model_is_the_papers_eq22() {
    let model = PanelModel::new(2).unwrap();
    assert_eq!(model.jacobian(), matrix(EQ22));
    // Eq. 9's cubic terms.
    let f = model.cubic_forces();
    assert_eq!(f[0], p("3*pi^4*q1^3 + 12*pi^4*q1*q2^2"));
    assert_eq!(f[1], p("12*pi^4*q1^2*q2 + 48*pi^4*q2^3"));
}

#[test]
fn n_mode_model_follows_the_design_conventions() {
    let model = PanelModel::new(5).unwrap();
    let k = model.stiffness();
    for i in 1..=5i64 {
        for j in 1..=5i64 {
            let expected = if i == j {
                p(&format!("{}*pi^4 - R_T*{}*pi^2", i.pow(4), i * i))
            } else {
                let odd = (i + j) % 2 == 1;
                let c = if odd { 4 * i * j } else { 0 };
                // The aerodynamic term enters K with the sign of the weak form: +p1 * int(phi_j' phi_i).
                p(&format!("{c}/({})*p1", i * i - j * j))
            };
            assert_eq!(
                k.get(i as usize - 1, j as usize - 1),
                &expected,
                "K[{i}][{j}]"
            );
        }
    }
    assert!(PanelModel::new(0).is_err());
}
