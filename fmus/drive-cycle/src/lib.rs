//! DriveCycle: vehicle speed over time from a table (CSV `time s, speed m/s` in the FMU's `resources/`, picked by
//! the string parameter `cycle.file`: accelerate, cruise, brake, stop), as an FMI 2.0 Co-Simulation FMU built
//! with fmi-cs.
//!
//! The speed is linear in time between rows, the first speed before the first row and the last past the last.
//! `distance` is the exact integral of that piecewise-linear speed from the start time (trapezoids of the whole
//! segments plus the part of the current one), so it carries no integration error at any step size.
//! `acceleration` is the slope of the segment the current time starts (0 outside the table).

use std::path::PathBuf;
use std::sync::OnceLock;

use fmi_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, DisplayUnit, Experiment, Initial, InstantiationContext, Kind, Log,
    Model, ModelError, ModelInfo, ModelResult, Unit, Variability, Variable,
};
use fmu_tables::shipped;
use serde::{Deserialize, Serialize};

/// The cycle `cycle.file` names when nobody sets it: in this FMU's resources/.
pub const DEFAULT_CYCLE: &str = "accelerate-cruise-brake.csv";

/// The cycles in this FMU's resources/, numbered from 1 by `cycle.fileIndex` in this order.
pub const SHIPPED_CYCLES: &[&str] = &[DEFAULT_CYCLE, "braking.csv", "constant-60kmh.csv"];

/// A piecewise-linear speed `v(t)` with its integral.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cycle {
    /// (time s, speed m/s), time strictly increasing, speed ≥ 0.
    points: Vec<(f64, f64)>,
    /// ∫ v dt from the first row's time to each row's time, m.
    cumulative: Vec<f64>,
}

impl Cycle {
    /// The cycle through `points` (at least two, times strictly increasing, speeds ≥ 0: checked by the caller).
    pub fn new(points: Vec<(f64, f64)>) -> Self {
        let mut cumulative = Vec::with_capacity(points.len());
        let mut sum = 0.0;
        cumulative.push(0.0);
        for w in points.windows(2) {
            sum += 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
            cumulative.push(sum);
        }
        Self { points, cumulative }
    }

    /// Index `k` of the segment `[t_k, t_k+1)` holding `t`, if `t` is inside the table.
    fn segment(&self, t: f64) -> Option<usize> {
        let p = &self.points;
        if t < p[0].0 || t >= p[p.len() - 1].0 {
            return None;
        }
        Some(p.partition_point(|q| q.0 <= t) - 1)
    }

    /// Speed at `t`, m/s.
    pub fn speed(&self, t: f64) -> f64 {
        let p = &self.points;
        match self.segment(t) {
            Some(k) => {
                let ((t0, v0), (t1, v1)) = (p[k], p[k + 1]);
                v0 + (v1 - v0) * ((t - t0) / (t1 - t0))
            }
            None if t < p[0].0 => p[0].1,
            None => p[p.len() - 1].1,
        }
    }

    /// Slope of the segment `t` starts, m/s².
    pub fn acceleration(&self, t: f64) -> f64 {
        self.segment(t).map_or(0.0, |k| {
            let ((t0, v0), (t1, v1)) = (self.points[k], self.points[k + 1]);
            (v1 - v0) / (t1 - t0)
        })
    }

    /// ∫ v dt from the first row's time to `t` (negative before it), m, exact.
    pub fn integral(&self, t: f64) -> f64 {
        let p = &self.points;
        let n = p.len();
        match self.segment(t) {
            Some(k) => self.cumulative[k] + 0.5 * (p[k].1 + self.speed(t)) * (t - p[k].0),
            None if t < p[0].0 => p[0].1 * (t - p[0].0),
            None => self.cumulative[n - 1] + p[n - 1].1 * (t - p[n - 1].0),
        }
    }
}

/// The FMU's whole state. `Default` gives the start values.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DriveCycle {
    /// Value of `cycle.file`.
    pub file: String,
    resource_dir: Result<PathBuf, String>,
    /// The table `file` names, or the sentence saying why it could not be loaded.
    cycle: Result<Cycle, String>,
    start_time: f64,
    t: f64,
}

impl Default for DriveCycle {
    fn default() -> Self {
        Self {
            file: DEFAULT_CYCLE.to_owned(),
            resource_dir: Err("no instance was created yet".to_owned()),
            cycle: Err("the cycle is not loaded yet".to_owned()),
            start_time: 0.0,
            t: 0.0,
        }
    }
}

impl DriveCycle {
    fn load(&self, file: &str) -> ModelResult<Cycle> {
        let path = fmu_tables::resolve(&self.resource_dir, "cycle.file", file)?;
        let rows = fmu_tables::read_table(&path, "cycle.file", file, ["time", "speed"])?;
        if let Some(&(t, v)) = rows.iter().find(|r| r.1 < 0.0) {
            return Err(ModelError::new(format!(
                "cycle.file = \"{file}\" is invalid: speeds must be 0 or greater (the vehicle does not reverse), but it is {v} m/s at t = {t} s."
            )));
        }
        Ok(Cycle::new(rows))
    }

    fn set_file(&mut self, file: &str) -> ModelResult {
        let cycle = self.load(file)?;
        self.file = file.to_owned();
        self.cycle = Ok(cycle);
        Ok(())
    }

    /// `cycle.fileIndex`: the shipped cycle `index` picks becomes `cycle.file`; 0 keeps `cycle.file`.
    fn set_file_index(&mut self, index: i32) -> ModelResult {
        match shipped::file_at(SHIPPED_CYCLES, "cycle.fileIndex", index)? {
            Some(file) => self.set_file(file),
            None => Ok(()),
        }
    }

    fn with_cycle(&self, f: impl Fn(&Cycle, f64) -> f64) -> f64 {
        self.cycle.as_ref().map_or(0.0, |c| f(c, self.t))
    }

    pub fn speed(&self) -> f64 {
        self.with_cycle(Cycle::speed)
    }

    pub fn acceleration(&self) -> f64 {
        self.with_cycle(Cycle::acceleration)
    }

    /// Distance since the start time, m.
    pub fn distance(&self) -> f64 {
        self.cycle.as_ref().map_or(0.0, |c| c.integral(self.t) - c.integral(self.start_time))
    }
}

const fn output(
    name: &'static str,
    value_reference: u32,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    get: fn(&DriveCycle) -> f64,
) -> Variable<DriveCycle> {
    Variable::real(name, value_reference, description, Causality::Output, Variability::Continuous, get, None)
        .with_unit(unit, display_unit)
}

/// The one table of variables.
pub static VARIABLES: &[Variable<DriveCycle>] = &[
    Variable {
        name: "cycle.file",
        value_reference: 0,
        description:
            "CSV file of the cycle (time s, speed m/s): a name in the FMU's resources folder or an absolute path",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::String { get: |m| m.file.as_str(), set: Some(DriveCycle::set_file) },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "cycle.fileIndex",
        value_reference: 0,
        description:
            "The cycle by number, for importers that drop String parameters: 1 = accelerate-cruise-brake.csv, \
                      2 = braking.csv, 3 = constant-60kmh.csv (in resources/), 0 = the file cycle.file names; \
                      setting 1 to 3 sets cycle.file",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Integer {
            min: Some(0),
            max: Some(SHIPPED_CYCLES.len() as i32),
            get: |m| shipped::index_of(SHIPPED_CYCLES, &m.file),
            set: Some(DriveCycle::set_file_index),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    output(
        "speed",
        0,
        "Vehicle speed, linear in time between the table's rows",
        "m/s",
        Some("km/h"),
        DriveCycle::speed,
    ),
    output(
        "distance",
        1,
        "Distance since the start time: the exact integral of the speed",
        "m",
        None,
        DriveCycle::distance,
    ),
    output(
        "acceleration",
        2,
        "Slope of the current segment of the speed table",
        "m/s2",
        None,
        DriveCycle::acceleration,
    ),
];

const NO_DISPLAY: &[DisplayUnit] = &[];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "DriveCycle",
    model_identifier: "DriveCycle",
    description: "Vehicle speed over time from a table (CSV in resources/), with its exact distance",
    author: "VehicleRide developers",
    version: env!("CARGO_PKG_VERSION"),
    license: "MIT OR Apache-2.0",
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    capabilities: Capabilities::LAYER,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.001 },
    units: &[
        Unit { name: "m", base: [0, 1, 0, 0, 0, 0, 0, 0], factor: 1.0, display_units: NO_DISPLAY },
        Unit {
            name: "m/s",
            base: [0, 1, -1, 0, 0, 0, 0, 0],
            factor: 1.0,
            display_units: &[DisplayUnit { name: "km/h", factor: 3.6, offset: 0.0 }],
        },
        Unit { name: "m/s2", base: [0, 1, -2, 0, 0, 0, 0, 0], factor: 1.0, display_units: NO_DISPLAY },
    ],
    enum_types: &[],
    log_categories: &[],
};

impl Model for DriveCycle {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn guid() -> &'static str {
        // Inline, not a String: nothing of it is left on the heap when the library is unloaded.
        static GUID: OnceLock<fmi_cs::description::BracedGuid> = OnceLock::new();
        GUID.get_or_init(fmi_cs::description::braced_guid::<DriveCycle>).as_str()
    }

    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }

    fn instantiated(&mut self, context: &InstantiationContext) {
        self.resource_dir = context.resource_dir.clone();
        // The default cycle, so the outputs are right in initialization mode; a failure is reported when the run
        // starts.
        self.cycle = self.load(&self.file.clone()).map_err(|e| e.message);
    }

    fn exit_initialization(&mut self, experiment: &Experiment, _log: &mut dyn Log) -> ModelResult {
        if let Err(message) = &self.cycle {
            return Err(ModelError::new(message.clone()));
        }
        (self.start_time, self.t) = (experiment.start_time, experiment.start_time);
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

/// The FMI 2.0 C API of `DriveCycle`, exported from the cdylib.
pub mod exports {
    fmi_cs::export_fmi2!(crate::DriveCycle);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_integral_is_the_area_under_the_table() {
        // 0 → 10 m/s in 10 s (50 m), 20 s at 10 m/s (200 m), to rest in 5 s (25 m), then at rest.
        let c = Cycle::new(vec![(0.0, 0.0), (10.0, 10.0), (30.0, 10.0), (35.0, 0.0), (40.0, 0.0)]);
        assert_eq!(c.integral(40.0), 275.0);
        assert_eq!(c.integral(100.0), 275.0);
        assert_eq!(c.integral(5.0), 12.5); // ½ · 5 s · 5 m/s
        assert_eq!(c.integral(32.5), 250.0 + 0.5 * (10.0 + 5.0) * 2.5);
        assert_eq!(c.speed(32.5), 5.0);
        assert_eq!(c.acceleration(32.5), -2.0);
        assert_eq!((c.speed(-1.0), c.integral(-1.0), c.acceleration(50.0)), (0.0, 0.0, 0.0));
    }

    #[test]
    fn the_integral_matches_a_fine_midpoint_sum() {
        let c = Cycle::new(vec![(0.0, 3.0), (1.3, 7.1), (2.9, 2.2), (4.0, 0.0)]);
        let n = 400_000;
        let h = 4.0 / n as f64;
        let sum: f64 = (0..n).map(|k| c.speed((k as f64 + 0.5) * h) * h).sum();
        // The midpoint rule is exact on each linear piece; only the segments straddling a row differ, O(h²).
        assert!((sum - c.integral(4.0)).abs() < 1e-9, "{sum} vs {}", c.integral(4.0));
    }
}
