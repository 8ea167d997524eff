//! The bridge: the vehicle model as an FMI [`Model`]. Maps the variable table onto the physics.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::run::Run;
use super::start_probe::StartProbe;
pub use super::twins::{TwinChoice, TwinMember, Twins};
use crate::fmi2::{ModelError, ModelResult};
use crate::ride::comfort::ComfortReaction;
use crate::ride::tyre::Enveloping;
use crate::ride::{
    border_from_i32, border_to_i32, check_height, check_internal_step, check_speed, ComfortFigures, Event, EventKind,
    Figure, Generator, InvalidParameter, RoadClass, RoadParams, Signal, Simulation, VehicleParams, DEFAULT_CRG_FILE,
};

/// Default internal step, s.
pub const DEFAULT_INTERNAL_STEP: f64 = 0.001;
/// Default speed: 60 km/h, m/s.
pub const DEFAULT_SPEED: f64 = 60.0 / 3.6;
/// `road.crg.uStart`'s start value, meaning "the data set's first u", m. FMI 2.0 has no "unset" Real start (NaN is
/// not a valid start), and importers that write every start value back (Simulink, Dymola) would otherwise pin any
/// CRG file to the shipped block's first u; no road lies 1e30 m along its reference line.
pub const U_START_FROM_DATA: f64 = -1e30;

/// The FMU's whole state: parameters, inputs and, after initialisation, the run.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RideModel {
    pub vehicle: VehicleParams,
    pub road: RoadParams,
    pub internal_step: f64,
    pub speed: f64,
    pub height_input: f64,
    /// ISO 2631-1 figures count from this time on, s.
    pub comfort_start: f64,
    /// Input rates given before the run starts (`fmi2SetRealInputDerivatives` in initialisation), m/s², m/s.
    pub(super) speed_rate: f64,
    pub(super) height_rate: f64,
    pub(super) start_time: f64,
    /// Which member of each Enumeration/Integer pair chose a value other than its start, before the run.
    #[serde(default)]
    pub(super) twins: Twins,
    /// The run, after initialisation, with what [`crate::fmi2::Model::prepare_reads`] stored of it.
    pub(super) sim: Run,
    /// Before the run: the simulation it would start as, for the getters (built by `prepare_reads`).
    #[serde(skip)]
    pub(super) probe: StartProbe,
    /// The FMU's resources/ folder from fmi2Instantiate, or why there is none (for `road.crg.file`).
    #[serde(skip, default = "no_resource_dir")]
    pub(super) resource_dir: Result<PathBuf, String>,
    /// Events the last step located (for FMI 3.0's `eventHandlingNeeded`; read right after the step).
    #[serde(skip)]
    pub(super) events_in_last_step: usize,
}

fn no_resource_dir() -> Result<PathBuf, String> {
    Err("no instance was created".to_owned())
}

/// The path `road.crg.file = name` stands for: an absolute path, a `file:` URI, or a name in resources/ ("" is
/// [`DEFAULT_CRG_FILE`]). Without a resources folder (fmusim passes NULL) a name is refused with a sentence.
pub fn resolve_crg_file(resource_dir: &Result<PathBuf, String>, name: &str) -> ModelResult<PathBuf> {
    if let Some(rest) = name.strip_prefix("file:") {
        let dir = crate::fmi2::resources::resource_dir(Some(name)).map_err(|why| {
            ModelError::new(format!("road.crg.file = \"{}\" is not a usable file: URI: {why}.", rest.escape_debug()))
        })?;
        return Ok(dir);
    }
    let name = if name.is_empty() { DEFAULT_CRG_FILE } else { name };
    if Path::new(name).is_absolute() {
        return Ok(PathBuf::from(name));
    }
    match resource_dir {
        Ok(dir) => Ok(dir.join(name)),
        Err(why) => Err(ModelError::new(format!(
            "road.crg.file = \"{}\" names a file in the FMU's resources folder, but there is none: {why}; give an \
             absolute path instead.",
            name.escape_debug()
        ))),
    }
}

impl Default for RideModel {
    fn default() -> Self {
        Self {
            vehicle: VehicleParams::default(),
            road: RoadParams::default(),
            internal_step: DEFAULT_INTERNAL_STEP,
            speed: DEFAULT_SPEED,
            height_input: 0.0,
            comfort_start: 0.0,
            speed_rate: 0.0,
            height_rate: 0.0,
            start_time: 0.0,
            twins: Twins::default(),
            sim: Run::default(),
            probe: StartProbe::default(),
            resource_dir: no_resource_dir(),
            events_in_last_step: 0,
        }
    }
}

/// An FMI Integer output of a count (saturates instead of wrapping).
fn clamp_count(n: u64) -> i32 {
    i32::try_from(n).unwrap_or(i32::MAX)
}

pub(super) fn model_error(e: InvalidParameter) -> ModelError {
    ModelError::new(e.to_string())
}

impl RideModel {
    /// This model's parameters and inputs around another run (the views of [`crate::fmi2::Model`]: everything but
    /// the run is small), without a start probe.
    pub(super) fn with_run(&self, sim: Run) -> Self {
        Self {
            vehicle: self.vehicle.clone(),
            road: self.road.clone(),
            internal_step: self.internal_step,
            speed: self.speed,
            height_input: self.height_input,
            comfort_start: self.comfort_start,
            speed_rate: self.speed_rate,
            height_rate: self.height_rate,
            start_time: self.start_time,
            twins: self.twins,
            sim,
            probe: StartProbe::default(),
            resource_dir: self.resource_dir.clone(),
            events_in_last_step: 0,
        }
    }

    /// Apply a change to the vehicle parameters if the changed one (`name`) keeps its rule; during a run the
    /// discretisation is rebuilt at once.
    pub fn set_vehicle(&mut self, name: &str, apply: impl FnOnce(&mut VehicleParams)) -> ModelResult {
        let mut candidate = self.vehicle.clone();
        apply(&mut candidate);
        candidate.check_one(name).map_err(model_error)?;
        if let Some(sim) = self.sim.get_mut() {
            sim.set_params(&candidate).map_err(model_error)?;
        }
        self.vehicle = candidate;
        Ok(())
    }

    /// Road parameters are fixed: each must be a finite number when set; their rules, some of which relate
    /// two of them, are checked together when the run starts.
    pub fn set_road_real(&mut self, name: &str, value: f64, apply: impl FnOnce(&mut RoadParams)) -> ModelResult {
        if !value.is_finite() {
            return Err(ModelError::invalid(name, value, "must be a finite number"));
        }
        self.set_road(apply)
    }

    pub fn set_road(&mut self, apply: impl FnOnce(&mut RoadParams)) -> ModelResult {
        apply(&mut self.road);
        Ok(())
    }

    pub fn set_speed(&mut self, v: f64) -> ModelResult {
        check_speed(v).map_err(model_error)?;
        if let Some(sim) = self.sim.get_mut() {
            sim.set_speed(v).map_err(model_error)?;
        }
        self.speed = v;
        self.speed_rate = 0.0;
        Ok(())
    }

    pub fn set_height_input(&mut self, h: f64) -> ModelResult {
        check_height(h).map_err(model_error)?;
        if let Some(sim) = self.sim.get_mut() {
            sim.set_height_input(h).map_err(model_error)?;
        }
        self.height_input = h;
        self.height_rate = 0.0;
        Ok(())
    }

    pub fn set_internal_step(&mut self, h: f64) -> ModelResult {
        check_internal_step(h).map_err(model_error)?;
        self.internal_step = h;
        Ok(())
    }

    pub(super) fn start(&self, t0: f64) -> Result<Simulation, InvalidParameter> {
        let mut sim =
            Simulation::new(&self.vehicle, &self.road, self.internal_step, t0, self.speed, self.height_input)?;
        sim.set_comfort_start(self.comfort_start)?;
        if self.speed_rate != 0.0 {
            sim.set_speed_rate(self.speed_rate)?;
        }
        if self.height_rate != 0.0 {
            sim.set_height_rate(self.height_rate)?;
        }
        Ok(sim)
    }

    pub fn set_comfort_start(&mut self, t: f64) -> ModelResult {
        if !t.is_finite() {
            return Err(ModelError::invalid("comfort.startTime", t, "must be a finite number"));
        }
        self.comfort_start = t;
        Ok(())
    }

    pub fn comfort(&self) -> Option<ComfortFigures> {
        match self.sim.reads() {
            Some(reads) => Some(reads.comfort),
            None => self.sim.get().map(Simulation::comfort),
        }
    }

    /// The run, or, before it starts (initialisation mode), what it would be at the start time.
    fn with_sim<T>(&self, f: impl FnOnce(&Simulation) -> T, otherwise: T) -> T {
        match (self.sim.get(), self.probe.get(self)) {
            (Some(sim), _) | (None, Some(sim)) => f(sim),
            (None, None) => match self.start(self.start_time) {
                Ok(sim) => f(&sim),
                Err(_) => otherwise,
            },
        }
    }

    pub fn signal(&self, s: Signal) -> f64 {
        match self.sim.reads() {
            Some(reads) => reads.signals[s as usize],
            None => self.with_sim(|sim| sim.output(s), f64::NAN),
        }
    }

    pub fn road_height(&self, wheel: usize) -> f64 {
        self.with_sim(|sim| sim.road_heights()[wheel], f64::NAN)
    }

    pub fn effective_height(&self, wheel: usize) -> f64 {
        self.with_sim(|sim| sim.effective_heights()[wheel], f64::NAN)
    }

    /// The tyre model set through the variable `name` (the enumeration or its Integer twin, see [`TwinChoice`]).
    pub fn set_enveloping_as(&mut self, name: &'static str, member: TwinMember, v: i32) -> ModelResult {
        let e = Enveloping::from_i32(v)
            .ok_or_else(|| ModelError::invalid(name, v, "must be 1 (PointContact) or 2 (TandemCam)"))?;
        // The pair's memory changes only with a value that is applied.
        let mut twin = self.twins.enveloping;
        if twin.admits(member, v, Enveloping::default() as i32) {
            self.set_vehicle(name, |p| p.tire.enveloping = e)?;
        }
        self.twins.enveloping = twin;
        Ok(())
    }

    pub fn distance(&self) -> f64 {
        self.sim.get().map_or(0.0, Simulation::distance)
    }

    pub fn lift_off(&self) -> bool {
        self.sim.get().is_some_and(Simulation::lift_off)
    }

    /// Whether the front (0) or rear (1) tyre touches the road now (true before the run).
    pub fn in_contact(&self, axle: usize) -> bool {
        self.with_sim(|sim| sim.in_contact(axle), true)
    }

    pub fn airborne_time(&self, axle: usize) -> f64 {
        self.sim.get().map_or(0.0, |sim| sim.airborne_time(axle))
    }

    pub fn lift_off_count(&self) -> i32 {
        self.sim.get().map_or(0, |sim| clamp_count(sim.lift_off_count()))
    }

    pub fn stop_contact_count(&self) -> i32 {
        self.sim.get().map_or(0, |sim| clamp_count(sim.stop_contact_count()))
    }

    pub fn damper_switch_count(&self) -> i32 {
        self.sim.get().map_or(0, |sim| clamp_count(sim.damper_switch_count()))
    }

    /// A fixed Boolean of the vehicle (contact or stops on or off).
    pub fn set_limit_flag(&mut self, name: &str, apply: impl FnOnce(&mut VehicleParams)) -> ModelResult {
        self.set_vehicle(name, apply)
    }

    /// Whether the getters answer from values stored by [`crate::fmi2::Model::prepare_reads`] (dropped by every
    /// change of the run; clones have none).
    pub fn has_stored_reads(&self) -> bool {
        self.sim.reads().is_some()
    }

    pub fn simulation(&self) -> Option<&Simulation> {
        self.sim.get()
    }

    /// A comfort figure, or 0 before the run has samples.
    pub fn comfort_figure(&self, f: impl Fn(&ComfortFigures) -> f64) -> f64 {
        self.comfort().as_ref().map_or(0.0, f)
    }

    /// `figure` of the run statistics of signal `i` of [`crate::ride::STATISTICS_SIGNALS`]; 0 before the run has
    /// samples.
    pub fn run_statistic(&self, i: usize, figure: Figure) -> f64 {
        self.sim.get().map_or(0.0, |sim| sim.run_statistics().figure(i, figure))
    }

    pub fn comfort_reaction(&self) -> i32 {
        self.comfort().map_or(ComfortReaction::NotUncomfortable, |c| c.reaction) as i32
    }

    pub fn road_class(&self) -> i32 {
        self.road.class as i32
    }

    pub fn set_road_class(&mut self, v: i32) -> ModelResult {
        self.set_road_class_as("road.class", TwinMember::Enumeration, v)
    }

    /// The road class set through the variable `name` (the enumeration or its Integer twin, see [`TwinChoice`]).
    pub fn set_road_class_as(&mut self, name: &'static str, member: TwinMember, v: i32) -> ModelResult {
        let class = RoadClass::from_i32(v)
            .ok_or_else(|| ModelError::invalid(name, v, "must be 1 (A) to 8 (H) or 9 (Custom)"))?;
        if self.twins.road_class.admits(member, v, RoadParams::default().class as i32) {
            self.road.class = class;
        }
        Ok(())
    }

    pub fn set_generator(&mut self, v: i32) -> ModelResult {
        self.set_generator_as("road.generator", TwinMember::Enumeration, v)
    }

    /// The generator set through the variable `name` (the enumeration or its Integer twin, see [`TwinChoice`]).
    pub fn set_generator_as(&mut self, name: &'static str, member: TwinMember, v: i32) -> ModelResult {
        let g = Generator::from_i32(v).ok_or_else(|| {
            ModelError::invalid(name, v, "must be 1 (Spectral), 2 (Harmonic), 3 (Wiener), 4 (External) or 5 (OpenCRG)")
        })?;
        if self.twins.generator.admits(member, v, RoadParams::default().generator as i32) {
            self.road.generator = g;
        }
        Ok(())
    }

    /// The OpenCRG border mode set through the variable `name` (the enumeration or its Integer twin, see
    /// [`TwinChoice`]).
    pub fn set_crg_border_as(&mut self, name: &'static str, member: TwinMember, v: i32) -> ModelResult {
        let b = border_from_i32(v)
            .ok_or_else(|| ModelError::invalid(name, v, "must be 1 (Keep), 2 (Repeat), 3 (Reflect) or 4 (Zero)"))?;
        if self.twins.crg_border.admits(member, v, border_to_i32(RoadParams::default().crg.border)) {
            self.road.crg.border = b;
        }
        Ok(())
    }

    /// `road.crg.uStart` as read: [`U_START_FROM_DATA`] while it is unset and no file has been read, else the u
    /// the run starts at (after initialisation, the data set's first u when unset).
    pub fn crg_u_start(&self) -> f64 {
        if self.road.crg.u_start.is_nan() && self.road.crg.track.is_none() {
            U_START_FROM_DATA
        } else {
            self.road.crg.start_u()
        }
    }

    /// `road.crg.uStart`: [`U_START_FROM_DATA`] (its start value, as importers write it back) leaves it unset.
    pub fn set_crg_u_start(&mut self, v: f64) -> ModelResult {
        let u = if v == U_START_FROM_DATA { f64::NAN } else { v };
        self.set_road_real("road.crg.uStart", v, |r| r.crg.u_start = u)
    }

    /// Reads the OpenCRG track of `road.crg.data`, or else of the file `road.crg.file` names (once, at the run's
    /// start; other generators: nothing).
    pub fn load_crg(&mut self) -> ModelResult {
        if self.road.generator != Generator::OpenCrg {
            return Ok(());
        }
        if !self.road.crg.data.is_empty() {
            return self.road.crg.load_data().map_err(ModelError::new);
        }
        let path = resolve_crg_file(&self.resource_dir, &self.road.crg.file)?;
        self.road.crg.load(&path).map_err(ModelError::new)
    }

    pub fn set_seed(&mut self, v: i32) -> ModelResult {
        if v < 0 {
            return Err(ModelError::invalid("road.seed", v, "must be 0 or greater"));
        }
        self.set_road(|r| r.seed = v as u32)
    }

    pub fn set_engine_order(&mut self, v: i32) -> ModelResult {
        if v < 1 {
            return Err(ModelError::invalid("engine.order", v, "must be an integer from 1 to 16"));
        }
        self.set_vehicle("engine.order", |p| p.engine.order = v as u32)
    }
}

/// One sentence for the event log.
pub(super) fn describe_event(e: &Event) -> String {
    let which = ["front", "rear"][e.axle];
    match e.kind {
        EventKind::LiftOff => format!("t = {} s: the {which} tyre left the road.", e.time),
        EventKind::Landing { airborne } => {
            format!("t = {} s: the {which} tyre landed after {airborne:.6} s in the air.", e.time)
        }
        EventKind::StopContact { bump } => {
            format!(
                "t = {} s: the {which} suspension reached its {} stop.",
                e.time,
                if bump { "bump" } else { "rebound" }
            )
        }
        EventKind::StopRelease { bump } => {
            format!("t = {} s: the {which} suspension left its {} stop.", e.time, if bump { "bump" } else { "rebound" })
        }
    }
}
