//! Evaluating a tape in floating point: one point at a time without allocating, a batch form
//! laid out for vectorisation, and a closure form.

use std::cell::RefCell;

use super::tape::{Instr, Slot, Tape};

/// Points per lane block in batch evaluation.
const LANES: usize = 64;

#[derive(Clone, Copy, Debug)]
enum Op {
    Add,
    Sub,
    Mul,
    Sqrt,
}

/// A compiled tape over one `[inputs | constants | temporaries]` buffer.
#[derive(Clone, Debug)]
pub struct Evaluator {
    code: Vec<(Op, u32, u32)>,
    outputs: Vec<u32>,
    n_inputs: usize,
    constants: Vec<f64>,
    buffer: Vec<f64>,
    lanes: Vec<f64>,
}

impl Evaluator {
    /// Resolves the tape's slots to buffer positions and fills in the constants.
    pub fn new(tape: &Tape) -> Evaluator {
        let n_inputs = tape.inputs.len();
        let n_constants = tape.constants.len();
        let index = |s: Slot| -> u32 {
            (match s {
                Slot::Input(i) => i,
                Slot::Constant(c) => n_inputs + c,
                Slot::Temp(t) => n_inputs + n_constants + t,
            }) as u32
        };
        let code = tape
            .instrs
            .iter()
            .map(|i| match *i {
                Instr::Add(a, b) => (Op::Add, index(a), index(b)),
                Instr::Sub(a, b) => (Op::Sub, index(a), index(b)),
                Instr::Mul(a, b) => (Op::Mul, index(a), index(b)),
                Instr::Sqrt(a) => (Op::Sqrt, index(a), index(a)),
            })
            .collect();
        let constants: Vec<f64> = tape.constants.iter().map(|c| c.value()).collect();
        let size = n_inputs + n_constants + tape.instrs.len();
        let mut buffer = vec![0.0; size];
        buffer[n_inputs..n_inputs + n_constants].copy_from_slice(&constants);
        Evaluator {
            code,
            outputs: tape.outputs.iter().map(|&s| index(s)).collect(),
            n_inputs,
            constants,
            buffer,
            lanes: Vec::new(),
        }
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.n_inputs
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs.len()
    }

    /// Evaluates at one point: `inputs.len()` must be `self.inputs()` and `out.len()`
    /// `self.outputs()` (checked in debug builds). Does not allocate.
    pub fn evaluate(&mut self, inputs: &[f64], out: &mut [f64]) {
        debug_assert_eq!(inputs.len(), self.n_inputs);
        debug_assert_eq!(out.len(), self.outputs.len());
        let first_temp = self.buffer.len() - self.code.len();
        let buf = &mut self.buffer;
        buf[..self.n_inputs].copy_from_slice(inputs);
        for (k, &(op, a, b)) in self.code.iter().enumerate() {
            let (x, y) = (buf[a as usize], buf[b as usize]);
            buf[first_temp + k] = match op {
                Op::Add => x + y,
                Op::Sub => x - y,
                Op::Mul => x * y,
                Op::Sqrt => x.sqrt(),
            };
        }
        for (o, &s) in out.iter_mut().zip(&self.outputs) {
            *o = buf[s as usize];
        }
    }

    /// Evaluates at `m` points. `inputs` is input-major (`inputs[i * m + j]` is input `i` at point
    /// `j`), `out` output-major (`out[k * m + j]`). Works in blocks of 64 points so each
    /// instruction is a loop the compiler can vectorise.
    pub fn evaluate_batch(&mut self, inputs: &[f64], out: &mut [f64]) {
        let m = if self.n_inputs == 0 { out.len() / self.outputs.len().max(1) } else { inputs.len() / self.n_inputs };
        debug_assert_eq!(inputs.len(), m * self.n_inputs);
        debug_assert_eq!(out.len(), m * self.outputs.len());
        let slots = self.buffer.len();
        if self.lanes.len() != slots * LANES {
            self.lanes = vec![0.0; slots * LANES];
            for (c, &v) in self.constants.iter().enumerate() {
                let at = (self.n_inputs + c) * LANES;
                self.lanes[at..at + LANES].fill(v);
            }
        }
        let first_temp = slots - self.code.len();
        let mut start = 0;
        while start < m {
            let width = LANES.min(m - start);
            for i in 0..self.n_inputs {
                self.lanes[i * LANES..i * LANES + width].copy_from_slice(&inputs[i * m + start..i * m + start + width]);
            }
            for (k, &(op, a, b)) in self.code.iter().enumerate() {
                let dst = (first_temp + k) * LANES;
                let (a, b) = (a as usize * LANES, b as usize * LANES);
                // Operands always precede the destination, so split there.
                let (lo, hi) = self.lanes.split_at_mut(dst);
                let d = &mut hi[..LANES];
                let x = &lo[a..a + LANES];
                let y = &lo[b..b + LANES];
                match op {
                    Op::Add => d.iter_mut().zip(x.iter().zip(y)).for_each(|(d, (x, y))| *d = x + y),
                    Op::Sub => d.iter_mut().zip(x.iter().zip(y)).for_each(|(d, (x, y))| *d = x - y),
                    Op::Mul => d.iter_mut().zip(x.iter().zip(y)).for_each(|(d, (x, y))| *d = x * y),
                    Op::Sqrt => d.iter_mut().zip(x).for_each(|(d, x)| *d = x.sqrt()),
                }
            }
            for (k, &s) in self.outputs.iter().enumerate() {
                let s = s as usize * LANES;
                out[k * m + start..k * m + start + width].copy_from_slice(&self.lanes[s..s + width]);
            }
            start += width;
        }
    }

    /// The first output as a plain function of the inputs (NaN if there is no output).
    pub fn into_fn(self) -> impl Fn(&[f64]) -> f64 {
        let state = RefCell::new((self, Vec::new()));
        move |inputs: &[f64]| {
            let (evaluator, out) = &mut *state.borrow_mut();
            out.resize(evaluator.outputs.len(), 0.0);
            evaluator.evaluate(inputs, out);
            out.first().copied().unwrap_or(f64::NAN)
        }
    }
}
