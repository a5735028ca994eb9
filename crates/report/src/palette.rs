//! The colours of every SVG, named by what they show: line series, markers and shaded bands of
//! the line plots; the stability ramp of the maps; the regions chart's regions; the curves.

use plotters::style::{RGBAColor, RGBColor, BLACK, WHITE};

/// The figure's background (also the regions chart's cells with no result yet).
pub const BACKGROUND: RGBColor = WHITE;
/// Legend and axis text.
pub const TEXT: RGBColor = BLACK;

/// The lines of a line plot, in order: line `k` takes `SERIES[k % 5]` (the first five colours
/// of the "category10" palette).
pub const SERIES: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];
/// The vertical marker line of a line plot (a critical value).
pub const MARKER: RGBColor = RGBColor(60, 60, 60);
/// A shaded band of a line plot (a window of buckled steps): translucent grey.
pub const SHADE: RGBAColor = RGBAColor(150, 150, 150, 0.35);

/// A stable state: a map cell with no unstable root, the regions chart's stable flat panel.
pub const STABLE: RGBColor = RGBColor(199, 233, 192);
/// Oscillation: a map cell with two unstable roots (a complex pair past a Hopf point), the
/// regions chart's limit cycles.
pub const OSCILLATING: RGBColor = RGBColor(252, 146, 114);
/// The stability ramp of a map: entry `k` for a cell with `k` unstable roots, the last for that
/// many or more; from green (stable) to dark red.
pub const STABILITY_RAMP: [RGBColor; 5] = [
    STABLE,
    RGBColor(253, 208, 162),
    OSCILLATING,
    RGBColor(222, 45, 38),
    RGBColor(165, 15, 21),
];
/// A map cell without an equilibrium.
pub const NO_EQUILIBRIUM: RGBColor = RGBColor(210, 210, 210);
/// A cell whose state is not decided: on a curve or degenerate (a Routh entry is zero) in a map,
/// a failed simulation in the regions chart.
pub const UNDECIDED: RGBColor = RGBColor(90, 90, 90);
/// The regions chart's panel at rest deflected (buckled).
pub const BUCKLED_STATIC: RGBColor = RGBColor(198, 219, 239);
/// The regions chart's motion neither at rest nor periodic.
pub const NON_PERIODIC: RGBColor = RGBColor(117, 107, 177);

/// The Hopf curve (a complex pair of roots crossing the imaginary axis); the blue of
/// `SERIES[0]`.
pub const HOPF_CURVE: RGBColor = RGBColor(31, 119, 180);
/// The fold or branch curve of a map, and the panel's divergence line: a real root crossing
/// zero.
pub const FOLD_CURVE: RGBColor = RGBColor(20, 20, 20);
