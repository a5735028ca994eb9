//! The instruction tape: straight-line code over one `[inputs | constants | temporaries]` buffer,
//! built with common-subexpression elimination on exact keys.

use std::collections::HashMap;

use hopf_poly::BigRational;

/// Where an operand lives in the evaluation buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Slot {
    /// Input number `i` (a variable).
    Input(usize),
    /// Constant number `i`.
    Constant(usize),
    /// Result of instruction number `i`.
    Temp(usize),
}

/// One instruction; binary operations take two slots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Instr {
    /// `a + b`.
    Add(Slot, Slot),
    /// `a - b`.
    Sub(Slot, Slot),
    /// `a * b`.
    Mul(Slot, Slot),
    /// `sqrt(a)`.
    Sqrt(Slot),
}

/// A named constant the tape refers to.
#[derive(Clone, Debug, PartialEq)]
pub enum Constant {
    /// An exact rational.
    Rational(BigRational),
    /// A named constant given to the compiler (e.g. `pi`), printed by name where the target
    /// language knows it and as its value otherwise.
    Named {
        /// The variable's name.
        name: String,
        /// Its value.
        value: f64,
    },
}

impl Constant {
    /// Its value in floating point.
    pub fn value(&self) -> f64 {
        match self {
            Constant::Rational(c) => hopf_poly::rational_to_f64(c),
            Constant::Named { value, .. } => *value,
        }
    }
}

/// Straight-line code computing several outputs from the inputs.
///
/// **Invariant:** an instruction refers only to inputs, constants and earlier temporaries; no two
/// instructions are equal (commutative operands are ordered), so shared subexpressions are
/// computed once.
#[derive(Clone, Debug)]
pub struct Tape {
    /// Names of the inputs, in order.
    pub inputs: Vec<String>,
    /// The constants.
    pub constants: Vec<Constant>,
    /// The instructions.
    pub instrs: Vec<Instr>,
    /// Which slot holds each output.
    pub outputs: Vec<Slot>,
}

/// Counts of the floating-point operations of a tape.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub adds: usize,
    /// Multiplications.
    pub muls: usize,
    /// Square roots.
    pub sqrts: usize,
}

impl OpCount {
    /// All operations.
    pub fn total(&self) -> usize {
        self.adds + self.muls + self.sqrts
    }
}

impl Tape {
    /// For each instruction, whether it depends on constants only (e.g. powers of pi); those are
    /// folded once when an evaluator is built.
    pub fn constant_instructions(&self) -> Vec<bool> {
        let mut constant = vec![false; self.instrs.len()];
        let is_constant = |s: Slot, constant: &[bool]| match s {
            Slot::Input(_) => false,
            Slot::Constant(_) => true,
            Slot::Temp(t) => constant[t],
        };
        for (k, i) in self.instrs.iter().enumerate() {
            constant[k] = match *i {
                Instr::Add(a, b) | Instr::Sub(a, b) | Instr::Mul(a, b) => {
                    is_constant(a, &constant) && is_constant(b, &constant)
                }
                Instr::Sqrt(a) => is_constant(a, &constant),
            };
        }
        constant
    }

    /// Operation counts per evaluation (constant subexpressions are folded, so not counted).
    pub fn count_ops(&self) -> OpCount {
        let mut c = OpCount::default();
        let constant = self.constant_instructions();
        for i in self
            .instrs
            .iter()
            .zip(&constant)
            .filter(|(_, &k)| !k)
            .map(|(i, _)| i)
        {
            match i {
                Instr::Add(..) | Instr::Sub(..) => c.adds += 1,
                Instr::Mul(..) => c.muls += 1,
                Instr::Sqrt(..) => c.sqrts += 1,
            }
        }
        c
    }

    /// The instructions output `k` needs, in tape order (for one function of generated code).
    pub fn needed_by(&self, k: usize) -> Vec<usize> {
        let mut needed = vec![false; self.instrs.len()];
        let mut stack: Vec<Slot> = vec![self.outputs[k]];
        while let Some(s) = stack.pop() {
            if let Slot::Temp(t) = s {
                if !needed[t] {
                    needed[t] = true;
                    match self.instrs[t] {
                        Instr::Add(a, b) | Instr::Sub(a, b) | Instr::Mul(a, b) => {
                            stack.extend([a, b])
                        }
                        Instr::Sqrt(a) => stack.push(a),
                    }
                }
            }
        }
        (0..self.instrs.len()).filter(|&t| needed[t]).collect()
    }
}

/// Builds a tape, sharing equal instructions and equal constants.
#[derive(Debug, Default)]
pub struct TapeBuilder {
    constants: Vec<Constant>,
    constant_index: HashMap<String, usize>,
    instrs: Vec<Instr>,
    instr_index: HashMap<Instr, usize>,
    powers: HashMap<(Slot, u32), Slot>,
}

impl TapeBuilder {
    /// The slot of a constant (shared with an equal one).
    pub fn constant(&mut self, c: Constant) -> Slot {
        let key = match &c {
            Constant::Rational(r) => r.to_string(),
            Constant::Named { name, .. } => format!("#{name}"),
        };
        let next = self.constants.len();
        let index = *self.constant_index.entry(key).or_insert(next);
        if index == next {
            self.constants.push(c);
        }
        Slot::Constant(index)
    }

    /// The slot of an instruction's result (shared with an equal one).
    pub fn push(&mut self, instr: Instr) -> Slot {
        let instr = match instr {
            Instr::Add(a, b) if b < a => Instr::Add(b, a),
            Instr::Mul(a, b) if b < a => Instr::Mul(b, a),
            other => other,
        };
        let next = self.instrs.len();
        let index = *self.instr_index.entry(instr).or_insert(next);
        if index == next {
            self.instrs.push(instr);
        }
        Slot::Temp(index)
    }

    /// `base^k` (k >= 1) by repeated squaring, sharing every intermediate power.
    pub fn power(&mut self, base: Slot, k: u32) -> Slot {
        if k == 1 {
            return base;
        }
        if let Some(&s) = self.powers.get(&(base, k)) {
            return s;
        }
        let half = self.power(base, k / 2);
        let square = self.push(Instr::Mul(half, half));
        let result = if k % 2 == 1 {
            self.push(Instr::Mul(square, base))
        } else {
            square
        };
        self.powers.insert((base, k), result);
        result
    }

    /// The finished tape.
    pub fn finish(self, inputs: Vec<String>, outputs: Vec<Slot>) -> Tape {
        Tape {
            inputs,
            constants: self.constants,
            instrs: self.instrs,
            outputs,
        }
    }
}
