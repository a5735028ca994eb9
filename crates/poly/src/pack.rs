//! Packing of exponent vectors into `u64` keys whose integer order is the term order.

/// A layout of bit fields, variable 0 in the most significant field, each field wide enough for a
/// given per-variable exponent bound. Adding two keys adds exponents as long as no field exceeds
/// its bound.
pub(crate) struct Packing {
    shifts: Vec<u32>,
    widths: Vec<u32>,
}

impl Packing {
    /// A layout for exponents up to `bounds[v]` in variable `v`; `None` if it needs over 64 bits.
    pub(crate) fn new(bounds: &[u32]) -> Option<Packing> {
        let widths: Vec<u32> = bounds.iter().map(|&b| 32 - b.leading_zeros()).collect();
        let total: u32 = widths.iter().sum();
        if total > 64 {
            return None;
        }
        let mut shifts = vec![0u32; bounds.len()];
        let mut shift = 0;
        for v in (0..bounds.len()).rev() {
            shifts[v] = shift;
            shift += widths[v];
        }
        Some(Packing { shifts, widths })
    }

    /// The key of an exponent vector (within the bounds).
    #[inline]
    pub(crate) fn pack(&self, e: &[u16]) -> u64 {
        e.iter()
            .zip(&self.shifts)
            .fold(0u64, |k, (&x, &s)| k | (u64::from(x) << s))
    }

    /// Exponent of variable `v` in `key`.
    #[inline]
    pub(crate) fn field(&self, key: u64, v: usize) -> u32 {
        let w = self.widths[v];
        if w == 0 {
            return 0;
        }
        ((key >> self.shifts[v]) & ((1u64 << w) - 1)) as u32
    }

    /// Writes the exponent vector of `key` into `out`.
    pub(crate) fn unpack(&self, key: u64, out: &mut [u16]) {
        for (v, o) in out.iter_mut().enumerate() {
            *o = self.field(key, v) as u16;
        }
    }

    /// True when every field of `a` is at least the same field of `b`.
    pub(crate) fn divides(&self, b: u64, a: u64) -> bool {
        (0..self.widths.len()).all(|v| self.field(a, v) >= self.field(b, v))
    }
}
