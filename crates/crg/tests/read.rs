//! The reader against values that could be false: the standard's text examples as printed, a grid written in
//! all four representations and read back bit for bit, bilinear heights computed by hand, the Belgian block's
//! header figures and an independent reader (the `opencrg` crate) on its grid.
mod common;

use crg::{read, read_path, write_crg, BorderMode, Format, Grid, Keep};

fn f32v(x: f64) -> f64 {
    x as f32 as f64
}

#[test]
fn every_text_example_reads() {
    let files = common::text_examples();
    assert_eq!(files.len(), 13);
    for f in files {
        let s = read_path(&f, Keep::All).unwrap_or_else(|e| panic!("{e}"));
        // 22 m at 1 m, or the arc's and circle's other lengths
        assert!(s.rows() >= 23, "{}", f.display());
        assert_eq!(s.kept_v().len(), 7, "{}", f.display());
    }
}

#[test]
fn straight_example_rows_and_nan_filling() {
    let s = read_path(&common::text_example("handmade_straight.crg"), Keep::All).unwrap();
    assert_eq!(s.kept_v(), &[-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5]);
    assert_eq!(s.u_range(), (0.0, 22.0));
    // row 2 as printed: 0 0 0 0.0111111 0 0 0
    let row1: Vec<f64> = (0..7).map(|k| s.grid(1, k)).collect();
    assert_eq!(row1, [0.0, 0.0, 0.0, f32v(0.0111111), 0.0, 0.0, 0.0]);
    // row 8: *missing* 0.0111111 0.0111111 0 0.0111111 0.0222222 *missing*: each NaN takes its nearest neighbour
    assert_eq!(s.grid(7, 0), f32v(0.0111111));
    assert_eq!(s.grid(7, 6), f32v(0.0222222));
    // row 16: 0.0111111 0.0111111 0.0111111 0 -0.0111111 -0.0222222 -0.0333333
    assert_eq!(s.grid(15, 6), f32v(-0.0333333));
    // the minimalist file says the same with only a v increment (centred) and no end u
    let m = read_path(&common::text_example("handmade_straight_minimalist.crg"), Keep::All).unwrap();
    assert_eq!(m.kept_v(), s.kept_v());
    for row in 0..23 {
        for k in 0..7 {
            assert_eq!(m.grid(row, k).to_bits(), s.grid(row, k).to_bits(), "row {row} section {k}");
        }
    }
}

#[test]
fn double_example_is_the_straight_one_in_float64() {
    let s = read_path(&common::text_example("handmade_straight.crg"), Keep::All).unwrap();
    let d = read_path(&common::text_example("handmade_straight_double.crg"), Keep::All).unwrap();
    assert_eq!(d.header.format, Format::Ldfi);
    assert_eq!(d.grid(1, 3), 0.0111111);
    for row in 0..23 {
        for k in 0..7 {
            // float32 rounding of a 7-digit number: half an ulp of 0.03 is 1.9e-9
            assert!((d.grid(row, k) - s.grid(row, k)).abs() < 2e-9, "row {row} section {k}");
        }
    }
}

#[test]
fn sloped_example_integrates_the_slope() {
    let s = read_path(&common::text_example("handmade_sloped.crg"), Keep::All).unwrap();
    // slope channel "unused", 0, 0.011, 0.022, ...: each value is the slope of the 1 m segment ending there; the
    // default reference point (u = 0, v = 0, grid 0) adds nothing
    let z_ref1 = 0.0;
    let z_ref2 = f32v(0.011);
    assert_eq!(s.height(0.0, 0.0, BorderMode::Keep), Some(0.0));
    let grid_1_0 = s.grid(1, 3);
    assert_eq!(grid_1_0, f32v(0.0111111));
    let h = s.height(1.0, 0.0, BorderMode::Keep).unwrap();
    assert!((h - (grid_1_0 + z_ref1)).abs() < 1e-15, "{h}");
    let h = s.height(2.0, 0.0, BorderMode::Keep).unwrap();
    assert!((h - (s.grid(2, 3) + z_ref2)).abs() < 1e-15, "{h}");
}

#[test]
fn banked_example_adds_banking_times_v() {
    let s = read_path(&common::text_example("handmade_banked.crg"), Keep::All).unwrap();
    // row 3 banking 0.011; at v = 1.5 (section 6) the height gains 1.5 · 0.011
    let h = s.height(2.0, 1.5, BorderMode::Keep).unwrap();
    assert!((h - (s.grid(2, 6) + 1.5 * f32v(0.011))).abs() < 1e-15, "{h}");
    let h = s.height(2.0, -1.0, BorderMode::Keep).unwrap();
    assert!((h - (s.grid(2, 2) - 1.0 * f32v(0.011))).abs() < 1e-15, "{h}");
}

/// 13 rows × 5 long sections of multiples of 1/64 (exact in float32 and in ten characters), one NaN.
fn test_grid() -> Grid {
    let z = (0..13)
        .map(|r| {
            (0..5)
                .map(|c| if r == 4 && c == 0 { f64::NAN } else { ((r * 7 + c * 3) % 23) as f64 / 64.0 - 0.15625 })
                .collect()
        })
        .collect();
    Grid { start_u: 100.0, increment: 0.25, section_v: vec![-1.0, -0.5, 0.0, 0.75, 1.0], z, slope: None, banking: None }
}

#[test]
fn one_grid_in_all_four_representations_reads_back_bit_for_bit() {
    let g = test_grid();
    for format in [Format::Lrfi, Format::Ldfi, Format::Krbi, Format::Kdbi] {
        let mut bytes = Vec::new();
        write_crg(&mut bytes, &g, format).unwrap();
        if !format.is_text() {
            // 65 numbers: 4 records of 20 float32 / 7 of 10 float64, after the header
            let header_len = bytes.windows(81).position(|w| w[..80].iter().all(|&b| b == b'$')).unwrap() + 81;
            assert_eq!(bytes.len() - header_len, if format == Format::Krbi { 4 * 80 } else { 7 * 80 });
        }
        let s = read(&mut &bytes[..], "test grid", Keep::All).unwrap_or_else(|e| panic!("{}: {e}", format.code()));
        assert_eq!(s.rows(), 13);
        assert_eq!(s.kept_v(), &g.section_v[..]);
        assert_eq!(s.u_range(), (100.0, 103.0));
        for (r, row) in g.z.iter().enumerate() {
            for (c, &z) in row.iter().enumerate() {
                // the NaN takes its neighbour in the same cross section
                let want = if z.is_nan() { row[1] } else { z };
                assert_eq!(s.grid(r, c).to_bits(), want.to_bits(), "{} row {r} section {c}", format.code());
            }
        }
    }
}

#[test]
fn bilinear_points_by_hand() {
    let g = Grid {
        start_u: 0.0,
        increment: 2.0,
        section_v: vec![-1.0, 1.0],
        z: vec![vec![0.0, 0.5], vec![1.0, 3.0]],
        slope: None,
        banking: None,
    };
    let mut bytes = Vec::new();
    write_crg(&mut bytes, &g, Format::Kdbi).unwrap();
    let s = read(&mut &bytes[..], "hand", Keep::Track(0.0)).unwrap();
    // the default reference point (u = 0, v = 0: grid 0.25) moves every height down by 0.25
    let z = |u, v| s.height(u, v, BorderMode::Keep).unwrap() + 0.25;
    // centre: mean of the four corners = 1.125
    assert_eq!(z(1.0, 0.0), 1.125);
    // u = 0.5 (a quarter), v = 0.5 (three quarters to the left): right edge 0.25, left edge 0.5 + 0.25·2.5 = 1.125
    // → 0.25 + 0.75·(1.125 − 0.25) = 0.90625
    assert_eq!(z(0.5, 0.5), 0.90625);
    assert_eq!(z(2.0, -1.0), 1.0);
    let t = s.track(0.5).unwrap();
    assert_eq!(t.height(0.5, BorderMode::Keep) + 0.25, 0.90625);
    // beyond the data
    assert_eq!(t.height(-1.0, BorderMode::Keep), t.height(0.0, BorderMode::Keep));
    assert_eq!(t.height(5.0, BorderMode::Zero), 0.0);
    assert_eq!(t.height(2.5, BorderMode::Repeat), t.height(0.5, BorderMode::Repeat));
    assert_eq!(t.height(2.5, BorderMode::Reflect), t.height(1.5, BorderMode::Reflect));
    assert_eq!(t.height(-0.5, BorderMode::Reflect), t.height(0.5, BorderMode::Reflect));
    assert_eq!(t.height(-0.5, BorderMode::Repeat), t.height(1.5, BorderMode::Repeat));
}

#[test]
fn belgian_block_header_figures() {
    let s = read_path(&common::belgian_block(), Keep::Track(0.0)).unwrap();
    let h = &s.header;
    assert_eq!(h.format, Format::Krbi);
    assert_eq!(s.rows(), 1001);
    assert_eq!(s.u_range(), (730.0, 740.0));
    assert_eq!(h.increment, 0.01);
    assert_eq!(h.section_v.len(), 341);
    assert!((h.section_v[0] + 1.7).abs() < 1e-12 && (h.section_v[340] - 1.7).abs() < 1e-12);
    assert!(h.comment.contains("DaimlerChrysler"));
    // only the two long sections around v = 0 are kept
    assert_eq!(s.kept_v().len(), 2);
    assert_eq!(s.kept_values(), 2 * 1001);
    // the raw data lies about 2.13 m up; the standard's default reference point puts z(730 m, 0) at 0
    assert_eq!(s.height(730.0, 0.0, BorderMode::Keep), Some(0.0));
    let t = s.track(0.0).unwrap();
    let track_max = t.heights().iter().fold(0.0f64, |m, z| m.max(z.abs()));
    assert!(track_max > 0.01 && track_max <= 0.068, "{track_max}");
}

#[test]
fn belgian_block_agrees_with_an_independent_reader() {
    let other = opencrg::CrgGrid::from_path(common::belgian_block()).unwrap();
    let (nu, nv) = other.dims();
    assert_eq!((nu, nv), (1001, 341));
    let all = read_path(&common::belgian_block(), Keep::All).unwrap();
    let values = other.z_values();
    let shift = other.z_shift();
    for r in 0..nu {
        for c in 0..nv {
            let theirs = values[r * nv + c] as f64 + shift;
            // their grid holds float32 and a constant shift, so compare within float32 rounding of 0.07 m
            assert!((all.grid(r, c) - theirs).abs() < 1e-8, "row {r} section {c}: {} vs {theirs}", all.grid(r, c));
        }
    }
    let mut x = 12345u64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut v = 0.0;
    let mut track = all.clone();
    // 100 tracks (a read each), 20 points on each
    for i in 0..2000 {
        if i % 20 == 0 {
            v = -1.7 + 3.4 * next();
            track = read_path(&common::belgian_block(), Keep::Track(v)).unwrap();
        }
        let u = 730.0 + 10.0 * next();
        // their elevation includes the default reference point's offset, as ours does
        let theirs = other.elevation_at_uv(opencrg::Uv { u, v }).unwrap();
        let ours = track.height(u, v, BorderMode::Keep).unwrap();
        assert!((ours - theirs).abs() < 1e-8, "z({u}, {v}) = {ours} vs {theirs}");
        assert_eq!(all.height(u, v, BorderMode::Keep).unwrap().to_bits(), ours.to_bits());
        if next() < 0.05 {
            assert_eq!(track.track(v).unwrap().height(u, BorderMode::Keep).to_bits(), ours.to_bits());
        }
    }
}

#[test]
fn border_modes_on_a_block_that_starts_at_730_m() {
    // u0 ≠ 0, so a mode that forgot where the data starts lands elsewhere; every u here is exact in binary
    let t = read_path(&common::belgian_block(), Keep::Track(0.0)).unwrap().track(0.0).unwrap();
    let inside = |u| t.height(u, BorderMode::Keep);
    assert_ne!(inside(733.25), inside(736.75), "premise: the two places differ");
    // Repeat: period 10 m from 730 m; Reflect: mirrored at 740 m and at 730 m
    assert_eq!(t.height(743.25, BorderMode::Repeat), inside(733.25));
    assert_eq!(t.height(726.75, BorderMode::Repeat), inside(736.75));
    assert_eq!(t.height(743.25, BorderMode::Reflect), inside(736.75));
    assert_eq!(t.height(726.75, BorderMode::Reflect), inside(733.25));
    assert_eq!(t.height(743.25, BorderMode::Keep), inside(740.0));
    assert_eq!(t.height(726.75, BorderMode::Keep), inside(730.0));
    assert_eq!(t.height(743.25, BorderMode::Zero), 0.0);
}

/// The Repeat border's remainder equals `f64::rem_euclid` bit for bit: the same heights as before it was made
/// cheaper. Random magnitudes from 1e-3 to 1e9 and lengths from a 1 cm grid's blocks, plus exact multiples.
#[test]
fn repeat_remainder_is_rem_euclid_bit_for_bit() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let unit = |r: u64| (r >> 11) as f64 / (1u64 << 53) as f64;
    for _ in 0..2_000_000 {
        let length = match next() % 3 {
            0 => 10.0,
            1 => (1 + next() % 100_000) as f64 * 0.01,
            _ => 10f64.powf(unit(next()) * 6.0 - 2.0),
        };
        let x = match next() % 4 {
            0 => (next() % 1_000_000) as f64 * length,
            1 => -10f64.powf(unit(next()) * 9.0),
            _ => 10f64.powf(unit(next()) * 12.0 - 3.0),
        };
        let (fast, exact) = (crg::remainder(x, length), x.rem_euclid(length));
        assert_eq!(fast.to_bits(), exact.to_bits(), "remainder({x:e}, {length:e}) = {fast:e}, rem_euclid {exact:e}");
    }
}
