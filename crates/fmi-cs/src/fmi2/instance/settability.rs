//! Which variables may be set in which state (FMI 2.0 section 2.2.7, restricted as the instance's module docs
//! say), and the `initial` the standard implies where a variable leaves it out.

use super::*;

/// `initial` as written, or the standard's default for the causality/variability combination.
pub fn effective_initial<M>(v: &Variable<M>) -> Option<Initial> {
    v.initial.or(match (v.causality, v.variability) {
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Parameter, _) => Some(Initial::Exact),
        (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => Some(Initial::Calculated),
        (Causality::Input | Causality::Independent, _) => None,
    })
}

/// Whether `v` may be set in `state`; the error is the rule, as the end of a sentence.
pub fn check_settable<M>(v: &Variable<M>, state: State) -> Result<(), &'static str> {
    match v.causality {
        Causality::Output => return Err("outputs cannot be set"),
        Causality::CalculatedParameter => return Err("calculated parameters cannot be set"),
        Causality::Independent => return Err("the independent variable cannot be set"),
        _ => {}
    }
    if v.variability == Variability::Constant {
        return Err("constants cannot be set");
    }
    let input = v.causality == Causality::Input;
    let initial = effective_initial(v);
    let allowed = match state {
        State::Instantiated => {
            if input || matches!(initial, Some(Initial::Exact | Initial::Approx)) {
                Ok(())
            } else {
                Err("before initialization only inputs and variables with initial = exact or approx can be set")
            }
        }
        State::InitializationMode => {
            if input || initial == Some(Initial::Exact) {
                Ok(())
            } else {
                Err("in initialization mode only inputs and variables with initial = exact can be set")
            }
        }
        State::StepComplete => {
            if input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable) {
                Ok(())
            } else {
                Err("after initialization only inputs and tunable parameters can be set")
            }
        }
        _ => Err("no variable can be set in this state"),
    };
    allowed?;
    let has_setter = match &v.kind {
        Kind::Real { set, .. } => set.is_some(),
        Kind::Integer { set, .. } | Kind::Enumeration { set, .. } => set.is_some(),
        Kind::Boolean { set, .. } => set.is_some(),
        Kind::String { set, .. } => set.is_some(),
        Kind::Binary { set, .. } => set.is_some(),
    };
    if has_setter {
        Ok(())
    } else {
        Err("the model provides no setter for it")
    }
}
