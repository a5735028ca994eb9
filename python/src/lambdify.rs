//! `hopf.lambdify`: polynomials compiled by `hopf_eval::compile` to a tape, and the tape's
//! `evaluate_parallel` over many points, without the GIL.

use hopf_eval::compile::{compile, evaluate_parallel_into, Output, PI};
use hopf_poly::{Poly, VarMap};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::boundary::{guarded, input_error};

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
        // A bytes object's data is aligned for f64 in CPython; copy only where it is not.
        let copied: Vec<f64>;
        let values: &[f64] = match bytemuck::try_cast_slice(inputs) {
            Ok(values) => values,
            Err(_) => {
                copied = inputs
                    .chunks_exact(8)
                    .map(|b| f64::from_ne_bytes(b.try_into().expect("8 bytes")))
                    .collect();
                &copied
            }
        };
        let n = points * self.outputs;
        let mut out = vec![0.0; n];
        py.detach(|| {
            guarded(|| {
                evaluate_parallel_into(&self.tape, values, points, &mut out)
                    .ok_or_else(|| input_error("the inputs do not match the tape"))
            })
        })?;
        PyBytes::new_with(py, n * 8, |bytes| {
            bytes.copy_from_slice(bytemuck::cast_slice(&out));
            Ok(())
        })
    }
}
