//! A tape evaluated over many points on every core: the points cut into blocks, each block
//! evaluated by its own [`Evaluator`] in batch form (rayon), the results laid out as one array.

use rayon::prelude::*;

use super::evaluator::Evaluator;
use super::tape::Tape;

/// Fewest points per block: below this one thread evaluates everything.
const POINTS_PER_BLOCK: usize = 16_384;

/// The tape's outputs at `points` points, on every core. `inputs` is input-major (`inputs[i *
/// points + j]` is input `i` at point `j`, so `inputs.len()` must be `tape.inputs.len() *
/// points`, checked); the result is output-major in the same form. The values are exactly those
/// of [`Evaluator::evaluate_batch`] on all the points at once.
///
/// ```
/// use hopf_eval::compile::{compile, evaluate_parallel, Output};
/// use hopf_poly::Poly;
/// let p = Poly::parse("x^2 + y").unwrap();
/// let tape = compile(&[Output::poly("f", p)], &["x", "y"], &[]).unwrap();
/// // x = 1, 2, 3 and y = 10, 20, 30.
/// let out = evaluate_parallel(&tape, &[1.0, 2.0, 3.0, 10.0, 20.0, 30.0], 3).unwrap();
/// assert_eq!(out, vec![11.0, 24.0, 39.0]);
/// ```
pub fn evaluate_parallel(tape: &Tape, inputs: &[f64], points: usize) -> Option<Vec<f64>> {
    let mut out = vec![0.0; tape.outputs.len() * points];
    evaluate_parallel_into(tape, inputs, points, &mut out)?;
    Some(out)
}

/// [`evaluate_parallel`] into `out` (output-major, `outputs * points` long, checked): `None`
/// where a length does not match.
///
/// ```
/// use hopf_eval::compile::{compile, evaluate_parallel_into, Output};
/// use hopf_poly::Poly;
/// let tape = compile(&[Output::poly("f", Poly::parse("x*y").unwrap())], &["x", "y"], &[]).unwrap();
/// let mut out = [0.0; 2];
/// evaluate_parallel_into(&tape, &[1.0, 2.0, 3.0, 4.0], 2, &mut out).unwrap();
/// assert_eq!(out, [3.0, 8.0]);
/// ```
pub fn evaluate_parallel_into(
    tape: &Tape,
    inputs: &[f64],
    points: usize,
    out: &mut [f64],
) -> Option<()> {
    let n_inputs = tape.inputs.len();
    let n_outputs = tape.outputs.len();
    if inputs.len() != n_inputs * points || out.len() != n_outputs * points {
        return None;
    }
    if points <= POINTS_PER_BLOCK {
        // One block: its batch layout is `out`'s, and the inputs need no gathering.
        Evaluator::new(tape).evaluate_batch(inputs, out);
        return Some(());
    }
    let blocks: Vec<(usize, usize)> = (0..points)
        .step_by(POINTS_PER_BLOCK)
        .map(|s| (s, (s + POINTS_PER_BLOCK).min(points)))
        .collect();
    let results: Vec<Vec<f64>> = blocks
        .par_iter()
        .map(|&(s, e)| {
            let mut block = Vec::with_capacity(n_inputs * (e - s));
            for i in 0..n_inputs {
                block.extend_from_slice(&inputs[i * points + s..i * points + e]);
            }
            let mut out = vec![0.0; n_outputs * (e - s)];
            Evaluator::new(tape).evaluate_batch(&block, &mut out);
            out
        })
        .collect();
    for (&(s, e), block) in blocks.iter().zip(&results) {
        for k in 0..n_outputs {
            out[k * points + s..k * points + e]
                .copy_from_slice(&block[k * (e - s)..(k + 1) * (e - s)]);
        }
    }
    Some(())
}
