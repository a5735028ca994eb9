//! Parallel solves of a flutter solver over many `(p2, R_T)` points (rayon), and the flutter
//! grid over the product of `p2` and `R_T` values.

use rayon::prelude::*;

use crate::dynamics::PanelDynamics;
use crate::error::Result;
use crate::flutter::{FlutterPoint, FlutterSolver, Method};

/// Solves at every point in parallel, one solver clone per worker; `progress` is called once per
/// finished point. Results are in the order of `points`.
pub fn solve_grid(
    solver: &FlutterSolver,
    points: &[(f64, f64)],
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<FlutterPoint>> {
    points
        .par_iter()
        .map_init(
            || solver.clone(),
            |s, &(p2, r_t)| {
                let r = s.solve(p2, r_t);
                progress();
                r
            },
        )
        .collect()
}

/// One point of a flutter grid: where, and the flutter point or why there is none.
#[derive(Clone, Debug)]
pub struct GridPoint {
    /// The aerodynamic damping.
    pub p2: f64,
    /// The thermal load.
    pub r_t: f64,
    /// The flutter point there.
    pub flutter: Result<FlutterPoint>,
}

/// The flutter points of the `modes`-mode panel by `method` at every `(p2, R_T)` of the
/// product of `p2` and `r_t` (p2 outer), checked by [`crate::check_point_values`] first and
/// solved in parallel; `progress` is called once per point.
///
/// ```
/// use hopf_panel::{grid::flutter_grid, Method};
/// let grid = flutter_grid(Method::Hurwitz, 2, &[0.1], &[0.0, 5.0], &|| {}).unwrap();
/// assert_eq!(grid.len(), 2);
/// assert!(grid.iter().all(|g| g.flutter.is_ok()));
/// ```
pub fn flutter_grid(
    method: Method,
    modes: usize,
    p2: &[f64],
    r_t: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<GridPoint>> {
    crate::check_point_values(Some(modes), p2, r_t)?;
    let solver = FlutterSolver::new(method, modes)?;
    let points: Vec<(f64, f64)> = p2
        .iter()
        .flat_map(|&a| r_t.iter().map(move |&b| (a, b)))
        .collect();
    let solved = solve_grid(&solver, &points, progress);
    Ok(points
        .into_iter()
        .zip(solved)
        .map(|((p2, r_t), flutter)| GridPoint { p2, r_t, flutter })
        .collect())
}

/// Kuznetsov's first Lyapunov coefficient `l1` of the flat panel at each flutter point of
/// `grid` (of the `modes`-mode panel), `None` where there is none: the `l1` of
/// [`crate::point::analyse_point`] for every point at once, in parallel.
///
/// ```
/// use hopf_panel::grid::{flutter_grid, grid_l1};
/// use hopf_panel::Method;
/// let grid = flutter_grid(Method::Hurwitz, 2, &[0.1], &[0.0, 1.0], &|| {}).unwrap();
/// let l1 = grid_l1(2, &grid).unwrap();
/// let point = hopf_panel::point::analyse_point(Method::Hurwitz, 2, 0.1, 1.0).unwrap();
/// let hopf_panel::point::PointOutcome::Flutter(flat) = point.outcome else { panic!() };
/// assert_eq!(l1[1], Some(flat.l1));
/// ```
pub fn grid_l1(modes: usize, grid: &[GridPoint]) -> Result<Vec<Option<f64>>> {
    let dynamics = PanelDynamics::of_modes(modes)?;
    grid.par_iter()
        .map(|g| match &g.flutter {
            Ok(p) => dynamics
                .flutter_normal_form(p.p1_cr, g.p2, g.r_t)
                .map(|f| Some(f.normal_form.l1)),
            Err(_) => Ok(None),
        })
        .collect()
}
