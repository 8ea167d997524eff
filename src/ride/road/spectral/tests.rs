//! The spectral road's lookups, generation and shared segments checked against independent computations: the
//! per-segment formula before the tables, the blend of freshly generated raw segments, fresh generation.

use std::collections::HashMap;

use rustfft::num_complex::Complex;
use rustfft::FftPlannerScalar;

use std::sync::Mutex;

use super::super::params::{Generator, RoadClass, RoadParams, N0};
use super::super::rng::{stream_rng, uniform};
use super::super::segment_store::{set_shared_segment_limit, shared_segments, DEFAULT_LIMIT_MIB};
use super::{Band, Spectral, Wheel, CACHE_HALVES, PENDING_HALVES};

const WHEELBASE: f64 = 2.6;

/// The tests that fill or bound the process's shared segment store, one at a time.
static STORE_TESTS: Mutex<()> = Mutex::new(());

/// Segment `j` as the generator computed it before the window and the amplitudes were tables (the window
/// `sin` and the line amplitudes per sample and line of every segment).
fn reference_segment(b: &Band, j: i64) -> Vec<f64> {
    let n = b.n;
    let len = n as f64 * b.dx;
    let dn = 1.0 / len;
    let stream = (b.index << 56) | (j as u64 & ((1u64 << 56) - 1));
    let mut rng = stream_rng(b.seed, Generator::Spectral, stream);
    let mut buf = vec![Complex::new(0.0, 0.0); n];
    for (k, c) in buf.iter_mut().enumerate().take(b.k_hi + 1).skip(b.k_lo) {
        let nk = k as f64 * dn;
        let gd = b.roughness * (nk / N0).powf(-b.waviness);
        let a = (2.0 * gd * dn).sqrt();
        let (s, co) = (std::f64::consts::TAU * uniform(&mut rng)).sin_cos();
        *c = Complex::new(a * co, a * s);
    }
    FftPlannerScalar::new().plan_fft_inverse(n).process(&mut buf);
    let w = std::f64::consts::PI / n as f64;
    buf.iter().enumerate().map(|(t, c)| c.re * (w * t as f64).sin()).collect()
}

/// The road as it was computed before the blended halves: every grid value `seg_j[t] + seg_{j−1}[t + H]`
/// from freshly generated raw segments ([`reference_segment`]), `floor`, the Catmull-Rom cubic in one
/// expression, the sum over sub-bands.
struct Reference {
    bands: Vec<Band>,
    segments: HashMap<(usize, i64), Vec<f64>>,
}

impl Reference {
    fn new(p: &RoadParams) -> Reference {
        Reference { bands: Spectral::new(p).bands, segments: HashMap::new() }
    }

    fn segment(&mut self, b: usize, j: i64) -> &[f64] {
        let band = &self.bands[b];
        self.segments.entry((b, j)).or_insert_with(|| reference_segment(band, j))
    }

    fn grid(&mut self, b: usize, i: i64) -> f64 {
        let h = (self.bands[b].n / 2) as i64;
        let j = i.div_euclid(h);
        let t = (i - j * h) as usize;
        let va = self.segment(b, j)[t];
        va + self.segment(b, j - 1)[t + h as usize]
    }

    fn band_profile(&mut self, b: usize, x: f64) -> f64 {
        let f = x / self.bands[b].dx;
        let fl = f.floor();
        let t = f - fl;
        let i = fl as i64;
        let [p0, p1, p2, p3] = [self.grid(b, i - 1), self.grid(b, i), self.grid(b, i + 1), self.grid(b, i + 2)];
        0.5 * (2.0 * p1
            + t * ((p2 - p0) + t * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + t * (3.0 * (p1 - p2) + p3 - p0))))
    }

    fn profile(&mut self, x: f64) -> f64 {
        (0..self.bands.len()).map(|b| self.band_profile(b, x)).sum()
    }
}

fn cases() -> Vec<(&'static str, RoadParams)> {
    let p = RoadParams::default();
    vec![
        ("default", p.clone()),
        ("short segments", RoadParams { min_frequency: 0.5, ..p.clone() }),
        ("sub-bands", RoadParams { min_frequency: 0.002, max_frequency: 10.0, seed: 7, ..p.clone() }),
        // Half-segments of 0.5 m, shorter than the wheelbase: the wheels never share one.
        ("halves under the wheelbase", RoadParams { min_frequency: 20.0, max_frequency: 25.0, seed: 3, ..p }),
    ]
}

/// Half-segment length of the longest sub-band, m.
fn longest_half(s: &Spectral) -> f64 {
    s.bands.iter().map(|b| (b.n / 2) as f64 * b.dx).fold(0.0, f64::max)
}

#[test]
fn segments_from_the_tables_equal_the_per_segment_computation() {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (name, p) in cases() {
        let mut s = Spectral::new(&p);
        for b in &mut s.bands {
            for j in [-3, -1, 0, 1, 7] {
                let reference = reference_segment(b, j);
                assert_eq!(bits(&b.generate(j)), bits(&reference), "{name}: band {} seg {j}", b.index);
                assert_eq!(bits(&b.segment(j)), bits(&reference), "{name}: band {} seg {j}, shared", b.index);
            }
        }
    }
}

/// The lookups (`profile_at` for each wheel, the front at `x` and the rear a wheelbase behind, and the fresh
/// `profile`) equal [`Reference`] bit for bit, over drives that cross several half-segment boundaries of every
/// sub-band from negative x: forward at a speed that varies, crawls and stops; backward; jumps back and
/// forth; and sweeps of a few grid cells around every boundary. Forward, each segment is fetched once
/// (once per wheel where the halves are shorter than the wheelbase), and the cache stays within its bound.
#[test]
fn lookups_equal_the_blend_of_fresh_raw_segments() {
    // Its sub-bands would fill the shared store with hundreds of segments.
    let _alone = STORE_TESTS.lock().unwrap_or_else(|e| e.into_inner());
    for (name, p) in cases() {
        let mut road = Spectral::new(&p);
        let mut fresh = Spectral::new(&p);
        let mut reference = Reference::new(&p);
        let half = longest_half(&road);
        let (x0, x1) = (-1.2 * half, 3.3 * half);
        let mut check = |road: &mut Spectral, fresh: &mut Spectral, x: f64, what: &str| {
            let [front, rear] = road.heights(x, x - WHEELBASE);
            let (rf, rr) = (reference.profile(x), reference.profile(x - WHEELBASE));
            assert_eq!(front.to_bits(), rf.to_bits(), "{name}: {what}: front at {x}");
            assert_eq!(rear.to_bits(), rr.to_bits(), "{name}: {what}: rear at {}", x - WHEELBASE);
            assert_eq!(road.profile_at(x, Wheel::Front).to_bits(), rf.to_bits(), "{name}: {what}: again at {x}");
            assert_eq!(fresh.profile(x).to_bits(), rf.to_bits(), "{name}: {what}: fresh at {x}");
        };
        // Forward: 300 000 steps (60 000 in debug builds), 0.1 … 1.9 × the mean step, stopped for 500 steps
        // every 40 000.
        let steps = if cfg!(debug_assertions) { 60_000 } else { 300_000 };
        let mean = (x1 - x0) / steps as f64;
        let (mut x, mut i) = (x0, 0);
        while x < x1 {
            check(&mut road, &mut fresh, x, "forward");
            if i % 40_000 >= 500 {
                x += mean * (1.0 + 0.9 * (i as f64 * 3e-4).sin());
            }
            i += 1;
        }
        let bound = |s: &Spectral| {
            s.bands.iter().map(|b| (CACHE_HALVES + PENDING_HALVES) * b.n / 2 + b.n + b.n / 10).sum::<usize>()
        };
        assert!(road.cached_samples() <= bound(&road), "{name}: {} cached", road.cached_samples());
        // Each segment the wheels' stencils need is fetched once; once per wheel where the wheels are in
        // different halves (a half one wheel blended, evicted before the other wheel comes, is blended anew).
        let generated_once = |s: &Spectral, (a, b): (f64, f64), what: &str| {
            for band in &s.bands {
                let h = (band.n / 2) as i64;
                let grid = |x: f64| (x / band.dx).floor() as i64;
                // Halves j_lo … j_hi of the stencils of a wheel driving over [a, b], of segments j − 1 and j.
                let segments = |a: f64, b: f64| ((grid(a) - 1).div_euclid(h) - 1)..=(grid(b) + 2).div_euclid(h);
                let (front, rear) = (segments(a, b), segments(a - WHEELBASE, b - WHEELBASE));
                let per_wheel = front.clone().count() + rear.clone().count();
                let mut both: Vec<i64> = front.chain(rear).collect();
                both.sort();
                both.dedup();
                let n = band.cache.fetched as usize;
                eprintln!("{name}: {what}: band {}: {n} segments fetched, {} needed", band.index, both.len());
                if h as f64 * band.dx > 2.0 * WHEELBASE {
                    assert_eq!(n, both.len(), "{name}: {what}: band {}", band.index);
                } else {
                    assert!(n >= both.len() && n <= per_wheel, "{name}: {what}: band {}", band.index);
                }
            }
        };
        generated_once(&road, (x0, x1), "forward");
        // Backward over the first boundaries, on a new road.
        let mut back = Spectral::new(&p);
        let mut x = 1.1 * half;
        while x > -0.6 * half {
            check(&mut back, &mut fresh, x, "backward");
            x -= 0.37 * mean;
        }
        generated_once(&back, (x, 1.1 * half), "backward");
        assert!(back.cached_samples() <= bound(&back), "{name}: {} cached", back.cached_samples());
        let mut u = 0x9e3779b97f4a7c15u64;
        for _ in 0..500 {
            u ^= u << 13;
            u ^= u >> 7;
            u ^= u << 17;
            let x = x0 + (x1 - x0) * ((u >> 11) as f64 / (1u64 << 53) as f64);
            check(&mut road, &mut fresh, x, "jump");
        }
        // Around every boundary of every sub-band, forward then backward, by a quarter cell.
        for b in 0..road.bands.len() {
            let (dx, h) = (road.bands[b].dx, (road.bands[b].n / 2) as i64);
            for j in (x0 / (h as f64 * dx)).ceil() as i64..=(x1 / (h as f64 * dx)) as i64 {
                let sweep: Vec<f64> = (-24..24).map(|q| (j * h) as f64 * dx + q as f64 * 0.25 * dx).collect();
                for &x in sweep.iter().chain(sweep.iter().rev()) {
                    check(&mut road, &mut fresh, x, "boundary");
                    check(&mut road, &mut fresh, x + WHEELBASE, "boundary, rear");
                }
            }
        }
        assert!(road.cached_samples() <= bound(&road), "{name}: {} cached", road.cached_samples());
    }
}

/// Roads that differ in one thing each that their segments depend on (seed, class, waviness, band, grid).
fn shared_cases() -> Vec<(&'static str, RoadParams)> {
    let p = RoadParams::default();
    let mut all = cases();
    all.push(("other seed", RoadParams { seed: 2, ..p.clone() }));
    all.push(("class E", RoadParams { class: RoadClass::E, ..p.clone() }));
    all.push(("waviness 2.5", RoadParams { waviness: 2.5, ..p.clone() }));
    all.push(("same grid, other lowest line", RoadParams { min_frequency: 0.012, ..p }));
    all
}

/// Steps of one drive: both wheels over 2.5 of the shortest half-segments of the road, from behind x = 0.
const SHARED_STEPS: usize = 1500;

fn drive_length(s: &Spectral) -> f64 {
    2.5 * s.bands.iter().map(|b| (b.n / 2) as f64 * b.dx).fold(f64::INFINITY, f64::min)
}

/// Step `k` of the drive on `road` compared with `reference` bit for bit.
fn check_step(road: &mut Spectral, reference: &mut Reference, k: usize, what: &str) {
    let x = -WHEELBASE + drive_length(road) * k as f64 / SHARED_STEPS as f64;
    let [front, rear] = road.heights(x, x - WHEELBASE);
    assert_eq!(front.to_bits(), reference.profile(x).to_bits(), "{what}: front at {x}");
    assert_eq!(rear.to_bits(), reference.profile(x - WHEELBASE).to_bits(), "{what}: rear at {x}");
}

fn generated(s: &Spectral) -> u64 {
    s.bands.iter().map(|b| b.cache.generated).sum()
}

/// Threads each drive every road at once, one step on each in turn (interleaved instances on different roads);
/// every height equals [`Reference`] (its own generator, no store). Returns the segments the instances generated.
fn drive_interleaved(threads: usize, what: &str) -> u64 {
    std::thread::scope(|scope| {
        let drives: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    let mut roads: Vec<_> = shared_cases()
                        .into_iter()
                        .map(|(name, p)| (name, Spectral::new(&p), Reference::new(&p)))
                        .collect();
                    let n = roads.len();
                    roads.rotate_left(t % n);
                    for k in 0..=SHARED_STEPS {
                        for (name, road, reference) in &mut roads {
                            check_step(road, reference, k, &format!("{what}, thread {t}, {name}"));
                        }
                    }
                    roads.iter().map(|(_, road, _)| generated(road)).sum::<u64>()
                })
            })
            .collect();
        drives.into_iter().map(|d| d.join().expect("a drive failed")).sum()
    })
}

/// The process's segment store: instances on one road generate its segments once, a restored (deserialized)
/// instance finds them, and every height, in threads, interleaved, with room for all or for two segments (so
/// that the store evicts all the time), is the reference generator's, bit for bit.
#[test]
fn shared_segments_give_the_bits_of_fresh_generation() {
    let _alone = STORE_TESTS.lock().unwrap_or_else(|e| e.into_inner());
    // Room for everything, so that no other test's roads evict these while the counts are checked.
    set_shared_segment_limit(1 << 30);
    let first = drive_interleaved(1, "first");
    assert!(first > 0, "the first instances generate their segments");
    assert_eq!(drive_interleaved(3, "repeated"), 0, "repeated instances generate nothing");

    let p = RoadParams::default();
    let (mut road, mut reference) = (Spectral::new(&p), Reference::new(&p));
    for k in 0..SHARED_STEPS / 2 {
        check_step(&mut road, &mut reference, k, "before the round trip");
    }
    let bytes = postcard::to_allocvec(&road).expect("serializes");
    let mut restored: Spectral = postcard::from_bytes(&bytes).expect("deserializes");
    assert_eq!(restored.cached_samples(), 0, "the state holds no segment");
    for k in SHARED_STEPS / 2..=SHARED_STEPS {
        check_step(&mut restored, &mut reference, k, "restored");
    }
    assert_eq!(generated(&restored), 0, "the restored instance found its segments");

    let default_segment = 65536 * 8 + 96;
    set_shared_segment_limit(2 * default_segment);
    let evicting = drive_interleaved(2, "evicting");
    assert!(evicting > first, "with room for two segments, instances generate again: {evicting}");
    let stats = shared_segments();
    assert!(stats.bytes <= 2 * default_segment, "{stats:?}");
    set_shared_segment_limit(DEFAULT_LIMIT_MIB << 20);
}
