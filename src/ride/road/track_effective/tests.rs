use crg::{BorderMode, Cursor};

use super::TrackProfile;
use crate::ride::road::test_tracks::belgian_block;
use crate::ride::road::track_envelope::track_envelope;
use crate::ride::tyre::envelope::interpolate;
use crate::ride::tyre::Vertex;
use crate::ride::VehicleParams;

/// [`TrackProfile::at`] with the piece found by a binary search over all breakpoints.
fn at_searched(f: &TrackProfile, u: f64) -> f64 {
    let u = match f.period {
        Some(p) => f.lo + crg::remainder(u - f.lo, p),
        None if u < f.lo => return f.outside[0],
        None if u > f.hi => return f.outside[1],
        None => u,
    };
    let real = &f.knots[..f.knots.len() - super::PAST];
    let k = real.partition_point(|k| k.u <= u).max(1) - 1;
    let knot = f.knots[k];
    knot.height + knot.slope * (u - knot.u)
}

/// w from its breakpoints alone, by linear interpolation: periodic, or flat beyond them.
fn w_reference(w: &[Vertex], period: Option<f64>, outside: [f64; 2], u: f64) -> f64 {
    let (lo, hi) = (w[0].0, w[w.len() - 1].0);
    match period {
        Some(p) => interpolate(w, lo + (u - lo).rem_euclid(p)),
        None if u < lo => outside[0],
        None if u > hi => outside[1],
        None => interpolate(w, u),
    }
}

/// q_eff from the axle's list is ½[w(X − l/2) + w(X + l/2)] from w's breakpoints to 1e-12 m, every 0.1 mm from
/// half a metre before the data (or its period) to half a metre past its end, in every border mode: across Repeat's
/// and Reflect's wrap-around, and onto Keep's and Zero's flat road outside, where it is that flat height exactly.
#[test]
fn the_axle_s_list_is_the_mean_of_the_two_cams_w_every_0_1_mm() {
    let vehicle = VehicleParams::default();
    let cams = vehicle.tandem_cam();
    for border in [BorderMode::Repeat, BorderMode::Reflect, BorderMode::Keep, BorderMode::Zero] {
        let w = track_envelope(&belgian_block(border), &cams.cam);
        let points: Vec<Vertex> = w.knots.iter().take_while(|k| k.u.is_finite()).map(|k| (k.u, k.height)).collect();
        let (lo, hi) = (points[0].0, points[points.len() - 1].0);
        for spacing in cams.spacing {
            let q = w.effective(spacing);
            let half = spacing / 2.0;
            let reference = |x: f64| {
                let w = |u| w_reference(&points, w.period, w.outside, u);
                0.5 * (w(x - half) + w(x + half))
            };
            let (mut worst, mut cursor) = (0.0_f64, Cursor::default());
            let (from, to) = match w.period {
                Some(_) => (lo - 0.5, hi + 0.5),
                None => (lo - half - 0.5, hi + half + 0.5),
            };
            let n = ((to - from) / 1e-4).round() as i64;
            for i in 0..=n {
                let x = from + i as f64 * 1e-4;
                let (got, want) = (q.at(x, &mut cursor), reference(x));
                worst = worst.max((got - want).abs());
                assert!((got - want).abs() <= 1e-12, "{border:?}, l_s = {spacing}, X = {x}: {got} vs {want}");
                if w.period.is_none() && (x < lo - half || x > hi + half) {
                    let flat = w.outside[usize::from(x > hi)];
                    assert_eq!(got, flat, "{border:?} at {x}: the flat road's height");
                }
            }
            println!(
                "{border:?}, l_s = {spacing} m: {} breakpoints, largest difference {worst:.1e} m",
                q.knots.len() - super::PAST
            );
        }
    }
}

/// The bucket read finds the piece a binary search finds, to the bit: along a long drive at a speed that varies
/// (steps of 0.1 to 40 mm), across the periods, after backward jumps (as after a restored state), and on a list
/// with repeated and clustered breakpoints (many in one bucket); and at every breakpoint and an ulp either side.
#[test]
fn the_bucket_read_gives_the_bits_of_a_binary_search() {
    let cams = VehicleParams::default().tandem_cam();
    let w = track_envelope(&belgian_block(BorderMode::Repeat), &cams.cam);
    let mut clustered: Vec<Vertex> = (0..400).map(|i| ((i as f64 * 0.01).powi(3), (i as f64 * 0.37).sin())).collect();
    clustered.insert(200, clustered[200]);
    let profiles = [
        w.effective(cams.spacing[0]),
        w.effective(cams.spacing[1]),
        TrackProfile::new(&clustered, None, [0.5, -0.5]),
        TrackProfile::new(&clustered, Some(clustered[clustered.len() - 1].0), [f64::NAN; 2]),
    ];
    for f in &profiles {
        let mut cursor = Cursor::default();
        let (mut x, mut n) = (-3.0, 0_u64);
        while x < 200.0 {
            let (near, searched) = (f.at(x, &mut cursor), at_searched(f, x));
            assert_eq!(near.to_bits(), searched.to_bits(), "x = {x}");
            n += 1;
            // The speed sweeps up and down; every 5000 reads a jump back by 7.3 m.
            let step = 1e-4 + 4e-2 * (0.5 + 0.5 * (n as f64 * 1e-3).sin());
            x += if n % 5000 == 0 { -7.3 } else { step };
        }
        for u in f.knots.iter().map(|k| k.u).filter(|u| u.is_finite()) {
            for u in [u.next_down(), u, u.next_up()] {
                assert_eq!(f.at(u, &mut cursor).to_bits(), at_searched(f, u).to_bits(), "at a breakpoint {u}");
            }
        }
    }
}
