//! `Model::prepare_reads`: the layer calls it once before the first `fmi2Get*` (Real, Integer, Boolean, String)
//! that follows any other call on the instance, never for a get the state table refuses, and never otherwise.
//!
//! Model: a value decaying as `x' = −x`, read as `y = gain·x`; it counts the calls of the hook.

use fmi_cs::fmi2::instance::InstantiateArgs;
use fmi_cs::fmi2::types::{fmi2Boolean, fmi2Status, fmi2StatusKind, fmi2Type};
use fmi_cs::fmi2::*;
use serde::{Deserialize, Serialize};

mod common;
use common::toy_info;

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct Decay {
    gain: f64,
    x: f64,
    t: f64,
    prepares: u32,
    /// The `values` of the last prepare_reads.
    hint: usize,
}

const VR_GAIN: u32 = 0;
const VR_Y: u32 = 1;
const VR_ON: u32 = 0;
const VR_STEPS: u32 = 0;
const VR_NAME: u32 = 0;

static VARIABLES: &[Variable<Decay>] = &[
    Variable::real(
        "gain",
        VR_GAIN,
        "",
        Causality::Parameter,
        Variability::Tunable,
        |m| m.gain,
        Some(|m, v| {
            m.gain = v;
            Ok(())
        }),
    ),
    Variable::real("y", VR_Y, "", Causality::Output, Variability::Continuous, |m| m.gain * m.x, None),
    Variable {
        name: "on",
        value_reference: VR_ON,
        description: "",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: None,
        kind: Kind::Boolean { get: |m| m.x > 0.0, set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "steps",
        value_reference: VR_STEPS,
        description: "",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: None,
        kind: Kind::Integer { min: None, max: None, get: |m| (m.t * 10.0).round() as i32, set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "name",
        value_reference: VR_NAME,
        description: "",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::String { get: |_| "decay", set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
];

static INFO: ModelInfo = ModelInfo { description: "x' = -x", ..toy_info("Decay", Capabilities::LAYER) };

impl Model for Decay {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn guid() -> &'static str {
        "{5d1f0b6e-0c64-4c1e-9d0a-2f6b7c1e0a13}"
    }
    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }
    fn exit_initialization(&mut self, experiment: &Experiment, _: &mut dyn Log) -> ModelResult {
        self.t = experiment.start_time;
        self.x = 1.0;
        Ok(())
    }
    fn do_step(&mut self, current_time: f64, step: f64, _: &mut dyn Log) -> ModelResult {
        self.x *= (-step).exp();
        self.t = current_time + step;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn prepare_reads(&mut self, values: usize) {
        self.prepares += 1;
        self.hint = values;
    }
}

fn instance() -> Box<Instance<Decay>> {
    Instance::<Decay>::instantiate(InstantiateArgs {
        instance_name: Ok("decay"),
        fmu_type: fmi2Type::fmi2CoSimulation,
        guid: Ok(Decay::guid()),
        resource_location: None,
        callbacks: None,
        visible: false,
        logging_on: false,
    })
    .expect("instantiate")
}

fn y(i: &mut Instance<Decay>) -> f64 {
    let mut v = [0.0];
    assert_eq!(i.get_real(Ok(&[VR_Y]), Ok(&mut v)), Status::Ok);
    v[0]
}

#[test]
fn the_hook_runs_once_before_each_run_of_reads() {
    let mut i = instance();
    assert_eq!(i.set_real(Ok(&[VR_GAIN]), Ok(&[2.0])), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.model().prepares, 0, "no read yet");
    // One run of reads of every base type: one call of the hook.
    assert_eq!(y(&mut i), 0.0, "x is set on leaving initialization mode");
    let (mut n, mut b, mut s) = ([0], [0 as fmi2Boolean], [std::ptr::null()]);
    assert_eq!(i.get_integer(Ok(&[VR_STEPS]), Ok(&mut n)), Status::Ok);
    assert_eq!(i.get_boolean(Ok(&[VR_ON]), Ok(&mut b)), Status::Ok);
    assert_eq!(i.get_string(Ok(&[VR_NAME]), Ok(&mut s)), Status::Ok);
    assert_eq!(y(&mut i), 0.0, "x is set on leaving initialization mode");
    assert_eq!(i.model().prepares, 1);
    // Every other call, whatever it does or returns, ends the run: the next read prepares again.
    let mut count = 1;
    let mut other_call = |i: &mut Instance<Decay>, call: &dyn Fn(&mut Instance<Decay>) -> Status, status: Status| {
        assert_eq!(call(i), status);
        let before = y(i);
        assert_eq!(y(i), before);
        count += 1;
        assert_eq!(i.model().prepares, count);
    };
    other_call(&mut i, &|i| i.exit_initialization_mode(), Status::Ok);
    other_call(&mut i, &|i| i.do_step(0.0, 0.5, true), Status::Ok);
    other_call(&mut i, &|i| i.set_real(Ok(&[VR_GAIN]), Ok(&[3.0])), Status::Ok);
    other_call(&mut i, &|i| i.get_real_status(fmi2StatusKind::fmi2LastSuccessfulTime, Ok(&mut 0.0)), Status::Ok);
    other_call(&mut i, &|i| i.set_debug_logging(false, Ok(Vec::new())), Status::Ok);
    other_call(
        &mut i,
        &|i| i.get_status(fmi2StatusKind::fmi2DoStepStatus, Ok(&mut fmi2Status::fmi2OK)),
        Status::Discard,
    );
    other_call(&mut i, &|i| i.terminate(), Status::Ok);
    assert_eq!(y(&mut i), 3.0 * (-0.5f64).exp());
}

#[test]
fn a_refused_read_does_not_prepare() {
    let mut i = instance();
    let mut v = [0.0];
    assert_eq!(i.get_real(Ok(&[VR_Y]), Ok(&mut v)), Status::Error, "values cannot be read in Instantiated");
    assert_eq!(i.model().prepares, 0);
}

#[test]
fn the_hook_is_told_how_many_values_the_first_read_asks_for() {
    let mut i = instance();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let mut v = [0.0; 3];
    assert_eq!(i.get_real(Ok(&[VR_GAIN, VR_Y, VR_GAIN]), Ok(&mut v)), Status::Ok);
    assert_eq!((i.model().prepares, i.model().hint), (1, 3));
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(y(&mut i), 0.0);
    assert_eq!((i.model().prepares, i.model().hint), (2, 1));
}
