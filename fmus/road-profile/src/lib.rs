//! RoadProfile: a longitudinal road profile (CSV `distance m, height m` in the FMU's `resources/`, picked by the
//! string parameter `profile.file`) played as the road height at the distance it gets as its input, as an FMI 2.0
//! Co-Simulation FMU built with fmi-cs. With `profile.source = OpenCRG` it plays one wheel track of an OpenCRG
//! surface instead (`crg.*`, the Belgian block shipped in resources/opencrg/), as VehicleRide's OpenCRG road.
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

use fmi_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, EnumItem, EnumType, Experiment, Initial, InstantiationContext, Kind,
    Log, Model, ModelError, ModelInfo, ModelResult, Unit, Variability, Variable,
};
use fmu_tables::shipped;
use serde::{Deserialize, Serialize};

#[allow(dead_code)] // the vehicle's file: its replay bookkeeping (release_before, amend_last) is not used here
#[path = "../../../src/ride/road/external.rs"]
mod external;

pub mod opencrg;

use opencrg::{border_from_i32, border_to_i32, CrgSource, SHIPPED_CRG_FILES};

/// The profile `profile.file` names when nobody sets it: in this FMU's resources/.
pub const DEFAULT_PROFILE: &str = "iso8608-class-c.csv";

/// The profiles in this FMU's resources/, numbered from 1 by `profile.fileIndex` in this order.
pub const SHIPPED_PROFILES: &[&str] = &[DEFAULT_PROFILE, "bump.csv"];

/// What `height` plays: `profile.source` (and its Integer twin `profile.sourceCode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Source {
    /// The CSV table `profile.file` names.
    Table = 1,
    /// The OpenCRG track `crg.*` selects.
    OpenCrg = 2,
}

impl Source {
    fn from_i32(v: i32) -> Option<Source> {
        match v {
            1 => Some(Source::Table),
            2 => Some(Source::OpenCrg),
            _ => None,
        }
    }
}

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
    /// Value of `profile.source`.
    pub source: Source,
    /// The `crg.*` parameters and their track.
    pub crg: CrgSource,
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
            source: Source::Table,
            crg: CrgSource::default(),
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

    /// `profile.source` set through the variable `name` (the Enumeration or its Integer twin).
    fn set_source_as(&mut self, name: &str, v: i32) -> ModelResult {
        self.source =
            Source::from_i32(v).ok_or_else(|| ModelError::invalid(name, v, "it must be 1 (Table) or 2 (OpenCRG)"))?;
        Ok(())
    }

    /// `crg.borderMode` set through the variable `name` (the Enumeration or its Integer twin).
    fn set_border_as(&mut self, name: &str, v: i32) -> ModelResult {
        let border = border_from_i32(v)
            .ok_or_else(|| ModelError::invalid(name, v, "it must be 1 (Keep), 2 (Repeat), 3 (Reflect) or 4 (Zero)"))?;
        self.set_crg(|c| c.border = border)
    }

    /// A `crg.*` parameter changed: the track is read again at fmi2ExitInitializationMode.
    fn set_crg(&mut self, apply: impl FnOnce(&mut CrgSource)) -> ModelResult {
        apply(&mut self.crg);
        self.crg.track = None;
        Ok(())
    }

    fn set_crg_real(&mut self, name: &str, x: f64, apply: impl FnOnce(&mut CrgSource)) -> ModelResult {
        if !x.is_finite() {
            return Err(ModelError::invalid(name, x, "it must be a finite number of metres"));
        }
        self.set_crg(apply)
    }

    /// `crg.fileIndex`: the shipped CRG file `index` picks becomes `crg.file`; 0 keeps `crg.file`.
    fn set_crg_file_index(&mut self, index: i32) -> ModelResult {
        match shipped::file_at(SHIPPED_CRG_FILES, "crg.fileIndex", index)? {
            Some(file) => self.set_crg(|c| c.file = file.to_owned()),
            None => Ok(()),
        }
    }

    fn crg_file_index(&self) -> i32 {
        let file = if self.crg.file.is_empty() { opencrg::DEFAULT_CRG_FILE } else { &self.crg.file };
        shipped::index_of(SHIPPED_CRG_FILES, file)
    }

    /// The output: the profile at the input distance (0 before a profile is loaded, which a run never sees:
    /// fmi2ExitInitializationMode refuses to start without one; an OpenCRG track is read there).
    pub fn height(&self) -> f64 {
        match self.source {
            Source::Table => self.profile.as_ref().map_or(0.0, |p| p.height(self.distance)),
            Source::OpenCrg => self.crg.height(self.distance).unwrap_or(0.0),
        }
    }

    fn span(&self) -> (f64, f64) {
        match self.source {
            Source::Table => self.profile.as_ref().map_or((0.0, 0.0), |p| (p.first, p.last)),
            Source::OpenCrg => self.crg.span().unwrap_or((0.0, 0.0)),
        }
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
        "Distance of the profile's first row (before it, the first height); OpenCRG: of the data's first u",
        Causality::CalculatedParameter,
        |m| m.span().0,
        None,
        &[],
    ),
    real(
        "profile.endDistance",
        3,
        "Distance of the profile's last row (past it, the last height); OpenCRG: of the data's last u",
        Causality::CalculatedParameter,
        |m| m.span().1,
        None,
        &[],
    ),
    Variable {
        name: "profile.source",
        value_reference: 1,
        description: "What height plays: Table (the CSV profile.file names) or OpenCRG (a wheel track of the crg.file surface)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            type_name: "ProfileSource",
            get: |m| m.source as i32,
            set: Some(|m, v| m.set_source_as("profile.source", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "profile.sourceCode",
        value_reference: 2,
        description: "profile.source as an Integer, for importers without Enumerations: 1 Table, 2 OpenCRG",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(2),
            get: |m| m.source as i32,
            set: Some(|m, v| m.set_source_as("profile.sourceCode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    // The OpenCRG source, VehicleRide's road.crg.* under the names crg.*: read at fmi2ExitInitializationMode.
    Variable {
        name: "crg.file",
        value_reference: 1,
        description: "OpenCRG file: an absolute path, a file: URI or a name in the FMU's resources folder; \"\" = the \
                      shipped Belgian block (opencrg/belgian_block.crg)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::String {
            get: |m| m.crg.file.as_str(),
            set: Some(|m, v| m.set_crg(|c| c.file = v.to_owned())),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "crg.fileIndex",
        value_reference: 3,
        description: "The OpenCRG file by number, for importers that drop String parameters: \
                      1 = opencrg/belgian_block.crg (in resources/), 0 = the file crg.file names; setting 1 sets crg.file",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(0),
            max: Some(SHIPPED_CRG_FILES.len() as i32),
            get: RoadProfile::crg_file_index,
            set: Some(RoadProfile::set_crg_file_index),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable::real(
        "crg.v",
        4,
        "Lateral position of the wheel track on the OpenCRG surface, left +",
        Causality::Parameter,
        Variability::Fixed,
        |m: &RoadProfile| m.crg.v,
        Some(|m: &mut RoadProfile, x| m.set_crg_real("crg.v", x, |c| c.v = x)),
    )
    .with_unit("m", None)
    .with_initial(Initial::Exact),
    Variable::real(
        "crg.uStart",
        5,
        "u at distance 0 on the OpenCRG surface; unset: the data set's first u (730 m for the shipped Belgian block)",
        Causality::Parameter,
        Variability::Fixed,
        |m: &RoadProfile| m.crg.start_u(),
        Some(|m: &mut RoadProfile, x| m.set_crg_real("crg.uStart", x, |c| c.u_start = x)),
    )
    .with_unit("m", None)
    .with_initial(Initial::Exact),
    Variable {
        name: "crg.borderMode",
        value_reference: 4,
        description: "Beyond the OpenCRG data in u: Keep (the last value), Repeat (end to end), Reflect, Zero",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            type_name: "CrgBorderMode",
            get: |m| border_to_i32(m.crg.border),
            set: Some(|m, v| m.set_border_as("crg.borderMode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "crg.borderModeCode",
        value_reference: 5,
        description: "crg.borderMode as an Integer, for importers without Enumerations: 1 Keep, 2 Repeat, 3 Reflect, 4 Zero",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(1),
            max: Some(4),
            get: |m| border_to_i32(m.crg.border),
            set: Some(|m, v| m.set_border_as("crg.borderModeCode", v)),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
];

static ENUM_TYPES: &[EnumType] = &[
    EnumType {
        name: "ProfileSource",
        description: "What RoadProfile plays",
        items: &[
            EnumItem { name: "Table", value: 1, description: "The CSV table profile.file names" },
            EnumItem { name: "OpenCRG", value: 2, description: "A wheel track of the OpenCRG surface crg.file names" },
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
    model_name: "RoadProfile",
    model_identifier: "RoadProfile",
    description: "A longitudinal road profile (CSV in resources/, or a wheel track of an OpenCRG surface) played as the height at the input distance, with VehicleRide's rules",
    author: "VehicleRide developers",
    version: env!("CARGO_PKG_VERSION"),
    license: "MIT OR Apache-2.0",
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    capabilities: Capabilities::LAYER,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
    units: &[Unit { name: "m", base: [0, 1, 0, 0, 0, 0, 0, 0], factor: 1.0, display_units: &[] }],
    enum_types: ENUM_TYPES,
    log_categories: &[],
};

impl Model for RoadProfile {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn guid() -> &'static str {
        // Inline, not a String: nothing of it is left on the heap when the library is unloaded.
        static GUID: OnceLock<fmi_cs::description::BracedGuid> = OnceLock::new();
        GUID.get_or_init(fmi_cs::description::braced_guid::<RoadProfile>).as_str()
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
        match self.source {
            Source::Table => {
                if let Err(message) = &self.profile {
                    return Err(ModelError::new(message.clone()));
                }
            }
            Source::OpenCrg => self.crg.load(&self.resource_dir)?,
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
    fmi_cs::export_fmi2!(crate::RoadProfile);
}
