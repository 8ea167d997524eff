//! The one table of the FMU's variables. Each row declares a variable once (name, value reference,
//! causality, variability, unit, description, limits) with the accessors that read and write it; the FMI
//! layer's get/set and the description writer both read this table. Start values are the physics
//! defaults, read through the getters from `RideModel::default()`.

use super::RideModel;
use crate::fmi2::{
    Capabilities, Causality, DefaultExperiment, DisplayUnit, EnumItem, EnumType, Initial, Kind, ModelInfo, Unit,
    Variability, Variable,
};
use crate::ride::{border_to_i32, Signal};

/// A parameter (initial exact) of type Real.
macro_rules! real_parameter {
    ($name:literal, $vr:literal, $variability:ident, $unit:expr, $display:expr, $min:expr, $max:expr, $desc:literal,
     get: $get:expr, set: $set:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            description: $desc,
            causality: Causality::Parameter,
            variability: Variability::$variability,
            initial: Some(Initial::Exact),
            kind: Kind::Real { unit: $unit, display_unit: $display, min: $min, max: $max, get: $get, set: Some($set) },
            initial_dependencies: None,
            dependencies: &[],
        }
    };
}

/// A vehicle parameter stored in `RideModel::vehicle` at `$($field).+`.
macro_rules! vehicle_parameter {
    ($name:literal, $vr:literal, $variability:ident, $unit:expr, $display:expr, $min:expr, $desc:literal, $($field:tt)+) => {
        real_parameter!($name, $vr, $variability, $unit, $display, $min, None, $desc,
            get: |m: &RideModel| m.vehicle.$($field)+,
            set: |m: &mut RideModel, v: f64| m.set_vehicle($name, |p| p.$($field)+ = v))
    };
}

/// A road parameter stored in `RideModel::road`.
macro_rules! road_parameter {
    ($name:literal, $vr:literal, $unit:expr, $min:expr, $desc:literal, $field:ident) => {
        real_parameter!($name, $vr, Fixed, $unit, None, $min, None, $desc,
            get: |m: &RideModel| m.road.$field,
            set: |m: &mut RideModel, v: f64| m.set_road_real($name, v, |r| r.$field = v))
    };
}

/// A continuous Real output computed from the run's state.
macro_rules! output {
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, get: $get:expr) => {
        output!($name, $vr, $unit, $desc, get: $get, depends_on: &[])
    };
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, get: $get:expr, depends_on: $deps:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            description: $desc,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: Kind::Real { unit: $unit, display_unit: None, min: None, max: None, get: $get, set: None },
            initial_dependencies: None,
            dependencies: $deps,
        }
    };
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, $signal:ident) => {
        output!($name, $vr, $unit, $desc, get: |m: &RideModel| m.signal(Signal::$signal))
    };
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, $signal:ident, depends_on: $deps:expr) => {
        output!($name, $vr, $unit, $desc, get: |m: &RideModel| m.signal(Signal::$signal), depends_on: $deps)
    };
}

/// A discrete Boolean or Integer output.
macro_rules! discrete_output {
    ($name:literal, $vr:literal, $desc:literal, Boolean, $get:expr) => {
        discrete_output!(@ $name, $vr, $desc, Kind::Boolean { get: $get, set: None })
    };
    ($name:literal, $vr:literal, $desc:literal, Integer, $get:expr) => {
        discrete_output!(@ $name, $vr, $desc, Kind::Integer { min: Some(0), max: None, get: $get, set: None })
    };
    (@ $name:literal, $vr:literal, $desc:literal, $kind:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            description: $desc,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: $kind,
            initial_dependencies: None,
            dependencies: &[],
        }
    };
}

/// A calculated parameter with its true dependencies.
macro_rules! calculated {
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, $deps:expr, get: $get:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            description: $desc,
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Calculated),
            kind: Kind::Real { unit: $unit, display_unit: None, min: None, max: None, get: $get, set: None },
            initial_dependencies: Some($deps),
            dependencies: &[],
        }
    };
}

const M: Option<&str> = Some("m");
const KG: Option<&str> = Some("kg");
const N_PER_M: Option<&str> = Some("N/m");
const NS_PER_M: Option<&str> = Some("N.s/m");
const ZERO: Option<f64> = Some(0.0);
/// With the External road, the front-wheel height set at a communication point acts at once: on the road
/// height, the tyre force and so the front axle's acceleration.
const EXTERNAL_ROAD: &[&str] = &["road.heightInput"];

pub static VARIABLES: &[Variable<RideModel>] = &[
    // Vehicle parameters (spec §2).
    vehicle_parameter!("body.mass", 1, Fixed, KG, None, ZERO, "Sprung mass without the engine", body_mass),
    vehicle_parameter!("body.pitchInertia", 2, Fixed, Some("kg.m2"), None, ZERO, "Body pitch inertia about its CG", pitch_inertia),
    vehicle_parameter!("engine.mass", 3, Fixed, KG, None, ZERO, "Engine (powertrain) mass on its mounts", engine_mass),
    vehicle_parameter!("axle.front.mass", 4, Fixed, KG, None, ZERO, "Front unsprung mass (whole axle)", front_axle_mass),
    vehicle_parameter!("axle.rear.mass", 5, Fixed, KG, None, ZERO, "Rear unsprung mass (whole axle)", rear_axle_mass),
    vehicle_parameter!("geometry.frontAxle", 6, Fixed, M, None, ZERO, "Body CG to front axle, ahead (positive)", front_axle),
    vehicle_parameter!("geometry.rearAxle", 7, Fixed, M, None, ZERO, "Body CG to rear axle, behind (positive)", rear_axle),
    vehicle_parameter!("geometry.engineMount", 8, Fixed, M, None, None, "Body CG to the engine-mount resultant, ahead positive", engine_mount),
    vehicle_parameter!("geometry.seat", 9, Fixed, M, None, None, "Body CG to the driver-seat base, ahead positive", seat),
    vehicle_parameter!("suspension.front.stiffness", 10, Tunable, N_PER_M, None, ZERO, "Front suspension wheel rate (whole axle)", front_stiffness),
    vehicle_parameter!("suspension.rear.stiffness", 11, Tunable, N_PER_M, None, ZERO, "Rear suspension wheel rate (whole axle)", rear_stiffness),
    vehicle_parameter!("suspension.front.damping", 12, Tunable, NS_PER_M, None, ZERO, "Front damping (whole axle)", front_damping),
    vehicle_parameter!("suspension.rear.damping", 13, Tunable, NS_PER_M, None, ZERO, "Rear damping (whole axle)", rear_damping),
    vehicle_parameter!("engine.mountStiffness", 14, Tunable, N_PER_M, None, ZERO, "Engine mount stiffness (all mounts)", mount_stiffness),
    vehicle_parameter!("engine.mountDamping", 15, Tunable, NS_PER_M, None, ZERO, "Engine mount damping (all mounts)", mount_damping),
    vehicle_parameter!("engine.speed", 16, Tunable, Some("rpm"), None, ZERO, "Crank speed", engine.speed),
    vehicle_parameter!("engine.unbalance", 17, Tunable, Some("kg.m"), None, ZERO, "Unbalance U in P = U w^2 cos(w t), w = 2 pi order speed/60; 0 switches the engine excitation off", engine.unbalance),
    vehicle_parameter!("tire.pressure", 18, Tunable, Some("Pa"), Some("MPa"), ZERO, "Inflation pressure; sets the tyre stiffness by Rhyne's law k[kgf/mm] = 0.00028 p[kPa] sqrt(W[mm] D[mm]) + 3.45", tire.pressure),
    vehicle_parameter!("tire.width", 19, Fixed, M, None, ZERO, "Tyre section width, for the stiffness law", tire.width),
    vehicle_parameter!("tire.rimDiameter", 20, Fixed, M, None, ZERO, "Rim diameter, for the stiffness law", tire.rim_diameter),
    vehicle_parameter!("tire.damping", 21, Fixed, NS_PER_M, None, ZERO, "Tyre damping per axle (0 by default: with a white road velocity it makes axle accelerations unbounded)", tire.damping),
    // Road parameters (spec §4).
    road_parameter!("road.roughness", 22, Some("m3"), ZERO, "Displacement PSD Gd(n0) at n0 = 0.1 cycle/m, used when road.class = Custom", roughness),
    road_parameter!("road.waviness", 23, Some("1"), ZERO, "Waviness w in Gd(n) = Gd(n0) (n/n0)^-w", waviness),
    road_parameter!("road.minFrequency", 24, Some("1/m"), ZERO, "Lower end of the generated band (spatial frequency)", min_frequency),
    road_parameter!("road.maxFrequency", 25, Some("1/m"), ZERO, "Upper end of the generated band (spatial frequency)", max_frequency),
    road_parameter!("road.cutoffFrequency", 26, Some("1/m"), ZERO, "Cut-off n_c of the Wiener generator; 0 = pure (drifting) Wiener process", cutoff_frequency),
    real_parameter!("solver.internalStep", 27, Fixed, Some("s"), None, ZERO, Some(0.1), "Internal step (upper bound); the grid is fixed in time, t = t0 + n h",
        get: |m: &RideModel| m.internal_step,
        set: |m: &mut RideModel, v: f64| m.set_internal_step(v)),
    real_parameter!("comfort.startTime", 28, Fixed, Some("s"), None, None, None, "ISO 2631-1 figures ignore what comes before this time",
        get: |m: &RideModel| m.comfort_start,
        set: |m: &mut RideModel, v: f64| m.set_comfort_start(v)),
    // Contact and travel limits (spec section 8).
    vehicle_parameter!("suspension.front.bumpTravel", 29, Fixed, M, None, ZERO, "Free compression travel of the front suspension from static to the bump stop", limits.bump_travel[0]),
    vehicle_parameter!("suspension.rear.bumpTravel", 30, Fixed, M, None, ZERO, "Free compression travel of the rear suspension from static to the bump stop", limits.bump_travel[1]),
    vehicle_parameter!("suspension.front.reboundTravel", 31, Fixed, M, None, ZERO, "Free extension travel of the front suspension from static to the rebound stop", limits.rebound_travel[0]),
    vehicle_parameter!("suspension.rear.reboundTravel", 32, Fixed, M, None, ZERO, "Free extension travel of the rear suspension from static to the rebound stop", limits.rebound_travel[1]),
    // Damper curves (spec section 9): the defaults r = 1, h = 1 are the linear damper.
    vehicle_parameter!("suspension.front.reboundRatio", 34, Tunable, Some("1"), None, ZERO, "Rebound / compression damping rate of the front damper below the knee (model spec section 9)", dampers[0].rebound_ratio),
    vehicle_parameter!("suspension.rear.reboundRatio", 35, Tunable, Some("1"), None, ZERO, "Rebound / compression damping rate of the rear damper below the knee (model spec section 9)", dampers[1].rebound_ratio),
    vehicle_parameter!("suspension.front.kneeVelocity", 36, Tunable, Some("m/s"), None, ZERO, "Knee of the front damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity", dampers[0].knee_velocity),
    vehicle_parameter!("suspension.rear.kneeVelocity", 37, Tunable, Some("m/s"), None, ZERO, "Knee of the rear damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity", dampers[1].knee_velocity),
    vehicle_parameter!("suspension.front.highSpeedRatio", 38, Tunable, Some("1"), None, ZERO, "Slope of the front damper curve above the knee / slope below it (below 1: digressive)", dampers[0].high_speed_ratio),
    vehicle_parameter!("suspension.rear.highSpeedRatio", 39, Tunable, Some("1"), None, ZERO, "Slope of the rear damper curve above the knee / slope below it (below 1: digressive)", dampers[1].high_speed_ratio),
    vehicle_parameter!("suspension.stopStiffness", 33, Tunable, N_PER_M, None, ZERO, "Stop spring rate (whole axle), bump and rebound, acting on the travel beyond the stop", limits.stop_stiffness),
    Variable {
        name: "tire.unilateralContact",
        value_reference: 2,
        description: "The tyre pushes but cannot pull: off the road the wheel flies; false: the linear tyre of the model spec section 1",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Boolean {
            get: |m: &RideModel| m.vehicle.limits.unilateral_contact,
            set: Some(|m: &mut RideModel, v: bool| m.set_limit_flag("tire.unilateralContact", |p| p.limits.unilateral_contact = v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "suspension.stops",
        value_reference: 3,
        description: "Bump and rebound stops act beyond the free travel; false: no stops (the linear model)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Boolean {
            get: |m: &RideModel| m.vehicle.limits.stops,
            set: Some(|m: &mut RideModel, v: bool| m.set_limit_flag("suspension.stops", |p| p.limits.stops = v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // Integer and enumeration parameters.
    Variable {
        name: "engine.order",
        value_reference: 1,
        description: "Excitation order of the crank speed (2: an inline-4's second-order shaking force)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(16),
            get: |m: &RideModel| m.vehicle.engine.order as i32,
            set: Some(|m: &mut RideModel, v: i32| m.set_engine_order(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.class",
        value_reference: 2,
        description: "ISO 8608 road class (sets Gd(n0)); Custom uses road.roughness",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            type_name: "RoadClass",
            get: |m: &RideModel| m.road_class(),
            set: Some(|m: &mut RideModel, v: i32| m.set_road_class(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.generator",
        value_reference: 3,
        description: "How the road profile is made (model spec section 4)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            type_name: "RoadGenerator",
            get: |m: &RideModel| m.road.generator as i32,
            set: Some(|m: &mut RideModel, v: i32| m.set_generator(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // Integer twins of the enumerations, for importers that ignore Enumeration variables (libcosim drops them
    // when it loads an FMU, so it could neither choose the External road nor read the verdict). Same values;
    // setting either of a pair sets both.
    Variable {
        name: "road.classCode",
        value_reference: 11,
        description: "road.class as an Integer, for importers without Enumerations: 1 (A) to 8 (H), 9 (Custom)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(9),
            get: |m: &RideModel| m.road_class(),
            set: Some(|m: &mut RideModel, v: i32| m.set_road_class_as("road.classCode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.generatorCode",
        value_reference: 12,
        description: "road.generator as an Integer, for importers without Enumerations: 1 Spectral, 2 Harmonic, 3 Wiener, 4 External, 5 OpenCRG",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(5),
            get: |m: &RideModel| m.road.generator as i32,
            set: Some(|m: &mut RideModel, v: i32| m.set_generator_as("road.generatorCode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.seed",
        value_reference: 4,
        description: "Seed of the road generator: the same seed gives the same road at any speed, on every platform",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(0),
            max: None,
            get: |m: &RideModel| m.road.seed as i32,
            set: Some(|m: &mut RideModel, v: i32| m.set_seed(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // OpenCRG road (road.generator = OpenCRG): one wheel track of a CRG surface, read at
    // fmi2ExitInitializationMode.
    Variable {
        name: "road.crg.file",
        value_reference: 300,
        description: "OpenCRG file: an absolute path, a file: URI or a name in the FMU's resources folder; \"\" = the shipped Belgian block (opencrg/belgian_block.crg)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::String { get: |m: &RideModel| m.road.crg.file.as_str(), set: Some(|m: &mut RideModel, v: &str| m.set_road(|r| r.crg.file = v.to_owned())) },
        initial_dependencies: None,
        dependencies: &[],
    },
    real_parameter!("road.crg.v", 300, Fixed, M, None, None, None, "Lateral position of the wheel track on the OpenCRG surface, left +",
        get: |m: &RideModel| m.road.crg.v,
        set: |m: &mut RideModel, v: f64| m.set_road_real("road.crg.v", v, |r| r.crg.v = v)),
    real_parameter!("road.crg.uStart", 301, Fixed, M, None, None, None, "u of the front wheel at distance 0 on the OpenCRG surface; unset: the data set's first u (730 m for the shipped Belgian block)",
        get: |m: &RideModel| m.road.crg.start_u(),
        set: |m: &mut RideModel, v: f64| m.set_road_real("road.crg.uStart", v, |r| r.crg.u_start = v)),
    Variable {
        name: "road.crg.borderMode",
        value_reference: 300,
        description: "Beyond the OpenCRG data in u: Keep (the last value), Repeat (end to end), Reflect, Zero",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            type_name: "CrgBorderMode",
            get: |m: &RideModel| border_to_i32(m.road.crg.border),
            set: Some(|m: &mut RideModel, v: i32| m.set_crg_border_as("road.crg.borderMode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.crg.borderModeCode",
        value_reference: 301,
        description: "road.crg.borderMode as an Integer, for importers without Enumerations: 1 Keep, 2 Repeat, 3 Reflect, 4 Zero",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(4),
            get: |m: &RideModel| border_to_i32(m.road.crg.border),
            set: Some(|m: &mut RideModel, v: i32| m.set_crg_border_as("road.crg.borderModeCode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // Calculated parameters.
    calculated!("tire.stiffness", 50, N_PER_M, "Vertical stiffness of one tyre from the pressure law", &["tire.pressure", "tire.width", "tire.rimDiameter"],
        get: |m: &RideModel| m.vehicle.tire.stiffness()),
    calculated!("vehicle.frontAxleLoadShare", 51, Some("1"), "Static front-axle share of the vehicle weight",
        &["body.mass", "engine.mass", "axle.front.mass", "axle.rear.mass", "geometry.frontAxle", "geometry.rearAxle", "geometry.engineMount"],
        get: |m: &RideModel| m.vehicle.front_axle_load_share()),
    calculated!("road.effectiveRoughness", 52, Some("m3"), "Gd(n0) in force (from road.class, or road.roughness for Custom)", &["road.roughness", "road.class"],
        get: |m: &RideModel| m.road.effective_roughness()),
    // Inputs.
    Variable {
        name: "vehicle.speed",
        value_reference: 60,
        description: "Forward speed; may change during the run; 0 to 150 m/s",
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            unit: Some("m/s"),
            display_unit: Some("km/h"),
            min: ZERO,
            max: Some(150.0),
            get: |m: &RideModel| m.speed,
            set: Some(|m: &mut RideModel, v: f64| m.set_speed(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "road.heightInput",
        value_reference: 61,
        description: "Front-wheel road height when road.generator = External; the rear wheel replays it one wheelbase later",
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            unit: M,
            display_unit: None,
            min: Some(-10.0),
            max: Some(10.0),
            get: |m: &RideModel| m.height_input,
            set: Some(|m: &mut RideModel, v: f64| m.set_height_input(v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // Outputs.
    output!("body.heave", 100, M, "Body heave at the CG, up positive", BodyHeave),
    output!("body.heaveVelocity", 101, Some("m/s"), "Body heave velocity at the CG", BodyHeaveVelocity),
    output!("body.heaveAcceleration", 102, Some("m/s2"), "Body vertical acceleration at the CG", BodyHeaveAcceleration),
    output!("body.pitch", 103, Some("rad"), "Body pitch, nose up positive", Pitch),
    output!("body.pitchRate", 104, Some("rad/s"), "Body pitch rate", PitchRate),
    output!("body.pitchAcceleration", 105, Some("rad/s2"), "Body pitch acceleration", PitchAcceleration),
    output!("seat.acceleration", 106, Some("m/s2"), "Vertical acceleration at the driver-seat base", SeatAcceleration),
    output!("engine.heave", 107, M, "Engine heave, up positive", EngineHeave),
    output!("engine.acceleration", 108, Some("m/s2"), "Engine vertical acceleration", EngineAcceleration),
    output!("engine.force", 109, Some("N"), "Engine shaking force P(t) = U w^2 cos(w t)", EngineForce),
    output!("engine.mountTravel", 110, M, "Engine mount travel, compression positive", MountTravel),
    output!("axle.front.heave", 111, M, "Front axle heave, up positive", FrontAxleHeave),
    output!("axle.front.acceleration", 112, Some("m/s2"), "Front axle vertical acceleration", FrontAxleAcceleration, depends_on: EXTERNAL_ROAD),
    output!("axle.rear.heave", 113, M, "Rear axle heave, up positive", RearAxleHeave),
    output!("axle.rear.acceleration", 114, Some("m/s2"), "Rear axle vertical acceleration", RearAxleAcceleration),
    output!("suspension.front.travel", 115, M, "Front suspension travel, compression positive", FrontTravel),
    output!("suspension.rear.travel", 116, M, "Rear suspension travel, compression positive", RearTravel),
    output!("tire.front.load", 117, Some("N"), "Dynamic front tyre load (whole axle), compression positive", FrontTireLoad, depends_on: EXTERNAL_ROAD),
    output!("tire.rear.load", 118, Some("N"), "Dynamic rear tyre load (whole axle), compression positive", RearTireLoad),
    output!("tire.front.airborneTime", 122, Some("s"), "Total time the front tyre has spent off the road since the start",
        get: |m: &RideModel| m.airborne_time(0)),
    output!("tire.rear.airborneTime", 123, Some("s"), "Total time the rear tyre has spent off the road since the start",
        get: |m: &RideModel| m.airborne_time(1)),
    output!("suspension.front.stopForce", 124, Some("N"), "Force of the front bump (+) or rebound (-) stop", FrontStopForce),
    output!("suspension.rear.stopForce", 125, Some("N"), "Force of the rear bump (+) or rebound (-) stop", RearStopForce),
    output!("suspension.front.damperForce", 126, Some("N"), "Force of the front damper, compression positive (its curve at the travel's rate)", FrontDamperForce),
    output!("suspension.rear.damperForce", 127, Some("N"), "Force of the rear damper, compression positive (its curve at the travel's rate)", RearDamperForce),
    output!("road.front.height", 119, M, "Road height under the front wheel", get: |m: &RideModel| m.road_height(0), depends_on: EXTERNAL_ROAD),
    output!("road.rear.height", 120, M, "Road height under the rear wheel", get: |m: &RideModel| m.road_height(1)),
    output!("vehicle.distance", 121, M, "Distance travelled by the front wheel", get: |m: &RideModel| m.distance()),
    // ISO 2631-1 comfort at the seat (spec section 6); figures count internal-grid samples from comfort.startTime.
    output!("comfort.seat.weightedAcceleration", 130, Some("m/s2"), "Wk-weighted vertical seat acceleration (ISO 2631-1, filter integrated exactly with the vehicle)", WeightedSeat),
    output!("comfort.seat.runningRms", 131, Some("m/s2"), "Running RMS of the weighted seat acceleration, linear integration over tau = 1 s (ISO 2631-1 eq. 2)",
        get: |m: &RideModel| m.comfort_figure(|c| c.running_rms)),
    output!("comfort.seat.aw", 132, Some("m/s2"), "Frequency-weighted RMS seat acceleration a_w since comfort.startTime (ISO 2631-1 6.4.2)",
        get: |m: &RideModel| m.comfort_figure(|c| c.aw)),
    output!("comfort.seat.mtvv", 133, Some("m/s2"), "Maximum transient vibration value: largest running RMS so far (ISO 2631-1 6.3.1)",
        get: |m: &RideModel| m.comfort_figure(|c| c.mtvv)),
    output!("comfort.seat.vdv", 134, None, "Vibration dose value (integral of a_w^4)^(1/4), in m/s^1.75 (ISO 2631-1 6.3.2)",
        get: |m: &RideModel| m.comfort_figure(|c| c.vdv)),
    output!("comfort.seat.crestFactor", 135, Some("1"), "Peak / a_w of the weighted seat acceleration (basic method valid up to 9, ISO 2631-1 6.2.1)",
        get: |m: &RideModel| m.comfort_figure(|c| c.crest_factor)),
    output!("comfort.pitch.aw", 136, Some("rad/s2"), "We-weighted RMS pitch acceleration since comfort.startTime",
        get: |m: &RideModel| m.comfort_figure(|c| c.pitch_aw)),
    output!("comfort.overall", 137, Some("m/s2"), "Vibration total value a_v = sqrt(a_wz^2 + (0.4 m/rad a_w,pitch)^2) for comfort, seat (ISO 2631-1 8.2)",
        get: |m: &RideModel| m.comfort_figure(|c| c.overall)),
    Variable {
        name: "comfort.reaction",
        value_reference: 5,
        description: "Likely comfort reaction to comfort.overall (ISO 2631-1 Annex C; overlapping bands split at their geometric means)",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        kind: Kind::Enumeration { type_name: "ComfortReaction", get: |m: &RideModel| m.comfort_reaction(), set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "comfort.reactionCode",
        value_reference: 13,
        description: "comfort.reaction as an Integer, for importers without Enumerations: 1 not uncomfortable … 6 extremely uncomfortable",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        kind: Kind::Integer { min: Some(1), max: Some(6), get: |m: &RideModel| m.comfort_reaction(), set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "tire.liftOff",
        value_reference: 1,
        description: "A tyre has left the road at some time during the run (with tire.unilateralContact = false: its dynamic load has reached minus its static load, where the linear tyre would pull)",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        kind: Kind::Boolean { get: |m: &RideModel| m.lift_off(), set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    discrete_output!("tire.front.inContact", 4, "The front tyre touches the road now", Boolean, |m: &RideModel| m.in_contact(0)),
    discrete_output!("tire.rear.inContact", 5, "The rear tyre touches the road now", Boolean, |m: &RideModel| m.in_contact(1)),
    discrete_output!("tire.liftOffCount", 6, "Lift-offs of either tyre since the start", Integer, |m: &RideModel| m.lift_off_count()),
    discrete_output!("suspension.stopContactCount", 7, "Bump or rebound stop engagements of either axle since the start", Integer,
        |m: &RideModel| m.stop_contact_count()),
    discrete_output!("suspension.damperSwitchCount", 8, "Moves of either damper onto another piece of its curve since the start", Integer,
        |m: &RideModel| m.damper_switch_count()),
];

const fn base(kg: i8, m: i8, s: i8, rad: i8) -> [i8; 8] {
    [kg, m, s, 0, 0, 0, 0, rad]
}

const NO_DISPLAY: &[DisplayUnit] = &[];

static UNITS: &[Unit] = &[
    Unit { name: "1", base: base(0, 0, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit { name: "1/m", base: base(0, -1, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit {
        name: "N",
        base: base(1, 1, -2, 0),
        factor: 1.0,
        display_units: &[DisplayUnit { name: "kN", factor: 1e-3, offset: 0.0 }],
    },
    Unit { name: "N.s/m", base: base(1, 0, -1, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit {
        name: "N/m",
        base: base(1, 0, -2, 0),
        factor: 1.0,
        display_units: &[DisplayUnit { name: "kN/m", factor: 1e-3, offset: 0.0 }],
    },
    Unit {
        name: "Pa",
        base: base(1, -1, -2, 0),
        factor: 1.0,
        display_units: &[
            DisplayUnit { name: "MPa", factor: 1e-6, offset: 0.0 },
            DisplayUnit { name: "bar", factor: 1e-5, offset: 0.0 },
        ],
    },
    Unit { name: "kg", base: base(1, 0, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit { name: "kg.m", base: base(1, 1, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit { name: "kg.m2", base: base(1, 2, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit {
        name: "m",
        base: base(0, 1, 0, 0),
        factor: 1.0,
        display_units: &[DisplayUnit { name: "mm", factor: 1e3, offset: 0.0 }],
    },
    Unit {
        name: "m/s",
        base: base(0, 1, -1, 0),
        factor: 1.0,
        display_units: &[DisplayUnit { name: "km/h", factor: 3.6, offset: 0.0 }],
    },
    Unit { name: "m/s2", base: base(0, 1, -2, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit { name: "m3", base: base(0, 3, 0, 0), factor: 1.0, display_units: NO_DISPLAY },
    Unit {
        name: "rad",
        base: base(0, 0, 0, 1),
        factor: 1.0,
        display_units: &[DisplayUnit { name: "deg", factor: 57.29577951308232, offset: 0.0 }],
    },
    Unit { name: "rad/s", base: base(0, 0, -1, 1), factor: 1.0, display_units: NO_DISPLAY },
    Unit { name: "rad/s2", base: base(0, 0, -2, 1), factor: 1.0, display_units: NO_DISPLAY },
    // Revolutions per minute: 1 rpm = 1/60 s⁻¹ (revolutions are dimensionless).
    Unit { name: "rpm", base: base(0, 0, -1, 0), factor: 1.0 / 60.0, display_units: NO_DISPLAY },
    Unit { name: "s", base: base(0, 0, 1, 0), factor: 1.0, display_units: NO_DISPLAY },
];

static ENUM_TYPES: &[EnumType] = &[
    EnumType {
        name: "RoadClass",
        description: "ISO 8608 road class",
        items: &[
            EnumItem { name: "A", value: 1, description: "Gd(n0) = 16e-6 m3" },
            EnumItem { name: "B", value: 2, description: "Gd(n0) = 64e-6 m3" },
            EnumItem { name: "C", value: 3, description: "Gd(n0) = 256e-6 m3" },
            EnumItem { name: "D", value: 4, description: "Gd(n0) = 1024e-6 m3" },
            EnumItem { name: "E", value: 5, description: "Gd(n0) = 4096e-6 m3" },
            EnumItem { name: "F", value: 6, description: "Gd(n0) = 16384e-6 m3" },
            EnumItem { name: "G", value: 7, description: "Gd(n0) = 65536e-6 m3" },
            EnumItem { name: "H", value: 8, description: "Gd(n0) = 262144e-6 m3" },
            EnumItem { name: "Custom", value: 9, description: "Gd(n0) = road.roughness" },
        ],
    },
    EnumType {
        name: "ComfortReaction",
        description: "ISO 2631-1 Annex C comfort reactions",
        items: &[
            EnumItem { name: "NotUncomfortable", value: 1, description: "below 0.315 m/s2" },
            EnumItem { name: "ALittleUncomfortable", value: 2, description: "0.315 to 0.63 m/s2 (here up to 0.561)" },
            EnumItem { name: "FairlyUncomfortable", value: 3, description: "0.5 to 1 m/s2 (here 0.561 to 0.894)" },
            EnumItem { name: "Uncomfortable", value: 4, description: "0.8 to 1.6 m/s2 (here 0.894 to 1.414)" },
            EnumItem { name: "VeryUncomfortable", value: 5, description: "1.25 to 2.5 m/s2 (here 1.414 to 2.236)" },
            EnumItem { name: "ExtremelyUncomfortable", value: 6, description: "above 2 m/s2 (here from 2.236)" },
        ],
    },
    EnumType {
        name: "RoadGenerator",
        description: "Road profile generator",
        items: &[
            EnumItem { name: "Spectral", value: 1, description: "Random-phase cosine sum (inverse FFT) on the band" },
            EnumItem { name: "Harmonic", value: 2, description: "One sine per 1/3-octave band (third source paper)" },
            EnumItem {
                name: "Wiener",
                value: 3,
                description: "Wiener process, optionally with a cut-off (first source paper)",
            },
            EnumItem {
                name: "External",
                value: 4,
                description: "Front height from road.heightInput; rear replays it one wheelbase later",
            },
            EnumItem {
                name: "OpenCRG",
                value: 5,
                description: "A wheel track of an ASAM OpenCRG surface (road.crg.*); rear a wheelbase behind",
            },
        ],
    },
    EnumType {
        name: "CrgBorderMode",
        description: "OpenCRG surface beyond its data in u",
        items: &[
            EnumItem { name: "Keep", value: 1, description: "The height at the nearest end" },
            EnumItem { name: "Repeat", value: 2, description: "The data repeated end to end" },
            EnumItem { name: "Reflect", value: 3, description: "The data mirrored at its ends" },
            EnumItem { name: "Zero", value: 4, description: "Height 0" },
        ],
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "VehicleRide",
    model_identifier: "VehicleRide",
    description: "5-DOF half vehicle (body bounce and pitch, engine on mounts, front and rear axles) on an ISO 8608 random road with engine excitation",
    author: "VehicleRide developers",
    version: env!("CARGO_PKG_VERSION"),
    license: "MIT OR Apache-2.0",
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    capabilities: Capabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: true,
    },
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
    units: UNITS,
    enum_types: ENUM_TYPES,
    log_categories: &[],
};
