//! `documentation/index.html`: one self-contained page (inline CSS, no scripts, no links out) written
//! from the variable table. Every text from the table is HTML-escaped.

use super::table::{causality_str, effective_initial, has_start, initial_str, variability_str};
use super::xml_shared::fmt_f64;
use super::STANDARD_LOG_CATEGORIES;
use crate::fmi2::{Causality, Kind, ModelInfo, Variable};
use std::fmt::Write;

/// Escapes `& < > " '` for text and attribute values.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

pub(crate) const CSS: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:2em auto;max-width:80em;padding:0 1em;color:#222;line-height:1.4}
h1{margin-bottom:.2em}h2{margin-top:2em;border-bottom:1px solid #ccc}h3{margin-top:1.5em}
table{border-collapse:collapse;width:100%;margin:.5em 0;font-size:.92em}
th,td{border:1px solid #ddd;padding:.3em .5em;text-align:left;vertical-align:top}
th{background:#f3f3f3}tr:nth-child(even) td{background:#fafafa}
code{font-family:ui-monospace,Menlo,Consolas,monospace;font-size:.95em}
td.num{text-align:right;font-family:ui-monospace,Menlo,Consolas,monospace;white-space:nowrap}
dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dt{font-weight:600}dd{margin:0}
.muted{color:#777}
";

const GROUPS: &[(Causality, &str)] = &[
    (Causality::Parameter, "Parameters"),
    (Causality::CalculatedParameter, "Calculated parameters"),
    (Causality::Input, "Inputs"),
    (Causality::Output, "Outputs"),
    (Causality::Local, "Local variables"),
    (Causality::Independent, "Independent variable"),
];

fn opt_f64(x: Option<f64>) -> String {
    x.map(fmt_f64).unwrap_or_default()
}

fn opt_i32(x: Option<i32>) -> String {
    x.map(|x| x.to_string()).unwrap_or_default()
}

fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// A Binary start value for people: empty, or its length.
pub(crate) fn binary_start(bytes: &[u8]) -> String {
    if bytes.is_empty() {
        "empty".into()
    } else {
        format!("{} bytes", bytes.len())
    }
}

struct Row {
    ty: String,
    unit: String,
    start: String,
    min: String,
    max: String,
}

fn row<M>(v: &Variable<M>, info: &ModelInfo, default: &M) -> Row {
    let start = has_start(v);
    match &v.kind {
        Kind::Real { unit, display_unit, min, max, get, .. } => Row {
            ty: "Real".into(),
            unit: match (unit, display_unit) {
                (Some(u), Some(d)) => format!("{} ({})", escape(u), escape(d)),
                (Some(u), None) => escape(u),
                _ => String::new(),
            },
            start: if start { fmt_f64(get(default)) } else { String::new() },
            min: opt_f64(*min),
            max: opt_f64(*max),
        },
        Kind::Integer { min, max, get, .. } => Row {
            ty: "Integer".into(),
            unit: String::new(),
            start: if start { get(default).to_string() } else { String::new() },
            min: opt_i32(*min),
            max: opt_i32(*max),
        },
        Kind::Enumeration { type_name, get, .. } => {
            let start = if start {
                let value = get(default);
                let item = info
                    .enum_types
                    .iter()
                    .find(|e| e.name == *type_name)
                    .and_then(|e| e.items.iter().find(|i| i.value == value));
                match item {
                    Some(i) => format!("{} ({value})", escape(i.name)),
                    None => value.to_string(),
                }
            } else {
                String::new()
            };
            Row {
                ty: format!("Enumeration <a href=\"#type-{0}\">{0}</a>", escape(type_name)),
                unit: String::new(),
                start,
                min: String::new(),
                max: String::new(),
            }
        }
        Kind::Boolean { get, .. } => Row {
            ty: "Boolean".into(),
            unit: String::new(),
            start: if start { get(default).to_string() } else { String::new() },
            min: String::new(),
            max: String::new(),
        },
        Kind::String { get, .. } => Row {
            ty: "String".into(),
            unit: String::new(),
            start: if start { format!("\"{}\"", escape(get(default))) } else { String::new() },
            min: String::new(),
            max: String::new(),
        },
        Kind::Binary { get, .. } => Row {
            ty: "Binary".into(),
            unit: String::new(),
            start: if start { binary_start(get(default)) } else { String::new() },
            min: String::new(),
            max: String::new(),
        },
    }
}

pub(crate) fn write<M>(info: &ModelInfo, vars: &[Variable<M>], default: &M, guid: &str) -> String {
    let mut h = String::new();
    let name = escape(info.model_name);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{name} — FMI 2.0 Co-Simulation FMU</title>\n<style>\n{CSS}</style>\n</head>\n<body>\n"
    );
    let _ = writeln!(h, "<h1>{name}</h1>");
    if !info.description.is_empty() {
        let _ = writeln!(h, "<p>{}</p>", escape(info.description));
    }
    let _ = writeln!(h, "<dl>");
    for (k, v) in [
        ("FMI version", "2.0 Co-Simulation".to_owned()),
        ("Model identifier", format!("<code>{}</code>", escape(info.model_identifier))),
        ("Version", escape(info.version)),
        ("Author", escape(info.author)),
        ("License", escape(info.license)),
        ("GUID", format!("<code>{}</code>", escape(guid))),
        ("Generated by", escape(info.generation_tool)),
    ] {
        if !v.is_empty() {
            let _ = writeln!(h, "<dt>{k}</dt><dd>{v}</dd>");
        }
    }
    let _ = writeln!(h, "</dl>");

    // Contents
    let _ = writeln!(h, "<h2>Variables</h2>");
    let _ = writeln!(
        h,
        "<p class=\"muted\">{} variables. Units are SI; the display unit, where there is one, is in parentheses. \
         Start values are the defaults of the FMU as instantiated.</p>",
        vars.len()
    );
    for (causality, title) in GROUPS {
        let group: Vec<&Variable<M>> = vars.iter().filter(|v| v.causality == *causality).collect();
        if group.is_empty() {
            continue;
        }
        let _ = writeln!(h, "<h3 id=\"{}\">{title} ({})</h3>", causality_str(*causality), group.len());
        let _ = writeln!(
            h,
            "<table>\n<thead><tr><th>Name</th><th>Causality</th><th>Variability</th><th>Initial</th><th>Type</th>\
             <th>Unit</th><th>Start</th><th>Min</th><th>Max</th><th>Description</th></tr></thead>\n<tbody>"
        );
        for v in group {
            let r = row(v, info, default);
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
                 <td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td></tr>",
                escape(v.name),
                causality_str(v.causality),
                variability_str(v.variability),
                effective_initial(v).map(initial_str).unwrap_or(""),
                r.ty,
                r.unit,
                r.start,
                r.min,
                r.max,
                escape(v.description),
            );
        }
        let _ = writeln!(h, "</tbody>\n</table>");
    }

    if !info.enum_types.is_empty() {
        let _ = writeln!(h, "<h2>Enumeration types</h2>");
        for e in info.enum_types {
            let _ = writeln!(h, "<h3 id=\"type-{0}\">{0}</h3>", escape(e.name));
            if !e.description.is_empty() {
                let _ = writeln!(h, "<p>{}</p>", escape(e.description));
            }
            let _ = writeln!(
                h,
                "<table>\n<thead><tr><th>Value</th><th>Name</th><th>Description</th></tr></thead>\n<tbody>"
            );
            for i in e.items {
                let _ = writeln!(
                    h,
                    "<tr><td class=\"num\">{}</td><td><code>{}</code></td><td>{}</td></tr>",
                    i.value,
                    escape(i.name),
                    escape(i.description)
                );
            }
            let _ = writeln!(h, "</tbody>\n</table>");
        }
    }

    if !info.units.is_empty() {
        let _ = writeln!(h, "<h2>Units</h2>");
        let _ = writeln!(
            h,
            "<table>\n<thead><tr><th>Unit</th><th>SI base units</th><th>Display units (display = factor · value + offset)</th></tr></thead>\n<tbody>"
        );
        const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        for u in info.units {
            let base: Vec<String> = BASE
                .iter()
                .zip(u.base)
                .filter(|(_, e)| *e != 0)
                .map(|(b, e)| if e == 1 { b.to_string() } else { format!("{b}<sup>{e}</sup>") })
                .collect();
            let displays: Vec<String> = u
                .display_units
                .iter()
                .map(|d| {
                    let mut s = format!("{}: factor {}", escape(d.name), fmt_f64(d.factor));
                    if d.offset != 0.0 {
                        let _ = write!(s, ", offset {}", fmt_f64(d.offset));
                    }
                    s
                })
                .collect();
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td></tr>",
                escape(u.name),
                if base.is_empty() { "1".to_owned() } else { base.join("·") },
                displays.join("; ")
            );
        }
        let _ = writeln!(h, "</tbody>\n</table>");
    }

    let c = info.capabilities;
    let _ = writeln!(h, "<h2>Co-Simulation capabilities</h2>\n<table>\n<tbody>");
    for (k, v) in [
        ("canHandleVariableCommunicationStepSize", yes_no(c.can_handle_variable_communication_step_size).to_owned()),
        ("canInterpolateInputs", yes_no(c.can_interpolate_inputs).to_owned()),
        ("maxOutputDerivativeOrder", c.max_output_derivative_order.to_string()),
        ("canGetAndSetFMUstate", yes_no(c.can_get_and_set_fmu_state).to_owned()),
        ("canSerializeFMUstate", yes_no(c.can_serialize_fmu_state).to_owned()),
        ("providesDirectionalDerivative", yes_no(c.provides_directional_derivative).to_owned()),
        ("canBeInstantiatedOnlyOncePerProcess", "no".to_owned()),
        ("needsExecutionTool", "no".to_owned()),
    ] {
        let _ = writeln!(h, "<tr><th><code>{k}</code></th><td>{v}</td></tr>");
    }
    let _ = writeln!(h, "</tbody>\n</table>");

    let de = info.default_experiment;
    let _ = writeln!(
        h,
        "<h2>Default experiment</h2>\n<table>\n<tbody>\n\
         <tr><th>Start time</th><td class=\"num\">{} s</td></tr>\n\
         <tr><th>Stop time</th><td class=\"num\">{} s</td></tr>\n\
         <tr><th>Communication step size</th><td class=\"num\">{} s</td></tr>\n</tbody>\n</table>",
        fmt_f64(de.start_time),
        fmt_f64(de.stop_time),
        fmt_f64(de.step_size)
    );

    let _ = writeln!(
        h,
        "<h2>Log categories</h2>\n<table>\n<thead><tr><th>Name</th><th>Description</th></tr></thead>\n<tbody>"
    );
    for (n, d) in STANDARD_LOG_CATEGORIES.iter().chain(info.log_categories) {
        let _ = writeln!(h, "<tr><td><code>{}</code></td><td>{}</td></tr>", escape(n), escape(d));
    }
    let _ = writeln!(h, "</tbody>\n</table>");

    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    #[test]
    fn escapes() {
        assert_eq!(super::escape(r#"<a & "b" 'c'>"#), "&lt;a &amp; &quot;b&quot; &#39;c&#39;&gt;");
    }
}
