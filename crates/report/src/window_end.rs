//! Where the N-mode panel's stable window closes ([`hopf_panel::window_end`]): its
//! Bogdanov-Takens points with their exact descriptions and certain bounds, as text or JSON.

use hopf_eval::format_number;
use hopf_panel::window_end::{BogdanovTakensPoint, ScaledRoot};
use serde::Serialize;

use crate::to_json_text;

/// The box and damping a window-end report is for.
#[derive(Clone, Copy, Debug)]
pub struct WindowBox {
    /// N.
    pub modes: usize,
    /// The damping at which the other roots are checked.
    pub p2: f64,
    /// The `R_T` range.
    pub r_t: [f64; 2],
    /// The `p1` range.
    pub p1: [f64; 2],
}

/// A coordinate's exact description in JSON.
#[derive(Serialize)]
pub struct ScaledRootJson {
    /// The value (`f64`).
    pub value: f64,
    /// Certain bounds, decimals.
    pub bounds: [String; 2],
    /// The square-free polynomial in `r = R_T/pi^2` (or `s = p1/pi^4`) whose root gives it.
    pub polynomial: String,
    /// The isolating interval of that root, exact rationals.
    pub interval: [String; 2],
}

/// One BT point in JSON.
#[derive(Serialize)]
pub struct WindowPointJson {
    /// `BT`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// `R_T`.
    #[serde(rename = "R_T")]
    pub r_t: ScaledRootJson,
    /// `p1`.
    pub p1: ScaledRootJson,
    /// Whether the other `2N - 2` roots are stable at `p2` (the window closes here).
    pub closes_window: bool,
    /// The largest real part of the other `2N - 2` eigenvalues at `p2`.
    pub others_abscissa: f64,
}

/// The JSON document of a window-end report.
#[derive(Serialize)]
pub struct WindowEndJson {
    /// N.
    pub modes: usize,
    /// The damping of the eigenvalue check.
    pub p2: f64,
    /// The BT points in the box, increasing in `R_T`.
    pub points: Vec<WindowPointJson>,
}

fn scaled_json(root: &ScaledRoot) -> ScaledRootJson {
    ScaledRootJson {
        value: root.value,
        bounds: [root.lower.clone(), root.upper.clone()],
        polynomial: root.polynomial.clone(),
        interval: [root.interval.0.clone(), root.interval.1.clone()],
    }
}

/// The points as JSON.
pub fn window_end_json(points: &[BogdanovTakensPoint], window: &WindowBox) -> String {
    to_json_text(&WindowEndJson {
        modes: window.modes,
        p2: window.p2,
        points: points
            .iter()
            .map(|p| WindowPointJson {
                kind: "BT",
                r_t: scaled_json(&p.r_t),
                p1: scaled_json(&p.p1),
                closes_window: p.closes_window(),
                others_abscissa: p.others_abscissa,
            })
            .collect(),
    })
}

/// The points in words; `why` says why no curve is traced (the front end's sentence).
pub fn window_end_text(points: &[BogdanovTakensPoint], window: &WindowBox, why: &str) -> String {
    let n = window.modes;
    let mut out = format!(
        "heated panel, {n} modes: Bogdanov-Takens points det K = e_{} = 0 (free of p2) for R_T in [{}, {}], p1 in [{}, {}]\n",
        n - 1,
        format_number(window.r_t[0]),
        format_number(window.r_t[1]),
        format_number(window.p1[0]),
        format_number(window.p1[1]),
    );
    out += &format!("{} Bogdanov-Takens point(s)\n", points.len());
    for p in points {
        out += &format!(
            "  BT at ({}, {}): R_T in [{}, {}], p1 in [{}, {}]; ",
            format_number(p.r_t.value),
            format_number(p.p1.value),
            p.r_t.lower,
            p.r_t.upper,
            p.p1.lower,
            p.p1.upper
        );
        let others = format!(
            "the other {} roots at p2 = {} have real parts up to {}",
            2 * n - 2,
            format_number(window.p2),
            format_number(p.others_abscissa)
        );
        if p.closes_window() {
            out += &format!("{others}: the stable window closes here\n");
        } else {
            out += &format!("{others}: not an end of the stable window\n");
        }
        for (name, power, root) in [("R_T", 2, &p.r_t), ("p1", 4, &p.p1)] {
            let var = if power == 2 { "r" } else { "s" };
            out += &format!(
                "    {name} = pi^{power} {var}, {var} the root of {} in [{}, {}]\n",
                root.polynomial, root.interval.0, root.interval.1
            );
        }
    }
    out += &format!("note: {why}\n");
    out
}
