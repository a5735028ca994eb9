//! Evaluating a tape in floating point: one point at a time without allocating, a batch form
//! laid out for vectorisation, and a closure form. Instructions that depend on constants only
//! (powers of pi, products of constants) are folded once, when the evaluator is built.

use std::cell::RefCell;

use super::tape::{Instr, Slot, Tape};

/// Points per lane block in batch evaluation.
const LANES: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    Add,
    Sub,
    Mul,
    Sqrt,
}

impl Op {
    #[inline(always)]
    fn apply(self, x: f64, y: f64) -> f64 {
        match self {
            Op::Add => x + y,
            Op::Sub => x - y,
            Op::Mul => x * y,
            Op::Sqrt => x.sqrt(),
        }
    }
}

/// A step's operation with its operand sources (`M` memory, `P` the previous step's result),
/// so that evaluation makes one dispatch per step.
#[derive(Clone, Copy, Debug)]
enum Kind {
    AddMM,
    AddPM,
    AddMP,
    SubMM,
    SubPM,
    SubMP,
    MulMM,
    MulPM,
    MulMP,
    SqrtM,
    SqrtP,
    Square,
}

impl Kind {
    fn of(op: Op, a_previous: bool, b_previous: bool) -> Kind {
        match (op, a_previous, b_previous) {
            // Both operands the previous result: only a square reads it twice from the register.
            (Op::Add, true, false) => Kind::AddPM,
            (Op::Add, false, true) => Kind::AddMP,
            (Op::Add, _, _) => Kind::AddMM,
            (Op::Sub, true, false) => Kind::SubPM,
            (Op::Sub, false, true) => Kind::SubMP,
            (Op::Sub, _, _) => Kind::SubMM,
            (Op::Mul, true, true) => Kind::Square,
            (Op::Mul, true, false) => Kind::MulPM,
            (Op::Mul, false, true) => Kind::MulMP,
            (Op::Mul, false, false) => Kind::MulMM,
            (Op::Sqrt, true, _) => Kind::SqrtP,
            (Op::Sqrt, false, _) => Kind::SqrtM,
        }
    }
}

/// One instruction that depends on the inputs: `buffer[dst] = buffer[a] op buffer[b]`, with
/// flags saying which operands are constants (scalars in batch mode).
#[derive(Clone, Copy, Debug)]
struct Step {
    op: Op,
    a: u32,
    b: u32,
    dst: u32,
    a_constant: bool,
    b_constant: bool,
    /// Operand `a` (or `b`) is the previous step's result: read it from a register, not memory
    /// (a Horner chain then runs at the latency of its operations).
    kind: Kind,
}

/// A batch operand: a block of lanes or a broadcast constant.
#[derive(Clone, Copy)]
enum Operand<'a> {
    Lane(&'a [f64; LANES]),
    Scalar(f64),
}

/// `d[j] = f(x[j], y[j])` over one lane block, monomorphised per operation so it vectorises.
#[inline(always)]
fn lanes_apply(d: &mut [f64; LANES], x: Operand, y: Operand, f: impl Fn(f64, f64) -> f64) {
    match (x, y) {
        (Operand::Lane(x), Operand::Lane(y)) => {
            for j in 0..LANES {
                d[j] = f(x[j], y[j]);
            }
        }
        (Operand::Scalar(x), Operand::Lane(y)) => {
            for j in 0..LANES {
                d[j] = f(x, y[j]);
            }
        }
        (Operand::Lane(x), Operand::Scalar(y)) => {
            for j in 0..LANES {
                d[j] = f(x[j], y);
            }
        }
        (Operand::Scalar(x), Operand::Scalar(y)) => d.fill(f(x, y)),
    }
}

/// A compiled tape over one `[inputs | constants | temporaries]` buffer.
#[derive(Clone, Debug)]
pub struct Evaluator {
    steps: Vec<Step>,
    outputs: Vec<u32>,
    n_inputs: usize,
    /// The buffer with constants and folded temporaries filled in.
    buffer: Vec<f64>,
    /// Which buffer positions hold constants (inputs never do).
    constant: Vec<bool>,
    lanes: Vec<f64>,
}

impl Evaluator {
    /// Resolves the tape's slots to buffer positions, fills in the constants and folds every
    /// constant-only instruction.
    pub fn new(tape: &Tape) -> Evaluator {
        let n_inputs = tape.inputs.len();
        let n_constants = tape.constants.len();
        let index = |s: Slot| -> usize {
            match s {
                Slot::Input(i) => i,
                Slot::Constant(c) => n_inputs + c,
                Slot::Temp(t) => n_inputs + n_constants + t,
            }
        };
        let size = n_inputs + n_constants + tape.instrs.len();
        let mut buffer = vec![0.0; size];
        let mut constant = vec![false; size];
        for (c, value) in tape.constants.iter().enumerate() {
            buffer[n_inputs + c] = value.value();
            constant[n_inputs + c] = true;
        }
        let folded = tape.constant_instructions();
        let mut steps = Vec::new();
        for (t, instr) in tape.instrs.iter().enumerate() {
            let (op, a, b) = match *instr {
                Instr::Add(a, b) => (Op::Add, index(a), index(b)),
                Instr::Sub(a, b) => (Op::Sub, index(a), index(b)),
                Instr::Mul(a, b) => (Op::Mul, index(a), index(b)),
                Instr::Sqrt(a) => (Op::Sqrt, index(a), index(a)),
            };
            let dst = n_inputs + n_constants + t;
            if folded[t] {
                buffer[dst] = op.apply(buffer[a], buffer[b]);
                constant[dst] = true;
            } else {
                let previous = steps.last().map(|p: &Step| p.dst as usize);
                steps.push(Step {
                    op,
                    a: a as u32,
                    b: b as u32,
                    dst: dst as u32,
                    a_constant: constant[a],
                    b_constant: constant[b],
                    kind: Kind::of(op, previous == Some(a), previous == Some(b)),
                });
            }
        }
        Evaluator {
            steps,
            outputs: tape.outputs.iter().map(|&s| index(s) as u32).collect(),
            n_inputs,
            buffer,
            constant,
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
        let buf = &mut self.buffer;
        buf[..self.n_inputs].copy_from_slice(inputs);
        let mut previous = 0.0;
        for s in &self.steps {
            let (a, b) = (s.a as usize, s.b as usize);
            // One dispatch per step: the operation and where its operands come from.
            previous = match s.kind {
                Kind::AddMM => buf[a] + buf[b],
                Kind::AddPM => previous + buf[b],
                Kind::AddMP => buf[a] + previous,
                Kind::SubMM => buf[a] - buf[b],
                Kind::SubPM => previous - buf[b],
                Kind::SubMP => buf[a] - previous,
                Kind::MulMM => buf[a] * buf[b],
                Kind::MulPM => previous * buf[b],
                Kind::MulMP => buf[a] * previous,
                Kind::Square => previous * previous,
                Kind::SqrtM => buf[a].sqrt(),
                Kind::SqrtP => previous.sqrt(),
            };
            buf[s.dst as usize] = previous;
        }
        for (o, &s) in out.iter_mut().zip(&self.outputs) {
            *o = buf[s as usize];
        }
    }

    /// Evaluates at `m` points. `inputs` is input-major (`inputs[i * m + j]` is input `i` at point
    /// `j`), `out` output-major (`out[k * m + j]`). Works in blocks of 64 points so each
    /// instruction is a loop the compiler can vectorise; constants enter as scalars.
    pub fn evaluate_batch(&mut self, inputs: &[f64], out: &mut [f64]) {
        let n_out = self.outputs.len().max(1);
        let m = out.len() / n_out;
        debug_assert_eq!(inputs.len(), m * self.n_inputs);
        let slots = self.buffer.len();
        if self.lanes.len() != slots * LANES {
            self.lanes = vec![0.0; slots * LANES];
            for (k, (&v, &c)) in self.buffer.iter().zip(&self.constant).enumerate() {
                if c {
                    self.lanes[k * LANES..(k + 1) * LANES].fill(v);
                }
            }
        }
        let mut start = 0;
        while start < m {
            let width = LANES.min(m - start);
            for i in 0..self.n_inputs {
                self.lanes[i * LANES..i * LANES + width]
                    .copy_from_slice(&inputs[i * m + start..i * m + start + width]);
            }
            for s in &self.steps {
                let dst = s.dst as usize * LANES;
                // Operands always precede the destination, so split there.
                let (lo, hi) = self.lanes.split_at_mut(dst);
                let d: &mut [f64; LANES] = (&mut hi[..LANES]).try_into().expect("lane block");
                let lane = |k: u32| -> &[f64; LANES] {
                    (&lo[k as usize * LANES..][..LANES])
                        .try_into()
                        .expect("lane block")
                };
                let scalar = |k: u32| lo[k as usize * LANES];
                let x = if s.a_constant {
                    Operand::Scalar(scalar(s.a))
                } else {
                    Operand::Lane(lane(s.a))
                };
                let y = if s.b_constant {
                    Operand::Scalar(scalar(s.b))
                } else {
                    Operand::Lane(lane(s.b))
                };
                match s.op {
                    Op::Add => lanes_apply(d, x, y, |a, b| a + b),
                    Op::Sub => lanes_apply(d, x, y, |a, b| a - b),
                    Op::Mul => lanes_apply(d, x, y, |a, b| a * b),
                    Op::Sqrt => lanes_apply(d, x, y, |a, _| a.sqrt()),
                }
            }
            for (k, &s) in self.outputs.iter().enumerate() {
                let s = s as usize * LANES;
                out[k * m + start..k * m + start + width]
                    .copy_from_slice(&self.lanes[s..s + width]);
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
