//! Facts derived from a variable table that both writers need, and the consistency check of the table
//! against the FMI 2.0 rules (so a wrong row fails at generation time, not in an importer).

use crate::fmi2::{Causality, Initial, Kind, Model, ModelInfo, Variability, Variable, FMI3_VR_STRIDE};
use std::collections::{BTreeMap, BTreeSet};

pub(crate) fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The `initial` in force for a row: the declared one, or the FMI 2.0 default for the
/// causality/variability combination (`None` for inputs and the independent variable).
pub(crate) fn effective_initial<M>(v: &Variable<M>) -> Option<Initial> {
    if v.initial.is_some() {
        return v.initial;
    }
    match (v.causality, v.variability) {
        (Causality::Input | Causality::Independent, _) => None,
        (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// FMI 2.0: a start value is required for inputs and for `initial` exact/approx, and forbidden otherwise
/// (calculated, independent).
pub(crate) fn has_start<M>(v: &Variable<M>) -> bool {
    v.causality == Causality::Input || matches!(effective_initial(v), Some(Initial::Exact | Initial::Approx))
}

/// FMI 2.0 `InitialUnknowns`: outputs with initial approx/calculated and all calculated parameters
/// (this writer exposes no continuous states or derivatives).
pub(crate) fn is_initial_unknown<M>(v: &Variable<M>) -> bool {
    match v.causality {
        Causality::CalculatedParameter => true,
        Causality::Output => matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated)),
        _ => false,
    }
}

/// 1-based `ModelVariables` index by name.
pub(crate) fn index_by_name<'a, M: 'static>(
    vars: impl IntoIterator<Item = &'a Variable<M>>,
) -> BTreeMap<&'static str, usize> {
    vars.into_iter().enumerate().map(|(i, v)| (v.name, i + 1)).collect()
}

/// 1-based indices of `names`, ascending and without duplicates; unknown names are left out (reported by [`check`]).
pub(crate) fn indices(names: &[&str], index: &BTreeMap<&'static str, usize>) -> Vec<usize> {
    names.iter().filter_map(|d| index.get(d).copied()).collect::<BTreeSet<_>>().into_iter().collect()
}

/// 1-based indices of a row's `initial_dependencies`, ascending and without duplicates.
/// Unknown names are left out here (reported by [`check`]).
pub(crate) fn dependency_indices<M>(v: &Variable<M>, index: &BTreeMap<&'static str, usize>) -> Option<Vec<usize>> {
    v.initial_dependencies
        .map(|deps| deps.iter().filter_map(|d| index.get(d).copied()).collect::<BTreeSet<_>>().into_iter().collect())
}

/// Every violation of the FMI 2.0 rules (and of the table's own cross references) found in the model's
/// info and table, one sentence each; empty when the table is consistent.
pub fn check<M: Model>() -> Vec<String> {
    check_parts(M::info(), M::variables(), &M::default())
}

fn check_parts<M>(info: &ModelInfo, vars: &[Variable<M>], model: &M) -> Vec<String> {
    let mut problems = Vec::new();
    let mut p = |s: String| problems.push(s);

    if info.model_identifier.is_empty()
        || !info.model_identifier.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        || info.model_identifier.starts_with(|c: char| c.is_ascii_digit())
    {
        p(format!(
            "modelIdentifier \"{}\" is invalid: it must be a C identifier (it names the shared library).",
            info.model_identifier
        ));
    }

    // units
    let mut units: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for u in info.units {
        let displays = u.display_units.iter().map(|d| d.name).collect::<BTreeSet<_>>();
        if displays.len() != u.display_units.len() {
            p(format!("Unit \"{}\" declares a display unit twice.", u.name));
        }
        for d in u.display_units {
            if !(d.factor.is_finite() && d.factor != 0.0 && d.offset.is_finite()) {
                p(format!(
                    "Display unit \"{}\" of unit \"{}\" has factor {} and offset {}: the factor must be finite and nonzero, the offset finite.",
                    d.name, u.name, d.factor, d.offset
                ));
            }
        }
        if units.insert(u.name, displays).is_some() {
            p(format!("Unit \"{}\" is defined twice.", u.name));
        }
    }

    // enumeration types
    let mut enums: BTreeMap<&str, BTreeSet<i32>> = BTreeMap::new();
    for e in info.enum_types {
        if e.items.is_empty() {
            p(format!("Enumeration type \"{}\" has no items.", e.name));
        }
        let values = e.items.iter().map(|i| i.value).collect::<BTreeSet<_>>();
        let names = e.items.iter().map(|i| i.name).collect::<BTreeSet<_>>();
        if values.len() != e.items.len() || names.len() != e.items.len() {
            p(format!("Enumeration type \"{}\" repeats an item name or value.", e.name));
        }
        if enums.insert(e.name, values).is_some() {
            p(format!("Enumeration type \"{}\" is defined twice.", e.name));
        }
    }

    // log categories
    let mut categories = BTreeSet::new();
    for (name, _) in super::STANDARD_LOG_CATEGORIES.iter().chain(info.log_categories) {
        if !categories.insert(*name) {
            p(format!("Log category \"{name}\" is declared twice."));
        }
    }

    let de = info.default_experiment;
    if !(de.start_time.is_finite()
        && de.stop_time.is_finite()
        && de.step_size.is_finite()
        && de.stop_time > de.start_time
        && de.step_size > 0.0)
    {
        p(format!(
            "DefaultExperiment start {} stop {} step {} is invalid: all finite, stop > start, step > 0.",
            de.start_time, de.stop_time, de.step_size
        ));
    }

    // variables
    let index = index_by_name(vars);
    let mut names = BTreeSet::new();
    let mut vrs = BTreeMap::new();
    for v in vars {
        let n = v.name;
        if !names.insert(n) {
            p(format!("Variable name \"{n}\" is not unique."));
        }
        if !is_structured_name(n) {
            p(format!("Variable name \"{n}\" is not a structured FMI name (dot-separated identifiers)."));
        }
        if v.value_reference >= FMI3_VR_STRIDE {
            p(format!(
                "Variable \"{n}\" has value reference {}, not below {FMI3_VR_STRIDE} (FMI 3.0 numbers each base type's references from a multiple of it).",
                v.value_reference
            ));
        }
        if let Some(other) = vrs.insert((format!("{:?}", v.base_type()), v.value_reference), n) {
            p(format!(
                "Variables \"{other}\" and \"{n}\" share value reference {} of base type {:?}.",
                v.value_reference,
                v.base_type()
            ));
        }

        use Causality as C;
        use Variability as V;
        let legal_variability = match v.causality {
            C::Parameter | C::CalculatedParameter => matches!(v.variability, V::Fixed | V::Tunable),
            C::Input => matches!(v.variability, V::Discrete | V::Continuous),
            C::Output => !matches!(v.variability, V::Fixed | V::Tunable),
            C::Local => true,
            C::Independent => v.variability == V::Continuous,
        };
        if !legal_variability {
            p(format!(
                "Variable \"{n}\": causality {} with variability {} is not allowed by FMI 2.0.",
                causality_str(v.causality),
                variability_str(v.variability)
            ));
        }
        if let Some(i) = v.initial {
            let legal_initial = match (v.causality, v.variability) {
                (C::Input | C::Independent, _) => false,
                (C::Parameter, _) | (_, V::Constant) => i == Initial::Exact,
                (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => i != Initial::Exact,
                _ => true,
            };
            if !legal_initial {
                p(format!(
                    "Variable \"{n}\": initial {} is not allowed for causality {} with variability {}.",
                    initial_str(i),
                    causality_str(v.causality),
                    variability_str(v.variability)
                ));
            }
        }
        if !matches!(v.kind, Kind::Real { .. }) && v.variability == V::Continuous {
            p(format!("Variable \"{n}\" is not Real and so cannot be continuous."));
        }
        if v.causality == C::Independent && !matches!(v.kind, Kind::Real { .. }) {
            p(format!("Variable \"{n}\" is independent and so must be Real."));
        }

        match &v.kind {
            Kind::Real { unit, display_unit, min, max, get, .. } => {
                match unit {
                    Some(u) if !units.contains_key(u) => {
                        p(format!("Variable \"{n}\" uses unit \"{u}\", which is not in ModelInfo::units."))
                    }
                    _ => {}
                }
                match (unit, display_unit) {
                    (None, Some(d)) => p(format!("Variable \"{n}\" has display unit \"{d}\" but no unit.")),
                    (Some(u), Some(d)) if units.get(u).is_some_and(|ds| !ds.contains(d)) => {
                        p(format!("Variable \"{n}\" uses display unit \"{d}\", which unit \"{u}\" does not declare."))
                    }
                    _ => {}
                }
                if let (Some(lo), Some(hi)) = (min, max) {
                    if lo > hi {
                        p(format!("Variable \"{n}\" has min {lo} > max {hi}."));
                    }
                }
                if min.is_some_and(f64::is_nan) || max.is_some_and(f64::is_nan) {
                    p(format!("Variable \"{n}\" has a NaN bound."));
                }
                if has_start(v) {
                    let s = get(model);
                    if s.is_nan() || min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
                        p(format!("Variable \"{n}\" has start {s} outside [{min:?}, {max:?}]."));
                    }
                }
            }
            Kind::Integer { min, max, get, .. } => {
                if let (Some(lo), Some(hi)) = (min, max) {
                    if lo > hi {
                        p(format!("Variable \"{n}\" has min {lo} > max {hi}."));
                    }
                }
                if has_start(v) {
                    let s = get(model);
                    if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
                        p(format!("Variable \"{n}\" has start {s} outside [{min:?}, {max:?}]."));
                    }
                }
            }
            Kind::Enumeration { type_name, get, .. } => match enums.get(type_name) {
                None => p(format!(
                    "Variable \"{n}\" has enumeration type \"{type_name}\", which is not in ModelInfo::enum_types."
                )),
                Some(values) => {
                    if has_start(v) && !values.contains(&get(model)) {
                        p(format!(
                            "Variable \"{n}\" has start {}, which is not an item of \"{type_name}\".",
                            get(model)
                        ));
                    }
                }
            },
            Kind::Boolean { .. } | Kind::String { .. } | Kind::Binary { .. } => {}
        }

        // direct dependencies of outputs on inputs
        if !v.dependencies.is_empty() && v.causality != C::Output {
            p(format!("Variable \"{n}\" declares direct dependencies but is not an output."));
        }
        for d in v.dependencies {
            match index.get(d) {
                Some(&i) if vars[i - 1].causality == C::Input => {}
                _ => p(format!("Output \"{n}\" depends directly on \"{d}\", which is not an input in the table.")),
            }
        }

        // initial dependencies
        if let Some(deps) = v.initial_dependencies {
            if !is_initial_unknown(v) {
                p(format!(
                    "Variable \"{n}\" declares initial_dependencies but is not an initial unknown (only outputs with initial approx/calculated and calculated parameters are)."
                ));
            }
            for d in deps {
                match index.get(d) {
                    None => p(format!("Variable \"{n}\" depends on \"{d}\", which is not in the table.")),
                    Some(&i) => {
                        let dv = &vars[i - 1];
                        let known = dv.causality == C::Input
                            || (effective_initial(dv) == Some(Initial::Exact)
                                && matches!(dv.causality, C::Parameter | C::Local | C::Output));
                        if !known {
                            p(format!(
                                "Variable \"{n}\" depends on \"{d}\" at initialisation, but \"{d}\" is not known then (FMI 2.0 allows inputs and variables with initial exact)."
                            ));
                        }
                        if *d == n {
                            p(format!("Variable \"{n}\" depends on itself."));
                        }
                    }
                }
            }
        }
    }
    problems
}

/// FMI 2.0 structured names, without array subscripts, quoted names or `der(...)`:
/// `ident ("." ident)*`, ident = `[A-Za-z_][A-Za-z0-9_]*`.
fn is_structured_name(name: &str) -> bool {
    name.split('.').all(|part| {
        let mut chars = part.chars();
        matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        assert!(is_structured_name("body.mass"));
        assert!(is_structured_name("_a.b1.c_2"));
        assert!(!is_structured_name("body..mass"));
        assert!(!is_structured_name("1body"));
        assert!(!is_structured_name("body mass"));
        assert!(!is_structured_name(""));
    }
}
