//! One error type: a sentence that names the file and what is wrong in it.
use std::fmt;

/// Why a CRG file was refused: `file` is the name it was opened by, `message` one sentence (no file name),
/// `refusal` what it is about, for a caller that names its own variables.
#[derive(Clone, Debug, PartialEq)]
pub struct CrgError {
    pub file: String,
    pub message: String,
    pub refusal: Refusal,
}

/// What a [`CrgError`] refuses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Refusal {
    /// The file: missing, unreadable, or not a CRG file this reader takes.
    File,
    /// A valid file, but the track asked for (`Keep::Track(v)`, m) lies outside its long sections `v_min … v_max`.
    TrackOutside { v: f64, v_min: f64, v_max: f64 },
}

impl CrgError {
    /// The refusal as one sentence naming the caller's variable: `v_variable` for a track outside the data,
    /// `file_variable` for the file.
    pub fn sentence(&self, file_variable: &str, v_variable: &str) -> String {
        match self.refusal {
            Refusal::TrackOutside { v, v_min, v_max } => {
                format!("{v_variable} = {v} m lies outside the data of {} in v ({v_min} … {v_max} m).", self.file)
            }
            Refusal::File => format!("{file_variable}: {self}."),
        }
    }
}

impl fmt::Display for CrgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "OpenCRG file '{}': {}", self.file, self.message)
    }
}

impl std::error::Error for CrgError {}

/// Longest excerpt of file content quoted in a message, in characters before escaping.
pub const EXCERPT_CHARS: usize = 24;

/// A short, escaped excerpt of what was found: the file may be any file, so never a whole line, never raw bytes.
pub fn excerpt(bytes: &[u8]) -> String {
    let cut = &bytes[..bytes.len().min(EXCERPT_CHARS)];
    let mut s: String = cut.iter().flat_map(|b| std::ascii::escape_default(*b)).map(char::from).collect();
    if bytes.len() > EXCERPT_CHARS {
        s.push('…');
    }
    format!("\"{s}\"")
}
