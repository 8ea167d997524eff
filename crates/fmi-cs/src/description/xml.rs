//! `modelDescription.xml` through serde: private structs that mirror the FMI 2.0 schema
//! (`fmi2ModelDescription.xsd`), in the schema's element order; `@name` fields are attributes,
//! `None` attributes and empty optional elements are left out.

use super::table::{
    causality_str, dependency_indices, has_start, index_by_name, indices, initial_str, is_initial_unknown,
    variability_str,
};
use super::xml_shared::{
    default_experiment, document, fmt_f64, items, log_categories, non_empty, unit_definitions, DefaultExperiment, Item,
    LogCategories, UnitDefinitions,
};
use crate::fmi2::{BaseType, Causality, Kind, ModelInfo, Variable};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none")]
    author: Option<&'a str>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none")]
    version: Option<&'a str>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none")]
    license: Option<&'a str>,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,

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
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct TypeDefinitions<'a> {
    #[serde(rename = "SimpleType")]
    simple_types: Vec<SimpleType<'a>>,
}

#[derive(Serialize)]
struct SimpleType<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "Enumeration")]
    enumeration: Enumeration<'a>,
}

#[derive(Serialize)]
struct Enumeration<'a> {
    #[serde(rename = "Item")]
    items: Vec<Item<'a>>,
}

#[derive(Serialize)]
struct ModelVariables<'a> {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable<'a>>,
}

#[derive(Serialize)]
struct ScalarVariable<'a> {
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
    #[serde(rename = "$value")]
    type_element: TypeElement<'a>,
}

/// The one type element of a `ScalarVariable`; serialized as an element named after the variant.
#[derive(Serialize)]
enum TypeElement<'a> {
    Real(Real<'a>),
    Integer(Integer),
    Enumeration(EnumerationVar<'a>),
    Boolean(Boolean),
    String(StringVar),
}

#[derive(Serialize)]
struct StringVar {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct Real<'a> {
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
}

#[derive(Serialize)]
struct Integer {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct EnumerationVar<'a> {
    #[serde(rename = "@declaredType")]
    declared_type: &'a str,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct Boolean {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    /// Space-separated 1-based indices; `Some("")` is "depends on nothing", `None` "on everything".
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

fn scalar_variable<'a, M>(v: &'a Variable<M>, default: &M) -> ScalarVariable<'a> {
    let start = has_start(v);
    let type_element = match &v.kind {
        Kind::Real { unit, display_unit, min, max, get, .. } => TypeElement::Real(Real {
            unit: *unit,
            display_unit: *display_unit,
            min: min.map(fmt_f64),
            max: max.map(fmt_f64),
            start: start.then(|| fmt_f64(get(default))),
        }),
        Kind::Integer { min, max, get, .. } => {
            TypeElement::Integer(Integer { min: *min, max: *max, start: start.then(|| get(default)) })
        }
        Kind::Enumeration { type_name, get, .. } => {
            TypeElement::Enumeration(EnumerationVar { declared_type: type_name, start: start.then(|| get(default)) })
        }
        Kind::Boolean { get, .. } => TypeElement::Boolean(Boolean { start: start.then(|| get(default)) }),
        Kind::String { get, .. } => TypeElement::String(StringVar { start: start.then(|| get(default).to_owned()) }),
        Kind::Binary { .. } => unreachable!("the FMI 2.0 description leaves Binary variables out"),
    };
    ScalarVariable {
        name: v.name,
        value_reference: v.value_reference,
        description: non_empty(v.description),
        causality: causality_str(v.causality),
        variability: variability_str(v.variability),
        initial: v.initial.map(initial_str),
        type_element,
    }
}

fn join(indices: &[usize]) -> String {
    indices.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
}

fn model_structure<M>(vars: &[&Variable<M>]) -> ModelStructure {
    let index = index_by_name(vars.iter().copied());
    let outputs: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        // Only the declared direct dependencies on inputs: everything else acts through the state.
        .map(|(i, v)| Unknown { index: i + 1, dependencies: Some(join(&indices(v.dependencies, &index))) })
        .collect();
    let initial_unknowns: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| is_initial_unknown(v))
        .map(|(i, v)| Unknown { index: i + 1, dependencies: dependency_indices(v, &index).map(|d| join(&d)) })
        .collect();
    ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
        initial_unknowns: (!initial_unknowns.is_empty()).then_some(Unknowns { unknowns: initial_unknowns }),
    }
}

pub(crate) fn write<M>(info: &ModelInfo, vars: &[Variable<M>], default: &M, guid: &str) -> String {
    // Binary variables exist in FMI 3.0 only.
    let vars: Vec<&Variable<M>> = vars.iter().filter(|v| v.base_type() != BaseType::Binary).collect();
    let caps = info.capabilities;
    let doc = FmiModelDescription {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid,
        description: non_empty(info.description),
        author: non_empty(info.author),
        version: non_empty(info.version),
        license: non_empty(info.license),
        generation_tool: info.generation_tool.to_owned(),
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: caps.can_handle_variable_communication_step_size,
            can_interpolate_inputs: caps.can_interpolate_inputs,
            max_output_derivative_order: caps.max_output_derivative_order,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: caps.can_get_and_set_fmu_state,
            can_serialize_fmu_state: caps.can_serialize_fmu_state,
            provides_directional_derivative: caps.provides_directional_derivative,
        },
        unit_definitions: unit_definitions(info),
        type_definitions: (!info.enum_types.is_empty()).then(|| TypeDefinitions {
            simple_types: info
                .enum_types
                .iter()
                .map(|e| SimpleType {
                    name: e.name,
                    description: non_empty(e.description),
                    enumeration: Enumeration { items: items(e) },
                })
                .collect(),
        }),
        log_categories: log_categories(info),
        default_experiment: default_experiment(info),
        model_variables: ModelVariables { variables: vars.iter().map(|v| scalar_variable(v, default)).collect() },
        model_structure: model_structure(&vars),
    };
    document(&doc)
}
