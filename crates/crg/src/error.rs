//! One error type: a sentence that names the file and what is wrong in it.
use std::fmt;

/// Why a CRG file was refused: `file` is the name it was opened by, `message` one sentence (no file name).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrgError {
    pub file: String,
    pub message: String,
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
