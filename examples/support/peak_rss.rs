//! The program's peak resident set size, for the examples that print what a drive costs.

/// The peak resident set size of this program (binary and libc included), KiB: `VmHWM` in /proc/self/status, which
/// starts afresh at exec. getrusage's `ru_maxrss`, the fallback where there is no /proc, keeps the peak of the
/// process that exec'd it: under `cargo run`, cargo's own (about 57 MB here).
pub fn peak_rss_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let hwm = status.lines().find_map(|l| l.strip_prefix("VmHWM:")?.trim().strip_suffix("kB")?.trim().parse().ok());
    hwm.unwrap_or_else(|| {
        // SAFETY: rusage is plain data (all-zero is valid) and getrusage only writes the struct it is given.
        let mut u: libc::rusage = unsafe { std::mem::zeroed() };
        unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
        u.ru_maxrss
    })
}

/// [`peak_rss_kib`] in MiB.
#[allow(dead_code)] // not every example prints MiB
pub fn peak_rss_mib() -> f64 {
    peak_rss_kib() as f64 / 1024.0
}
