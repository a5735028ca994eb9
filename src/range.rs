//! Command-line values that are a number or a range `start:stop:count`.

/// The values of `text` for the option `option`: one number, or `count` evenly spaced values
/// from `start` to `stop` inclusive. The message says what is allowed.
pub fn parse_values(option: &str, text: &str) -> Result<Vec<f64>, String> {
    let number = |s: &str| -> Result<f64, String> {
        let x: f64 = s.trim().parse().map_err(|_| {
            format!("{option} {text:?}: {s:?} is not a number; give a number or start:stop:count, e.g. 0:30:301")
        })?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("{option} {text:?}: values must be finite"))
        }
    };
    let parts: Vec<&str> = text.split(':').collect();
    match parts.as_slice() {
        [one] => Ok(vec![number(one)?]),
        [start, stop, count] => {
            let (a, b) = (number(start)?, number(stop)?);
            let n: usize = count.trim().parse().ok().filter(|&n| (1..=10_000_000).contains(&n)).ok_or_else(|| {
                format!("{option} {text:?}: the count {count:?} must be a whole number from 1 to 10000000")
            })?;
            if n == 1 && a != b {
                return Err(format!(
                    "{option} {text:?}: a range of 1 point needs start = stop"
                ));
            }
            Ok((0..n)
                .map(|k| {
                    if n == 1 {
                        a
                    } else {
                        a + (b - a) * k as f64 / (n - 1) as f64
                    }
                })
                .collect())
        }
        _ => Err(format!(
            "{option} {text:?}: expected a number or start:stop:count, e.g. 0:30:301"
        )),
    }
}
