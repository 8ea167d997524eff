//! An independent Rust importer of the built FMU, through the `fmu-runner` crate (a dev-dependency):
//! unpack, parse the model description, load the library, one Co-Simulation instance, a fixed-step run,
//! the chosen Real outputs written to a CSV (shortest round-trip `{:e}` formatting, so no digit is lost).
//!
//! ```text
//! cargo run --release --example import_fmu -- build/VehicleRide.fmu out.csv \
//!     [--seed 7] [--engine-speed 1500] [--stop 20] [--step 0.01] [--signals a,b,c] [--time product|accumulate]
//! ```
//!
//! Call order: fmi2Instantiate → fmi2SetupExperiment(0, stop) → fmi2SetInteger(road.seed) →
//! fmi2SetReal(engine.speed) → fmi2EnterInitializationMode → fmi2ExitInitializationMode → fmi2GetReal at
//! t = 0, then `fmi2DoStep(t, step)` and fmi2GetReal after each step → fmi2FreeInstance (fmu-runner 0.4.4 has
//! no fmi2Terminate). Every step passes the constant `step` as communicationStepSize, and as
//! currentCommunicationPoint either `t_k = k * step` (`--time product`, the default; fmpy instead passes the
//! step `t_{k+1} - t_k`) or the running sum `t += step` (`--time accumulate`, as many simple masters do; it
//! drifts ~3e-13 s from k/100 by 20 s). tests/python/test_importers.py compares both with fmpy and libcosim.

use std::collections::HashMap;
use std::io::Write;
use std::process::ExitCode;

use fmu_runner::{fmi2Type, Fmu, FmuError, FmuInstance};
use libfmi::fmi2Status;

struct StderrLog;

impl log::Log for StderrLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            eprintln!("[{} {}] {}", r.level(), r.target(), r.args());
        }
    }
    fn flush(&self) {}
}

struct Args {
    fmu: String,
    out: String,
    seed: i32,
    engine_speed: f64,
    stop: f64,
    step: f64,
    signals: Vec<String>,
    accumulate: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut pos = Vec::new();
    let mut a = Args {
        fmu: String::new(),
        out: String::new(),
        seed: 7,
        engine_speed: 1500.0,
        stop: 20.0,
        step: 0.01,
        signals: ["seat.acceleration", "body.heave", "axle.front.acceleration", "tire.rear.load", "vehicle.distance"]
            .map(String::from)
            .to_vec(),
        accumulate: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| format!("{name} needs a value"));
        match arg.as_str() {
            "--seed" => a.seed = value("--seed")?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--engine-speed" => {
                a.engine_speed = value("--engine-speed")?.parse().map_err(|e| format!("--engine-speed: {e}"))?
            }
            "--stop" => a.stop = value("--stop")?.parse().map_err(|e| format!("--stop: {e}"))?,
            "--step" => a.step = value("--step")?.parse().map_err(|e| format!("--step: {e}"))?,
            "--signals" => a.signals = value("--signals")?.split(',').map(String::from).collect(),
            "--time" => {
                a.accumulate = match value("--time")?.as_str() {
                    "product" => false,
                    "accumulate" => true,
                    other => return Err(format!("--time: {other} is neither product nor accumulate")),
                }
            }
            _ if arg.starts_with("--") => return Err(format!("unknown option {arg}")),
            _ => pos.push(arg),
        }
    }
    match <[String; 2]>::try_from(pos) {
        Ok([fmu, out]) => {
            a.fmu = fmu;
            a.out = out;
        }
        Err(_) => {
            return Err("usage: import_fmu <fmu> <out.csv> [--seed N] [--engine-speed X] [--stop T] [--step H] \
                        [--signals a,b] [--time product|accumulate]"
                .into())
        }
    }
    if !(a.step > 0.0 && a.stop > 0.0) {
        return Err("--step and --stop must be > 0".into());
    }
    Ok(a)
}

fn run(a: &Args) -> Result<(usize, usize), String> {
    let lib = Fmu::unpack(&a.fmu)
        .map_err(|e| format!("unpacking {}: {e} ({e:?})", a.fmu))?
        .load(fmi2Type::fmi2CoSimulation)
        .map_err(|e| format!("loading the FMU's library: {e} ({e:?})"))?;
    let vars = lib.variables();
    let var = |name: &str| vars.get(name).ok_or_else(|| format!("no variable {name} in the model description"));
    let outputs = a.signals.iter().map(|n| var(n)).collect::<Result<Vec<_>, _>>()?;
    let (seed, speed) = (var("road.seed")?, var("engine.speed")?);

    let cs = FmuInstance::instantiate(&lib, true).map_err(|e| format!("fmi2Instantiate: {e}"))?;
    let call = |what: &str, r: Result<(), FmuError>| r.map_err(|e| format!("{what}: {e}"));
    call("fmi2SetupExperiment", cs.setup_experiment(0.0, Some(a.stop), None))?;
    call("fmi2SetInteger(road.seed)", cs.set_integers(&HashMap::from([(seed, a.seed)])))?;
    call("fmi2SetReal(engine.speed)", cs.set_reals(&HashMap::from([(speed, a.engine_speed)])))?;
    call("fmi2EnterInitializationMode", cs.enter_initialization_mode())?;
    call("fmi2ExitInitializationMode", cs.exit_initialization_mode())?;

    let file = std::fs::File::create(&a.out).map_err(|e| format!("{}: {e}", a.out))?;
    let mut w = std::io::BufWriter::new(file);
    let io = |e: std::io::Error| format!("{}: {e}", a.out);
    writeln!(w, "time,{}", a.signals.join(",")).map_err(io)?;
    let mut record = |t: f64| -> Result<(), String> {
        let v = cs.get_reals(&outputs).map_err(|e| format!("fmi2GetReal at t = {t}: {e}"))?;
        let row: Vec<String> = outputs.iter().map(|s| format!("{:e}", v[s])).collect();
        writeln!(w, "{t:e},{}", row.join(",")).map_err(io)
    };

    let mut t = 0.0_f64;
    record(t)?;
    let (mut steps, mut warnings) = (0, 0);
    while t < a.stop - 0.5 * a.step {
        // fmu-runner reports every status but fmi2OK as an error; fmi2Warning (e.g. tyre lift-off) is a
        // completed step.
        match cs.do_step(t, a.step, true) {
            Ok(()) => {}
            Err(FmuError::BadFunctionCall(fmi2Status::fmi2Warning)) => warnings += 1,
            Err(e) => return Err(format!("fmi2DoStep({t}, {}): {e}", a.step)),
        }
        steps += 1;
        t = if a.accumulate { t + a.step } else { steps as f64 * a.step };
        record(t)?;
    }
    w.flush().map_err(io)?;
    Ok((steps, warnings))
}

fn main() -> ExitCode {
    let _ = log::set_logger(&StderrLog).map(|()| log::set_max_level(log::LevelFilter::Warn));
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("import_fmu: {e}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok((steps, warnings)) => {
            println!(
                "import_fmu: {steps} steps of {} s ({warnings} returned fmi2Warning), {} signals -> {}",
                args.step,
                args.signals.len(),
                args.out
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("import_fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
