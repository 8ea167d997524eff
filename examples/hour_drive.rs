//! Whole-run benchmark: one simulated hour of driving (default road, 60 km/h, engine and comfort
//! filters on, 1 ms internal step) through the FMU's C API, from this small Rust host (the same `fmi2*`
//! functions the cdylib exports), printing wall time, internal steps per second and peak memory.
//!
//!   cargo run --release --example hour_drive [-- OPTIONS]
//!     --hours H         simulated hours (default 1)
//!     --comm STEP       communication step, s (default 0.01 = 10 internal steps)
//!     --outputs         also read every Real output once per communication step (one fmi2GetReal)
//!     --accumulate      pass t += STEP as the communication point, as many hosts do, instead of t = k·STEP
//!     --class C         ISO 8608 road class A … H (default C)
//!     --kmh V           speed, km/h (default 60)
//!     --only MODEL      `linear` or `contact`: run one model only (default: both, side by side)
//!     --tyre MODEL      `point` or `cam`: tire.enveloping PointContact or TandemCam (default: the model's, TandemCam)
//!
//! Each drive runs twice, side by side: the linear model (tire.unilateralContact = suspension.stops = false: the
//! model as it was before tyre contact and stops) and the default model with tyre contact and stops, which prints its events
//! (lift-offs, stop contacts) and the extra cost per event, (wall time − linear wall time) / switches. On a road
//! with no events the two should cost the same. The costs are printed, never asserted.
//!
//! Peak memory is the program's peak resident set size, binary and libc included (VmHWM: under `cargo run` too, the
//! figure `/usr/bin/time -v` gives for the binary alone). Targets (printed, not asserted): one hour < 0.5 s wall,
//! peak RSS < 50 MB.
use std::time::Instant;

#[path = "../benches/support/capi.rs"]
mod capi;
use capi::{real_output_vrs, vr, Fmu, Setting};
#[path = "support/peak_rss.rs"]
mod peak_rss;
use peak_rss::peak_rss_kib;

fn main() {
    let mut hours: f64 = 1.0;
    let mut comm: f64 = 0.01;
    let mut outputs = false;
    let mut accumulate = false;
    let mut setting = Setting::DEFAULT;
    let mut only: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--hours" => hours = args.next().and_then(|v| v.parse().ok()).expect("--hours H"),
            "--comm" => comm = args.next().and_then(|v| v.parse().ok()).expect("--comm STEP"),
            "--outputs" => outputs = true,
            "--accumulate" => accumulate = true,
            "--class" => {
                let c = args.next().expect("--class A…H");
                setting.road_class = "ABCDEFGH".find(c.as_str()).expect("--class A…H") as i32 + 1;
            }
            "--kmh" => setting.speed = args.next().and_then(|v| v.parse::<f64>().ok()).expect("--kmh V") / 3.6,
            "--only" => only = args.next(),
            "--tyre" => {
                setting.enveloping = match args.next().as_deref() {
                    Some("point") => 1,
                    Some("cam") => 2,
                    _ => panic!("--tyre point|cam"),
                }
            }
            "-h" | "--help" => {
                println!("usage: hour_drive [--hours H] [--comm STEP] [--outputs] [--accumulate] [--class C] [--kmh V] [--only linear|contact] [--tyre point|cam]");
                return;
            }
            other => panic!("unknown argument {other} (see --help)"),
        }
    }
    let mut linear_wall = None;
    for linear in [true, false] {
        if only.as_deref().is_some_and(|o| o != if linear { "linear" } else { "contact" }) {
            continue;
        }
        let s = Setting { linear, ..setting };
        let run = drive(hours, comm, outputs, accumulate, &s);
        if linear {
            linear_wall = Some(run);
        } else if let Some(base) = linear_wall {
            let extra = run.0 - base.0;
            let switches = run.1 as f64;
            println!(
                "  vs linear: {:+.3} s wall ({:+.1} %){}",
                extra,
                100.0 * extra / base.0,
                if switches > 0.0 {
                    format!(
                        ", {:.1} µs per switch ({} switches: lift-offs, landings, stop contacts and releases)",
                        extra / switches * 1e6,
                        run.1
                    )
                } else {
                    ", no switch in the drive".into()
                }
            );
        }
    }
}

/// One drive; returns (stepping wall time s, switches).
fn drive(hours: f64, comm: f64, outputs: bool, accumulate: bool, setting: &Setting) -> (f64, u64) {
    let stop = hours * 3600.0;
    let n_comm = (stop / comm).round() as u64;
    let rss_start = peak_rss_kib();

    let t_init = Instant::now();
    let fmu = Fmu::running_with(Some(stop), setting);
    let init = t_init.elapsed();
    let h = fmu.get_real(vr("solver.internalStep"));

    let vrs = real_output_vrs();
    let mut out = vec![0.0; vrs.len()];
    let mut checksum = 0.0;
    // FNV-1a over the bits of every output read: equal fingerprints mean bit-identical runs.
    let mut fingerprint = 0xcbf2_9ce4_8422_2325_u64;
    let t_run = Instant::now();
    let mut t = 0.0;
    for k in 0..n_comm {
        fmu.step(t, comm);
        t = if accumulate { t + comm } else { (k + 1) as f64 * comm };
        if outputs {
            fmu.get_reals(&vrs, &mut out);
            checksum += out[0];
            for v in &out {
                fingerprint = (fingerprint ^ v.to_bits()).wrapping_mul(0x100_0000_01b3);
            }
        }
    }
    let run = t_run.elapsed().as_secs_f64();
    let aw = fmu.get_real(vr("comfort.seat.aw"));
    let distance = fmu.get_real(vr("vehicle.distance"));
    let lift_offs = fmu.get_integer(vr("tire.liftOffCount"));
    let stops = fmu.get_integer(vr("suspension.stopContactCount"));
    let airborne = [fmu.get_real(vr("tire.front.airborneTime")), fmu.get_real(vr("tire.rear.airborneTime"))];
    let in_air = [vr("tire.front.inContact"), vr("tire.rear.inContact")].map(|r| {
        let mut v = 1;
        unsafe { vehicle_ride::exports::fmi2GetBoolean(fmu.0, &r, 1, &mut v) };
        u64::from(v == 0)
    });
    drop(fmu);
    // Each lift-off is followed by a landing (unless still in the air), each stop contact by a release (about).
    let switches = 2 * lift_offs as u64 - in_air[0] - in_air[1] + 2 * stops as u64;

    let steps = (stop / h).round();
    let rss = peak_rss_kib();
    println!(
        "hour_drive [{}]: {hours} h simulated ({:.1} km), internal step {h} s, {n_comm} fmi2DoStep of {comm} s{}{}",
        setting.label(),
        distance / 1e3,
        if outputs { format!(", fmi2GetReal of {} outputs after each", vrs.len()) } else { String::new() },
        if accumulate { ", communication points accumulated (t += step)" } else { ", communication points k·step" },
    );
    println!("  initialisation        {:.2} ms", init.as_secs_f64() * 1e3);
    println!(
        "  stepping wall time    {run:.3} s   (target < 0.5 s per simulated hour: {})",
        if run / hours < 0.5 { "met" } else { "MISSED" }
    );
    println!("  internal steps/s      {:.3e}   ({:.1} ns per internal step)", steps / run, run / steps * 1e9);
    println!("  real-time factor      {:.0}×", stop / run);
    println!(
        "  peak RSS              {:.1} MB (at start {:.1} MB)   (target < 50 MB: {})",
        rss as f64 / 1024.0,
        rss_start as f64 / 1024.0,
        if (rss as f64 / 1024.0) < 50.0 { "met" } else { "MISSED" }
    );
    println!(
        "  comfort.seat.aw       {aw:.4} m/s²{}",
        if outputs {
            format!("  (checksum {checksum:.3e}, fingerprint of all reads {fingerprint:016x})")
        } else {
            String::new()
        }
    );
    if !setting.linear {
        println!(
            "  events                {lift_offs} lift-offs ({:.1} per simulated hour), airborne {:.3} / {:.3} s front / rear ({:.3} / {:.3} % of the time), {stops} stop contacts",
            lift_offs as f64 / hours,
            airborne[0],
            airborne[1],
            100.0 * airborne[0] / stop,
            100.0 * airborne[1] / stop
        );
    }
    (run, switches)
}
