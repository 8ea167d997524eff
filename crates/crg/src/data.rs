//! The data section after `$$$$`: rows of `channels` numbers in one of the four representations, streamed record
//! by record to a row sink, so nothing but one cross section is held besides what the sink keeps.
use std::io::{BufRead, Read};

use crate::error::excerpt;
use crate::header::{read_line, Format, Header, MAX_ROWS};

/// Streams every cross section of the data to `row` (its index and its `channels` values, NaN where the file has
/// none); returns the number of rows. Errors are one sentence (no file name).
pub fn read_rows(
    r: &mut impl BufRead,
    header: &Header,
    mut row: impl FnMut(usize, &[f64]) -> Result<(), String>,
) -> Result<usize, String> {
    if header.format.is_text() {
        read_text(r, header, &mut row)
    } else {
        read_binary(r, header, &mut row)
    }
}

fn too_many() -> String {
    format!("holds more than {MAX_ROWS} cross sections")
}

fn read_text(
    r: &mut impl BufRead,
    header: &Header,
    row: &mut impl FnMut(usize, &[f64]) -> Result<(), String>,
) -> Result<usize, String> {
    let (per, width) = (header.format.per_record(), header.format.width());
    let channels = header.channels.len();
    let mut values = Vec::with_capacity(channels);
    let mut buf = Vec::new();
    let mut line_no = header.lines;
    let mut rows = 0usize;
    loop {
        values.clear();
        while values.len() < channels {
            let more = read_line(r, &mut buf, 4 * 80).map_err(|e| match e {
                Some(e) => format!("cannot be read after line {line_no}: {e}"),
                None => format!("line {}: longer than an 80-byte data record", line_no + 1),
            })?;
            line_no += 1;
            if !more {
                if values.is_empty() && header.rows.is_none_or(|n| rows == n) {
                    return Ok(rows);
                }
                return Err(truncated(header, rows));
            }
            if values.is_empty() && buf.iter().all(u8::is_ascii_whitespace) {
                // Blank lines are accepted only at the end of the data.
                if rest_is_blank(r)? && header.rows.is_none_or(|n| rows == n) {
                    return Ok(rows);
                }
                return Err(format!("line {line_no}: a blank line inside the data"));
            }
            if header.rows == Some(rows) {
                return Err(format!(
                    "line {line_no}: more data than the {rows} cross sections the header's reference_line_end_u gives"
                ));
            }
            let want = per.min(channels - values.len());
            parse_record(&buf, want, width, header.format == Format::Lrfi, &mut values)
                .map_err(|m| format!("line {line_no}: {m}"))?;
        }
        if rows >= MAX_ROWS {
            return Err(too_many());
        }
        row(rows, &values)?;
        rows += 1;
    }
}

fn rest_is_blank(r: &mut impl BufRead) -> Result<bool, String> {
    let mut chunk = [0u8; 4096];
    loop {
        match r.read(&mut chunk) {
            Ok(0) => return Ok(true),
            Ok(n) if chunk[..n].iter().all(u8::is_ascii_whitespace) => {}
            Ok(_) => return Ok(false),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(format!("cannot be read: {e}")),
        }
    }
}

/// `want` fixed-width numbers from one text record; `*`-led fields are NaN.
fn parse_record(line: &[u8], want: usize, width: usize, single: bool, out: &mut Vec<f64>) -> Result<(), String> {
    for k in 0..want {
        let from = k * width;
        if from >= line.len() {
            return Err(format!("expected {want} numbers of {width} characters, found {} characters", line.len()));
        }
        let field = &line[from..line.len().min(from + width)];
        let text =
            std::str::from_utf8(field).map_err(|_| format!("number {} is not text: {}", k + 1, excerpt(field)))?;
        let text = text.trim();
        if text.starts_with('*') {
            out.push(f64::NAN);
            continue;
        }
        // LRFI holds float32, as KRBI does: read the text as float32 directly (no double rounding)
        let x = if single { text.parse::<f32>().map(f64::from) } else { text.parse::<f64>() };
        let x = x.map_err(|_| format!("number {} is not a number: {}", k + 1, excerpt(field)))?;
        if !x.is_finite() {
            return Err(format!("number {} is not finite: {}", k + 1, excerpt(field)));
        }
        out.push(x);
    }
    let rest = &line[(want * width).min(line.len())..];
    if !rest.iter().all(u8::is_ascii_whitespace) {
        return Err(format!("more numbers in the record than the {want} the row needs: {}", excerpt(rest)));
    }
    Ok(())
}

fn truncated(header: &Header, rows: usize) -> String {
    match header.rows {
        Some(n) => format!(
            "is truncated: the data ends in cross section {} of the {n} the header's reference_line_end_u gives",
            rows + 1
        ),
        None => format!("is truncated: the data ends inside cross section {}", rows + 1),
    }
}

fn read_binary(
    r: &mut impl BufRead,
    header: &Header,
    row: &mut impl FnMut(usize, &[f64]) -> Result<(), String>,
) -> Result<usize, String> {
    let (per, width) = (header.format.per_record(), header.format.width());
    let channels = header.channels.len();
    let mut record = [0u8; 80];
    let mut values: Vec<f64> = Vec::with_capacity(channels);
    let mut rows = 0usize;
    let mut records = 0usize;
    // Rows of NaN only are held back: at the end they may be the last record's padding.
    let mut nan_rows = 0usize;
    loop {
        if header.rows == Some(rows) {
            return match read_full(r, &mut record)? {
                0 => Ok(rows),
                _ => Err(format!(
                    "more data than the {rows} cross sections the header's reference_line_end_u gives (after \
                     record {records})"
                )),
            };
        }
        let got = read_full(r, &mut record)?;
        if got == 0 {
            if header.rows.is_some() || rows == 0 {
                return Err(truncated(header, rows));
            }
            let leftover = values.len() + nan_rows * channels;
            if leftover >= per && nan_rows > 0 {
                return Err(format!("cross section {} has no valid value (all NaN)", rows + 1));
            }
            if leftover >= per || values.iter().any(|x| !x.is_nan()) {
                return Err(truncated(header, rows));
            }
            return Ok(rows);
        }
        if got < 80 {
            return Err(format!("is truncated: its last data record (record {}) has {got} of 80 bytes", records + 1));
        }
        records += 1;
        for k in 0..per {
            let b = &record[k * width..(k + 1) * width];
            let x = match header.format {
                Format::Krbi => f32::from_be_bytes([b[0], b[1], b[2], b[3]]) as f64,
                _ => f64::from_be_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
            };
            if x.is_infinite() {
                return Err(format!("record {records}: number {} is infinite", k + 1));
            }
            values.push(x);
            if values.len() == channels {
                if header.rows.is_none() && values.iter().all(|x| x.is_nan()) {
                    nan_rows += 1;
                } else {
                    if nan_rows > 0 {
                        return Err(format!("cross section {} has no valid value (all NaN)", rows + 1));
                    }
                    if rows >= MAX_ROWS {
                        return Err(too_many());
                    }
                    row(rows, &values)?;
                    rows += 1;
                    if header.rows == Some(rows) {
                        values.clear();
                        break;
                    }
                }
                values.clear();
            }
        }
    }
}

/// Fills `buf` as far as the input goes; the number of bytes read.
fn read_full(r: &mut impl Read, buf: &mut [u8]) -> Result<usize, String> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(format!("cannot be read: {e}")),
        }
    }
    Ok(n)
}
