//! RoadProfile: a longitudinal road profile (CSV `distance m, height m` in the FMU's `resources/`, picked by the
//! string parameter `profile.file`) played as the road height at the distance it gets as its input, as an FMI 2.0
//! Co-Simulation FMU built with fmi2-cs.
//!
//! The interpolation is VehicleRide's own rule for its External road (linear in distance; before the first row the
//! first height, past the last row the last height; rows closer than 0.1 mm merged): the same source file,
//! `src/ride/road/external.rs`, is compiled into this crate, so the two cannot drift apart. (Depending on the
//! vehicle crate instead would link its `fmi2*` exports into this library beside this FMU's own.)
//!
//! `height` depends directly on `distance` (feed-through, declared in ModelStructure): it is the profile at the
//! distance set last, at any time, also between steps; stepping only advances the clock.

use std::path::PathBuf;
use std::sync::OnceLock;

use fmi2_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, Experiment, Initial, InstantiationContext, Kind, Log, Model,
    ModelError, ModelInfo, ModelResult, Unit, Variability, Variable,
};
use fmu_tables::shipped;
use serde::{Deserialize, Serialize};

#[allow(dead_code)] // the vehicle's file: its replay bookkeeping (release_before, amend_last) is not used here
#[path = "../../../src/ride/road/external.rs"]
mod external;

/// The profile `profile.file` names when nobody sets it: in this FMU's resources/.
pub const DEFAULT_PROFILE: &str = "iso8608-class-c.csv";

/// The profiles in this FMU's resources/, numbered from 1 by `profile.fileIndex` in this order.
pub const SHIPPED_PROFILES: &[&str] = &[DEFAULT_PROFILE, "bump.csv"];

/// A loaded profile: VehicleRide's External record, filled with the table's rows.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Profile {
    rule: external::External,
    first: f64,
    last: f64,
}

impl Profile {
    /// The profile through `rows` (distance strictly increasing).
    pub fn new(rows: &[(f64, f64)]) -> Self {
        let mut rule = external::External::default();
        for &(x, h) in rows {
            rule.record(x, h);
        }
        Self { rule, first: rows[0].0, last: rows[rows.len() - 1].0 }
    }

    /// Road height at distance `x`, m.
    pub fn height(&self, x: f64) -> f64 {
        self.rule.height(x)
    }
}

/// The FMU's whole state. `Default` gives the start values.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RoadProfile {
    /// Value of `profile.file`.
    pub file: String,
    /// The resources folder from fmi2Instantiate, or why there is none.
    resource_dir: Result<PathBuf, String>,
    /// The table `file` names, or the sentence saying why it could not be loaded.
    profile: Result<Profile, ModelErrorText>,
    /// Input: distance travelled, m.
    pub distance: f64,
    t: f64,
}

/// A [`ModelError`]'s sentence, kept until the run needs the profile.
type ModelErrorText = String;

impl Default for RoadProfile {
    fn default() -> Self {
        Self {
            file: DEFAULT_PROFILE.to_owned(),
            resource_dir: Err("no instance was created yet".to_owned()),
            profile: Err("the profile is not loaded yet".to_owned()),
            distance: 0.0,
            t: 0.0,
        }
    }
}

impl RoadProfile {
    /// Loads the table `file` names (the error is the sentence for the log).
    fn load(&self, file: &str) -> ModelResult<Profile> {
        let path = fmu_tables::resolve(&self.resource_dir, "profile.file", file)?;
        let rows = fmu_tables::read_table(&path, "profile.file", file, ["distance", "height"])?;
        Ok(Profile::new(&rows))
    }

    fn set_file(&mut self, file: &str) -> ModelResult {
        let profile = self.load(file)?;
        self.file = file.to_owned();
        self.profile = Ok(profile);
        Ok(())
    }

    /// `profile.fileIndex`: the shipped profile `index` picks becomes `profile.file`; 0 keeps `profile.file`.
    fn set_file_index(&mut self, index: i32) -> ModelResult {
        match shipped::file_at(SHIPPED_PROFILES, "profile.fileIndex", index)? {
            Some(file) => self.set_file(file),
            None => Ok(()),
        }
    }

    /// The output: the profile at the input distance (0 before a profile is loaded, which a run never sees:
    /// fmi2ExitInitializationMode refuses to start without one).
    pub fn height(&self) -> f64 {
        self.profile.as_ref().map_or(0.0, |p| p.height(self.distance))
    }

    fn span(&self) -> (f64, f64) {
        self.profile.as_ref().map_or((0.0, 0.0), |p| (p.first, p.last))
    }
}

const fn real(
    name: &'static str,
    value_reference: u32,
    description: &'static str,
    causality: Causality,
    get: fn(&RoadProfile) -> f64,
    set: Option<fn(&mut RoadProfile, f64) -> ModelResult>,
    dependencies: &'static [&'static str],
) -> Variable<RoadProfile> {
    let variability = match causality {
        Causality::CalculatedParameter => Variability::Fixed,
        _ => Variability::Continuous,
    };
    Variable::real(name, value_reference, description, causality, variability, get, set)
        .with_unit("m", None)
        .depending_on(dependencies)
}

/// The one table of variables.
pub static VARIABLES: &[Variable<RoadProfile>] = &[
    Variable {
        name: "profile.file",
        value_reference: 0,
        description:
            "CSV file of the profile (distance m, height m): a name in the FMU's resources folder or an absolute path",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::String { get: |m| m.file.as_str(), set: Some(RoadProfile::set_file) },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "profile.fileIndex",
        value_reference: 0,
        description: "The profile by number, for importers that drop String parameters: 1 = iso8608-class-c.csv, \
                      2 = bump.csv (in resources/), 0 = the file profile.file names; setting 1 or 2 sets profile.file",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(0),
            max: Some(SHIPPED_PROFILES.len() as i32),
            get: |m| shipped::index_of(SHIPPED_PROFILES, &m.file),
            set: Some(RoadProfile::set_file_index),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    real(
        "distance",
        0,
        "Distance travelled along the profile",
        Causality::Input,
        |m| m.distance,
        Some(|m, x| {
            if !x.is_finite() {
                return Err(ModelError::invalid("distance", x, "it must be a finite number of metres"));
            }
            m.distance = x;
            Ok(())
        }),
        &[],
    ),
    real("height", 1, "Road height at the input distance", Causality::Output, RoadProfile::height, None, &["distance"]),
    real(
        "profile.startDistance",
        2,
        "Distance of the profile's first row (before it, the first height)",
        Causality::CalculatedParameter,
        |m| m.span().0,
        None,
        &[],
    ),
    real(
        "profile.endDistance",
        3,
        "Distance of the profile's last row (past it, the last height)",
        Causality::CalculatedParameter,
        |m| m.span().1,
        None,
        &[],
    ),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "RoadProfile",
    model_identifier: "RoadProfile",
    description: "A longitudinal road profile (CSV in resources/) played as the height at the input distance, with VehicleRide's interpolation rule",
    author: "VehicleRide developers",
    version: env!("CARGO_PKG_VERSION"),
    license: "MIT OR Apache-2.0",
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    capabilities: Capabilities::LAYER,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
    units: &[Unit { name: "m", base: [0, 1, 0, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] }],
    enum_types: &[],
    log_categories: &[],
};

impl Model for RoadProfile {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn guid() -> &'static str {
        // Inline, not a String: nothing of it is left on the heap when the library is unloaded.
        static GUID: OnceLock<fmi2_cs::description::BracedGuid> = OnceLock::new();
        GUID.get_or_init(fmi2_cs::description::braced_guid::<RoadProfile>).as_str()
    }

    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }

    fn instantiated(&mut self, context: &InstantiationContext) {
        self.resource_dir = context.resource_dir.clone();
        // The default profile, so `height` is right in initialization mode; a failure is reported when the run
        // starts (fmusim, say, passes no resource folder and may set an absolute path first).
        self.profile = self.load(&self.file.clone()).map_err(|e| e.message);
    }

    fn exit_initialization(&mut self, experiment: &Experiment, _log: &mut dyn Log) -> ModelResult {
        if let Err(message) = &self.profile {
            return Err(ModelError::new(message.clone()));
        }
        self.t = experiment.start_time;
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64, _log: &mut dyn Log) -> ModelResult {
        self.t = current_time + step;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.t
    }
}

/// The FMI 2.0 C API of `RoadProfile`, exported from the cdylib.
pub mod exports {
    fmi2_cs::export_fmi2!(crate::RoadProfile);
}
