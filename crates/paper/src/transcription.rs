//! The paper's equations and numbers, typed from the text of Cao & Yao (2019) as a reader would,
//! independently of the code that derives them. `pi` is a symbol, `I` the imaginary unit, `w` is
//! omega. Shorthands the paper defines (Q, S, S1, ...) are listed with each formula.

/// A formula with the shorthands it uses (each may use earlier ones).
#[derive(Clone, Copy, Debug)]
pub struct Formula {
    /// The formula.
    pub text: &'static str,
    /// `(name, text)` definitions substituted into it.
    pub definitions: &'static [(&'static str, &'static str)],
}

const Q: (&str, &str) = ("Q", "17*pi^4 - 5*pi^2*R_T");

/// Eq. 9: stiffness matrix multiplying `(q1, q2)`.
pub const EQ9_STIFFNESS: &str = "
    pi^4 - R_T*pi^2,   -8/3*p1
    8/3*p1,            16*pi^4 - 4*R_T*pi^2
";

/// Eq. 9: damping matrix multiplying `(q1', q2')`.
pub const EQ9_DAMPING: &str = "
    p2, 0
    0,  p2
";

/// Eq. 9: the cubic forces `F1`, `F2`.
pub const EQ9_FORCES: [&str; 2] = [
    "3*pi^4*q1^3 + 12*pi^4*q1*q2^2",
    "12*pi^4*q1^2*q2 + 48*pi^4*q2^3",
];

/// Eq. 22 (= Eq. 10 without F): the Jacobian at the flat equilibrium.
pub const EQ22: &str = "
    0,                   0,                        1,   0
    0,                   0,                        0,   1
    -(pi^4 - R_T*pi^2),  8/3*p1,                   -p2, 0
    -8/3*p1,             -(16*pi^4 - 4*R_T*pi^2),  0,   -p2
";

/// Eq. 24: `a0 .. a4`.
pub const EQ24: [&str; 5] = [
    "1",
    "2*p2",
    "17*pi^4 - 5*pi^2*R_T + p2^2",
    "(17*pi^4 - 5*pi^2*R_T)*p2",
    "16*pi^8 - 20*pi^6*R_T + 4*pi^4*R_T^2 + 64/9*p1^2",
];

/// Eq. 25: `Delta_1 .. Delta_3`.
pub const EQ25: [&str; 3] = [
    "2*p2",
    "p2*(17*pi^4 - 5*pi^2*R_T) + 2*p2^3",
    "p2^2*(225*pi^8 - 90*pi^6*R_T + 9*pi^4*R_T^2 + 34*pi^4*p2^2 - 10*pi^2*R_T*p2^2 - 256/9*p1^2)",
];

/// Eq. 26: `U_cr^2 = FIRST + SQRT_COEFFICIENT * sqrt(N)`; `rho` is the panel's density,
/// `rho_inf` the air's, `M` the Mach number.
pub const EQ26_FIRST: &str = "9/256 * D/(rho*h*L^2) * (17*pi^4 - 5*pi^2*R_T)";
/// Eq. 26: the factor in front of `sqrt(N)`.
pub const EQ26_SQRT_COEFFICIENT: &str = "9/256 * pi^2*D*M/(rho_inf*L^3)";
/// Eq. 26: `N`.
pub const EQ26_N: &str =
    "rho_inf^2*L^2/((rho*h)^2*M^2) * (17*pi^2 - 5*R_T)^2 + (80*pi^2 - 16*R_T)^2";
/// After Eq. 26: `p1_cr = L^3 rho_inf / M * U_cr^2`, as printed.
pub const EQ26_P1_AS_PRINTED: &str = "L^3*rho_inf/M * U^2";
/// Eq. 5: `p1 = L^3 rho_inf U^2 / (D sqrt(M^2 - 1))`, with `beta = sqrt(M^2 - 1)`.
pub const EQ5_P1: &str = "L^3*rho_inf*U^2/(D*beta)";
/// Eq. 5: `p2 = L^2 rho_inf U (M^2 - 2) / (sqrt(rho h D) (M^2 - 1)^(3/2))`; `s = sqrt(rho h D)`,
/// `g = (M^2 - 2)/(M^2 - 1)^(3/2)`.
pub const EQ5_P2: &str = "L^2*rho_inf*U*g/s";

/// Eq. 27: `omega^2 = Delta_1/Delta_2 * a4`, as printed.
pub const EQ27: Formula = Formula {
    text: "2*(16*pi^8 - 20*pi^6*R_T + 4*pi^4*R_T^2 + 64/9*p1^2) / (17*pi^4 - 5*pi^2*R_T + 2*p2^2)",
    definitions: &[],
};

/// Eq. 28: the left eigenvector `W = u (x1, x2, x3, x4)`.
pub const EQ28_W: [Formula; 4] = [
    Formula {
        text: "u * 3/(8*p1) * ((16*pi^4 - 4*R_T*pi^2)*(p2 + I*w) + I*w*(p2 + I*w)^2)",
        definitions: EQ28_U,
    },
    Formula {
        text: "u * (p2 + I*w)",
        definitions: EQ28_U,
    },
    Formula {
        text: "u * 3/(8*p1) * ((16*pi^4 - 4*R_T*pi^2) + I*w*(p2 + I*w))",
        definitions: EQ28_U,
    },
    Formula {
        text: "u",
        definitions: EQ28_U,
    },
];

/// Eq. 28: `u`.
pub const EQ28_U: &[(&str, &str)] = &[
    Q,
    ("u", "8*p1 / (3*p2*(Q - 6*w^2) + 6*I*w*(Q - 2*w^2 + p2^2))"),
];

/// Eq. 29: the right eigenvector `V`.
pub const EQ29_V: [Formula; 4] = [
    Formula {
        text: "1",
        definitions: &[],
    },
    Formula {
        text: "3/(8*p1) * ((pi^4 - R_T*pi^2) - (w^2 - I*w*p2))",
        definitions: &[],
    },
    Formula {
        text: "I*w",
        definitions: &[],
    },
    Formula {
        text: "3/(8*p1) * (I*w*(pi^4 - R_T*pi^2) - (I*w^3 + w^2*p2))",
        definitions: &[],
    },
];

/// The matrix `B = dA/dp1` printed after Eq. 29.
pub const EQ29_B: &str = "
    0,    0,   0, 0
    0,    0,   0, 0
    0,    8/3, 0, 0
    -8/3, 0,   0, 0
";

/// Eq. 32: `alpha'(p1_cr) = Re(W B V)`.
pub const EQ32: Formula = Formula {
    text: "(a_tilde + b_tilde) / (9*p1*(p2^2*S^2 + 4*w^2*(Q - 2*w^2 + p2^2)^2))",
    definitions: &[
        ("a_tilde", "18*(Q - 2*w^2 + p2^2)*w^2*(Q*p2 - 2*w^2*p2)"),
        (
            "b_tilde",
            "p2*S*(9*(S1 - Q*w^2 + w^4 - p2^2*w^2) - 64*p1^2)",
        ),
        ("S", "Q - 6*w^2"),
        ("S1", "(16*pi^4 - 4*R_T*pi^2)*(pi^4 - R_T*pi^2)"),
        Q,
    ],
};

/// Table 1 and the text of Sec. 4.2: the aluminium panel and the flow.
pub mod example {
    /// Young's modulus E, Pa.
    pub const YOUNGS_MODULUS: f64 = 78.55e9;
    /// Poisson's ratio mu.
    pub const POISSON_RATIO: f64 = 0.3;
    /// Panel density rho, kg/m^3.
    pub const DENSITY: f64 = 2710.0;
    /// Thermal expansion alpha, 1/K.
    pub const THERMAL_EXPANSION: f64 = 22.68e-6;
    /// Length L, m.
    pub const LENGTH: f64 = 0.5;
    /// Thickness h, m.
    pub const THICKNESS: f64 = 0.002;
    /// Speed of sound at 11 km, m/s.
    pub const SPEED_OF_SOUND: f64 = 295.065;
    /// Mach number.
    pub const MACH: f64 = 5.0;
    /// Altitude, m.
    pub const ALTITUDE: f64 = 11000.0;

    /// The printed results, as printed (the digits matter).
    pub const PRINTED: [(&str, &str); 12] = [
        ("sec42.D", "57.546"),
        ("eq24.a1", "2.51248"),
        ("eq24.a2", "1308.34"),
        ("eq24.a3", "1641.61"),
        ("eq24.a4", "427937.36"),
        ("eq25.Delta1", "2.51248"),
        ("eq25.Delta2", "1645.57"),
        ("eq26.U_cr", "1219.0157"),
        ("eq27.omega", "25.5613"),
        ("eq32.alpha_prime", "1.01735"),
        ("sec42.p1_cr", "234.99"),
        ("eq24.a0", "1"),
    ];

    /// Table 2: `p1` and the printed eigenvalues `[re, im]` (conjugates implied).
    pub const TABLE2: [(&str, f64, [[&str; 2]; 2]); 3] = [
        (
            "table2.p1_200",
            200.0,
            [["-0.579477", "31.3121"], ["-0.579477", "18.0455"]],
        ),
        (
            "table2.p1_234.99",
            234.99,
            [["-1.25624", "25.5613"], ["0", "25.5613"]],
        ),
        (
            "table2.p1_260",
            260.0,
            [["-6.36051", "26.1808"], ["5.0391", "26.1808"]],
        ),
    ];

    /// The printed value of `id`.
    pub fn printed(id: &str) -> Option<&'static str> {
        PRINTED.iter().find(|(k, _)| *k == id).map(|(_, v)| *v)
    }
}
