//! Every branch of a plane curve `g(u, v) = 0` in the unit square, by pseudo-arclength
//! continuation on `g` and its gradient: branches are seeded where `g` changes sign along the
//! lines of a grid (the square's edges among them) and at given points on the curve (its exact
//! extremal and singular points, so that an oval between grid lines is found too); a seed on a
//! branch already traced is skipped, and each branch runs both ways from its seed until it
//! leaves the square or closes on itself.

/// The value and gradient of the curve's function at a point, `None` where it is not finite.
pub(crate) type Value = Option<(f64, [f64; 2])>;

/// One traced branch: its points in order along the curve, and whether it closes on itself
/// (then the last point is the first again).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Branch {
    /// The points, in the unit square.
    pub points: Vec<[f64; 2]>,
    /// Whether the branch is a closed curve.
    pub closed: bool,
}

/// The most steps of one direction of one branch.
const MAX_STEPS: usize = 20_000;

/// The smallest step before a branch is given up (a cusp or an isolated point).
const MIN_STEP: f64 = 1e-9;

/// Newton's corrector: the most iterations and the step at which it has converged.
const CORRECTOR_STEPS: usize = 12;
const CORRECTOR_TOLERANCE: f64 = 1e-13;

/// The tracer of one curve on a `cells x cells` grid of the unit square.
pub(crate) struct Tracer<'a> {
    g: &'a mut dyn FnMut([f64; 2]) -> Value,
    cells: usize,
    max_step: f64,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

fn inside(z: [f64; 2]) -> bool {
    (0.0..=1.0).contains(&z[0]) && (0.0..=1.0).contains(&z[1])
}

/// The distance from `z` to the segment `a b`.
fn segment_distance(z: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let ab = sub(b, a);
    let length2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if length2 > 0.0 {
        (((z[0] - a[0]) * ab[0] + (z[1] - a[1]) * ab[1]) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm(sub(z, [a[0] + t * ab[0], a[1] + t * ab[1]]))
}

impl<'a> Tracer<'a> {
    /// A tracer of `g` (value and gradient in the unit square) seeded on a `cells` grid.
    pub(crate) fn new(g: &'a mut dyn FnMut([f64; 2]) -> Value, cells: usize) -> Tracer<'a> {
        Tracer {
            g,
            cells,
            max_step: 0.5 / cells as f64,
        }
    }

    /// The point of the curve nearest `z` along the gradient (Newton's method), where it
    /// converges.
    pub(crate) fn project(&mut self, z: [f64; 2]) -> Option<[f64; 2]> {
        self.correct(z, None)
    }

    fn value(&mut self, z: [f64; 2]) -> Option<f64> {
        (self.g)(z).map(|(v, _)| v)
    }

    /// Every branch: from the sign changes on the grid lines, then from `extra` seeds.
    pub(crate) fn branches(&mut self, extra: &[[f64; 2]]) -> Vec<Branch> {
        let mut seeds = self.grid_seeds();
        seeds.extend_from_slice(extra);
        let mut out: Vec<Branch> = Vec::new();
        let near = 0.25 / self.cells as f64;
        for seed in seeds {
            let on_one = out.iter().any(|b| {
                b.points
                    .windows(2)
                    .any(|w| segment_distance(seed, w[0], w[1]) < near)
            });
            if on_one {
                continue;
            }
            if let Some(branch) = self.branch_from(seed) {
                out.push(branch);
            }
        }
        out
    }

    /// The points where `g` changes sign along each grid line, each found by bisection.
    fn grid_seeds(&mut self) -> Vec<[f64; 2]> {
        let n = self.cells;
        let at = |i: usize| i as f64 / n as f64;
        let mut values = vec![vec![None; n + 1]; n + 1];
        for (i, column) in values.iter_mut().enumerate() {
            for (j, v) in column.iter_mut().enumerate() {
                *v = self.value([at(i), at(j)]);
            }
        }
        let mut seeds = Vec::new();
        for i in 0..=n {
            for j in 0..n {
                // Along v at u = i/n, and along u at v = i/n.
                for (a, b) in [
                    ([at(i), at(j)], [at(i), at(j + 1)]),
                    ([at(j), at(i)], [at(j + 1), at(i)]),
                ] {
                    let index = |z: [f64; 2]| {
                        values[(z[0] * n as f64).round() as usize]
                            [(z[1] * n as f64).round() as usize]
                    };
                    if let (Some(ga), Some(gb)) = (index(a), index(b)) {
                        if ga == 0.0 {
                            seeds.push(a);
                        } else if ga * gb < 0.0 {
                            if let Some(z) = self.bisect(a, b, ga) {
                                seeds.push(z);
                            }
                        }
                    }
                }
            }
        }
        seeds
    }

    /// The sign change of `g` on the segment `a b` (`g(a) = ga`), by bisection to rounding.
    fn bisect(&mut self, mut a: [f64; 2], mut b: [f64; 2], ga: f64) -> Option<[f64; 2]> {
        for _ in 0..64 {
            let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            if mid == a || mid == b {
                break;
            }
            let gm = self.value(mid)?;
            if gm == 0.0 {
                return Some(mid);
            }
            if (gm < 0.0) == (ga < 0.0) {
                a = mid;
            } else {
                b = mid;
            }
        }
        Some([0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])])
    }

    /// The unit tangent at `z`, or `None` where the gradient vanishes or is not finite.
    fn tangent(&mut self, z: [f64; 2]) -> Option<[f64; 2]> {
        let (_, d) = (self.g)(z)?;
        let length = norm(d);
        (length > 0.0 && length.is_finite()).then(|| [-d[1] / length, d[0] / length])
    }

    /// The branch through `seed`: forward until it leaves the square or closes, then backward.
    fn branch_from(&mut self, seed: [f64; 2]) -> Option<Branch> {
        let start = self.correct(seed, None)?;
        let t = self.tangent(start)?;
        let (forward, closed) = self.run(start, t);
        if closed {
            return Some(Branch {
                points: forward,
                closed,
            });
        }
        let (backward, _) = self.run(start, [-t[0], -t[1]]);
        let mut points: Vec<[f64; 2]> = backward.into_iter().rev().collect();
        points.extend_from_slice(&forward[1..]);
        (points.len() >= 2).then_some(Branch {
            points,
            closed: false,
        })
    }

    /// Newton's corrector from `z`: on `g = 0`, and on the line through `z` normal to the
    /// direction `along` (pseudo-arclength) where given, else along the gradient.
    fn correct(&mut self, mut z: [f64; 2], along: Option<[f64; 2]>) -> Option<[f64; 2]> {
        let anchor = z;
        for _ in 0..CORRECTOR_STEPS {
            let (v, d) = (self.g)(z)?;
            let t = along.unwrap_or([-d[1], d[0]]);
            // [d; t] dz = [-v; -t.(z - anchor)]
            let det = d[0] * t[1] - d[1] * t[0];
            if det == 0.0 || !det.is_finite() {
                return None;
            }
            let r = -(t[0] * (z[0] - anchor[0]) + t[1] * (z[1] - anchor[1]));
            let dz = [(-v * t[1] - d[1] * r) / det, (d[0] * r + v * t[0]) / det];
            z = [z[0] + dz[0], z[1] + dz[1]];
            if !(z[0].is_finite() && z[1].is_finite()) {
                return None;
            }
            if norm(dz) <= CORRECTOR_TOLERANCE {
                return Some(z);
            }
        }
        let (v, d) = (self.g)(z)?;
        (v.abs() <= 1e-9 * norm(d)).then_some(z)
    }

    /// One direction of a branch from `start` with tangent `t`: the points, and whether the
    /// branch closed on itself.
    fn run(&mut self, start: [f64; 2], mut t: [f64; 2]) -> (Vec<[f64; 2]>, bool) {
        let mut points = vec![start];
        let mut z = start;
        let mut h = self.max_step / 4.0;
        let mut travelled = 0.0;
        for _ in 0..MAX_STEPS {
            let predicted = [z[0] + h * t[0], z[1] + h * t[1]];
            let next = self.correct(predicted, Some(t));
            let tangent = next.and_then(|n| self.tangent(n).map(|nt| (n, nt)));
            let Some((next, mut nt)) = tangent else {
                h /= 2.0;
                if h < MIN_STEP {
                    break;
                }
                continue;
            };
            if nt[0] * t[0] + nt[1] * t[1] < 0.0 {
                nt = [-nt[0], -nt[1]];
            }
            let turn = nt[0] * t[0] + nt[1] * t[1];
            let step = norm(sub(next, z));
            if turn < 0.95 || step > 2.0 * h {
                h /= 2.0;
                if h < MIN_STEP {
                    break;
                }
                continue;
            }
            if !inside(next) {
                if let Some(edge) = self.edge_crossing(z, next) {
                    points.push(edge);
                }
                return (points, false);
            }
            travelled += step;
            if travelled > 4.0 * h && norm(sub(next, start)) < 1.5 * h.max(step) {
                points.push(start);
                return (points, true);
            }
            points.push(next);
            z = next;
            t = nt;
            if turn > 0.995 {
                h = (1.5 * h).min(self.max_step);
            }
        }
        (points, false)
    }

    /// Where the branch from `z` (inside) to `outside` crosses the square's edge: on the edge
    /// it leaves by, the sign change of `g` nearest the crossing of the chord.
    fn edge_crossing(&mut self, z: [f64; 2], outside: [f64; 2]) -> Option<[f64; 2]> {
        let mut t_exit: f64 = 1.0;
        let mut axis = 0;
        for k in 0..2 {
            let d = outside[k] - z[k];
            let bound = if outside[k] > 1.0 {
                1.0
            } else if outside[k] < 0.0 {
                0.0
            } else {
                continue;
            };
            let t = (bound - z[k]) / d;
            if t < t_exit {
                t_exit = t;
                axis = k;
            }
        }
        let mut crossing = [
            z[0] + t_exit * (outside[0] - z[0]),
            z[1] + t_exit * (outside[1] - z[1]),
        ];
        crossing[axis] = crossing[axis].round();
        // Newton along the edge in the other coordinate.
        let other = 1 - axis;
        for _ in 0..CORRECTOR_STEPS {
            let (v, d) = (self.g)(crossing)?;
            if d[other] == 0.0 {
                break;
            }
            let step = v / d[other];
            crossing[other] = (crossing[other] - step).clamp(0.0, 1.0);
            if step.abs() <= CORRECTOR_TOLERANCE {
                break;
            }
        }
        Some(crossing)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(z: [f64; 2]) -> Value {
        let (u, v) = (z[0] - 0.5, z[1] - 0.5);
        Some((u * u + v * v - 0.01, [2.0 * u, 2.0 * v]))
    }

    #[test]
    fn a_small_circle_between_grid_lines_is_found_from_an_extra_seed_once() {
        // Radius 0.1 about the centre; a grid of 4 cells has lines at 0.25, 0.5, 0.75: the line
        // u = 0.5 crosses it, so the grid alone finds it; the extra seed is then a duplicate.
        let mut g = circle;
        let branches = Tracer::new(&mut g, 4).branches(&[[0.6, 0.5]]);
        assert_eq!(branches.len(), 1, "{branches:?}");
        assert!(branches[0].closed);
        for z in &branches[0].points {
            assert!((norm(sub(*z, [0.5, 0.5])) - 0.1).abs() < 1e-10);
        }
        // A grid of 2 cells misses it (lines 0, 0.5, 1 ... crosses at u = 0.5): a grid of 3
        // (lines at 1/3, 2/3) misses it, and the extra seed finds it.
        let mut g = circle;
        assert!(Tracer::new(&mut g, 3).branches(&[]).is_empty());
        let mut g = circle;
        let found = Tracer::new(&mut g, 3).branches(&[[0.6, 0.5]]);
        assert_eq!(found.len(), 1);
        assert!(found[0].closed);
    }

    #[test]
    fn a_line_across_the_square_ends_on_both_edges() {
        // u + 2 v = 1: from (1, 0) to (0, 1/2).
        let mut g = |z: [f64; 2]| Some((z[0] + 2.0 * z[1] - 1.0, [1.0, 2.0]));
        let branches = Tracer::new(&mut g, 8).branches(&[]);
        assert_eq!(branches.len(), 1, "{branches:?}");
        let b = &branches[0];
        assert!(!b.closed);
        let ends = [b.points[0], b.points[b.points.len() - 1]];
        let mut ends: Vec<[f64; 2]> = ends.to_vec();
        ends.sort_by(|a, b| a[0].total_cmp(&b[0]));
        assert!(norm(sub(ends[0], [0.0, 0.5])) < 1e-12, "{ends:?}");
        assert!(norm(sub(ends[1], [1.0, 0.0])) < 1e-12, "{ends:?}");
    }

    #[test]
    fn two_crossing_lines_are_two_branches() {
        // (u - 0.5)(v - 0.5) = 0: a singular point at the centre.
        let mut g = |z: [f64; 2]| {
            let (u, v) = (z[0] - 0.5, z[1] - 0.5);
            Some((u * v, [v, u]))
        };
        let branches = Tracer::new(&mut g, 7).branches(&[]);
        assert_eq!(branches.len(), 2, "{branches:?}");
    }
}
