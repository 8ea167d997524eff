//! A CRG writer for tests, benchmarks and generated roads: one grid in any of the four representations.
use std::io::{self, Write};

use crate::header::Format;

/// A regular grid to write: `z[row][section]` at u = start_u + row · increment and v = section_v[section].
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub start_u: f64,
    pub increment: f64,
    pub section_v: Vec<f64>,
    pub z: Vec<Vec<f64>>,
    /// Reference line slope per row (m/m), written as a data channel.
    pub slope: Option<Vec<f64>>,
    /// Reference line banking per row (m/m), written as a data channel.
    pub banking: Option<Vec<f64>>,
}

/// Writes `grid` as a CRG file in `format`. Text formats need every number to fit its 10 or 20 characters
/// (an `InvalidInput` error otherwise); LRFI and KRBI store float32.
pub fn write_crg(w: &mut impl Write, grid: &Grid, format: Format) -> io::Result<()> {
    let rows = grid.z.len();
    writeln!(w, "$CT\nwritten by the crg crate\n$ROAD_CRG")?;
    writeln!(w, "reference_line_start_u = {:?}", grid.start_u)?;
    writeln!(w, "reference_line_end_u = {:?}", grid.start_u + grid.increment * rows.saturating_sub(1) as f64)?;
    writeln!(w, "reference_line_increment = {:?}", grid.increment)?;
    writeln!(w, "$\n$KD_DEFINITION\n#:{}", format.code())?;
    writeln!(w, "U:reference line u,m,{:?},{:?}", grid.start_u, grid.increment)?;
    if grid.slope.is_some() {
        writeln!(w, "D:reference line slope,m/m")?;
    }
    if grid.banking.is_some() {
        writeln!(w, "D:reference line banking,m/m")?;
    }
    for v in &grid.section_v {
        writeln!(w, "D:long section at v = {v:?},m")?;
    }
    writeln!(w, "$\n{}", "$".repeat(80))?;
    let (per, width) = (format.per_record(), format.width());
    let mut pending = Vec::with_capacity(80);
    for (row, z) in grid.z.iter().enumerate() {
        let channel = |c: &Option<Vec<f64>>| c.as_ref().map(|c| c[row]);
        let values = channel(&grid.slope).into_iter().chain(channel(&grid.banking)).chain(z.iter().copied());
        if format.is_text() {
            let mut line = String::with_capacity(80);
            for (k, x) in values.enumerate() {
                if k > 0 && k % per == 0 {
                    writeln!(w, "{line}")?;
                    line.clear();
                }
                line.push_str(&text_number(x, width, format == Format::Lrfi)?);
            }
            writeln!(w, "{line}")?;
        } else {
            for x in values {
                match format {
                    Format::Krbi => pending.extend_from_slice(&(x as f32).to_be_bytes()),
                    _ => pending.extend_from_slice(&x.to_be_bytes()),
                }
                if pending.len() == 80 {
                    w.write_all(&pending)?;
                    pending.clear();
                }
            }
        }
    }
    if !pending.is_empty() {
        while pending.len() < 80 {
            match format {
                Format::Krbi => pending.extend_from_slice(&f32::NAN.to_be_bytes()),
                _ => pending.extend_from_slice(&f64::NAN.to_be_bytes()),
            }
        }
        w.write_all(&pending)?;
    }
    Ok(())
}

/// One number right-aligned in `width` characters, the shortest text that reads back to the same value.
fn text_number(x: f64, width: usize, single: bool) -> io::Result<String> {
    if x.is_nan() {
        return Ok(format!("{:*<width$}", "*missing"));
    }
    let text = if single { format!("{:?}", x as f32) } else { format!("{x:?}") };
    let text = if text.len() <= width {
        text
    } else if single {
        format!("{:e}", x as f32)
    } else {
        format!("{x:e}")
    };
    if text.len() > width {
        return Err(io::Error::new(io::ErrorKind::InvalidInput, format!("{x} does not fit {width} characters")));
    }
    Ok(format!("{text:>width$}"))
}
