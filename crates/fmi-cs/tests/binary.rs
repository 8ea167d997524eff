//! Binary variables and FMI 3.0 value references on two toy tables: one with a Binary parameter, one without it.
//! The FMI 2.0 description leaves Binary out (so it equals the table without it); the variable lists show it.

use fmi_cs::description;
use fmi_cs::fmi2::{
    fmi3_value_reference, BaseType, Capabilities, Causality, Experiment, Kind, Log, Model, ModelInfo, ModelResult,
    Variability, Variable, FMI3_TIME_VALUE_REFERENCE, FMI3_VR_STRIDE,
};
use serde::{Deserialize, Serialize};

mod common;
use common::toy_info;

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct State {
    gain: f64,
    blob: Vec<u8>,
    count: i32,
    t: f64,
}

const INFO: ModelInfo = toy_info("Blob", Capabilities::LAYER);

macro_rules! toy {
    ($ty:ident, $count_vr:expr, [$($extra:expr),*]) => {
        #[derive(Clone, Debug, Default, Serialize, Deserialize)]
        pub struct $ty(State);

        impl $ty {
            const VARIABLES: &'static [Variable<$ty>] = &[
                Variable::real("gain", 1, "", Causality::Parameter, Variability::Fixed, |m| m.0.gain, None),
                $($extra,)*
                Variable {
                    name: "count",
                    value_reference: $count_vr,
                    description: "",
                    causality: Causality::Output,
                    variability: Variability::Discrete,
                    initial: None,
                    kind: Kind::Integer { min: None, max: None, get: |m| m.0.count, set: None },
                    initial_dependencies: None,
                    dependencies: &[],
                },
            ];
        }

        impl Model for $ty {
            fn info() -> &'static ModelInfo {
                &INFO
            }
            fn guid() -> &'static str {
                "{00000000-0000-5000-8000-000000000000}"
            }
            fn variables() -> &'static [Variable<Self>] {
                Self::VARIABLES
            }
            fn exit_initialization(&mut self, e: &Experiment, _: &mut dyn Log) -> ModelResult {
                self.0.t = e.start_time;
                Ok(())
            }
            fn do_step(&mut self, t: f64, h: f64, _: &mut dyn Log) -> ModelResult {
                self.0.t = t + h;
                Ok(())
            }
            fn time(&self) -> f64 {
                self.0.t
            }
        }
    };
}

toy!(Plain, 1, []);
toy!(
    WithBlob,
    1,
    [Variable {
        name: "blob",
        value_reference: 1,
        description: "bytes",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Binary {
            get: |m| m.0.blob.as_slice(),
            set: Some(|m, v| {
                m.0.blob = v.to_vec();
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    }]
);
toy!(TooHigh, FMI3_VR_STRIDE, []);

#[test]
fn the_fmi2_description_leaves_binary_variables_out() {
    assert!(description::check::<WithBlob>().is_empty(), "{:?}", description::check::<WithBlob>());
    let with = description::model_description_xml::<WithBlob>("");
    assert!(!with.contains("blob") && !with.contains("Binary"), "{with}");
    // Without the Binary row the 2.0 text is the same, so the output's ModelStructure index is that of the table
    // without it (the Binary row sits between the two in the table).
    assert_eq!(with, description::model_description_xml::<Plain>(""));
    assert_eq!(description::guid::<WithBlob>(), description::guid::<Plain>());
}

#[test]
fn the_variable_lists_show_binary_variables() {
    let markdown = description::variables_markdown::<WithBlob>();
    assert!(markdown.contains("| `blob` | parameter, fixed | Binary |  | empty | bytes |"), "{markdown}");
    let html = description::documentation_html::<WithBlob>();
    assert!(html.contains("<code>blob</code>") && html.contains("Binary"), "not in the HTML list");
}

#[test]
fn fmi3_value_references_are_unique_across_types() {
    let vrs: Vec<(BaseType, u32)> =
        WithBlob::variables().iter().map(|v| (v.base_type(), fmi3_value_reference(v))).collect();
    // Each 2.0 reference is 1; 3.0 adds the base type's offset.
    assert_eq!(vrs, [(BaseType::Real, 1), (BaseType::Binary, 40_001), (BaseType::Integer, 10_001)]);
    let offsets = [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String, BaseType::Binary]
        .map(BaseType::fmi3_offset);
    assert_eq!(offsets, [0, 10_000, 20_000, 30_000, 40_000]);
    // Below the time's reference, whatever the 2.0 reference the check lets through.
    assert!(offsets.iter().all(|o| o + FMI3_VR_STRIDE - 1 < FMI3_TIME_VALUE_REFERENCE));
}

#[test]
fn a_value_reference_of_ten_thousand_is_refused() {
    let problems = description::check::<TooHigh>().join("\n");
    assert!(problems.contains("\"count\" has value reference 10000, not below 10000"), "{problems}");
}
