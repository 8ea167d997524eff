//! Prints a CRG file's header figures and a wheel track's height statistics: `cargo run -p crg --example crg_dump -- FILE [V]`.
fn main() {
    let mut args = std::env::args().skip(1);
    let path = std::path::PathBuf::from(args.next().expect("usage: crg_dump FILE [V]"));
    let v: f64 = args.next().map(|s| s.parse().expect("V in m")).unwrap_or(0.0);
    let s = match crg::read_path(&path, crg::Keep::Track(v)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let h = &s.header;
    let (u0, u1) = s.u_range();
    println!("format {} | u {u0} … {u1} m at {} m, {} cross sections", h.format.code(), h.increment, s.rows());
    println!(
        "{} long sections, v {} … {} m; kept {:?}",
        h.section_v.len(),
        h.section_v[0],
        h.section_v[h.section_v.len() - 1],
        s.kept_v()
    );
    let t = s.track(v).expect("v inside");
    let z = t.heights();
    let n = z.len() as f64;
    let mean = z.iter().sum::<f64>() / n;
    let rms = (z.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
    let (lo, hi) = z.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let imax = z.iter().position(|&x| x == hi).unwrap_or(0);
    println!(
        "track v = {v} m: min {lo:.6} m, max {hi:.6} m (row {imax}), mean {mean:.6} m, rms about the mean {rms:.6} m"
    );
}
