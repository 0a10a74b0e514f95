//! Times in messages ([`Time`]): the shortest form that names the communication point.

/// A time in seconds as the shortest decimal that reads back within a relative 1e-12 of it:
/// `0.104` for 0.10400000000000001 (the sum of 104 steps of 1e-3), `9` for 9.0. Far finer than
/// any communication step, so it still names one communication point; written `t = {} s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Time(pub f64);

impl std::fmt::Display for Time {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = self.0;
        if t.is_finite() {
            let tol = 1e-12 * t.abs();
            for p in 0..17 {
                let s = format!("{t:.p$}");
                if s.parse::<f64>().is_ok_and(|r| (r - t).abs() <= tol) {
                    return f.write_str(&s);
                }
            }
        }
        write!(f, "{t}")
    }
}

#[cfg(test)]
mod tests {
    use super::Time;

    #[test]
    fn times_read_as_their_communication_point() {
        let t = (0..104).fold(0.0, |t, _| t + 1e-3);
        assert_ne!(t.to_string(), "0.104");
        assert_eq!(Time(t).to_string(), "0.104");
        assert_eq!(Time(0.1 + 0.2).to_string(), "0.3");
        assert_eq!(Time(9.0).to_string(), "9");
        assert_eq!(Time(0.0).to_string(), "0");
        assert_eq!(Time(-1.5).to_string(), "-1.5");
        assert_eq!(Time(1.234567e-7).to_string(), "0.0000001234567");
        assert_eq!(Time(f64::NAN).to_string(), "NaN");
        assert_eq!(Time(f64::INFINITY).to_string(), "inf");
    }
}
