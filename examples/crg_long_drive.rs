//! Memory benchmark of the OpenCRG road: a generated pavé of KM km × 3.4 m at 1 cm (KRBI, float32; 10 km
//! is 1.36 GB) is written cross section by cross section into a temporary directory, then driven
//! (`road.generator = OpenCRG`, track v = 0, 60 km/h, 1 ms internal step) through `Simulation`; it prints the peak
//! RSS and the wall time per internal step, and deletes the file. Opt-in: it writes KM × 136 MB.
//!
//!   cargo run --release --example crg_long_drive [-- OPTIONS]
//!     --km KM        length of the road, km (default 10)
//!     --quick        the quick profile: 0.2 km (27 MB, a few seconds)
//!     --dir DIR      where the file goes (default the system's temporary directory)
//!     --linear       tyre contact and stops off (the linear model)
//!     --point-contact  tire.enveloping = PointContact instead of the default enveloping tyre (TandemCam)
//!
//! The pavé: stones of 16 cm (along u) × 12 cm, every other row shifted by half a stone, each stone's height drawn
//! uniformly in ±8 mm from a seeded hash of its indices (deterministic), joints 1 cm wide 5 mm deep. Peak RSS is
//! the program's peak resident set size (VmHWM), binary included; the target (printed, not asserted) is < 150 MB
//! for 10 km: the reader keeps only the two long sections around the track, the road only the track's heights.
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use vehicle_ride::fmu::{DEFAULT_INTERNAL_STEP, DEFAULT_SPEED};
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{Generator, RoadParams, Simulation, VehicleParams};

#[path = "support/peak_rss.rs"]
mod peak_rss;
use peak_rss::peak_rss_mib;

/// Long sections from v = −1.7 m to 1.7 m at 1 cm.
const SECTIONS: usize = 341;
/// Grid step in u and v, cm.
const STEP_CM: f64 = 1.0;
const SEED: u64 = 24;

/// splitmix64: a well-mixed 64-bit hash, so neighbouring stones get unrelated heights.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The pavé's height at grid row `row` (u = row cm) and long section `col` (v = col cm − 1.7 m), m.
fn pave_height(row: usize, col: usize) -> f32 {
    let (length, width, joint) = (16, 12, 1);
    let i = row / length;
    let shifted = col + if i % 2 == 1 { width / 2 } else { 0 };
    let j = shifted / width;
    let stone = mix(SEED ^ mix((i as u64) << 32 | j as u64));
    let top = ((stone >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * 0.008;
    let in_joint = row % length < joint || shifted % width < joint;
    (if in_joint { top - 0.005 } else { top }) as f32
}

/// Writes the pavé with `rows` cross sections as KRBI, one cross section at a time (memory: one record).
fn write_pave(path: &Path, rows: usize) -> std::io::Result<()> {
    let mut w = BufWriter::with_capacity(1 << 20, File::create(path)?);
    writeln!(w, "$CT\ngenerated pave for the memory benchmark (examples/crg_long_drive.rs)\n$ROAD_CRG")?;
    writeln!(w, "reference_line_start_u = 0.0")?;
    writeln!(w, "reference_line_end_u = {:?}", (rows - 1) as f64 * STEP_CM / 100.0)?;
    writeln!(w, "reference_line_increment = {:?}", STEP_CM / 100.0)?;
    writeln!(w, "$\n$KD_DEFINITION\n#:KRBI")?;
    writeln!(w, "U:reference line u,m,0.0,{:?}", STEP_CM / 100.0)?;
    for col in 0..SECTIONS {
        writeln!(w, "D:long section at v = {:?},m", (col as f64 - 170.0) / 100.0)?;
    }
    writeln!(w, "$\n{}", "$".repeat(80))?;
    // KRBI: big-endian float32, 20 to an 80-byte record, records filled across cross sections.
    let mut record = Vec::with_capacity(80);
    for row in 0..rows {
        for col in 0..SECTIONS {
            record.extend_from_slice(&pave_height(row, col).to_be_bytes());
            if record.len() == 80 {
                w.write_all(&record)?;
                record.clear();
            }
        }
    }
    if !record.is_empty() {
        while record.len() < 80 {
            record.extend_from_slice(&f32::NAN.to_be_bytes());
        }
        w.write_all(&record)?;
    }
    w.flush()
}

/// Removes the generated file when dropped, also after a panic.
struct Remove(PathBuf);

impl Drop for Remove {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn main() {
    let mut km: f64 = 10.0;
    let mut dir = std::env::temp_dir();
    let mut linear = false;
    let mut point_contact = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--km" => km = args.next().and_then(|v| v.parse().ok()).expect("--km KM"),
            "--quick" => km = 0.2,
            "--dir" => dir = args.next().expect("--dir DIR").into(),
            "--linear" => linear = true,
            "--point-contact" => point_contact = true,
            "-h" | "--help" => {
                println!("usage: crg_long_drive [--km KM | --quick] [--dir DIR] [--linear] [--point-contact]");
                return;
            }
            other => panic!("unknown argument {other} (see --help)"),
        }
    }
    assert!(km > 0.0 && km <= 100.0, "--km must lie in (0, 100]");
    let rows = (km * 1e5 / STEP_CM).round() as usize + 1;
    let path = dir.join(format!("vehicle_ride_pave_{}_{km}km.crg", std::process::id()));
    let _remove = Remove(path.clone());

    let t = Instant::now();
    write_pave(&path, rows).expect("writing the generated pavé");
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!(
        "crg_long_drive: {km} km × 3.4 m at 1 cm pavé ({rows} cross sections × {SECTIONS} long sections, KRBI), \
         {:.1} MB written in {:.2} s to {}",
        bytes as f64 / 1e6,
        t.elapsed().as_secs_f64(),
        path.display()
    );
    println!("  peak RSS after writing   {:.1} MB", peak_rss_mib());

    let mut vehicle = VehicleParams::default();
    vehicle.limits.unilateral_contact = !linear;
    vehicle.limits.stops = !linear;
    if point_contact {
        vehicle.tire.enveloping = Enveloping::PointContact;
    }
    let mut road = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    road.crg.file = path.display().to_string();
    let t = Instant::now();
    road.crg.load(&path).expect("reading the generated pavé");
    let read = t.elapsed().as_secs_f64();
    drop(_remove); // the track is in memory: the file is no longer needed
    println!("  read (track v = 0)       {read:.2} s, peak RSS {:.1} MB", peak_rss_mib());

    let h = DEFAULT_INTERNAL_STEP;
    let speed = DEFAULT_SPEED;
    let mut sim = Simulation::new(&vehicle, &road, h, 0.0, speed, 0.0).expect("the OpenCRG run starts");
    // the front wheel from the first to the last cross section
    let stop = km * 1e3 / speed;
    let comm = 0.01;
    let n_comm = (stop / comm).floor() as u64;
    let t = Instant::now();
    for k in 1..=n_comm {
        sim.advance_to(k as f64 * comm);
    }
    let run = t.elapsed().as_secs_f64();
    let steps = (n_comm as f64 * comm / h).round();
    let rss = peak_rss_mib();
    println!(
        "  drive                    {:.1} s simulated at {:.0} km/h ({}, {:?}), {steps} internal steps of {h} s in \
         {run:.3} s: \
         {:.1} ns per internal step",
        n_comm as f64 * comm,
        speed * 3.6,
        if linear { "contact and stops off" } else { "contact and stops on" },
        vehicle.tire.enveloping,
        run / steps * 1e9
    );
    println!(
        "  peak RSS                 {rss:.1} MB (target < 150 MB for 10 km: {}); file deleted",
        if rss < 150.0 { "met" } else { "MISSED" }
    );
    println!("  distance {:.3} km", sim.distance() / 1e3);
}
