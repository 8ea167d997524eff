//! The one error type of the physics: a parameter that breaks a rule.
use std::fmt::{self, Display};

/// A parameter that breaks a rule: names the variable (FMI name, e.g. `"road.minFrequency"`), the value and the rule.
///
/// Displayed as `road.minFrequency = 3 is invalid: must be less than road.maxFrequency (2.83).`
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidParameter {
    /// FMI structured name of the variable, e.g. `"road.minFrequency"`.
    pub name: &'static str,
    /// The offending value, as displayed.
    pub value: String,
    /// The rule it breaks, e.g. `"must be less than road.maxFrequency (2.83)"` (no final full stop).
    pub rule: String,
}

impl InvalidParameter {
    /// A new error for variable `name` with value `value` breaking `rule`.
    pub fn new(name: &'static str, value: impl Display, rule: impl Into<String>) -> Self {
        InvalidParameter { name, value: value.to_string(), rule: rule.into() }
    }
}

impl Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is invalid: {}.", self.name, self.value, self.rule)
    }
}

impl std::error::Error for InvalidParameter {}
