//! Two-column numeric tables (`x, y` per line, CSV) that the system FMUs (RoadProfile, DriveCycle) read from
//! their `resources/` folder. A table is at least two rows of finite numbers with strictly increasing `x`;
//! an optional first line that is not numeric is a header, `#` starts a comment line. Errors are one sentence
//! naming the string parameter, its value and the rule broken (with the line).

use std::path::{Path, PathBuf};

use fmi_cs::fmi2::{ModelError, ModelResult};

pub mod shipped;

/// The file `name` (the value of the string parameter `variable`) names: an absolute path as it is, a relative
/// one inside the FMU's resources folder, which the importer may not have given (`resource_dir` says why).
pub fn resolve(resource_dir: &Result<PathBuf, String>, variable: &str, name: &str) -> ModelResult<PathBuf> {
    if name.trim().is_empty() {
        return Err(ModelError::invalid(variable, "\"\"", "it must name a CSV file in the FMU's resources folder"));
    }
    if Path::new(name).is_absolute() {
        return Ok(PathBuf::from(name));
    }
    match resource_dir {
        Ok(dir) => Ok(dir.join(name)),
        Err(why) => Err(ModelError::new(format!(
            "{variable} = \"{name}\" cannot be read: {why}, and a relative name is looked up in the FMU's resources folder."
        ))),
    }
}

/// Reads the table `name` (value of `variable`) from `path`; `what` names the two columns for the messages.
pub fn read_table(path: &Path, variable: &str, name: &str, what: [&str; 2]) -> ModelResult<Vec<(f64, f64)>> {
    let fail = |line: Option<u64>, rule: String| {
        let at = line.map(|l| format!(" (line {l} of {})", path.display())).unwrap_or_default();
        ModelError::new(format!("{variable} = \"{name}\" is invalid: {rule}{at}."))
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_path(path)
        .map_err(|e| ModelError::new(format!("{variable} = \"{name}\" cannot be read: {e}.")))?;
    let mut rows: Vec<(f64, f64)> = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| fail(None, format!("it is no readable CSV ({e})")))?;
        let line = record.position().map(|p| p.line());
        let numbers: Vec<Option<f64>> = record.iter().map(|f| f.parse::<f64>().ok()).collect();
        if k == 0 && numbers.first().is_some_and(Option::is_none) {
            continue; // a header
        }
        let (x, y) = match numbers.as_slice() {
            [Some(x), Some(y)] => (*x, *y),
            _ => {
                return Err(fail(line, format!("every line must hold two numbers, {} and {}", what[0], what[1])));
            }
        };
        if !(x.is_finite() && y.is_finite()) {
            return Err(fail(line, "every value must be finite".to_owned()));
        }
        if let Some(&(last, _)) = rows.last() {
            if x <= last {
                return Err(fail(
                    line,
                    format!("{} must increase strictly from line to line ({x} after {last})", what[0]),
                ));
            }
        }
        rows.push((x, y));
    }
    if rows.len() < 2 {
        return Err(fail(None, format!("the table needs at least two rows, it has {}", rows.len())));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> (tempdir::Dir, PathBuf) {
        let dir = tempdir::Dir::new();
        let path = dir.0.join("t.csv");
        std::fs::write(&path, text).unwrap();
        (dir, path)
    }

    mod tempdir {
        pub struct Dir(pub std::path::PathBuf);
        impl Dir {
            pub fn new() -> Self {
                use std::sync::atomic::{AtomicU32, Ordering};
                static N: AtomicU32 = AtomicU32::new(0);
                let p = std::env::temp_dir().join(format!(
                    "fmu-tables-{}-{}",
                    std::process::id(),
                    N.fetch_add(1, Ordering::Relaxed)
                ));
                std::fs::create_dir_all(&p).unwrap();
                Self(p)
            }
        }
        impl Drop for Dir {
            fn drop(&mut self) {
                let _ = std::fs::remove_dir_all(&self.0);
            }
        }
    }

    const W: [&str; 2] = ["distance", "height"];

    #[test]
    fn header_comments_and_spaces_are_accepted() {
        let (_d, p) = write("distance_m, height_m\n# measured\n0, 0.001\n 0.5 ,-2e-3\n1,0\n");
        assert_eq!(read_table(&p, "f", "t.csv", W).unwrap(), vec![(0.0, 0.001), (0.5, -0.002), (1.0, 0.0)]);
    }

    #[test]
    fn broken_tables_name_the_line_and_the_rule() {
        for (text, rule) in [
            ("0,0\n0,1\n", "distance must increase strictly"),
            ("0,0\n1\n", "two numbers"),
            ("0,0\n1,x\n", "two numbers"),
            ("0,0\n1,inf\n", "finite"),
            ("0,0\n", "at least two rows"),
        ] {
            let (_d, p) = write(text);
            let e = read_table(&p, "road.file", "t.csv", W).unwrap_err().message;
            assert!(e.starts_with("road.file = \"t.csv\" is invalid: "), "{e}");
            assert!(e.contains(rule), "{text:?}: {e}");
        }
    }

    #[test]
    fn relative_names_need_the_resource_folder() {
        let dir: Result<PathBuf, String> = Ok("/r".into());
        assert_eq!(resolve(&dir, "f", "a.csv").unwrap(), PathBuf::from("/r/a.csv"));
        assert_eq!(resolve(&dir, "f", "/abs/a.csv").unwrap(), PathBuf::from("/abs/a.csv"));
        let none: Result<PathBuf, String> = Err("the importer passed no resource location (NULL)".into());
        let e = resolve(&none, "profile.file", "a.csv").unwrap_err().message;
        assert!(e.starts_with("profile.file = \"a.csv\" cannot be read: the importer passed no resource"), "{e}");
        assert!(resolve(&dir, "f", " ").unwrap_err().message.contains("must name a CSV file"));
    }
}
