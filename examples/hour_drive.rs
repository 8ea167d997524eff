//! Whole-run benchmark (issue #6): one simulated hour of driving (default road, 60 km/h, engine and comfort
//! filters on, 1 ms internal step) through the FMU's C API, from this small Rust host (the same `fmi2*`
//! functions the cdylib exports), printing wall time, internal steps per second and peak memory.
//!
//!   cargo run --release --example hour_drive [-- OPTIONS]
//!     --hours H         simulated hours (default 1)
//!     --comm STEP       communication step, s (default 0.01 = 10 internal steps)
//!     --outputs         also read every Real output once per communication step (one fmi2GetReal)
//!     --accumulate      pass t += STEP as the communication point, as many hosts do, instead of t = k·STEP
//!
//! Peak memory is getrusage(RUSAGE_SELF).ru_maxrss (the whole process, binary and libc included); the same figure
//! as `/usr/bin/time -v`'s "Maximum resident set size". Targets (printed, not asserted): one hour < 0.5 s wall,
//! peak RSS < 50 MB.
use std::time::Instant;

#[path = "../benches/support/capi.rs"]
mod capi;
use capi::{real_output_vrs, vr, Fmu};

fn peak_rss_kib() -> i64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    u.ru_maxrss // KiB on Linux
}

fn main() {
    let mut hours: f64 = 1.0;
    let mut comm: f64 = 0.01;
    let mut outputs = false;
    let mut accumulate = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--hours" => hours = args.next().and_then(|v| v.parse().ok()).expect("--hours H"),
            "--comm" => comm = args.next().and_then(|v| v.parse().ok()).expect("--comm STEP"),
            "--outputs" => outputs = true,
            "--accumulate" => accumulate = true,
            "-h" | "--help" => {
                println!("usage: hour_drive [--hours H] [--comm STEP] [--outputs] [--accumulate]");
                return;
            }
            other => panic!("unknown argument {other} (see --help)"),
        }
    }
    let stop = hours * 3600.0;
    let n_comm = (stop / comm).round() as u64;
    let rss_start = peak_rss_kib();

    let t_init = Instant::now();
    let fmu = Fmu::running(Some(stop));
    let init = t_init.elapsed();
    let h = fmu.get_real(vr("solver.internalStep"));

    let vrs = real_output_vrs();
    let mut out = vec![0.0; vrs.len()];
    let mut checksum = 0.0;
    let t_run = Instant::now();
    let mut t = 0.0;
    for k in 0..n_comm {
        fmu.step(t, comm);
        t = if accumulate { t + comm } else { (k + 1) as f64 * comm };
        if outputs {
            fmu.get_reals(&vrs, &mut out);
            checksum += out[0];
        }
    }
    let run = t_run.elapsed().as_secs_f64();
    let aw = fmu.get_real(vr("comfort.seat.aw"));
    let distance = fmu.get_real(vr("vehicle.distance"));
    drop(fmu);

    let steps = (stop / h).round();
    let rss = peak_rss_kib();
    println!(
        "hour_drive: {hours} h simulated ({:.1} km), internal step {h} s, {n_comm} fmi2DoStep of {comm} s{}{}",
        distance / 1e3,
        if outputs { format!(", fmi2GetReal of {} outputs after each", vrs.len()) } else { String::new() },
        if accumulate { ", communication points accumulated (t += step)" } else { ", communication points k·step" },
    );
    println!("  initialisation        {:.2} ms", init.as_secs_f64() * 1e3);
    println!("  stepping wall time    {run:.3} s   (target < 0.5 s per simulated hour: {})", if run / hours < 0.5 { "met" } else { "MISSED" });
    println!("  internal steps/s      {:.3e}   ({:.1} ns per internal step)", steps / run, run / steps * 1e9);
    println!("  real-time factor      {:.0}×", stop / run);
    println!(
        "  peak RSS              {:.1} MB (at start {:.1} MB)   (target < 50 MB: {})",
        rss as f64 / 1024.0,
        rss_start as f64 / 1024.0,
        if (rss as f64 / 1024.0) < 50.0 { "met" } else { "MISSED" }
    );
    println!("  comfort.seat.aw       {aw:.4} m/s²{}", if outputs { format!("  (checksum {checksum:.3e})") } else { String::new() });
}
