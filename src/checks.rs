//! The one home of the scalar rules that parameters and specification fields must satisfy.
//! Each caller turns a broken rule into its own error, naming the field and the value.

/// A rule a scalar must satisfy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// Finite (not NaN, not ±∞).
    Finite,
    /// Finite and > 0.
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
}

impl Rule {
    /// Whether `value` satisfies the rule.
    pub fn holds(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Rule::Finite => true,
                Rule::Positive => value > 0.0,
                Rule::NonNegative => value >= 0.0,
            }
    }

    /// The rule in words, as error messages quote it ("x = -1: must be positive and finite").
    pub fn reason(self) -> &'static str {
        match self {
            Rule::Finite => "must be finite",
            Rule::Positive => "must be positive and finite",
            Rule::NonNegative => "must be non-negative and finite",
        }
    }

    /// `value` if it satisfies the rule, else the rule's wording.
    pub fn check(self, value: f64) -> Result<f64, &'static str> {
        if self.holds(value) {
            Ok(value)
        } else {
            Err(self.reason())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Rule;

    #[test]
    fn rules_at_their_boundaries() {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for rule in [Rule::Finite, Rule::Positive, Rule::NonNegative] {
                assert!(!rule.holds(v), "{rule:?} {v}");
            }
        }
        assert!(Rule::Finite.holds(-1e300) && Rule::Finite.holds(0.0));
        assert!(!Rule::Positive.holds(0.0) && Rule::Positive.holds(f64::MIN_POSITIVE));
        assert!(Rule::NonNegative.holds(0.0) && !Rule::NonNegative.holds(-f64::MIN_POSITIVE));
        assert_eq!(
            Rule::Positive.check(-1.0),
            Err("must be positive and finite")
        );
        assert_eq!(Rule::NonNegative.check(2.0), Ok(2.0));
    }
}
