//! The OpenCRG source (`profile.source = OpenCRG`): heights against a closed form on a planar surface written by
//! crg's writer (bilinear interpolation is exact on a plane), against the crg crate's full-surface evaluator on the
//! Belgian block (VehicleRide's road reads the same track; systems/tests/test_units.py compares the two FMUs),
//! the border modes past the end, and the bad-input sentences.

use std::path::{Path, PathBuf};

use crg::{write_crg, BorderMode, Format, Grid, Keep};
use fmi_cs::fmi2::{Experiment, InstantiationContext, Kind, Model, ModelResult, NoLog};
use road_profile::RoadProfile;

fn belgian_block() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../resources/opencrg/belgian_block.crg")
}

fn repository_resources() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../resources")
}

/// A RoadProfile as fmi2Instantiate leaves it, with `resource_dir` as its resources folder.
fn instance(resource_dir: Result<PathBuf, String>) -> RoadProfile {
    let mut m = RoadProfile::default();
    m.instantiated(&InstantiationContext { instance_name: "test".into(), resource_dir });
    m
}

fn variable(name: &str) -> &'static Kind<RoadProfile> {
    &RoadProfile::variables().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).kind
}

fn set_real(m: &mut RoadProfile, name: &str, x: f64) -> ModelResult {
    match variable(name) {
        Kind::Real { set: Some(set), .. } => set(m, x),
        _ => panic!("{name} is no settable Real"),
    }
}

fn set_int(m: &mut RoadProfile, name: &str, x: i32) -> ModelResult {
    match variable(name) {
        Kind::Integer { set: Some(set), .. } | Kind::Enumeration { set: Some(set), .. } => set(m, x),
        _ => panic!("{name} is no settable Integer"),
    }
}

fn set_string(m: &mut RoadProfile, name: &str, x: &str) -> ModelResult {
    match variable(name) {
        Kind::String { set: Some(set), .. } => set(m, x),
        _ => panic!("{name} is no settable String"),
    }
}

fn get_real(m: &RoadProfile, name: &str) -> f64 {
    match variable(name) {
        Kind::Real { get, .. } => get(m),
        _ => panic!("{name} is no Real"),
    }
}

fn start(m: &mut RoadProfile) -> ModelResult {
    m.exit_initialization(&Experiment { start_time: 0.0, stop_time: None, tolerance: None }, &mut NoLog)
}

/// The height RoadProfile plays at `distance`.
fn height_at(m: &mut RoadProfile, distance: f64) -> f64 {
    set_real(m, "distance", distance).unwrap();
    get_real(m, "height")
}

/// A RoadProfile on the OpenCRG file `file` (absolute), track `v`, `u_start` (None: unset), border code `border`.
fn on_crg(file: &Path, v: f64, u_start: Option<f64>, border: i32) -> ModelResult<RoadProfile> {
    let mut m = instance(Err("not needed".into()));
    set_int(&mut m, "profile.sourceCode", 2)?;
    set_string(&mut m, "crg.file", file.to_str().unwrap())?;
    set_real(&mut m, "crg.v", v)?;
    if let Some(u) = u_start {
        set_real(&mut m, "crg.uStart", u)?;
    }
    set_int(&mut m, "crg.borderModeCode", border)?;
    start(&mut m)?;
    Ok(m)
}

struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        let p = std::env::temp_dir().join(format!("road-profile-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

// The plane z = A + B·u + C·v, on a grid whose values are all exact binary fractions.
const A: f64 = 0.125;
const B: f64 = 1.0 / 64.0;
const C: f64 = -1.0 / 32.0;
const U0: f64 = 100.0;
const DU: f64 = 0.5;
const ROWS: usize = 41; // u 100 … 120 m
const LENGTH: f64 = DU * (ROWS - 1) as f64;

fn plane_file(dir: &TempDir) -> PathBuf {
    let section_v = vec![-1.5, -0.5, 0.5, 1.5];
    let z = (0..ROWS).map(|r| section_v.iter().map(|&v| A + B * (U0 + DU * r as f64) + C * v).collect()).collect();
    let grid = Grid { start_u: U0, increment: DU, section_v, z, slope: None, banking: None };
    let path = dir.0.join("plane.crg");
    let mut bytes = Vec::new();
    write_crg(&mut bytes, &grid, Format::Kdbi).unwrap();
    std::fs::write(&path, bytes).unwrap();
    path
}

/// The plane as the file presents it: without a $ROAD_CRG_MODS block the standard's default reference point
/// (first u, v = 0) is moved to height 0, so z(u, v) = B·(u − U0) + C·v.
fn plane(u: f64, v: f64) -> f64 {
    B * (u - U0) + C * v
}

#[test]
fn a_planar_surface_plays_its_closed_form_between_grid_points() {
    let dir = TempDir::new("plane");
    let file = plane_file(&dir);
    let (v, u_start) = (0.3, 103.25); // between two long sections; distance 0 between cross sections too
    let mut m = on_crg(&file, v, Some(u_start), 1).unwrap();
    // the span of the data as distances from uStart
    assert_eq!((get_real(&m, "profile.startDistance"), get_real(&m, "profile.endDistance")), (-3.25, 16.75));
    for k in 0..=400 {
        let d = -3.2 + 19.9 * k as f64 / 400.0; // inside the data, off the grid
        let want = plane(u_start + d, v);
        let got = height_at(&mut m, d);
        // a few ulp of heights below 0.4 m (u = uStart + d and the interpolation each round once or twice)
        assert!((got - want).abs() < 1e-15, "d = {d}: {got} vs {want}");
    }
    // Keep: before and past the data, the height at the nearest end
    assert!((height_at(&mut m, -50.0) - plane(U0, v)).abs() < 1e-15);
    assert!((height_at(&mut m, 500.0) - plane(U0 + LENGTH, v)).abs() < 1e-15);
}

#[test]
fn past_the_end_repeat_reflect_and_zero_do_what_their_names_say() {
    let dir = TempDir::new("border");
    let file = plane_file(&dir);
    let v = -0.7;
    let (mut repeat, mut reflect, mut zero) =
        (on_crg(&file, v, None, 2).unwrap(), on_crg(&file, v, None, 3).unwrap(), on_crg(&file, v, None, 4).unwrap());
    // uStart unset: the data's first u, so distance d is u = 100 + d
    assert_eq!(get_real(&repeat, "crg.uStart"), U0);
    for x in [0.1, 3.3, 7.77, 12.5, 19.9] {
        for laps in [1.0, 2.0, 7.0] {
            let d = laps * LENGTH + x; // past the end by `laps` − 1 lengths and x
            assert!((height_at(&mut repeat, d) - plane(U0 + x, v)).abs() < 1e-14, "Repeat {d}");
        }
        // Reflect: mirrored at the end, one length on the data runs backwards
        assert!((height_at(&mut reflect, LENGTH + x) - plane(U0 + LENGTH - x, v)).abs() < 1e-14, "Reflect {x}");
        assert_eq!(height_at(&mut zero, LENGTH + x), 0.0);
        assert_eq!(height_at(&mut zero, -x), 0.0);
    }
    // Repeat is no Keep: 5 m past the end the height is that of 5 m on, not the end's
    assert!((height_at(&mut repeat, LENGTH + 5.0) - height_at(&mut repeat, LENGTH)).abs() > 0.05);
}

#[test]
fn the_belgian_block_track_is_the_surface_evaluators_height_to_the_bit() {
    // crg's Surface::height interpolates the whole grid in u and v; the FMU plays the precomputed track of
    // VehicleRide's road (z(uStart + distance, v)): the two agree bit for bit.
    let surface = crg::read_path(&belgian_block(), Keep::All).unwrap();
    // what a RoadProfile that ignored profile.source would play: the default table
    let mut table = instance(Ok(Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")));
    start(&mut table).unwrap();
    for (v, u_start, border) in [(0.755, 731.234, 2), (-0.75, 730.0, 1), (0.0, 735.5, 3)] {
        let mut m = on_crg(&belgian_block(), v, Some(u_start), border).unwrap();
        let mode = [BorderMode::Keep, BorderMode::Repeat, BorderMode::Reflect][border as usize - 1];
        let mut different = 0;
        for k in 0..3000 {
            let d = -2.0 + 0.0107 * k as f64; // −2 … 30 m: before the data and past its 10 m
            let want = surface.height(u_start + d, v, mode).unwrap();
            let got = height_at(&mut m, d);
            assert_eq!(got.to_bits(), want.to_bits(), "v {v}, uStart {u_start}, d {d}: {got} vs {want}");
            different += usize::from(got != height_at(&mut table, d));
        }
        assert!(different > 2900, "the CRG source, not the default table");
    }
}

#[test]
fn a_name_is_looked_up_in_the_resources_folder_and_the_selector_picks_the_belgian_block() {
    let mut m = instance(Ok(repository_resources()));
    set_int(&mut m, "profile.source", 2).unwrap();
    set_string(&mut m, "crg.file", "").unwrap(); // "" stands for the Belgian block, as in VehicleRide
    set_int(&mut m, "crg.fileIndex", 1).unwrap();
    set_real(&mut m, "crg.v", 0.75).unwrap();
    start(&mut m).unwrap();
    let mut by_path = on_crg(&belgian_block(), 0.75, None, 1).unwrap();
    assert_eq!(get_real(&m, "crg.uStart"), 730.0);
    for d in [0.0, 1.2345, 9.99] {
        assert_eq!(height_at(&mut m, d).to_bits(), height_at(&mut by_path, d).to_bits());
    }
}

/// The sentence the run's start gives for the CRG settings `edit` makes, on an instance with resources `dir`.
fn refusal(dir: Result<PathBuf, String>, edit: impl FnOnce(&mut RoadProfile)) -> String {
    let mut m = instance(dir);
    set_int(&mut m, "profile.sourceCode", 2).unwrap();
    edit(&mut m);
    start(&mut m).expect_err("the run must not start").message
}

#[test]
fn bad_crg_settings_are_refused_with_one_sentence_naming_the_variable() {
    let absolute = |m: &mut RoadProfile| set_string(m, "crg.file", belgian_block().to_str().unwrap()).unwrap();
    let e = refusal(Err("the importer passed no resource location (fmuResourceLocation = NULL)".into()), |_| {});
    assert_eq!(
        e,
        "crg.file = \"opencrg/belgian_block.crg\" names a file in the FMU's resources folder, but there is none: \
         the importer passed no resource location (fmuResourceLocation = NULL); give an absolute path instead."
    );
    let e = refusal(Ok(repository_resources()), |m| set_string(m, "crg.file", "/no/such.crg").unwrap());
    assert_eq!(e, "crg.file: OpenCRG file '/no/such.crg': does not exist.");
    let e = refusal(Ok(repository_resources()), |m| {
        absolute(m);
        set_real(m, "crg.v", 2.5).unwrap();
    });
    let v_range = crg::read_path(&belgian_block(), Keep::Track(0.0)).unwrap().header.section_v;
    let (v0, v1) = (v_range[0], v_range[v_range.len() - 1]);
    assert!(v1 < 2.5, "the premise: v = 2.5 m lies beyond the data ({v0} … {v1} m)");
    assert!(
        e.starts_with("crg.v = 2.5 m lies outside the data of ") && e.ends_with(&format!(" in v ({v0} … {v1} m).")),
        "{e}"
    );
    let e = refusal(Ok(repository_resources()), |m| {
        absolute(m);
        set_real(m, "crg.uStart", 10.0).unwrap();
    });
    assert!(e.starts_with("crg.uStart = 10 m lies outside the data of ") && e.ends_with("(u 730 … 740 m)."), "{e}");
    let dir = TempDir::new("bad");
    let text = dir.0.join("not-a-crg.crg");
    std::fs::write(&text, "distance,height\n0,0\n1,0\n").unwrap();
    let e = refusal(Ok(repository_resources()), |m| set_string(m, "crg.file", text.to_str().unwrap()).unwrap());
    assert!(e.starts_with(&format!("crg.file: OpenCRG file '{}': ", text.display())), "{e}");
    let e = refusal(Ok(repository_resources()), |m| set_string(m, "crg.file", "file://remote/x.crg").unwrap());
    assert!(e.starts_with("crg.file = \"//remote/x.crg\" is not a usable file: URI: "), "{e}");
    // Set-time checks: the variable, the value and the rule.
    let mut m = instance(Ok(repository_resources()));
    for (result, sentence) in [
        (set_real(&mut m, "crg.v", f64::NAN), "crg.v = NaN is invalid: it must be a finite number of metres."),
        (
            set_real(&mut m, "crg.uStart", f64::INFINITY),
            "crg.uStart = inf is invalid: it must be a finite number of metres.",
        ),
        (
            set_int(&mut m, "profile.sourceCode", 3),
            "profile.sourceCode = 3 is invalid: it must be 1 (Table) or 2 (OpenCRG).",
        ),
        (
            set_int(&mut m, "crg.borderMode", 0),
            "crg.borderMode = 0 is invalid: it must be 1 (Keep), 2 (Repeat), 3 (Reflect) or 4 (Zero).",
        ),
        (
            set_int(&mut m, "crg.fileIndex", 2),
            "crg.fileIndex = 2 is invalid: it must be 0 (the file the string parameter names) or 1 to 1 \
             (1 = opencrg/belgian_block.crg).",
        ),
    ] {
        assert_eq!(result.expect_err(sentence).message, sentence);
    }
}

#[test]
fn without_a_resources_folder_an_absolute_crg_path_still_runs() {
    // fmusim passes no resource location: the default table cannot be read, which an OpenCRG run does not need.
    let mut m = on_crg(&belgian_block(), 0.0, None, 1).unwrap();
    assert_eq!(height_at(&mut m, 0.0), 0.0); // the default reference point: z(730 m, 0) = 0
    assert!(height_at(&mut m, 5.0).abs() > 0.0);
}
