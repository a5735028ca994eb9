//! Command-line values that are a number or a range `start:stop:count`, and how a typed value
//! is echoed in messages.

/// The most points one range may have, and the most points of a grid of ranges.
pub const MAX_POINTS: usize = 1_000_000;

/// `text` cut to 80 characters for messages ([`hopf_poly::shown`]).
pub use hopf_poly::shown;

/// The values of `text` for the option `option`: one number, or `count` evenly spaced values
/// from `start` to `stop` inclusive. The message says what is allowed.
pub fn parse_values(option: &str, text: &str) -> Result<Vec<f64>, String> {
    let typed = shown(text);
    let number = |s: &str| -> Result<f64, String> {
        let x: f64 = s.trim().parse().map_err(|_| {
            format!(
                "{option} {typed:?}: {:?} is not a number; give a number or start:stop:count, e.g. 0:30:301",
                shown(s)
            )
        })?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("{option} {typed:?}: values must be finite"))
        }
    };
    let parts: Vec<&str> = text.split(':').collect();
    match parts.as_slice() {
        [one] => Ok(vec![number(one)?]),
        [start, stop, count] => {
            let (a, b) = (number(start)?, number(stop)?);
            let n: usize = count.trim().parse().ok().filter(|&n| (1..=MAX_POINTS).contains(&n)).ok_or_else(|| {
                format!("{option} {typed:?}: the count {:?} must be a whole number from 1 to {MAX_POINTS}", shown(count))
            })?;
            if n == 1 && a != b {
                return Err(format!(
                    "{option} {typed:?}: a range of 1 point needs start = stop"
                ));
            }
            // a (1 - t) + b t stays finite between finite ends (b - a may not).
            Ok((0..n)
                .map(|k| {
                    let t = if n == 1 {
                        0.0
                    } else {
                        k as f64 / (n - 1) as f64
                    };
                    a * (1.0 - t) + b * t
                })
                .collect())
        }
        _ => Err(format!(
            "{option} {typed:?}: expected a number or start:stop:count, e.g. 0:30:301"
        )),
    }
}
