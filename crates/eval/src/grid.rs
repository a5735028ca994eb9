//! The axis of a two-parameter grid (a model's stability map, the panel's stability chart):
//! evenly spaced values of one parameter, both ends included.

/// One axis of a two-parameter grid: parameter index, ends (included) and number of points.
#[derive(Clone, Debug)]
pub struct MapAxis {
    /// The parameter's index.
    pub parameter: usize,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values (at least 2).
    pub count: usize,
}

impl MapAxis {
    /// The `k`-th value.
    pub fn value(&self, k: usize) -> f64 {
        if self.count <= 1 {
            return self.lo;
        }
        self.lo + (self.hi - self.lo) * k as f64 / (self.count - 1) as f64
    }
}
