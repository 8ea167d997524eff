//! Integer selectors of the tables an FMU ships in its `resources/`, twins of its string parameter for the
//! importers that drop String parameter bindings (OMSimulator, fmpy's SSP master): `k` in 1 … n picks the k-th
//! shipped file, 0 stands for any other file (an absolute path), which only the string parameter can name.

use fmi2_cs::fmi2::{ModelError, ModelResult};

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
