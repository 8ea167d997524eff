//! A wheel's cursor only saves work: remainders and heights through it equal `f64::rem_euclid` and the plain
//! formula (floor, linear interpolation) bit for bit, along wheel-like walks, jumps, seams and stale cursors.
mod common;

use crg::{read_path, remainder_near, BorderMode, Cursor, Keep, Track};

fn xorshift(mut state: u64) -> impl FnMut() -> u64 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    }
}

fn unit(r: u64) -> f64 {
    (r >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn the_remainder_from_a_cursor_is_rem_euclid_bit_for_bit() {
    let mut next = xorshift(0x9e37_79b9_7f4a_7c15);
    // one cursor throughout: every walk starts from the last one's, often for another period
    let mut cursor = Cursor::default();
    let (mut cases, mut seams) = (0, 0);
    for _ in 0..20_000 {
        let length = match next() % 3 {
            0 => 10.0,
            1 => (1 + next() % 100_000) as f64 * 0.01,
            _ => 10f64.powf(unit(next()) * 6.0 - 2.0),
        };
        let mut x = match next() % 3 {
            0 => unit(next()) * length,
            1 => 10f64.powf(unit(next()) * 12.0 - 3.0),
            _ => -10f64.powf(unit(next()) * 4.0),
        };
        for _ in 0..100 {
            let check = |x: f64, cursor: &mut Cursor| {
                let (near, exact) = (remainder_near(x, length, cursor), x.rem_euclid(length));
                assert_eq!(near.to_bits(), exact.to_bits(), "x = {x:e}, period {length:e}: {near:e} vs {exact:e}");
            };
            check(x, &mut cursor);
            cases += 1;
            x = match next() % 50 {
                // a seam: the (positive) multiple of the period nearest x, and its neighbours a few ulps away
                0 => {
                    let m = (x / length).round().max(1.0) * length;
                    seams += 1;
                    f64::from_bits(m.to_bits().wrapping_add(next() % 7).wrapping_sub(3))
                }
                // a jump, back or far ahead
                1 => x + (unit(next()) - 0.5) * 100.0 * length,
                // a wheel's step: up to 5 % of the period ahead
                _ => x + unit(next()) * 0.05 * length,
            };
        }
    }
    assert!(cases == 2_000_000 && seams > 30_000, "{cases} cases, {seams} seams");
}

/// z(u) by the plain formula: the border by `rem_euclid`, the row by `floor`.
fn plain_height(t: &Track, u: f64, border: BorderMode) -> f64 {
    let (u0, u1) = t.u_range();
    let length = u1 - u0;
    let u = if u >= u0 && u <= u1 {
        u
    } else {
        match border {
            BorderMode::Zero => return 0.0,
            BorderMode::Keep => u.clamp(u0, u1),
            _ if !u.is_finite() => u.clamp(u0, u1),
            BorderMode::Repeat => u0 + (u - u0).rem_euclid(length),
            BorderMode::Reflect => {
                let x = (u - u0).rem_euclid(2.0 * length);
                u0 + if x > length { 2.0 * length - x } else { x }
            }
        }
    };
    let z = t.heights();
    let s = ((u - u0) / t.increment()).max(0.0);
    let k = (s.floor() as usize).min(z.len() - 2);
    let f = s - k as f64;
    z[k] + f * (z[k + 1] - z[k])
}

#[test]
fn heights_near_a_cursor_are_the_plain_formula_bit_for_bit() {
    let t = read_path(&common::belgian_block(), Keep::Track(0.0)).unwrap().track(0.0).unwrap();
    let wheelbase = 2.6;
    let mut next = xorshift(0x2545_f491_4f6c_dd1d);
    for border in [BorderMode::Repeat, BorderMode::Reflect, BorderMode::Keep, BorderMode::Zero] {
        let same = |u: f64, cursor: &mut Cursor| {
            let want = plain_height(&t, u, border).to_bits();
            assert_eq!(t.height_near(u, border, cursor).to_bits(), want, "{border:?} at u = {u}");
            assert_eq!(t.height(u, border).to_bits(), want, "{border:?} at u = {u}");
        };
        // two wheels from the data's start at 60 km/h and 1 ms for 2 km (200 repetitions of the 10 m block), the
        // rear one starting a wheelbase before the data
        let mut cursors = [Cursor::default(); 2];
        let dx = 60.0 / 3.6 * 0.001;
        for k in 0..120_000 {
            let front = 730.0 + k as f64 * dx;
            same(front, &mut cursors[0]);
            same(front - wheelbase, &mut cursors[1]);
        }
        // anywhere, in any order, through one cursor: negative, far, on the seams, not finite
        let mut cursor = Cursor::default();
        for _ in 0..20_000 {
            let u = match next() % 4 {
                0 => 730.0 + (next() % 2001) as f64 * 5.0,
                1 => 730.0 + (unit(next()) - 0.5) * 1e7,
                _ => 730.0 + (unit(next()) - 0.3) * 100.0,
            };
            same(u, &mut cursor);
        }
        for u in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 730.0, 740.0, 750.0, 720.0, 1e300, -1e300] {
            same(u, &mut cursor);
        }
    }
}
