//! The process's peak resident set size, for the examples that print what a drive costs.

/// getrusage(RUSAGE_SELF).ru_maxrss: the whole process (binary and libc included), KiB on Linux; the same figure
/// as `/usr/bin/time -v`'s "Maximum resident set size".
pub fn peak_rss_kib() -> i64 {
    // SAFETY: rusage is plain data (all-zero is valid) and getrusage only writes the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    u.ru_maxrss
}

/// [`peak_rss_kib`] in MiB.
#[allow(dead_code)] // not every example prints MiB
pub fn peak_rss_mib() -> f64 {
    peak_rss_kib() as f64 / 1024.0
}
