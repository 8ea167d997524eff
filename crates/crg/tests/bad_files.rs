//! Bad files: one sentence naming the file and what is wrong, never a panic or an unbounded allocation; and a
//! mutation fuzz over the real files (a short run here; `CRG_FUZZ_INPUTS=1000000` for the long one).
mod common;

use crg::{read, read_path, Keep, Refusal};

fn refused(bytes: &[u8], keep: Keep) -> String {
    match read(&mut &bytes[..], "bad.crg", keep) {
        Ok(_) => panic!("accepted: {}", String::from_utf8_lossy(&bytes[..bytes.len().min(400)])),
        Err(e) => {
            let s = e.to_string();
            assert!(s.starts_with("OpenCRG file 'bad.crg': "), "{s}");
            assert!(!s.contains('\n'), "one sentence: {s}");
            s
        }
    }
}

fn straight() -> String {
    std::fs::read_to_string(common::text_example("handmade_straight.crg")).unwrap()
}

fn expect(bytes: &[u8], keep: Keep, what: &str) {
    let s = refused(bytes, keep);
    assert!(s.contains(what), "{s:?} should say {what:?}");
}

#[test]
fn missing_and_empty() {
    let e = read_path(std::path::Path::new("/nonexistent/road.crg"), Keep::Track(0.0)).unwrap_err();
    assert_eq!(e.to_string(), "OpenCRG file '/nonexistent/road.crg': does not exist");
    expect(b"", Keep::Track(0.0), "is empty");
}

#[test]
fn truncated_text_and_binary() {
    let t = straight();
    let cut = &t[..t[..t.len() - 200].rfind('\n').unwrap() + 1];
    expect(cut.as_bytes(), Keep::Track(0.0), "truncated");
    let b = std::fs::read(common::belgian_block()).unwrap();
    expect(&b[..b.len() - 80], Keep::Track(0.0), "truncated");
    expect(&b[..b.len() - 3], Keep::Track(0.0), "has 77 of 80 bytes");
    // the distribution's damaged copy: five bytes lost inside the binary data
    let mut damaged = b.clone();
    damaged.drain(125_998..126_003);
    expect(&damaged, Keep::Track(0.0), "truncated");
    // and data beyond what the header says
    let mut long = b.clone();
    long.extend_from_slice(&[0u8; 80]);
    expect(&long, Keep::Track(0.0), "more data than the 1001 cross sections");
}

#[test]
fn count_mismatch_and_format() {
    let t = straight();
    expect(
        t.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = 30.0").as_bytes(),
        Keep::All,
        "truncated",
    );
    expect(
        t.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = 20.0").as_bytes(),
        Keep::All,
        "more data than the 21",
    );
    expect(t.replace("#:LRFI", "#:XYZW").as_bytes(), Keep::All, "unknown data format \"XYZW\"");
    expect(t.replace("D:long section 7,m", "").as_bytes(), Keep::All, "makes 7 long sections, but 6 are defined");
    expect(
        t.replace(" 0.0111111 0.0111111 0.0000000 0.0000000", " 0.01x1111 0.0111111 0.0000000 0.0000000").as_bytes(),
        Keep::All,
        "is not a number: \" 0.01x1111\"",
    );
}

#[test]
fn header_numbers() {
    let t = straight();
    expect(
        t.replace("REFERENCE_LINE_INCREMENT = 1.0", "REFERENCE_LINE_INCREMENT = 0.0").as_bytes(),
        Keep::All,
        "must be greater than 0",
    );
    expect(
        t.replace("REFERENCE_LINE_INCREMENT = 1.0", "REFERENCE_LINE_INCREMENT = -1.0").as_bytes(),
        Keep::All,
        "must be greater than 0",
    );
    expect(
        t.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = 1e999").as_bytes(),
        Keep::All,
        "is not finite",
    );
    expect(
        t.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = nan").as_bytes(),
        Keep::All,
        "expected a number",
    );
    // 10^12 points: refused from the header, before any allocation
    expect(
        t.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = 142857142857").as_bytes(),
        Keep::Track(0.0),
        "claims 142857142858 cross sections",
    );
}

#[test]
fn all_nan_cross_section_and_track_outside() {
    let t = straight();
    let row = " 0.0000000 0.0000000 0.0000000 0.0111111 0.0000000 0.0000000 0.0000000";
    let nan = " *missing* *missing* *missing* *missing* *missing* *missing* *missing*";
    expect(t.replacen(row, nan, 1).as_bytes(), Keep::Track(0.0), "cross section 2 (u = 1 m) has no valid height");
    expect(t.as_bytes(), Keep::Track(1.6), "the track at v = 1.6 m lies outside the data in v (-1.5 … 1.5 m)");
    // what each refuses, for a caller that names its own variable: the track, or the file
    let refusal = |bytes: &[u8], keep| read(&mut &bytes[..], "bad.crg", keep).unwrap_err().refusal;
    assert_eq!(refusal(t.as_bytes(), Keep::Track(1.6)), Refusal::TrackOutside { v: 1.6, v_min: -1.5, v_max: 1.5 });
    assert_eq!(
        refusal(t.as_bytes(), Keep::Track(-1.5000001)),
        Refusal::TrackOutside { v: -1.5000001, v_min: -1.5, v_max: 1.5 }
    );
    assert_eq!(refusal(t.replacen(row, nan, 1).as_bytes(), Keep::Track(0.0)), Refusal::File);
    assert_eq!(refusal(b"", Keep::Track(0.0)), Refusal::File);
}

#[test]
fn unimplemented_modifier_and_option_are_named() {
    let t = straight();
    let with = |block: &str| t.replace("$KD_Definition", &format!("{block}\n$KD_Definition"));
    expect(
        with("$ROAD_CRG_MODS\nREFPOINT_Z = 1.0\n$").as_bytes(),
        Keep::All,
        "the modifier refpoint_z is not implemented",
    );
    expect(
        with("$ROAD_CRG_MODS\nSCALE_LENGTH = 2.0\n$").as_bytes(),
        Keep::All,
        "the modifier scale_length is not implemented",
    );
    expect(
        with("$ROAD_CRG_OPTS\nBORDER_OFFSET_U = 0.1\n$").as_bytes(),
        Keep::All,
        "border_offset_u = 0.1 is not implemented",
    );
    expect(with("$ROAD_CRG_FILE\nother.crg\n$").as_bytes(), Keep::All, "$ROAD_CRG_FILE");
    // an implemented one changes the heights: scale 2, offset 0.5, and no default reference point (a block is there)
    let scaled =
        read(&mut with("$ROAD_CRG_MODS\nSCALE_Z_GRID = 2\nREFLINE_OFFSET_Z = 0.5\n$").as_bytes(), "m", Keep::All)
            .unwrap();
    let plain = read(&mut t.as_bytes(), "p", Keep::All).unwrap();
    let (a, b) = (
        scaled.height(3.0, 0.0, crg::BorderMode::Keep).unwrap(),
        plain.height(3.0, 0.0, crg::BorderMode::Keep).unwrap(),
    );
    assert_eq!(a, 2.0 * b + 0.5);
}

#[test]
fn excerpts_are_short_and_escaped() {
    let t = straight().replace("#:LRFI", &format!("#:\u{7}{}", "A".repeat(500)));
    let s = refused(t.as_bytes(), Keep::All);
    assert!(s.contains("\\x07AAAA") && s.len() < 200, "{s}");
    let binary: Vec<u8> = (0..4096u32).map(|i| (i * 7919 % 251) as u8).collect();
    let s = refused(&binary, Keep::All);
    assert!(s.len() < 200, "{s}");
}

/// xorshift64: the mutations are reproducible from the seed printed on failure.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn mutate(rng: &mut Rng, base: &[u8]) -> Vec<u8> {
    let mut b = base.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(b.len());
        let last = at.min(b.len() - 1);
        match rng.below(6) {
            0 => b[last] ^= 1 << rng.below(8),
            1 => b[last] = b"0123456789.-+e*$!=:#\n \r"[rng.below(23)],
            2 => b.truncate(at),
            3 => {
                let n = rng.below(64).min(b.len() - at);
                b.drain(at..at + n);
            }
            4 => {
                let from = rng.below(b.len());
                let n = rng.below(80).min(b.len() - from);
                let piece: Vec<u8> = b[from..from + n].to_vec();
                b.splice(at..at, piece);
            }
            _ => {
                let digits = format!("{}", rng.next() % 10u64.pow(rng.below(20) as u32).max(1));
                b.splice(at..at, digits.bytes());
            }
        }
        if b.is_empty() {
            break;
        }
    }
    b
}

#[test]
fn mutation_fuzz_never_panics() {
    let inputs: usize = std::env::var("CRG_FUZZ_INPUTS").ok().and_then(|s| s.parse().ok()).unwrap_or(3000);
    let mut bases: Vec<Vec<u8>> = common::text_examples().iter().map(|p| std::fs::read(p).unwrap()).collect();
    // the Belgian block's header and its first 40 records: the binary path, small enough to mutate often
    let b = std::fs::read(common::belgian_block()).unwrap();
    bases.push(b[..9880 + 40 * 80].to_vec());
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut accepted = 0usize;
    for i in 0..inputs {
        let base = &bases[i % bases.len()];
        let input = mutate(&mut rng, base);
        let keep = if i % 3 == 0 { Keep::All } else { Keep::Track(0.0) };
        let outcome = std::panic::catch_unwind(|| read(&mut &input[..], "fuzz.crg", keep).map(|s| s.rows()));
        match outcome {
            Ok(Ok(rows)) => {
                assert!(rows > 0);
                accepted += 1;
            }
            Ok(Err(e)) => assert!(e.to_string().len() < 400, "input {i}: {e}"),
            Err(_) => panic!("input {i} panicked; rng state before it is reproducible from the seed"),
        }
    }
    println!("{inputs} mutated inputs, {accepted} still read as CRG files");
}
