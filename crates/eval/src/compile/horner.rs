//! Multivariate Horner schemes: a polynomial written as nested `((c_d x + c_(d-1)) x + ...)`
//! in one variable after another, emitted onto a tape. The variable order is chosen by counting
//! the operations of every order.

use hopf_poly::{BigRational, Poly};
use num_traits::{One, Signed, Zero};

use super::tape::{Constant, Instr, Slot, TapeBuilder};

/// How the polynomial's variables map to tape operands.
#[derive(Clone, Debug)]
pub struct Binding {
    /// For each variable of the polynomial's map, its slot (an input, or the constant pi).
    pub slots: Vec<Slot>,
}

/// Emits `p` in Horner form with variables eliminated in `order` (indices into `p`'s map);
/// returns the result slot, or `None` for the zero polynomial.
pub fn emit(b: &mut TapeBuilder, p: &Poly, order: &[usize], binding: &Binding) -> Option<Slot> {
    if p.is_zero() {
        return None;
    }
    let Some((&v, rest)) = order.split_first() else {
        let c = p.constant_value().expect("every variable eliminated");
        return Some(b.constant(Constant::Rational(c)));
    };
    if p.degree(v) == 0 {
        return emit(b, p, rest, binding);
    }
    let x = binding.slots[v];
    let parts = p.coefficients_in(v);
    // Horner from the top degree down, skipping zero coefficients with a power of x.
    let mut acc: Option<Accumulator> = None;
    let mut last_degree = parts.len() - 1;
    for k in (0..parts.len()).rev() {
        let Some(ck) = nonzero_term(b, &parts[k], rest, binding) else {
            continue;
        };
        acc = Some(match acc {
            None if ck.is_one => Accumulator::One,
            None => Accumulator::Slot(ck.into_slot(b)),
            Some(a) => {
                let shifted = b.power(x, (last_degree - k) as u32);
                let scaled = a.times(b, shifted);
                Accumulator::Slot(ck.added_to(b, scaled))
            }
        });
        last_degree = k;
    }
    let acc = acc.expect("a non-zero polynomial has a non-zero coefficient");
    Some(if last_degree > 0 {
        let shifted = b.power(x, last_degree as u32);
        acc.times(b, shifted)
    } else {
        match acc {
            Accumulator::Slot(s) => s,
            Accumulator::One => b.constant(Constant::Rational(BigRational::one())),
        }
    })
}

/// The running Horner value; `One` saves the multiplication by a leading coefficient 1.
enum Accumulator {
    One,
    Slot(Slot),
}

impl Accumulator {
    fn times(self, b: &mut TapeBuilder, s: Slot) -> Slot {
        match self {
            Accumulator::One => s,
            Accumulator::Slot(a) => b.push(Instr::Mul(a, s)),
        }
    }
}

/// A coefficient ready to be added: a slot, possibly negated (so that `a + (-c)` becomes `a - c`).
struct Signed1 {
    slot: Slot,
    negative: bool,
    is_one: bool,
}

impl Signed1 {
    fn into_slot(self, b: &mut TapeBuilder) -> Slot {
        if self.negative {
            let zero = b.constant(Constant::Rational(BigRational::zero()));
            b.push(Instr::Sub(zero, self.slot))
        } else {
            self.slot
        }
    }

    fn added_to(self, b: &mut TapeBuilder, a: Slot) -> Slot {
        if self.negative {
            b.push(Instr::Sub(a, self.slot))
        } else {
            b.push(Instr::Add(a, self.slot))
        }
    }
}

/// The coefficient polynomial as a slot, pulling a negative constant's sign out.
fn nonzero_term(
    b: &mut TapeBuilder,
    p: &Poly,
    rest: &[usize],
    binding: &Binding,
) -> Option<Signed1> {
    if let Some(c) = p.constant_value() {
        if c.is_zero() {
            return None;
        }
        let negative = c.is_negative();
        return Some(Signed1 {
            is_one: c.is_one(),
            slot: b.constant(Constant::Rational(c.abs())),
            negative,
        });
    }
    // A single term with a negative coefficient: emit its magnitude and subtract.
    if p.nterms() == 1 && p.coefficient(0).is_negative() {
        let positive = -p;
        let slot = emit(b, &positive, rest, binding)?;
        return Some(Signed1 {
            slot,
            negative: true,
            is_one: false,
        });
    }
    let slot = emit(b, p, rest, binding)?;
    Some(Signed1 {
        slot,
        negative: false,
        is_one: false,
    })
}
