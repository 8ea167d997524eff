//! The FMI 3.0 `modelDescription.xml` on a toy table with every kind of variable: checked against the FMI 2.0
//! description of the same table (names, units, start values, structure must agree), against the standard's
//! value-reference numbering, and against the vendored FMI 3.0 XML schema (lxml in the workspace's `.venv`).

use fmi_cs::description::{self, cli};
use fmi_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, DisplayUnit, EnumItem, EnumType, Experiment, Initial, Kind, Log, Model,
    ModelInfo, ModelResult, Unit, Variability, Variable,
};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------------------------------------------------
// Toy models

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct State {
    mass: f64,
    speed: f64,
    height: f64,
    road_class: i32,
    seed: i32,
    engine_on: bool,
    file: String,
    crg: Vec<u8>,
    time: f64,
}

impl Default for State {
    fn default() -> Self {
        Self {
            mass: 1013.0,
            speed: 16.666666666666668,
            height: -0.001,
            road_class: 3,
            seed: -7,
            engine_on: true,
            file: "a<b> & \"c\".crg".into(),
            crg: vec![0xca, 0xfe, 0x00, 0x0f],
            time: 0.0,
        }
    }
}

const UNITS: &[Unit] = &[
    Unit { name: "kg", base: [1, 0, 0, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] },
    Unit {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        factor: 1.0,
        display_units: &[DisplayUnit { name: "mm", factor: 1000.0, offset: 0.0 }],
    },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0, 0, 0, 0, 0],
        factor: 1.0,
        display_units: &[DisplayUnit { name: "km/h", factor: 3.6, offset: 0.0 }],
    },
    Unit { name: "s", base: [0, 0, 1, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] },
];

const ENUMS: &[EnumType] = &[EnumType {
    name: "RoadClass",
    description: "ISO 8608 <class>",
    items: &[
        EnumItem { name: "A", value: 1, description: "very good" },
        EnumItem { name: "C", value: 3, description: "" },
        EnumItem { name: "Custom", value: 9, description: "from road.roughness" },
    ],
}];

/// A toy model type with the given capabilities and the same table.
macro_rules! toy_model {
    ($ty:ident, $capabilities:expr) => {
        #[derive(Clone, Debug, Default, Serialize, Deserialize)]
        pub struct $ty(State);

        impl $ty {
            const INFO: ModelInfo = ModelInfo {
                model_name: "Toy3",
                model_identifier: "Toy3",
                description: "A toy <model> & its \"description\"",
                author: "Tester",
                version: "1.2.3",
                license: "MIT",
                capabilities: $capabilities,
                default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
                units: UNITS,
                enum_types: ENUMS,
                generation_tool: fmi_cs::description::GENERATION_TOOL,
                log_categories: &[("logRoad", "Road generator <messages>")],
            };

            const VARIABLES: &'static [Variable<$ty>] = &[
                Variable::<$ty>::real(
                    "body.mass",
                    0,
                    "sprung mass",
                    Causality::Parameter,
                    Variability::Fixed,
                    |m| m.0.mass,
                    None,
                )
                .with_unit("kg", None),
                Variable::<$ty>::real(
                    "road.speed",
                    2,
                    "",
                    Causality::Parameter,
                    Variability::Tunable,
                    |m| m.0.speed,
                    None,
                )
                .with_unit("m/s", Some("km/h")),
                Variable::<$ty>::real(
                    "road.height",
                    3,
                    "",
                    Causality::Input,
                    Variability::Continuous,
                    |m| m.0.height,
                    None,
                )
                .with_unit("m", Some("mm")),
                Variable::<$ty>::real(
                    "body.heave",
                    4,
                    "",
                    Causality::Output,
                    Variability::Continuous,
                    |m| m.0.height,
                    None,
                )
                .with_unit("m", None)
                .depending_on(&["road.height"]),
                Variable::<$ty>::real("body.pitch", 5, "", Causality::Output, Variability::Continuous, |_| 0.0, None),
                Variable {
                    initial_dependencies: Some(&["road.speed", "body.mass"]),
                    ..Variable::<$ty>::real(
                        "body.load",
                        6,
                        "static load",
                        Causality::CalculatedParameter,
                        Variability::Fixed,
                        |m| 9.81 * m.0.mass,
                        None,
                    )
                },
                Variable {
                    name: "road.class",
                    value_reference: 1,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Enumeration { type_name: "RoadClass", get: |m| m.0.road_class, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "road.seed",
                    value_reference: 2,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: Some(Initial::Exact),
                    kind: Kind::Integer { min: Some(-100), max: Some(100), get: |m| m.0.seed, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "engine.on",
                    value_reference: 1,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Tunable,
                    initial: None,
                    kind: Kind::Boolean { get: |m| m.0.engine_on, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "wheel.liftOff",
                    value_reference: 2,
                    description: "",
                    causality: Causality::Output,
                    variability: Variability::Discrete,
                    initial: None,
                    kind: Kind::Boolean { get: |_| false, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "road.file",
                    value_reference: 1,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::String { get: |m| &m.0.file, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "road.crg.data",
                    value_reference: 1,
                    description: "the road as bytes",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Binary { get: |m| &m.0.crg, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
            ];
        }

        impl Model for $ty {
            fn info() -> &'static ModelInfo {
                &Self::INFO
            }
            fn guid() -> &'static str {
                static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
                GUID.get_or_init(description::guid::<Self>)
            }
            fn variables() -> &'static [Variable<Self>] {
                Self::VARIABLES
            }
            fn exit_initialization(&mut self, _: &Experiment, _: &mut dyn Log) -> ModelResult {
                Ok(())
            }
            fn do_step(&mut self, t: f64, h: f64, _: &mut dyn Log) -> ModelResult {
                self.0.time = t + h;
                Ok(())
            }
            fn time(&self) -> f64 {
                self.0.time
            }
        }
    };
}

toy_model!(Toy, Capabilities::LAYER);
toy_model!(
    ToyEvents,
    Capabilities {
        provides_adjoint_derivatives: true,
        might_return_early_from_do_step: true,
        provides_intermediate_update: true,
        can_return_early_after_intermediate_update: true,
        has_event_mode: true,
        fixed_internal_step_size: Some(0.0005),
        ..Capabilities::LAYER
    }
);

/// A table that declares `time` itself, which the FMI 3.0 face adds.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Clash(State);

impl Clash {
    const VARIABLES: &'static [Variable<Clash>] =
        &[Variable::<Clash>::real("time", 0, "", Causality::Local, Variability::Continuous, |m| m.0.time, None)];
}

impl Model for Clash {
    fn info() -> &'static ModelInfo {
        &Toy::INFO
    }
    fn guid() -> &'static str {
        static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
        GUID.get_or_init(description::guid::<Self>)
    }
    fn variables() -> &'static [Variable<Self>] {
        Self::VARIABLES
    }
    fn exit_initialization(&mut self, _: &Experiment, _: &mut dyn Log) -> ModelResult {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn Log) -> ModelResult {
        Ok(())
    }
    fn time(&self) -> f64 {
        0.0
    }
}

// ---------------------------------------------------------------------------------------------------------
// What the XML parses back into (only the parts the tests look at)

#[derive(Debug, Deserialize)]
struct Md3 {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: BTreeMap<String, String>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: BTreeMap<String, serde::de::IgnoredAny>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: TypeDefinitions3,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables3,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure3,
}

#[derive(Debug, Deserialize)]
struct TypeDefinitions3 {
    #[serde(rename = "EnumerationType")]
    types: Vec<EnumerationType3>,
}

#[derive(Debug, Deserialize)]
struct EnumerationType3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Item")]
    items: Vec<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
struct ModelVariables3 {
    #[serde(rename = "$value")]
    variables: Vec<V3>,
}

#[derive(Debug, Deserialize)]
enum V3 {
    Float64(A3),
    Int32(A3),
    Boolean(A3),
    String(A3),
    Binary(A3),
    Enumeration(A3),
}

impl V3 {
    fn type_name(&self) -> &'static str {
        match self {
            V3::Float64(_) => "Float64",
            V3::Int32(_) => "Int32",
            V3::Boolean(_) => "Boolean",
            V3::String(_) => "String",
            V3::Binary(_) => "Binary",
            V3::Enumeration(_) => "Enumeration",
        }
    }
    fn a(&self) -> &A3 {
        match self {
            V3::Float64(a) | V3::Int32(a) | V3::Boolean(a) | V3::String(a) | V3::Binary(a) | V3::Enumeration(a) => a,
        }
    }
    /// The start value's text, from the attribute or (String, Binary) the `Start` element.
    fn start(&self) -> Option<&str> {
        let a = self.a();
        a.start.as_deref().or(a.start_element.as_ref().map(|s| s.value.as_str()))
    }
}

#[derive(Debug, Deserialize)]
struct A3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality")]
    causality: String,
    #[serde(rename = "@variability")]
    variability: String,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "@intermediateUpdate")]
    intermediate_update: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "Start")]
    start_element: Option<Start3>,
}

#[derive(Debug, Deserialize)]
struct Start3 {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Debug, Deserialize)]
struct ModelStructure3 {
    #[serde(rename = "Output", default)]
    outputs: Vec<Unknown3>,
    #[serde(rename = "InitialUnknown", default)]
    initial_unknowns: Vec<Unknown3>,
}

#[derive(Debug, Deserialize)]
struct Unknown3 {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

fn parse3(xml: &str) -> Md3 {
    quick_xml::de::from_str(xml).unwrap_or_else(|e| panic!("the FMI 3.0 description does not parse back: {e}\n{xml}"))
}

/// The same table's FMI 2.0 description, read loosely: per variable its attributes, its type element's name and
/// attributes; the `ModelStructure` unknowns as (index, dependencies).
#[derive(Debug, Deserialize)]
struct Md2 {
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: BTreeMap<String, String>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: BTreeMap<String, serde::de::IgnoredAny>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables2,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure2,
}

#[derive(Debug, Deserialize)]
struct ModelVariables2 {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<Sv2>,
}

#[derive(Debug, Deserialize)]
struct Sv2 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality")]
    causality: String,
    #[serde(rename = "@variability")]
    variability: String,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "$value")]
    type_element: TypeElement2,
}

#[derive(Debug, Deserialize)]
enum TypeElement2 {
    Real(BTreeMap<String, String>),
    Integer(BTreeMap<String, String>),
    Enumeration(BTreeMap<String, String>),
    Boolean(BTreeMap<String, String>),
    String(BTreeMap<String, String>),
}

impl TypeElement2 {
    fn attrs(&self) -> &BTreeMap<String, String> {
        match self {
            TypeElement2::Real(a)
            | TypeElement2::Integer(a)
            | TypeElement2::Enumeration(a)
            | TypeElement2::Boolean(a)
            | TypeElement2::String(a) => a,
        }
    }
    /// The FMI 3.0 element FMI 3.0 maps this FMI 2.0 type to.
    fn fmi3_type(&self) -> &'static str {
        match self {
            TypeElement2::Real(_) => "Float64",
            TypeElement2::Integer(_) => "Int32",
            TypeElement2::Enumeration(_) => "Enumeration",
            TypeElement2::Boolean(_) => "Boolean",
            TypeElement2::String(_) => "String",
        }
    }
}

#[derive(Debug, Deserialize)]
struct ModelStructure2 {
    #[serde(rename = "Outputs")]
    outputs: Unknowns2,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns2,
}

#[derive(Debug, Deserialize)]
struct Unknowns2 {
    #[serde(rename = "Unknown")]
    unknowns: Vec<BTreeMap<String, String>>,
}

/// The FMI 3.0 value-reference offsets of the layer's numbering (FMI 3.0 references are unique across types).
fn offset(fmi3_type: &str) -> u32 {
    match fmi3_type {
        "Float64" => 0,
        "Int32" | "Enumeration" => 10_000,
        "Boolean" => 20_000,
        "String" => 30_000,
        "Binary" => 40_000,
        other => panic!("no offset for {other}"),
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// `Ok` or the validator's messages: `xml` against the vendored `fmi3ModelDescription.xsd`, with lxml.
fn schema_errors(xml: &str) -> Result<(), String> {
    let root = workspace_root();
    let python = root.join(".venv/bin/python");
    assert!(python.is_file(), "{} is missing: run ./scripts/setup-venv (lxml validates the XML)", python.display());
    let xsd = root.join("crates/fmi-cs/schema/fmi-3.0/fmi3ModelDescription.xsd");
    let script = "import sys, lxml.etree as E\n\
        schema = E.XMLSchema(E.parse(sys.argv[1]))\n\
        ok = schema.validate(E.fromstring(sys.stdin.buffer.read()))\n\
        print(schema.error_log)\n\
        sys.exit(0 if ok else 1)\n";
    let mut child = std::process::Command::new(python)
        .args(["-c", script])
        .arg(xsd)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::io::Write::write_all(child.stdin.as_mut().unwrap(), xml.as_bytes()).unwrap();
    drop(child.stdin.take());
    let out = child.wait_with_output().unwrap();
    if out.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&out.stdout).into_owned())
    }
}

// ---------------------------------------------------------------------------------------------------------
// Tests

#[test]
fn the_toy_descriptions_validate_against_the_fmi3_schema() {
    for xml in [cli::generate3::<Toy>().unwrap(), cli::generate3::<ToyEvents>().unwrap()] {
        if let Err(e) = schema_errors(&xml) {
            panic!("the FMI 3.0 description breaks fmi3ModelDescription.xsd:\n{e}\n{xml}");
        }
    }
    // The check is not vacuous: an FMI 2.0 element in a 3.0 description is refused.
    let wrong = cli::generate3::<Toy>().unwrap().replace("<Float64 name=\"body.mass\"", "<Real name=\"body.mass\"");
    assert!(schema_errors(&wrong).is_err(), "a <Real> variable passed the FMI 3.0 schema");
}

#[test]
fn header_and_capabilities() {
    let md = parse3(&cli::generate3::<Toy>().unwrap());
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.naming, "structured");
    // One token for both standards: the 2.0 description's GUID, which the library checks.
    let md2: Md2 = quick_xml::de::from_str(&cli::generate::<Toy>().unwrap()).unwrap();
    assert_eq!(md.instantiation_token, md2.guid);
    assert_eq!(md.instantiation_token, Toy::guid());
    let cs = &md.co_simulation;
    assert_eq!(cs["@modelIdentifier"], "Toy3");
    // The capabilities both standards name are the same facts.
    for (fmi3, fmi2) in [
        ("@canHandleVariableCommunicationStepSize", "@canHandleVariableCommunicationStepSize"),
        ("@canGetAndSetFMUState", "@canGetAndSetFMUstate"),
        ("@canSerializeFMUState", "@canSerializeFMUstate"),
        ("@providesDirectionalDerivatives", "@providesDirectionalDerivative"),
        ("@maxOutputDerivativeOrder", "@maxOutputDerivativeOrder"),
    ] {
        assert_eq!(cs[fmi3], md2.co_simulation[fmi2], "{fmi3}");
    }
    for absent_in_the_layer in [
        "@providesAdjointDerivatives",
        "@providesIntermediateUpdate",
        "@mightReturnEarlyFromDoStep",
        "@canReturnEarlyAfterIntermediateUpdate",
        "@hasEventMode",
    ] {
        assert_eq!(cs[absent_in_the_layer], "false", "{absent_in_the_layer}");
    }
    assert!(!cs.contains_key("@fixedInternalStepSize"));
    // FMI 2.0 only: no such attributes in 3.0.
    assert!(!cs.contains_key("@canInterpolateInputs") && !cs.contains_key("@canNotUseMemoryManagementFunctions"));
    assert_eq!(md.unit_definitions.len(), md2.unit_definitions.len());
    let items: Vec<(&str, &str)> =
        md.type_definitions.types[0].items.iter().map(|i| (i["@name"].as_str(), i["@value"].as_str())).collect();
    assert_eq!(md.type_definitions.types[0].name, "RoadClass");
    assert_eq!(items, [("A", "1"), ("C", "3"), ("Custom", "9")]);
}

#[test]
fn fmi3_capabilities_and_intermediate_update_follow_the_model() {
    let md = parse3(&cli::generate3::<ToyEvents>().unwrap());
    let cs = &md.co_simulation;
    for declared in [
        "@providesAdjointDerivatives",
        "@providesIntermediateUpdate",
        "@mightReturnEarlyFromDoStep",
        "@canReturnEarlyAfterIntermediateUpdate",
        "@hasEventMode",
    ] {
        assert_eq!(cs[declared], "true", "{declared}");
    }
    assert_eq!(cs["@fixedInternalStepSize"].parse::<f64>().unwrap(), 0.0005);
    // Every continuous-time (Float64, continuous) input and output, and nothing else, is accessible in
    // Intermediate Update Mode: the standard allows the attribute on continuous-time variables only.
    for v in &md.model_variables.variables {
        let a = v.a();
        let continuous = v.type_name() == "Float64" && a.variability == "continuous";
        let expected = (continuous && matches!(a.causality.as_str(), "input" | "output")).then(|| "true".to_owned());
        assert_eq!(a.intermediate_update, expected, "{}", a.name);
    }
    assert!(md
        .model_variables
        .variables
        .iter()
        .any(|v| v.a().causality == "input" && v.a().intermediate_update.is_some()));
    assert!(md
        .model_variables
        .variables
        .iter()
        .any(|v| v.a().causality == "output" && v.a().intermediate_update.is_none()));
}

#[test]
fn time_comes_first_then_the_table_as_in_fmi2() {
    let md = parse3(&cli::generate3::<Toy>().unwrap());
    let md2: Md2 = quick_xml::de::from_str(&cli::generate::<Toy>().unwrap()).unwrap();
    let (time, rest) = md.model_variables.variables.split_first().unwrap();
    let t = time.a();
    assert_eq!(
        (time.type_name(), t.name.as_str(), t.value_reference, t.causality.as_str(), t.variability.as_str()),
        ("Float64", "time", 50_000, "independent", "continuous")
    );
    assert_eq!((t.unit.as_deref(), time.start()), (Some("s"), None));
    // FMI 2.0 has no Binary type: its description leaves that row out, the 3.0 one has it last, as the table.
    let (binary, rest) = rest.split_last().unwrap();
    assert_eq!((binary.type_name(), binary.a().name.as_str()), ("Binary", "road.crg.data"));
    assert_eq!(binary.start(), Some("CAFE000F"), "Binary start as xs:hexBinary");
    assert_eq!(rest.len(), md2.model_variables.variables.len());
    for (v3, v2) in rest.iter().zip(&md2.model_variables.variables) {
        let a = v3.a();
        let t2 = &v2.type_element;
        assert_eq!(a.name, v2.name);
        assert_eq!(v3.type_name(), t2.fmi3_type(), "{}", a.name);
        assert_eq!(
            (&a.description, &a.causality, &a.variability, &a.initial),
            (&v2.description, &v2.causality, &v2.variability, &v2.initial),
            "{}",
            a.name
        );
        let attr2 = |k: &str| t2.attrs().get(k).cloned();
        assert_eq!(v3.start().map(str::to_owned), attr2("@start"), "start of {}", a.name);
        assert_eq!((a.unit.clone(), a.display_unit.clone()), (attr2("@unit"), attr2("@displayUnit")), "{}", a.name);
        assert_eq!((a.min.clone(), a.max.clone()), (attr2("@min"), attr2("@max")), "{}", a.name);
        assert_eq!(a.declared_type, attr2("@declaredType"), "{}", a.name);
        assert_eq!(a.intermediate_update, None, "{}: the layer provides no intermediate update", a.name);
    }
    // The String start is a <Start> element, escaped and read back whole.
    let file = rest.iter().find(|v| v.a().name == "road.file").unwrap();
    assert_eq!(file.a().start, None);
    assert_eq!(file.start(), Some("a<b> & \"c\".crg"));
}

#[test]
fn value_references_are_unique_across_types_by_the_layer_numbering() {
    let md = parse3(&cli::generate3::<Toy>().unwrap());
    let mut seen = std::collections::BTreeSet::new();
    for v in &md.model_variables.variables {
        assert!(seen.insert(v.a().value_reference), "value reference {} twice", v.a().value_reference);
    }
    // time: past the five types' ranges, as the models use Real value reference 0.
    assert_eq!(md.model_variables.variables[0].a().value_reference, 50_000);
    for (v3, row) in md.model_variables.variables[1..].iter().zip(Toy::variables()) {
        assert_eq!(v3.a().value_reference, offset(v3.type_name()) + row.value_reference, "{}", row.name);
    }
}

#[test]
fn model_structure_by_value_reference_matches_fmi2_by_index() {
    let md = parse3(&cli::generate3::<Toy>().unwrap());
    let md2: Md2 = quick_xml::de::from_str(&cli::generate::<Toy>().unwrap()).unwrap();
    let vr_by_name: BTreeMap<&str, u32> =
        md.model_variables.variables.iter().map(|v| (v.a().name.as_str(), v.a().value_reference)).collect();
    // FMI 2.0 names a variable by its 1-based index in ModelVariables: translate to names, then to 3.0 references.
    let name_of = |index: &str| md2.model_variables.variables[index.parse::<usize>().unwrap() - 1].name.as_str();
    let translate = |u: &BTreeMap<String, String>| {
        let deps = u.get("@dependencies").map(|d| {
            let mut refs: Vec<u32> = d.split_whitespace().map(|i| vr_by_name[name_of(i)]).collect();
            refs.sort_unstable();
            refs.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
        });
        (vr_by_name[name_of(&u["@index"])], deps)
    };
    let fmi3 = |us: &[Unknown3]| us.iter().map(|u| (u.value_reference, u.dependencies.clone())).collect::<Vec<_>>();
    let outputs2: Vec<_> = md2.model_structure.outputs.unknowns.iter().map(translate).collect();
    let initial2: Vec<_> = md2.model_structure.initial_unknowns.unknowns.iter().map(translate).collect();
    assert_eq!(fmi3(&md.model_structure.outputs), outputs2);
    assert_eq!(fmi3(&md.model_structure.initial_unknowns), initial2);
    // And the facts themselves: heave feeds through from the road input, the load follows speed and mass.
    let heave = md.model_structure.outputs.iter().find(|u| u.value_reference == vr_by_name["body.heave"]).unwrap();
    assert_eq!(heave.dependencies.as_deref(), Some(vr_by_name["road.height"].to_string().as_str()));
    let load = md.model_structure.initial_unknowns.iter().find(|u| u.value_reference == vr_by_name["body.load"]);
    let expected = format!("{} {}", vr_by_name["body.mass"], vr_by_name["road.speed"]);
    assert_eq!(load.unwrap().dependencies.as_deref(), Some(expected.as_str()));
}

#[test]
fn a_table_that_declares_time_is_refused() {
    let panic = std::panic::catch_unwind(cli::generate3::<Clash>).unwrap_err();
    let message = panic.downcast_ref::<String>().unwrap();
    assert!(message.contains("Variable \"time\" is declared by the table"), "{message}");
}

#[test]
fn a_stale_fmi3_file_is_explained_with_its_command() {
    let dir = std::env::temp_dir().join(format!("fmi-cs-md3-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("modelDescription.xml");
    std::fs::write(&path, cli::generate3::<Toy>().unwrap()).unwrap();
    assert_eq!(cli::check_file_for::<Toy>(cli::Standard::Fmi3, &path), Ok(()));
    // The 2.0 description is not the 3.0 one.
    assert!(cli::check_file::<Toy>(&path).is_err());
    std::fs::write(&path, cli::generate3::<Toy>().unwrap().replace("sprung mass", "unsprung mass")).unwrap();
    let e = cli::check_file_for::<Toy>(cli::Standard::Fmi3, &path).unwrap_err();
    assert!(e.contains("out of date") && e.contains("cargo run --bin model-description -- --fmi3"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_fmi3_fmu_carries_the_libraries_under_platform_tuples() {
    let (linux, windows, arm) = (b"ELF linux".as_slice(), b"MZ windows".as_slice(), b"ELF arm".as_slice());
    let files = cli::fmu_entries_with::<Toy>(
        cli::Standard::Fmi3,
        &[("x86_64-linux", linux), ("x86_64-windows", windows), ("aarch64-linux", arm)],
    )
    .unwrap();
    let names: Vec<&str> = files.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "binaries/aarch64-linux/Toy3.so",
            "binaries/x86_64-linux/Toy3.so",
            "binaries/x86_64-windows/Toy3.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    assert_eq!(files["binaries/x86_64-windows/Toy3.dll"], windows);
    assert_eq!(String::from_utf8(files["modelDescription.xml"].clone()).unwrap(), cli::generate3::<Toy>().unwrap());
    // The same documentation as the FMI 2.0 FMU.
    let fmi2 = cli::fmu_entries_for::<Toy>(&[("linux64", linux)]).unwrap();
    assert_eq!(files["documentation/index.html"], fmi2["documentation/index.html"]);
    // FMI 2.0 platform names are not FMI 3.0 tuples, and the other way round.
    let e = cli::fmu_entries_with::<Toy>(cli::Standard::Fmi3, &[("linux64", linux)]).unwrap_err();
    assert!(e.contains("unknown platform \"linux64\"") && e.contains("x86_64-linux"), "{e}");
    assert!(cli::fmu_entries_for::<Toy>(&[("x86_64-linux", linux)]).is_err());
    if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        assert_eq!(cli::platform3(), Some(("x86_64-linux", "so")));
    }
}
