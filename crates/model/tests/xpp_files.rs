//! Real published XPPAUT files (`tests/data/xpp/`, sources in its README) read as they are
//! written: each either reads and gives the default command's result (an equilibrium by
//! Newton's method, its stability, the exact analysis of J(x, p)), or is refused naming a
//! construct that changes the vector field.

use hopf_model::{analyse_numeric_equilibrium, Error, Model, ModelFormat, Stability, XppFeature};

/// The collected files and what each must give.
enum Expected {
    /// Reads; Newton's method converges to an equilibrium of this stability.
    Reads(Stability),
    /// Reads, but J(x, p)'s exact analysis passes the term budget (the numeric part stands).
    ReadsNumericOnly(Stability),
    /// Refused, naming this feature.
    Refused(XppFeature),
}

fn files() -> Vec<(&'static str, Expected)> {
    use Expected::*;
    use Stability::*;
    let unstable = |k| Unstable { unstable_roots: k };
    let axis = |m, k| NotHyperbolic {
        on_axis: m,
        unstable_roots: k,
    };
    vec![
        ("xppaut-ode-lorenz.ode", Reads(unstable(2))),
        ("xppaut-ode-rossler.ode", Reads(unstable(2))),
        ("xppaut-tstauto-lo.ode", Reads(Stable)),
        ("xppaut-ode-lo.ode", Reads(Stable)),
        ("xppaut-tstauto-bistable.ode", Reads(unstable(1))),
        ("xppaut-ode-vanderpol.ode", Reads(unstable(2))),
        ("xppaut-ode-vdp.ode", Reads(unstable(2))),
        ("xppaut-ode-fhn3d.ode", Reads(axis(1, 0))),
        ("xppaut-tstauto-she.ode", ReadsNumericOnly(unstable(1))),
        ("xppaut-tstauto-torx.ode", Reads(unstable(1))),
        ("xppaut-help-odes-third.ode", Reads(unstable(2))),
        ("xppaut-ode-henhei.ode", Reads(axis(4, 0))),
        ("xppaut-tstauto-lamom.ode", Reads(unstable(2))),
        ("xppaut-ode-fieldnoy.ode", Reads(unstable(2))),
        ("xppaut-ode-lin.ode", Reads(unstable(1))),
        ("xppaut-ode-fhn.ode", Refused(XppFeature::Time)),
        ("xppaut-ode-osc.ode", Refused(XppFeature::Wiener)),
        (
            "xppaut-ode-delay.ode",
            Refused(XppFeature::Delay("delay".into())),
        ),
        (
            "xppaut-ode-lecar.ode",
            Refused(XppFeature::NotRational("tanh".into())),
        ),
        (
            "xppaut-tstauto-ab.ode",
            Refused(XppFeature::NotRational("exp".into())),
        ),
        (
            "xppaut-tstauto-brper.ode",
            Refused(XppFeature::NotRational("sqrt".into())),
        ),
        ("xppaut-help-odes-tyson.ode", Refused(XppFeature::Global)),
        ("xppaut-ode-minode.ode", Refused(XppFeature::Export)),
        ("helene-todd-if.ode", Refused(XppFeature::Global)),
    ]
}

fn read(file: &str) -> Result<Model, Error> {
    let path = format!("{}/../../tests/data/xpp/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Model::read(&text, ModelFormat::Xpp)
}

#[test]
fn every_collected_file_reads_or_is_refused_for_a_vector_field_feature() {
    let listed: Vec<&str> = files().iter().map(|(f, _)| *f).collect();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/xpp");
    let mut on_disk: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ode"))
        .collect();
    on_disk.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    assert_eq!(on_disk, sorted, "every collected file has an expectation");
    for (file, expected) in files() {
        match (read(file), expected) {
            (Ok(model), Expected::Reads(stability) | Expected::ReadsNumericOnly(stability)) => {
                let found = analyse_numeric_equilibrium(&model, 1e6).unwrap();
                let e = found.equilibrium.unwrap_or_else(|e| panic!("{file}: {e}"));
                assert_eq!(e.stability, stability, "{file}");
                assert_eq!(e.eigenvalues.len(), model.states.len(), "{file}");
                let numeric_only = matches!(
                    files().iter().find(|(f, _)| *f == file),
                    Some((_, Expected::ReadsNumericOnly(_)))
                );
                assert_eq!(found.exact.is_err(), numeric_only, "{file}");
            }
            (Err(Error::XppUnsupported { feature, .. }), Expected::Refused(want)) => {
                assert_eq!(feature, want, "{file}");
            }
            (got, _) => panic!("{file}: unexpected {:?}", got.map(|m| m.states)),
        }
    }
}

#[test]
fn lorenz_and_rossler_equilibria_match_their_closed_forms() {
    // Lorenz (r = 27, s = 10, b = 2.66666 in the file), from init (-7.5, -3.6, 30):
    // x = y = -sqrt(b (r - 1)), z = r - 1.
    let e = analyse_numeric_equilibrium(&read("xppaut-ode-lorenz.ode").unwrap(), 1e6)
        .unwrap()
        .equilibrium
        .unwrap();
    let x = -(2.66666f64 * 26.0).sqrt();
    assert!((e.states[0] - x).abs() < 1e-12 && (e.states[1] - x).abs() < 1e-12);
    assert!((e.states[2] - 26.0).abs() < 1e-12);
    // Rossler (b = 0.2, a = 4), from 0: y the root of b y^2 + a y + b = 0 nearer 0,
    // x = -b y, z = -y.
    let e = analyse_numeric_equilibrium(&read("xppaut-ode-rossler.ode").unwrap(), 1e6)
        .unwrap()
        .equilibrium
        .unwrap();
    let (a, b) = (4.0f64, 0.2f64);
    let y = (-a + (a * a - 4.0 * b * b).sqrt()) / (2.0 * b);
    assert!((e.states[1] - y).abs() < 1e-12);
    assert!((e.states[0] + b * y).abs() < 1e-12 && (e.states[2] + y).abs() < 1e-12);
}

#[test]
fn case_insensitive_names_keep_their_first_spelling() {
    // fhn3d.ode: `i'=0` declares the state spelt `i`; `dv/dt = f(v)-w+I` uses it as `I`.
    let m = read("xppaut-ode-fhn3d.ode").unwrap();
    assert_eq!(m.states, ["v", "i", "w"]);
    assert_eq!(m.parameter_index("EPS", "the test").unwrap(), 1);
    // she.ode: `i P11SS=0.40...` sets the state written `p11ss` in its equation.
    let m = read("xppaut-tstauto-she.ode").unwrap();
    match &m.equilibrium {
        hopf_model::Equilibrium::Numeric(start) => {
            assert_eq!(start[0], 0.4048147756870142)
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_eigenvalues_are_roots_of_the_exact_characteristic_polynomial_at_the_equilibrium() {
    // An independent check of both halves of the default command: the exact a_k of J(x, p),
    // evaluated at the numeric equilibrium and the file's values, vanish (relative to the
    // terms' size, |lambda| taken at least 1) at every eigenvalue that nalgebra found.
    for (file, expected) in files() {
        if !matches!(expected, Expected::Reads(_)) {
            continue;
        }
        let model = read(file).unwrap();
        let found = analyse_numeric_equilibrium(&model, 1e6).unwrap();
        let e = found.equilibrium.unwrap();
        let exact = found.exact.unwrap();
        let names = exact.linearisation.cleared.vars().names().to_vec();
        let values: Vec<(&str, f64)> = names
            .iter()
            .map(|n| {
                let k = model.vars().index_of(n).unwrap();
                let v = if k < model.states.len() {
                    e.states[k]
                } else if n == "pi" {
                    std::f64::consts::PI
                } else {
                    found.parameters[k - model.states.len()]
                };
                (n.as_str(), v)
            })
            .collect();
        let a: Vec<f64> = exact
            .hurwitz
            .coefficients
            .iter()
            .map(|c| c.eval_f64_named(&values).unwrap())
            .collect();
        // The coefficients are those of D J (denominators cleared): its eigenvalues are D times J's.
        let d = exact
            .linearisation
            .denominator
            .eval_f64_named(&values)
            .unwrap();
        for l in e.eigenvalues.iter().map(|l| l * d) {
            let (mut value, mut size) = (nalgebra::Complex::new(0.0, 0.0), 0.0);
            for c in &a {
                value = value * l + *c;
                size = size * l.norm().max(1.0) + c.abs();
            }
            assert!(
                value.norm() <= 1e-9 * size,
                "{file}: p({l}) = {value}, terms {size}"
            );
        }
    }
}
