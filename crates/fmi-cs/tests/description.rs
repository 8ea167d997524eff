//! `modelDescription.xml`, GUID, documentation and FMU packaging, checked on toy models defined here
//! (every kind of variable, an enumeration, units). The committed descriptions of the workspace's FMUs are
//! checked by their own crates' tests.

use fmi_cs::description::{self, cli};
use fmi_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, DisplayUnit, EnumItem, EnumType, Experiment, Initial, Kind, Log, Model,
    ModelInfo, ModelResult, Unit, Variability, Variable,
};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};

// ---------------------------------------------------------------------------------------------------------
// Toy models

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ToyState {
    mass: f64,
    stiffness: f64,
    tiny: f64,
    third: f64,
    huge: f64,
    speed: f64,
    road_class: i32,
    seed: i32,
    engine_on: bool,
    lift_off: bool,
    heave: f64,
    load_share: f64,
    count: i32,
    time: f64,
}

impl Default for ToyState {
    fn default() -> Self {
        Self {
            mass: 1013.0,
            stiffness: 0.1 + 0.2,
            tiny: 5e-324,
            third: 1.0 / 3.0,
            huge: 1.7976931348623157e308,
            speed: 16.666666666666668,
            road_class: 3,
            seed: -7,
            engine_on: true,
            lift_off: false,
            heave: 0.0,
            load_share: 0.5,
            count: 0,
            time: 0.0,
        }
    }
}

const UNITS: &[Unit] = &[
    Unit { name: "1", base: [0; 8], factor: 1.0, display_units: &[] },
    Unit { name: "kg", base: [1, 0, 0, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] },
    Unit {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        factor: 1.0,
        display_units: &[DisplayUnit { name: "mm", factor: 1000.0, offset: 0.0 }],
    },
    Unit { name: "N/m", base: [1, 0, -2, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0, 0, 0, 0, 0],
        factor: 1.0,
        display_units: &[DisplayUnit { name: "km/h", factor: 3.6, offset: 0.0 }],
    },
    Unit {
        name: "K",
        base: [0, 0, 0, 0, 1, 0, 0, 0],
        factor: 1.0,
        display_units: &[DisplayUnit { name: "degC", factor: 1.0, offset: -273.15 }],
    },
];

const ENUMS: &[EnumType] = &[EnumType {
    name: "RoadClass",
    description: "ISO 8608 <class> & \"custom\"",
    items: &[
        EnumItem { name: "A", value: 1, description: "very good" },
        EnumItem { name: "B", value: 2, description: "" },
        EnumItem { name: "C", value: 3, description: "average" },
        EnumItem { name: "Custom", value: 9, description: "from road.roughness" },
    ],
}];

/// Defines a toy model type whose table differs only in the given mass description (for the GUID tests).
macro_rules! toy_model {
    ($ty:ident, $mass_description:expr) => {
        #[derive(Clone, Debug, Default, Serialize, Deserialize)]
        pub struct $ty(ToyState);

        impl $ty {
            const INFO: ModelInfo = ModelInfo {
                model_name: "Toy",
                model_identifier: "Toy",
                description: "A toy <model> & its \"description\"",
                author: "Tester",
                version: "1.2.3",
                license: "MIT",
                capabilities: Capabilities::LAYER,
                default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
                units: UNITS,
                enum_types: ENUMS,
                generation_tool: fmi_cs::description::GENERATION_TOOL,
                log_categories: &[("logRoad", "Road generator <messages>")],
            };

            const VARIABLES: &'static [Variable<$ty>] = &[
                Variable {
                    name: "body.mass",
                    value_reference: 0,
                    description: $mass_description,
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("kg"),
                        display_unit: None,
                        min: Some(0.0),
                        max: None,
                        get: |m| m.0.mass,
                        set: Some(|m, v| {
                            m.0.mass = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "suspension.stiffness",
                    value_reference: 1,
                    description: "awkward float 0.1 + 0.2",
                    causality: Causality::Parameter,
                    variability: Variability::Tunable,
                    initial: Some(Initial::Exact),
                    kind: Kind::Real {
                        unit: Some("N/m"),
                        display_unit: None,
                        min: Some(5e-324),
                        max: Some(f64::MAX),
                        get: |m| m.0.stiffness,
                        set: Some(|m, v| {
                            m.0.stiffness = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "odd.tiny",
                    value_reference: 2,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Real {
                        unit: None,
                        display_unit: None,
                        min: None,
                        max: None,
                        get: |m| m.0.tiny,
                        set: Some(|m, v| {
                            m.0.tiny = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "odd.third",
                    value_reference: 3,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("1"),
                        display_unit: None,
                        min: Some(-1e-5),
                        max: Some(1e20),
                        get: |m| m.0.third,
                        set: Some(|m, v| {
                            m.0.third = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "odd.huge",
                    value_reference: 4,
                    description: "",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("K"),
                        display_unit: Some("degC"),
                        min: None,
                        max: None,
                        get: |m| m.0.huge,
                        set: Some(|m, v| {
                            m.0.huge = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "vehicle.speed",
                    value_reference: 5,
                    description: "forward speed",
                    causality: Causality::Input,
                    variability: Variability::Continuous,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("m/s"),
                        display_unit: Some("km/h"),
                        min: Some(0.0),
                        max: None,
                        get: |m| m.0.speed,
                        set: Some(|m, v| {
                            m.0.speed = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "road.class",
                    value_reference: 0,
                    description: "ISO 8608 class",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Enumeration {
                        type_name: "RoadClass",
                        get: |m| m.0.road_class,
                        set: Some(|m, v| {
                            m.0.road_class = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "road.seed",
                    value_reference: 1,
                    description: "seed",
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Integer {
                        min: Some(-100),
                        max: Some(100),
                        get: |m| m.0.seed,
                        set: Some(|m, v| {
                            m.0.seed = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "engine.on",
                    value_reference: 0,
                    description: "engine running",
                    causality: Causality::Parameter,
                    variability: Variability::Tunable,
                    initial: None,
                    kind: Kind::Boolean {
                        get: |m| m.0.engine_on,
                        set: Some(|m, v| {
                            m.0.engine_on = v;
                            Ok(())
                        }),
                    },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "body.heave",
                    value_reference: 6,
                    description: "heave of the CG",
                    causality: Causality::Output,
                    variability: Variability::Continuous,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("m"),
                        display_unit: Some("mm"),
                        min: None,
                        max: None,
                        get: |m| m.0.heave,
                        set: None,
                    },
                    initial_dependencies: Some(&["vehicle.speed", "body.mass"]),
                    dependencies: &[],
                },
                Variable {
                    name: "tire.liftOff",
                    value_reference: 1,
                    description: "a tyre lifted off",
                    causality: Causality::Output,
                    variability: Variability::Discrete,
                    initial: Some(Initial::Exact),
                    kind: Kind::Boolean { get: |m| m.0.lift_off, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
                Variable {
                    name: "vehicle.frontAxleLoadShare",
                    value_reference: 7,
                    description: "static front share",
                    causality: Causality::CalculatedParameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: Kind::Real {
                        unit: Some("1"),
                        display_unit: None,
                        min: Some(0.0),
                        max: Some(1.0),
                        get: |m| m.0.load_share,
                        set: None,
                    },
                    initial_dependencies: Some(&["body.mass"]),
                    dependencies: &[],
                },
                Variable {
                    name: "road.count",
                    value_reference: 2,
                    description: "samples so far",
                    causality: Causality::Output,
                    variability: Variability::Discrete,
                    initial: Some(Initial::Approx),
                    kind: Kind::Integer { min: None, max: None, get: |m| m.0.count, set: None },
                    initial_dependencies: Some(&[]),
                    dependencies: &[],
                },
                Variable {
                    name: "comfort.reaction",
                    value_reference: 3,
                    description: "ISO 2631 reaction",
                    causality: Causality::Output,
                    variability: Variability::Discrete,
                    initial: None,
                    kind: Kind::Enumeration { type_name: "RoadClass", get: |m| m.0.road_class, set: None },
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

toy_model!(Toy, "sprung mass <kg> & \"more\"");
toy_model!(ToySame, "sprung mass <kg> & \"more\"");
toy_model!(ToyChanged, "sprung mass <kg> & \"more\"!");

// ---------------------------------------------------------------------------------------------------------
// What the XML parses back into (only the parts the tests look at)

#[derive(Debug, Deserialize)]
struct Md {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: String,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: BTreeMap<String, String>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: BTreeMap<String, String>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Debug, Deserialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<XUnit>,
}

#[derive(Debug, Deserialize)]
struct XUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base: BTreeMap<String, String>,
    #[serde(rename = "DisplayUnit", default)]
    display_units: Vec<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleType>,
}

#[derive(Debug, Deserialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "Enumeration")]
    enumeration: XEnumeration,
}

#[derive(Debug, Deserialize)]
struct XEnumeration {
    #[serde(rename = "Item")]
    items: Vec<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<Sv>,
}

#[derive(Debug, Deserialize)]
struct Sv {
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
    #[serde(rename = "Real")]
    real: Option<BTreeMap<String, String>>,
    #[serde(rename = "Integer")]
    integer: Option<BTreeMap<String, String>>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<BTreeMap<String, String>>,
    #[serde(rename = "Boolean")]
    boolean: Option<BTreeMap<String, String>>,
    #[serde(rename = "String")]
    string: Option<BTreeMap<String, String>>,
}

impl Sv {
    fn base_type(&self) -> &'static str {
        match (&self.real, &self.integer, &self.enumeration, &self.boolean, &self.string) {
            (Some(_), None, None, None, None) => "Real",
            (None, Some(_), None, None, None) | (None, None, Some(_), None, None) => "Integer",
            (None, None, None, Some(_), None) => "Boolean",
            (None, None, None, None, Some(_)) => "String",
            _ => panic!("{} must have exactly one type element", self.name),
        }
    }
    fn attrs(&self) -> &BTreeMap<String, String> {
        [&self.real, &self.integer, &self.enumeration, &self.boolean, &self.string]
            .into_iter()
            .flatten()
            .next()
            .unwrap()
    }
    fn start(&self) -> Option<&str> {
        self.attrs().get("@start").map(String::as_str)
    }
}

#[derive(Debug, Deserialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Debug, Deserialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<XUnknown>,
}

#[derive(Debug, Deserialize)]
struct XUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

fn parse(xml: &str) -> Md {
    quick_xml::de::from_str(xml).unwrap_or_else(|e| panic!("the description does not parse back: {e}\n{xml}"))
}

fn parse_f64(s: &str) -> f64 {
    match s {
        "INF" => f64::INFINITY,
        "-INF" => f64::NEG_INFINITY,
        s => s.parse().unwrap_or_else(|e| panic!("{s:?} is not a double: {e}")),
    }
}

// ---------------------------------------------------------------------------------------------------------
// Tests

#[test]
fn toy_table_is_consistent() {
    assert_eq!(description::check::<Toy>(), Vec::<String>::new());
}

#[test]
fn xml_is_deterministic_and_formatted() {
    let a = description::model_description_xml::<Toy>("{guid}");
    let b = description::model_description_xml::<Toy>("{guid}");
    assert_eq!(a, b);
    assert!(a.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription "), "{a}");
    assert!(a.ends_with("</fmiModelDescription>\n"));
    assert!(!a.ends_with("\n\n"));
    assert!(!a.contains('\t') && !a.contains('\r'));
    for line in a.lines().skip(1) {
        let indent = line.len() - line.trim_start().len();
        assert_eq!(indent % 2, 0, "indentation is not a multiple of 2: {line:?}");
    }
    assert!(a.contains("\n  <CoSimulation "), "{a}");
    assert!(a.contains("\n    <ScalarVariable "), "{a}");
    assert!(a.contains("\n      <Real "), "{a}");
    // Schema order of the top-level elements.
    let order = [
        "<CoSimulation",
        "<UnitDefinitions",
        "<TypeDefinitions",
        "<LogCategories",
        "<DefaultExperiment",
        "<ModelVariables",
        "<ModelStructure",
    ];
    let positions: Vec<usize> = order.iter().map(|e| a.find(e).unwrap_or_else(|| panic!("{e} missing"))).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "elements out of schema order");
}

#[test]
fn header_capabilities_units_types_categories() {
    let xml = description::model_description_xml::<Toy>("{guid}");
    let md = parse(&xml);
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "Toy");
    assert_eq!(md.guid, "{guid}");
    assert_eq!(md.description, "A toy <model> & its \"description\"");
    assert_eq!(md.generation_tool, format!("fmi-cs {}", env!("CARGO_PKG_VERSION")));
    assert_eq!(md.naming, "structured");
    assert_eq!(md.event_indicators, 0);

    let cs = &md.co_simulation;
    let expect = [
        ("@modelIdentifier", "Toy"),
        ("@needsExecutionTool", "false"),
        ("@canHandleVariableCommunicationStepSize", "true"),
        ("@canInterpolateInputs", "false"),
        ("@maxOutputDerivativeOrder", "0"),
        ("@canBeInstantiatedOnlyOncePerProcess", "false"),
        ("@canNotUseMemoryManagementFunctions", "true"),
        ("@canGetAndSetFMUstate", "true"),
        ("@canSerializeFMUstate", "true"),
        ("@providesDirectionalDerivative", "false"),
    ];
    for (k, v) in expect {
        assert_eq!(cs.get(k).map(String::as_str), Some(v), "CoSimulation {k}");
    }
    assert_eq!(cs.len(), expect.len());

    let units = &md.unit_definitions.units;
    assert_eq!(units.iter().map(|u| u.name.as_str()).collect::<Vec<_>>(), ["1", "kg", "m", "N/m", "m/s", "K"]);
    assert!(units[0].base.is_empty(), "dimensionless: empty BaseUnit");
    assert_eq!(units[3].base, BTreeMap::from([("@kg".into(), "1".into()), ("@s".into(), "-2".into())]));
    assert_eq!(units[4].display_units[0].get("@name").unwrap(), "km/h");
    assert_eq!(parse_f64(&units[4].display_units[0]["@factor"]), 3.6);
    assert_eq!(units[4].display_units[0].get("@offset"), None);
    assert_eq!(parse_f64(&units[5].display_units[0]["@offset"]), -273.15);

    let types = &md.type_definitions.types;
    assert_eq!(types.len(), 1);
    assert_eq!(types[0].name, "RoadClass");
    assert_eq!(types[0].description, "ISO 8608 <class> & \"custom\"");
    let items: Vec<(&str, &str)> =
        types[0].enumeration.items.iter().map(|i| (i["@name"].as_str(), i["@value"].as_str())).collect();
    assert_eq!(items, [("A", "1"), ("B", "2"), ("C", "3"), ("Custom", "9")]);
    assert_eq!(types[0].enumeration.items[1].get("@description"), None, "empty descriptions are left out");

    let categories: Vec<&str> = md.log_categories.categories.iter().map(|c| c["@name"].as_str()).collect();
    let mut expected: Vec<&str> = description::STANDARD_LOG_CATEGORIES.iter().map(|c| c.0).collect();
    assert_eq!(
        expected,
        ["logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logAll"]
    );
    expected.push("logRoad");
    assert_eq!(categories, expected);

    let de = &md.default_experiment;
    assert_eq!(parse_f64(&de["@startTime"]), 0.0);
    assert_eq!(parse_f64(&de["@stopTime"]), 60.0);
    assert_eq!(parse_f64(&de["@stepSize"]), 0.001);
    assert!(!de.contains_key("@tolerance"));
}

#[test]
fn variables_in_table_order_with_start_values_from_default() {
    let md = parse(&description::model_description_xml::<Toy>(""));
    let vars = Toy::variables();
    let default = Toy::default();
    let xs = &md.model_variables.variables;
    assert_eq!(xs.len(), vars.len());
    for (x, v) in xs.iter().zip(vars) {
        assert_eq!(x.name, v.name);
        assert_eq!(x.value_reference, v.value_reference);
        assert_eq!(x.description.as_deref().unwrap_or(""), v.description);
        let initial = v.initial.map(|i| format!("{i:?}").to_lowercase());
        assert_eq!(x.initial, initial, "{}", v.name);
        assert_eq!(x.causality.to_lowercase(), format!("{:?}", v.causality).to_lowercase());
        assert_eq!(x.variability, format!("{:?}", v.variability).to_lowercase());
        // FMI 2.0: start for inputs and initial exact/approx (parameters default to exact), never for calculated.
        let calculated = matches!(v.initial, Some(Initial::Calculated))
            || (v.initial.is_none()
                && matches!(v.causality, Causality::Output | Causality::CalculatedParameter)
                && v.variability != Variability::Constant);
        assert_eq!(x.start().is_none(), calculated, "start of {}", v.name);
        match &v.kind {
            Kind::Real { unit, display_unit, min, max, get, .. } => {
                let a = x.real.as_ref().expect("Real");
                assert_eq!(a.get("@unit").map(String::as_str), *unit);
                assert_eq!(a.get("@displayUnit").map(String::as_str), *display_unit);
                assert_eq!(a.get("@min").map(|s| parse_f64(s).to_bits()), min.map(f64::to_bits), "{}", v.name);
                assert_eq!(a.get("@max").map(|s| parse_f64(s).to_bits()), max.map(f64::to_bits), "{}", v.name);
                if let Some(s) = x.start() {
                    assert_eq!(parse_f64(s).to_bits(), get(&default).to_bits(), "start of {} = {s}", v.name);
                }
            }
            Kind::Integer { min, max, get, .. } => {
                let a = x.integer.as_ref().expect("Integer");
                assert_eq!(a.get("@min").map(|s| s.parse::<i32>().unwrap()), *min);
                assert_eq!(a.get("@max").map(|s| s.parse::<i32>().unwrap()), *max);
                if let Some(s) = x.start() {
                    assert_eq!(s.parse::<i32>().unwrap(), get(&default));
                }
            }
            Kind::Enumeration { type_name, get, .. } => {
                let a = x.enumeration.as_ref().expect("Enumeration");
                assert_eq!(a["@declaredType"], *type_name);
                if let Some(s) = x.start() {
                    assert_eq!(s.parse::<i32>().unwrap(), get(&default));
                }
            }
            Kind::Boolean { get, .. } => {
                x.boolean.as_ref().expect("Boolean");
                if let Some(s) = x.start() {
                    assert_eq!(s.parse::<bool>().unwrap(), get(&default));
                }
            }
            Kind::String { get, .. } => {
                x.string.as_ref().expect("String");
                if let Some(s) = x.start() {
                    assert_eq!(s, get(&default));
                }
            }
            Kind::Binary { .. } => unreachable!("the FMI 2.0 description has no Binary variable"),
        }
    }
    // Spot checks of the exact text of awkward floats.
    let by_name: BTreeMap<&str, &Sv> = xs.iter().map(|x| (x.name.as_str(), x)).collect();
    assert_eq!(by_name["suspension.stiffness"].start(), Some("0.30000000000000004"));
    assert_eq!(by_name["odd.tiny"].start(), Some("5e-324"));
    assert_eq!(by_name["odd.huge"].start(), Some("1.7976931348623157e308"));
    assert_eq!(by_name["body.mass"].start(), Some("1013"));
    assert_eq!(by_name["vehicle.speed"].start(), Some("16.666666666666668"));
    assert_eq!(by_name["engine.on"].start(), Some("true"));
    assert_eq!(by_name["tire.liftOff"].start(), Some("false"));
    assert_eq!(by_name["road.count"].start(), Some("0"));
    assert_eq!(by_name["road.class"].start(), Some("3"));
    assert_eq!(by_name["body.heave"].start(), None);
    assert_eq!(by_name["vehicle.speed"].initial, None, "inputs have no initial");
}

#[test]
fn value_references_unique_per_base_type() {
    let md = parse(&description::model_description_xml::<Toy>(""));
    let mut seen = BTreeSet::new();
    for x in &md.model_variables.variables {
        assert!(seen.insert((x.base_type(), x.value_reference)), "{} repeats a value reference", x.name);
    }
    // The toy reuses numbers across base types on purpose.
    assert!(seen.contains(&("Real", 0)) && seen.contains(&("Integer", 0)) && seen.contains(&("Boolean", 0)));
}

#[test]
fn model_structure_indices_point_at_the_right_variables() {
    let md = parse(&description::model_description_xml::<Toy>(""));
    let xs = &md.model_variables.variables;
    let name_at = |i: usize| xs[i - 1].name.as_str();
    let index_of = |n: &str| xs.iter().position(|x| x.name == n).unwrap() + 1;

    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    let names: Vec<&str> = outputs.iter().map(|u| name_at(u.index)).collect();
    assert_eq!(names, ["body.heave", "tire.liftOff", "road.count", "comfort.reaction"]);
    assert!(outputs.iter().all(|u| xs[u.index - 1].causality == "output"));
    assert!(outputs.iter().all(|u| u.dependencies.as_deref() == Some("")), "no direct feedthrough");
    assert!(outputs.windows(2).all(|w| w[0].index < w[1].index));

    // FMI 2.0: outputs with initial approx/calculated and calculated parameters, by ascending index.
    let initial = &md.model_structure.initial_unknowns.as_ref().unwrap().unknowns;
    let names: Vec<&str> = initial.iter().map(|u| name_at(u.index)).collect();
    assert_eq!(names, ["body.heave", "vehicle.frontAxleLoadShare", "road.count", "comfort.reaction"]);
    assert!(initial.windows(2).all(|w| w[0].index < w[1].index));
    let deps: BTreeMap<&str, Option<&str>> =
        initial.iter().map(|u| (name_at(u.index), u.dependencies.as_deref())).collect();
    let heave = format!("{} {}", index_of("body.mass"), index_of("vehicle.speed"));
    assert_eq!(deps["body.heave"], Some(heave.as_str()), "sorted ascending, not in table order");
    assert_eq!(deps["vehicle.frontAxleLoadShare"], Some(index_of("body.mass").to_string().as_str()));
    assert_eq!(deps["road.count"], Some(""));
    assert_eq!(deps["comfort.reaction"], None, "None: attribute omitted");
    let xml = description::model_description_xml::<Toy>("");
    assert!(!xml.contains("dependenciesKind"));
}

#[test]
fn guid_follows_content() {
    let g = description::guid::<Toy>();
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    let uuid = uuid::Uuid::parse_str(&g[1..37]).unwrap();
    assert_eq!(uuid.get_version_num(), 5);
    assert_eq!(g, description::guid::<Toy>(), "deterministic");
    assert_eq!(g, description::guid::<ToySame>(), "same content, same GUID");
    assert_ne!(g, description::guid::<ToyChanged>(), "a changed description changes the GUID");
    // The description embeds whatever GUID it is given; M::guid() is the content GUID.
    assert_eq!(Toy::guid(), g);
    assert_eq!(parse(&cli::generate::<Toy>().unwrap()).guid, g);
}

#[test]
fn html_is_escaped_and_self_contained() {
    let html = description::documentation_html::<Toy>();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.ends_with("</html>\n"));
    assert_eq!(html, description::documentation_html::<Toy>());
    assert!(html.contains("A toy &lt;model&gt; &amp; its &quot;description&quot;"));
    assert!(html.contains("sprung mass &lt;kg&gt; &amp; &quot;more&quot;"));
    assert!(html.contains("ISO 8608 &lt;class&gt; &amp; &quot;custom&quot;"));
    assert!(html.contains("Road generator &lt;messages&gt;"));
    for raw in ["<model>", "<kg>", "<class>", "<messages>", "\"more\""] {
        assert!(!html.contains(raw), "unescaped {raw}");
    }
    let lower = html.to_lowercase();
    for forbidden in ["<script", "<link", "src=", "http:", "https:", "@import", "url("] {
        assert!(!lower.contains(forbidden), "not self-contained: {forbidden}");
    }
    for name in Toy::variables().iter().map(|v| v.name) {
        assert!(html.contains(&format!("<code>{name}</code>")), "{name} missing");
    }
    for section in [
        "Parameters",
        "Calculated parameters",
        "Inputs",
        "Outputs",
        "Enumeration types",
        "Default experiment",
        "canGetAndSetFMUstate",
    ] {
        assert!(html.contains(section), "{section} missing");
    }
    assert!(html.contains("16.666666666666668"));
    assert!(html.contains("C (3)"), "enumeration start shown by item name");
}

#[test]
fn fmu_is_reproducible_and_well_formed() {
    let lib = b"\x7fELF not really a library".to_vec();
    let files = cli::fmu_entries::<Toy>(&lib).unwrap();
    let a = cli::zip_bytes(&files).unwrap();
    let b = cli::zip_bytes(&cli::fmu_entries::<Toy>(&lib).unwrap()).unwrap();
    assert_eq!(a, b, "same input, same bytes");

    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
    let names: Vec<String> = archive.file_names().map(|n| n.unwrap().into_owned()).collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(names.len(), 3);
    let (platform, ext) = cli::platform().unwrap();
    let mut expected = vec![
        format!("binaries/{platform}/Toy.{ext}"),
        "documentation/index.html".into(),
        "modelDescription.xml".into(),
    ];
    expected.sort();
    assert_eq!(sorted, expected);
    for (i, expected_name) in expected.iter().enumerate() {
        let mut f = archive.by_index(i).unwrap();
        let name = f.name().unwrap().into_owned();
        assert_eq!(&name, expected_name, "entries in sorted order");
        assert_eq!(f.compression(), zip::CompressionMethod::Deflated);
        assert_eq!(f.unix_mode().map(|m| m & 0o7777), Some(0o644));
        assert!(f.is_file());
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut f, &mut bytes).unwrap();
        assert_eq!(bytes, files[&name]);
    }
}

// A table that breaks rules is reported, every problem in one list.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Broken(ToyState);

impl Broken {
    const INFO: ModelInfo = ModelInfo { model_identifier: "1bad", log_categories: &[("logAll", "again")], ..Toy::INFO };
    const VARIABLES: &'static [Variable<Broken>] = &[
        Variable {
            name: "a",
            value_reference: 0,
            description: "",
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: Some(Initial::Exact),
            kind: Kind::Real {
                unit: Some("furlong"),
                display_unit: None,
                min: Some(20.0),
                max: None,
                get: |m| m.0.speed,
                set: None,
            },
            initial_dependencies: None,
            dependencies: &[],
        },
        Variable {
            name: "a",
            value_reference: 0,
            description: "",
            causality: Causality::Parameter,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real {
                unit: Some("m"),
                display_unit: Some("km/h"),
                min: None,
                max: None,
                get: |m| m.0.mass,
                set: None,
            },
            initial_dependencies: None,
            dependencies: &[],
        },
        Variable {
            name: "b.2x",
            value_reference: 0,
            description: "",
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Enumeration { type_name: "Nope", get: |_| 0, set: None },
            initial_dependencies: Some(&["missing", "b.2x"]),
            dependencies: &[],
        },
    ];
}

impl Model for Broken {
    fn info() -> &'static ModelInfo {
        &Self::INFO
    }
    fn guid() -> &'static str {
        "{not-a-content-guid}"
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

#[test]
fn broken_tables_are_reported() {
    let problems = description::check::<Broken>().join("\n");
    for expected in [
        "modelIdentifier \"1bad\"",
        "Log category \"logAll\" is declared twice",
        "Variable name \"a\" is not unique",
        "share value reference 0",
        "causality parameter with variability continuous",
        "initial exact is not allowed for causality input",
        "unit \"furlong\"",
        "display unit \"km/h\", which unit \"m\" does not declare",
        "start 16.666666666666668 outside",
        "\"b.2x\" is not a structured FMI name",
        "is not Real and so cannot be continuous",
        "enumeration type \"Nope\"",
        "depends on \"missing\", which is not in the table",
        "\"b.2x\" depends on \"b.2x\" at initialisation",
    ] {
        assert!(problems.contains(expected), "expected a problem with {expected:?} in:\n{problems}");
    }
    let panic = std::panic::catch_unwind(|| description::model_description_xml::<Broken>("")).unwrap_err();
    let message = panic.downcast_ref::<String>().unwrap();
    assert!(message.contains("is inconsistent") && message.contains("furlong"), "{message}");
}

#[test]
fn guid_mismatch_and_stale_file_are_explained() {
    // Broken's guid() is not its content GUID (and its table is broken, so generation would panic first);
    // use Toy for the file check instead.
    let dir = std::env::temp_dir().join(format!("vehicle-ride-md-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("modelDescription.xml");
    std::fs::write(&path, cli::generate::<Toy>().unwrap()).unwrap();
    assert_eq!(cli::check_file::<Toy>(&path), Ok(()));
    let stale = cli::generate::<Toy>().unwrap().replace("sprung mass", "unsprung mass");
    std::fs::write(&path, stale).unwrap();
    let e = cli::check_file::<Toy>(&path).unwrap_err();
    assert!(e.contains("out of date") && e.contains("cargo run --bin model-description"), "{e}");
    assert!(e.contains("committed:") && e.contains("unsprung mass"), "{e}");
    std::fs::remove_file(&path).unwrap();
    let e = cli::check_file::<Toy>(&path).unwrap_err();
    assert!(e.contains("cargo run --bin model-description"), "{e}");
    let _ = std::fs::remove_dir(&dir);
}
