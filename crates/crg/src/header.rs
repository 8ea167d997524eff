//! The header blocks before the `$$$$` line: `$CT`, `$ROAD_CRG`, `$ROAD_CRG_OPTS`, `$ROAD_CRG_MODS`,
//! `$KD_DEFINITION`; everything the data section and the evaluation need, checked.
use std::io::BufRead;

use crate::error::excerpt;

/// Longest header line accepted, bytes; a longer one means this is not a CRG header.
pub const MAX_LINE: usize = 4096;
/// Most header lines accepted before the `$$$$` separator.
pub const MAX_HEADER_LINES: usize = 100_000;
/// Most data channels (columns) accepted.
pub const MAX_CHANNELS: usize = 100_000;
/// Most cross sections (rows) accepted: 100 km at 1 cm. The kept data is at most 32 bytes a row.
pub const MAX_ROWS: usize = 10_000_000;

/// The four data representations of the standard.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Text, 10-character float32 numbers, 8 to an 80-byte record, each row starting a new record.
    Lrfi,
    /// Text, 20-character float64 numbers, 4 to a record, each row starting a new record.
    Ldfi,
    /// Binary big-endian float32, 20 to a record, records filled across rows, the last padded with NaN.
    Krbi,
    /// Binary big-endian float64, 10 to a record, as KRBI otherwise.
    Kdbi,
}

impl Format {
    pub fn code(self) -> &'static str {
        match self {
            Format::Lrfi => "LRFI",
            Format::Ldfi => "LDFI",
            Format::Krbi => "KRBI",
            Format::Kdbi => "KDBI",
        }
    }

    /// Numbers per 80-byte record.
    pub fn per_record(self) -> usize {
        match self {
            Format::Lrfi => 8,
            Format::Ldfi => 4,
            Format::Krbi => 20,
            Format::Kdbi => 10,
        }
    }

    /// Bytes (binary) or characters (text) of one number.
    pub fn width(self) -> usize {
        match self {
            Format::Lrfi => 10,
            Format::Ldfi => 20,
            Format::Krbi => 4,
            Format::Kdbi => 8,
        }
    }

    pub fn is_text(self) -> bool {
        matches!(self, Format::Lrfi | Format::Ldfi)
    }
}

/// What one data column holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Channel {
    /// Read and not needed for heights (reference line u, x, y, heading phi).
    Unused,
    /// Reference line z, m.
    RefZ,
    /// Reference line longitudinal slope, m/m.
    Slope,
    /// Reference line banking (cross slope), m/m; z grows by banking · v.
    Banking,
    /// A long section at lateral position v (m, left +), or at the position the header's v increment gives.
    Section(Option<f64>),
}

/// What to do with a NaN grid value (`grid_nan_mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NanMode {
    /// 0: keep NaN (refused by the evaluator when it reaches a kept long section).
    Keep,
    /// 1: set to zero (plus `grid_nan_offset`).
    Zero,
    /// 2 (default): the nearest valid value of the same cross section (plus `grid_nan_offset`).
    Nearest,
}

/// `$ROAD_CRG_MODS` modifiers that change heights; the others are refused by name (see [`read_header`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Mods {
    pub scale_z_grid: f64,
    pub scale_slope: f64,
    pub scale_banking: f64,
    pub refline_offset_z: f64,
    pub nan_mode: NanMode,
    pub nan_offset: f64,
}

impl Default for Mods {
    fn default() -> Self {
        Mods {
            scale_z_grid: 1.0,
            scale_slope: 1.0,
            scale_banking: 1.0,
            refline_offset_z: 0.0,
            nan_mode: NanMode::Nearest,
            nan_offset: 0.0,
        }
    }
}

/// The header, checked: a grid of `rows` (if the header says) × `section_v.len()` long sections.
#[derive(Clone, Debug, PartialEq)]
pub struct Header {
    pub format: Format,
    pub channels: Vec<Channel>,
    /// u of the first cross section and the u increment (> 0), m.
    pub start_u: f64,
    pub increment: f64,
    /// Cross sections the header implies (`reference_line_end_u`), or `None`: as many as the data holds.
    pub rows: Option<usize>,
    /// v of each long section, ascending (right to left), m.
    pub section_v: Vec<f64>,
    pub start_z: f64,
    pub end_z: Option<f64>,
    pub start_slope: Option<f64>,
    pub end_slope: Option<f64>,
    pub start_banking: Option<f64>,
    pub end_banking: Option<f64>,
    pub mods: Mods,
    /// Whether the file has a `$ROAD_CRG_MODS` block (without one, the standard's default modifiers apply).
    pub mods_block: bool,
    /// `border_mode_u` of `$ROAD_CRG_OPTS` (the standard's codes 0…4), if the file states one.
    pub border_mode_u: Option<i64>,
    /// Text of `$CT` (at most 4 KiB kept).
    pub comment: String,
    /// Header lines read, the `$$$$` separator included (data records of text formats count on from here).
    pub lines: usize,
}

#[derive(Clone, Copy, PartialEq)]
enum Block {
    None,
    Comment,
    Road,
    Opts,
    Mods,
    Definition,
    Ignored,
}

/// Reads one line (without its `\n` and a `\r` before it) into `buf`; `Ok(false)` at the end of input.
/// A line longer than `max` bytes is an error (`Err(None)`), an I/O failure `Err(Some(_))`.
pub(crate) fn read_line(r: &mut impl BufRead, buf: &mut Vec<u8>, max: usize) -> Result<bool, Option<std::io::Error>> {
    buf.clear();
    loop {
        let avail = match r.fill_buf() {
            Ok(a) => a,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Some(e)),
        };
        if avail.is_empty() {
            if buf.ends_with(b"\r") {
                buf.pop();
            }
            return Ok(!buf.is_empty());
        }
        let (take, done) = match avail.iter().position(|&b| b == b'\n') {
            Some(i) => (i + 1, true),
            None => (avail.len(), false),
        };
        if buf.len() + take > max + 2 {
            return Err(None);
        }
        buf.extend_from_slice(&avail[..take]);
        r.consume(take);
        if done {
            buf.pop();
            if buf.ends_with(b"\r") {
                buf.pop();
            }
            return Ok(true);
        }
    }
}

/// A number as the header writes it: the first word of `text`, or its longest numeric prefix (C `atof`, so
/// `2.0+e00` is 2), which must be finite.
pub(crate) fn parse_number(text: &str) -> Result<f64, String> {
    let word = text.split_whitespace().next().unwrap_or("");
    let b = word.as_bytes();
    let mut end = 0;
    let digits = |i: &mut usize| {
        let from = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > from
    };
    if end < b.len() && (b[end] == b'+' || b[end] == b'-') {
        end += 1;
    }
    let mut any = digits(&mut end);
    if end < b.len() && b[end] == b'.' {
        end += 1;
        any |= digits(&mut end);
    }
    if !any {
        return Err(format!("expected a number, found {}", excerpt(word.as_bytes())));
    }
    if end < b.len() && (b[end] == b'e' || b[end] == b'E') {
        let mut j = end + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if digits(&mut j) {
            end = j;
        }
    }
    let x: f64 = word[..end].parse().map_err(|_| format!("expected a number, found {}", excerpt(b)))?;
    if !x.is_finite() {
        return Err(format!("the number {} is not finite", excerpt(word.as_bytes())));
    }
    Ok(x)
}

#[derive(Default)]
struct RoadValues {
    start_u: Option<f64>,
    end_u: Option<f64>,
    increment: Option<f64>,
    v_right: Option<f64>,
    v_left: Option<f64>,
    v_increment: Option<f64>,
    start_z: Option<f64>,
    end_z: Option<f64>,
    start_s: Option<f64>,
    end_s: Option<f64>,
    start_b: Option<f64>,
    end_b: Option<f64>,
}

/// Reads and checks the header up to and including the `$$$$` line; the reader is then at the first data byte.
/// Errors are one sentence without the file name (the caller adds it).
pub fn read_header(r: &mut impl BufRead) -> Result<Header, String> {
    let mut buf = Vec::new();
    let mut line_no = 0usize;
    let mut block = Block::None;
    let mut road = RoadValues::default();
    let mut mods = Mods::default();
    let mut border_mode_u = None;
    let mut format = None;
    let mut channels = Vec::new();
    let mut comment = String::new();
    let mut seen_road = false;
    let mut mods_block = false;
    loop {
        let more = read_line(r, &mut buf, MAX_LINE).map_err(|e| match e {
            Some(e) => format!("cannot be read after line {line_no}: {e}"),
            None => format!("line {} is longer than {MAX_LINE} bytes: not an OpenCRG header", line_no + 1),
        })?;
        if !more {
            return Err(if line_no == 0 {
                "is empty".to_string()
            } else {
                format!("ends after {line_no} lines without the '$$$$' line that starts the data")
            });
        }
        line_no += 1;
        if line_no > MAX_HEADER_LINES {
            return Err(format!("has no '$$$$' data separator in its first {MAX_HEADER_LINES} lines"));
        }
        let at = |msg: String| format!("line {line_no}: {msg}");
        let Ok(line) = std::str::from_utf8(&buf) else {
            if block == Block::Comment || block == Block::Ignored {
                continue;
            }
            // ISO-8859-1 is allowed in comments only; anything else outside them is not a header.
            if buf.first() == Some(&b'*') {
                continue;
            }
            return Err(at(format!("is not text: {}", excerpt(&buf))));
        };
        if line.starts_with("$$$$") {
            break;
        }
        if let Some(tag) = line.strip_prefix('$') {
            let name = tag.split(|c: char| c.is_whitespace() || c == '!').next().unwrap_or("").to_ascii_uppercase();
            block = match name.as_str() {
                "" => Block::None,
                "CT" => Block::Comment,
                "ROAD_CRG" => {
                    seen_road = true;
                    Block::Road
                }
                "ROAD_CRG_OPTS" => Block::Opts,
                "ROAD_CRG_MODS" => {
                    mods_block = true;
                    Block::Mods
                }
                "KD_DEFINITION" => Block::Definition,
                "ROAD_CRG_FILE" => {
                    return Err(at("refers to another CRG file ($ROAD_CRG_FILE), which is not supported".into()))
                }
                _ => Block::Ignored,
            };
            continue;
        }
        if block == Block::Comment {
            if comment.len() < 4096 {
                comment.push_str(line);
                comment.push('\n');
            }
            continue;
        }
        if line.starts_with('*') || block == Block::Ignored || block == Block::None {
            continue;
        }
        let content = line.split('!').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        match block {
            Block::Definition => read_definition(content, &mut format, &mut channels).map_err(at)?,
            Block::Road | Block::Opts | Block::Mods => {
                let Some((key, value)) = content.split_once('=') else {
                    return Err(at(format!("expected 'name = value', found {}", excerpt(content.as_bytes()))));
                };
                let key = key.trim().to_ascii_lowercase();
                let x = parse_number(value).map_err(|m| at(format!("{key}: {m}")))?;
                match block {
                    Block::Road => road_value(&mut road, &key, x),
                    Block::Opts => opts_value(&mut border_mode_u, &key, x).map_err(at)?,
                    _ => mods_value(&mut mods, &key, x).map_err(at)?,
                }
            }
            _ => {}
        }
    }
    if !seen_road {
        return Err("has no $ROAD_CRG block".into());
    }
    let format = format.unwrap_or(Format::Krbi);
    if channels.is_empty() {
        return Err("defines no data channels (D: lines in $KD_DEFINITION)".into());
    }
    build(road, (mods, mods_block), border_mode_u, format, channels, comment, line_no)
}

fn read_definition(content: &str, format: &mut Option<Format>, channels: &mut Vec<Channel>) -> Result<(), String> {
    if let Some(code) = content.strip_prefix("#:") {
        let code = code.trim().to_ascii_uppercase();
        *format = Some(match code.as_str() {
            "LRFI" => Format::Lrfi,
            "LDFI" => Format::Ldfi,
            "KRBI" => Format::Krbi,
            "KDBI" => Format::Kdbi,
            _ => return Err(format!("unknown data format {} (LRFI, LDFI, KRBI or KDBI)", excerpt(code.as_bytes()))),
        });
        return Ok(());
    }
    let (kind, rest) = content.split_at(content.find(':').ok_or_else(|| {
        format!("expected a channel definition (U:, D: or #:), found {}", excerpt(content.as_bytes()))
    })?);
    let rest = &rest[1..];
    let mut fields = rest.split(',');
    let name = fields.next().unwrap_or("").trim().to_ascii_lowercase();
    let channel = match kind.trim().to_ascii_uppercase().as_str() {
        // A U: channel with a start and an increment is virtual: no column in the data.
        "U" if rest.split(',').count() >= 4 => return Ok(()),
        "U" => Channel::Unused,
        "D" => match name.as_str() {
            "reference line phi" | "reference line x" | "reference line y" | "reference line u" => Channel::Unused,
            "reference line z" => Channel::RefZ,
            "reference line slope" => Channel::Slope,
            "reference line banking" => Channel::Banking,
            n if n.starts_with("long section at v") => {
                let v = n
                    .split_once('=')
                    .map(|(_, v)| v)
                    .ok_or_else(|| format!("long section without '= v': {}", excerpt(name.as_bytes())))?;
                Channel::Section(Some(parse_number(v).map_err(|m| format!("long section position: {m}"))?))
            }
            n if n.starts_with("long section") => Channel::Section(None),
            _ => return Err(format!("unknown data channel {}", excerpt(name.as_bytes()))),
        },
        "T" => return Ok(()),
        k => return Err(format!("unknown channel kind {} (U:, D: or #:)", excerpt(k.as_bytes()))),
    };
    if channels.len() >= MAX_CHANNELS {
        return Err(format!("more than {MAX_CHANNELS} data channels"));
    }
    channels.push(channel);
    Ok(())
}

fn road_value(road: &mut RoadValues, key: &str, x: f64) {
    let slot = match key {
        "reference_line_start_u" => &mut road.start_u,
        "reference_line_end_u" => &mut road.end_u,
        "reference_line_increment" => &mut road.increment,
        "long_section_v_right" => &mut road.v_right,
        "long_section_v_left" => &mut road.v_left,
        "long_section_v_increment" => &mut road.v_increment,
        "reference_line_start_z" => &mut road.start_z,
        "reference_line_end_z" => &mut road.end_z,
        "reference_line_start_s" => &mut road.start_s,
        "reference_line_end_s" => &mut road.end_s,
        "reference_line_start_b" => &mut road.start_b,
        "reference_line_end_b" => &mut road.end_b,
        // Placement in x, y, heading and geodetic position: they do not change z(u, v).
        _ => return,
    };
    *slot = Some(x);
}

fn opts_value(border_mode_u: &mut Option<i64>, key: &str, x: f64) -> Result<(), String> {
    match key {
        "border_mode_u" => {
            if x.fract() != 0.0 || !(0.0..=4.0).contains(&x) {
                return Err(format!("border_mode_u = {x} is not one of the standard's modes 0…4"));
            }
            *border_mode_u = Some(x as i64);
        }
        // Only v inside the data is driven, so the v border does not matter; a zero offset changes nothing.
        "border_mode_v" | "border_offset_v" => {}
        "border_offset_u" | "border_smooth_ubeg" | "border_smooth_uend" if x == 0.0 => {}
        "border_offset_u" | "border_smooth_ubeg" | "border_smooth_uend" => {
            return Err(format!("the option {key} = {x} is not implemented (only 0)"))
        }
        // Evaluation bookkeeping of the reference library (messages, logs, checks, x/y search).
        k if k.starts_with("warn_")
            || k.starts_with("log_")
            || k.starts_with("check_")
            || k.starts_with("refline_search_")
            || k == "refline_continuation" => {}
        _ => return Err(format!("the option {key} is not implemented")),
    }
    Ok(())
}

fn mods_value(mods: &mut Mods, key: &str, x: f64) -> Result<(), String> {
    match key {
        "scale_z_grid" => mods.scale_z_grid = x,
        "scale_slope" => mods.scale_slope = x,
        "scale_banking" => mods.scale_banking = x,
        "refline_offset_z" => mods.refline_offset_z = x,
        "grid_nan_offset" => mods.nan_offset = x,
        "grid_nan_mode" => {
            mods.nan_mode = match x {
                0.0 => NanMode::Keep,
                1.0 => NanMode::Zero,
                2.0 => NanMode::Nearest,
                _ => return Err(format!("grid_nan_mode = {x} is not 0, 1 or 2")),
            }
        }
        // Planar placement only (x, y, heading, curvature): z(u, v) is unchanged.
        "scale_curvature"
        | "refline_offset_x"
        | "refline_offset_y"
        | "refline_offset_phi"
        | "refline_rotcenter_x"
        | "refline_rotcenter_y" => {}
        _ => return Err(format!("the modifier {key} is not implemented")),
    }
    Ok(())
}

fn build(
    road: RoadValues,
    (mods, mods_block): (Mods, bool),
    border_mode_u: Option<i64>,
    format: Format,
    channels: Vec<Channel>,
    comment: String,
    lines: usize,
) -> Result<Header, String> {
    let increment = road.increment.ok_or("has no reference_line_increment in $ROAD_CRG")?;
    if increment <= 0.0 {
        return Err(format!("reference_line_increment = {increment} m: the u increment must be greater than 0"));
    }
    let start_u = road.start_u.unwrap_or(0.0);
    let rows = match road.end_u {
        None => None,
        Some(end_u) => {
            let n = (end_u - start_u) / increment;
            let whole = n.round();
            if n.is_nan() || n < 0.0 || (n - whole).abs() > 1e-4 {
                return Err(format!(
                    "reference_line_end_u − start_u = {} m is not a whole number of increments ({increment} m)",
                    end_u - start_u
                ));
            }
            if whole >= MAX_ROWS as f64 {
                return Err(format!(
                    "the header claims {:.0} cross sections ({start_u} … {end_u} m at {increment} m), more than \
                     the {MAX_ROWS} accepted",
                    whole + 1.0
                ));
            }
            Some(whole as usize + 1)
        }
    };
    let sections: Vec<Option<f64>> =
        channels.iter().filter_map(|c| if let Channel::Section(v) = c { Some(*v) } else { None }).collect();
    let n = sections.len();
    if n == 0 {
        return Err("defines no long sections (D:long section channels)".into());
    }
    for (kind, name) in [
        (Channel::RefZ, "reference line z"),
        (Channel::Slope, "reference line slope"),
        (Channel::Banking, "reference line banking"),
    ] {
        if channels.iter().filter(|&&c| c == kind).count() > 1 {
            return Err(format!("defines the channel '{name}' twice"));
        }
    }
    let section_v: Vec<f64> = if sections.iter().all(Option::is_some) {
        sections.iter().map(|v| v.unwrap_or(0.0)).collect()
    } else if sections.iter().any(Option::is_some) {
        return Err("mixes long sections at explicit v with numbered long sections".into());
    } else {
        let (right, left, inc) = (road.v_right, road.v_left, road.v_increment);
        let (right, inc) = match (right, left, inc) {
            (Some(r), _, Some(i)) => (r, i),
            (None, Some(l), Some(i)) => (l - i * (n - 1) as f64, i),
            (Some(r), Some(l), None) if n > 1 => (r, (l - r) / (n - 1) as f64),
            (Some(r), _, None) if n == 1 => (r, 1.0),
            // an increment alone: centred on the reference line
            (None, None, Some(i)) => (-i * (n - 1) as f64 / 2.0, i),
            _ => return Err("does not say where the long sections are (long_section_v_right/left/increment)".into()),
        };
        if inc <= 0.0 {
            return Err(format!("long_section_v_increment = {inc} m: the v increment must be greater than 0"));
        }
        if let (Some(r), Some(l)) = (road.v_right, road.v_left) {
            let m = (l - r) / inc;
            if (m - (n - 1) as f64).abs() > 1e-4 {
                return Err(format!(
                    "long_section_v_right … left ({r} … {l} m at {inc} m) makes {} long sections, but {n} are defined",
                    m.round() + 1.0
                ));
            }
        }
        (0..n).map(|i| right + inc * i as f64).collect()
    };
    if section_v.windows(2).any(|w| w[1] <= w[0]) {
        return Err("long section positions v do not increase from right to left".into());
    }
    Ok(Header {
        format,
        channels,
        start_u,
        increment,
        rows,
        section_v,
        start_z: road.start_z.unwrap_or(0.0),
        end_z: road.end_z,
        start_slope: road.start_s,
        end_slope: road.end_s,
        start_banking: road.start_b,
        end_banking: road.end_b,
        mods,
        mods_block,
        border_mode_u,
        comment,
        lines,
    })
}
