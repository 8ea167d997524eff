//! Integer selectors of the tables an FMU ships in its `resources/`, twins of its string parameter for the
//! importers that drop String parameter bindings (OMSimulator, fmpy's SSP master): `k` in 1 … n picks the k-th
//! shipped file, 0 stands for any other file (an absolute path), which only the string parameter can name.

use std::path::Path;

use fmi_cs::fmi2::{Model, ModelError, ModelResult};

/// The selector's value for `file`: its 1-based position in `shipped`, 0 for a file not among them.
pub fn index_of(shipped: &[&str], file: &str) -> i32 {
    shipped.iter().position(|s| *s == file).map_or(0, |k| k as i32 + 1)
}

/// The shipped file the selector `variable = index` picks; `None` for 0, which keeps the string parameter's file.
pub fn file_at(shipped: &[&'static str], variable: &str, index: i32) -> ModelResult<Option<&'static str>> {
    match index {
        0 => Ok(None),
        k if k >= 1 && (k as usize) <= shipped.len() => Ok(Some(shipped[k as usize - 1])),
        _ => Err(ModelError::invalid(variable, index, &rule(shipped))),
    }
}

/// "it must be 0 (…) or 1 to n (1 = a.csv, 2 = b.csv)": the rule as the log states it.
fn rule(shipped: &[&str]) -> String {
    let items: Vec<String> = shipped.iter().enumerate().map(|(k, s)| format!("{} = {s}", k + 1)).collect();
    format!("it must be 0 (the file the string parameter names) or 1 to {} ({})", shipped.len(), items.join(", "))
}

/// Checks what each FMU's `tests/shipped.rs` promises of its selector: `shipped` lists exactly the files under `dir`
/// (relative, `/`-separated) whose names end in `extension`, and the description of the variable `selector` of
/// `M` names each as "k = file". The error says what differs.
pub fn check_selector<M: Model>(dir: &Path, extension: &str, shipped: &[&str], selector: &str) -> Result<(), String> {
    let mut on_disk = Vec::new();
    list_files(dir, dir, extension, &mut on_disk).map_err(|e| format!("{}: {e}", dir.display()))?;
    on_disk.sort();
    let mut listed: Vec<String> = shipped.iter().map(|s| s.to_string()).collect();
    listed.sort();
    if listed != on_disk {
        return Err(format!("{selector} lists {listed:?}, {} holds {on_disk:?}", dir.display()));
    }
    let variable = M::variables().iter().find(|v| v.name == selector).ok_or(format!("no variable {selector}"))?;
    for (k, file) in shipped.iter().enumerate() {
        let item = format!("{} = {file}", k + 1);
        if !variable.description.contains(&item) {
            return Err(format!("the description of {selector} lacks {item:?}: {:?}", variable.description));
        }
    }
    Ok(())
}

/// The files under `dir` ending in `extension`, as paths relative to `root`.
fn list_files(root: &Path, dir: &Path, extension: &str, out: &mut Vec<String>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            list_files(root, &path, extension, out)?;
        } else if path.to_string_lossy().ends_with(extension) {
            let relative = path.strip_prefix(root).expect("under root").components();
            out.push(relative.map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHIPPED: &[&str] = &["a.csv", "b.csv"];

    #[test]
    fn the_selector_and_the_file_name_are_two_views_of_one_choice() {
        for (k, name) in SHIPPED.iter().enumerate() {
            let index = k as i32 + 1;
            assert_eq!(file_at(SHIPPED, "x.fileIndex", index).unwrap(), Some(*name));
            assert_eq!(index_of(SHIPPED, name), index);
        }
        assert_eq!(file_at(SHIPPED, "x.fileIndex", 0).unwrap(), None);
        assert_eq!(index_of(SHIPPED, "/elsewhere/a.csv"), 0);
    }

    #[test]
    fn an_index_past_the_list_names_the_variable_the_value_and_the_files() {
        for bad in [-1, 3, i32::MAX] {
            let e = file_at(SHIPPED, "x.fileIndex", bad).unwrap_err().message;
            assert_eq!(
                e,
                format!(
                    "x.fileIndex = {bad} is invalid: it must be 0 (the file the string parameter names) or 1 to 2 \
                     (1 = a.csv, 2 = b.csv)."
                )
            );
        }
    }
}
