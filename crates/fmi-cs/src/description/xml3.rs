//! The FMI 3.0 `modelDescription.xml` through serde: private structs that mirror `fmi3ModelDescription.xsd`
//! (vendored in `schema/fmi-3.0/`), in the schema's element order. Same table, names, units, enumerations and
//! start values as the FMI 2.0 writer ([`super::xml`]); what differs is the standard's: Float64/Int32 elements,
//! value references unique across types, `ModelStructure` by value reference, the independent variable `time`.

use super::table::{causality_str, has_start, initial_str, is_initial_unknown, variability_str};
use super::xml_shared::{
    default_experiment, document, fmt_f64, items, log_categories, non_empty, unit_definitions, DefaultExperiment, Item,
    LogCategories, UnitDefinitions,
};
use crate::fmi2::{fmi3_value_reference, Causality, Kind, ModelInfo, Variable, FMI3_TIME_VALUE_REFERENCE};
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none")]
    author: Option<&'a str>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none")]
    version: Option<&'a str>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none")]
    license: Option<&'a str>,
    #[serde(rename = "@generationTool")]
    generation_tool: &'a str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'a str,

    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    unit_definitions: Option<UnitDefinitions<'a>>,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    type_definitions: Option<TypeDefinitions<'a>>,
    #[serde(rename = "LogCategories", skip_serializing_if = "Option::is_none")]
    log_categories: Option<LogCategories<'a>>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables<'a>,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@fixedInternalStepSize", skip_serializing_if = "Option::is_none")]
    fixed_internal_step_size: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
}

#[derive(Serialize)]
struct TypeDefinitions<'a> {
    #[serde(rename = "EnumerationType")]
    enumeration_types: Vec<EnumerationType<'a>>,
}

#[derive(Serialize)]
struct EnumerationType<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "Item")]
    items: Vec<Item<'a>>,
}

#[derive(Serialize)]
struct ModelVariables<'a> {
    #[serde(rename = "$value")]
    variables: Vec<TypedVariable<'a>>,
}

/// One variable, serialized as an element named after the variant (its FMI 3.0 type).
#[derive(Serialize)]
enum TypedVariable<'a> {
    Float64(Attributes<'a>),
    Int32(Attributes<'a>),
    Boolean(Attributes<'a>),
    String(Attributes<'a>),
    Binary(Attributes<'a>),
    Enumeration(Attributes<'a>),
}

/// The attributes of every type in one struct (each type leaves out what it does not have); String and
/// Binary give their start as a `<Start value=".."/>` child, the others as an attribute.
#[derive(Serialize, Default)]
struct Attributes<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "@causality")]
    causality: &'a str,
    #[serde(rename = "@variability")]
    variability: &'a str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'a str>,
    #[serde(rename = "@intermediateUpdate", skip_serializing_if = "Option::is_none")]
    intermediate_update: Option<bool>,
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'a str>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'a str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'a str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "Start", skip_serializing_if = "Option::is_none")]
    start_element: Option<Start>,
}

#[derive(Serialize)]
struct Start {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output")]
    outputs: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    initial_unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    /// Space-separated value references; `Some("")` is "depends on nothing", `None` "on everything".
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// `xs:hexBinary` text of `bytes` (upper-case digits, as the schema's canonical form).
fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02X}")).collect()
}

/// The independent variable the 3.0 face adds: FMI 3.0 requires one, and the models' tables declare none.
fn time_variable(info: &ModelInfo) -> TypedVariable<'static> {
    TypedVariable::Float64(Attributes {
        name: "time",
        value_reference: FMI3_TIME_VALUE_REFERENCE,
        description: Some("Simulation time"),
        causality: "independent",
        variability: "continuous",
        unit: info.units.iter().any(|u| u.name == "s").then_some("s"),
        ..Attributes::default()
    })
}

fn typed_variable<'a, M>(v: &'a Variable<M>, default: &M, intermediate_update: bool) -> TypedVariable<'a> {
    let start = has_start(v);
    let mut a = Attributes {
        name: v.name,
        value_reference: fmi3_value_reference(v),
        description: non_empty(v.description),
        causality: causality_str(v.causality),
        variability: variability_str(v.variability),
        initial: v.initial.map(initial_str),
        intermediate_update: (intermediate_update && crate::fmi3::intermediate_update(v)).then_some(true),
        ..Attributes::default()
    };
    match &v.kind {
        Kind::Real { unit, display_unit, min, max, get, .. } => {
            a.unit = *unit;
            a.display_unit = *display_unit;
            a.min = min.map(fmt_f64);
            a.max = max.map(fmt_f64);
            a.start = start.then(|| fmt_f64(get(default)));
            TypedVariable::Float64(a)
        }
        Kind::Integer { min, max, get, .. } => {
            a.min = min.map(|x| x.to_string());
            a.max = max.map(|x| x.to_string());
            a.start = start.then(|| get(default).to_string());
            TypedVariable::Int32(a)
        }
        Kind::Enumeration { type_name, get, .. } => {
            a.declared_type = Some(type_name);
            a.start = start.then(|| get(default).to_string());
            TypedVariable::Enumeration(a)
        }
        Kind::Boolean { get, .. } => {
            a.start = start.then(|| get(default).to_string());
            TypedVariable::Boolean(a)
        }
        Kind::String { get, .. } => {
            a.start_element = start.then(|| Start { value: get(default).to_owned() });
            TypedVariable::String(a)
        }
        Kind::Binary { get, .. } => {
            a.start_element = start.then(|| Start { value: hex(get(default)) });
            TypedVariable::Binary(a)
        }
    }
}

/// Space-separated 3.0 value references of `names` (ascending, without duplicates; unknown names are reported
/// by the table check and left out here).
fn references(names: &[&str], vr: &BTreeMap<&'static str, u32>) -> String {
    let set: BTreeSet<u32> = names.iter().filter_map(|n| vr.get(n).copied()).collect();
    set.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
}

fn model_structure<M>(vars: &[Variable<M>]) -> ModelStructure {
    let vr: BTreeMap<&'static str, u32> = vars.iter().map(|v| (v.name, fmi3_value_reference(v))).collect();
    ModelStructure {
        // Only the declared direct dependencies on inputs: everything else acts through the state.
        outputs: vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| Unknown { value_reference: vr[v.name], dependencies: Some(references(v.dependencies, &vr)) })
            .collect(),
        initial_unknowns: vars
            .iter()
            .filter(|v| is_initial_unknown(v))
            .map(|v| Unknown {
                value_reference: vr[v.name],
                dependencies: v.initial_dependencies.map(|d| references(d, &vr)),
            })
            .collect(),
    }
}

/// Every clash of 3.0 value references or names in the table with each other or with the added `time`, one
/// sentence each (the table check keeps each base type's references in its own range; this is the 3.0 face's
/// own guarantee).
pub(crate) fn value_reference_clashes<M>(vars: &[Variable<M>]) -> Vec<String> {
    let mut seen = BTreeMap::from([(FMI3_TIME_VALUE_REFERENCE, "time")]);
    let mut problems = Vec::new();
    for v in vars {
        if v.name == "time" {
            problems
                .push("Variable \"time\" is declared by the table, but the FMI 3.0 face adds it itself.".to_owned());
        }
        if let Some(other) = seen.insert(fmi3_value_reference(v), v.name) {
            problems.push(format!(
                "Variables \"{other}\" and \"{}\" share FMI 3.0 value reference {}.",
                v.name,
                fmi3_value_reference(v)
            ));
        }
    }
    problems
}

pub(crate) fn write<M>(info: &ModelInfo, vars: &[Variable<M>], default: &M, instantiation_token: &str) -> String {
    let caps = info.capabilities;
    let intermediate_update = caps.provides_intermediate_update;
    let mut variables = vec![time_variable(info)];
    variables.extend(vars.iter().map(|v| typed_variable(v, default, intermediate_update)));
    let doc = FmiModelDescription {
        fmi_version: "3.0",
        model_name: info.model_name,
        instantiation_token,
        description: non_empty(info.description),
        author: non_empty(info.author),
        version: non_empty(info.version),
        license: non_empty(info.license),
        generation_tool: info.generation_tool,
        variable_naming_convention: "structured",
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: caps.can_get_and_set_fmu_state,
            can_serialize_fmu_state: caps.can_serialize_fmu_state,
            provides_directional_derivatives: caps.provides_directional_derivative,
            provides_adjoint_derivatives: caps.provides_adjoint_derivatives,
            can_handle_variable_communication_step_size: caps.can_handle_variable_communication_step_size,
            fixed_internal_step_size: caps.fixed_internal_step_size.map(fmt_f64),
            max_output_derivative_order: caps.max_output_derivative_order,
            provides_intermediate_update: caps.provides_intermediate_update,
            might_return_early_from_do_step: caps.might_return_early_from_do_step,
            can_return_early_after_intermediate_update: caps.can_return_early_after_intermediate_update,
            has_event_mode: caps.has_event_mode,
        },
        unit_definitions: unit_definitions(info),
        type_definitions: (!info.enum_types.is_empty()).then(|| TypeDefinitions {
            enumeration_types: info
                .enum_types
                .iter()
                .map(|e| EnumerationType { name: e.name, description: non_empty(e.description), items: items(e) })
                .collect(),
        }),
        log_categories: log_categories(info),
        default_experiment: default_experiment(info),
        model_variables: ModelVariables { variables },
        model_structure: model_structure(vars),
    };
    document(&doc)
}

#[cfg(test)]
mod tests {
    use super::hex;

    #[test]
    fn hex_binary() {
        assert_eq!(hex(&[]), "");
        assert_eq!(hex(&[0x00, 0x0f, 0xa5, 0xff]), "000FA5FF");
    }
}
