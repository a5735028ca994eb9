//! `hopf.lambdify`: polynomials compiled by `hopf_eval::compile` to a tape, and the tape's
//! `Evaluator::evaluate_batch` over many points, without the GIL, one block per core.

use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_poly::{Poly, VarMap};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::boundary::{guarded, input_error};

/// Fewest points per thread: below this one thread evaluates everything.
const MIN_POINTS_PER_THREAD: usize = 16_384;

/// A compiled set of polynomials over named inputs.
#[pyclass(module = "hopf._native", frozen)]
pub struct Tape {
    tape: hopf_eval::compile::Tape,
    inputs: usize,
    outputs: usize,
}

/// Compiles the polynomials `exprs` (text as SymPy prints it, `**` or `^`) over the inputs
/// `args`; `pi` is the circle constant unless it is an input.
#[pyfunction]
pub fn compile_tape(exprs: Vec<String>, args: Vec<String>) -> PyResult<Tape> {
    guarded(|| {
        let vars = VarMap::new(&args);
        let outputs = exprs
            .iter()
            .enumerate()
            .map(|(k, text)| {
                Poly::parse_in(text, &vars)
                    .map(|p| Output::poly(&format!("f{k}"), p))
                    .map_err(|e| input_error(format!("expression {} ({text}): {e}", k + 1)))
            })
            .collect::<PyResult<Vec<Output>>>()?;
        let names: Vec<&str> = args.iter().map(String::as_str).collect();
        let tape = compile(&outputs, &names, &[PI]).map_err(input_error)?;
        Ok(Tape {
            tape,
            inputs: args.len(),
            outputs: outputs.len(),
        })
    })
}

#[pymethods]
impl Tape {
    /// The number of inputs.
    #[getter]
    fn inputs(&self) -> usize {
        self.inputs
    }

    /// The number of outputs.
    #[getter]
    fn outputs(&self) -> usize {
        self.outputs
    }

    /// Evaluates at `points` points: `inputs` holds native-endian f64, input-major
    /// (`inputs[i * points + j]`); the result is output-major in the same form.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        inputs: &[u8],
        points: usize,
    ) -> PyResult<Bound<'py, PyBytes>> {
        if inputs.len() != points * self.inputs * 8 {
            return Err(input_error(format!(
                "the inputs hold {} bytes, not {} inputs x {points} points x 8",
                inputs.len(),
                self.inputs
            )));
        }
        let values: Vec<f64> = inputs
            .chunks_exact(8)
            .map(|b| f64::from_ne_bytes(b.try_into().expect("8 bytes")))
            .collect();
        let out = py.detach(|| guarded(|| Ok(self.evaluate_parallel(&values, points))))?;
        let bytes: Vec<u8> = out.iter().flat_map(|v| v.to_ne_bytes()).collect();
        Ok(PyBytes::new(py, &bytes))
    }
}

impl Tape {
    /// Output-major values at `m` points, the points cut into one block per core.
    fn evaluate_parallel(&self, inputs: &[f64], m: usize) -> Vec<f64> {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let threads = (m / MIN_POINTS_PER_THREAD).clamp(1, cores);
        let block = m.div_ceil(threads).max(1);
        let blocks: Vec<(usize, usize)> = (0..m)
            .step_by(block)
            .map(|s| (s, (s + block).min(m)))
            .collect();
        let results: Vec<Vec<f64>> = std::thread::scope(|scope| {
            let handles: Vec<_> = blocks
                .iter()
                .map(|&(s, e)| scope.spawn(move || self.evaluate_block(inputs, m, s, e)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
                .collect()
        });
        let mut out = vec![0.0; self.outputs * m];
        for (&(s, e), block) in blocks.iter().zip(&results) {
            for k in 0..self.outputs {
                out[k * m + s..k * m + e].copy_from_slice(&block[k * (e - s)..(k + 1) * (e - s)]);
            }
        }
        out
    }

    /// The points `s..e` of `m`.
    fn evaluate_block(&self, inputs: &[f64], m: usize, s: usize, e: usize) -> Vec<f64> {
        let width = e - s;
        let mut block = Vec::with_capacity(self.inputs * width);
        for i in 0..self.inputs {
            block.extend_from_slice(&inputs[i * m + s..i * m + e]);
        }
        let mut out = vec![0.0; self.outputs * width];
        Evaluator::new(&self.tape).evaluate_batch(&block, &mut out);
        out
    }
}
