//! The parts of `modelDescription.xml` that FMI 2.0 and FMI 3.0 write alike (units, enumeration items, log
//! categories, the default experiment, number formatting), as serde structs in the schemas' element order.

use super::STANDARD_LOG_CATEGORIES;
use crate::fmi2::{EnumType, ModelInfo};
use serde::Serialize;

/// XML `xs:double` text that parses back to the same `f64`: Rust's shortest round-trip digits, in
/// exponent form for very small or very large magnitudes; `INF`, `-INF`, `NaN` for the rest.
pub(crate) fn fmt_f64(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.to_owned()
    } else if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e15) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

pub(super) fn non_empty(s: &str) -> Option<&str> {
    (!s.is_empty()).then_some(s)
}

#[derive(Serialize)]
pub(super) struct UnitDefinitions<'a> {
    #[serde(rename = "Unit")]
    units: Vec<Unit<'a>>,
}

#[derive(Serialize)]
pub(super) struct Unit<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnit<'a>>,
}

/// Exponents of the SI base units; zero exponents are left out (an empty `<BaseUnit/>` is dimensionless).
#[derive(Serialize)]
pub(super) struct BaseUnit {
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i8>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i8>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i8>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i8>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i8>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i8>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i8>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i8>,
}

#[derive(Serialize)]
pub(super) struct DisplayUnit<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
pub(super) struct Item<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
}

#[derive(Serialize)]
pub(super) struct LogCategories<'a> {
    #[serde(rename = "Category")]
    categories: Vec<Category<'a>>,
}

#[derive(Serialize)]
pub(super) struct Category<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
}

#[derive(Serialize)]
pub(super) struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

/// `UnitDefinitions`, or `None` for a model without units.
pub(super) fn unit_definitions(info: &ModelInfo) -> Option<UnitDefinitions<'_>> {
    (!info.units.is_empty()).then(|| UnitDefinitions {
        units: info
            .units
            .iter()
            .map(|u| Unit {
                name: u.name,
                base_unit: BaseUnit {
                    factor: (u.factor != 1.0).then(|| fmt_f64(u.factor)),
                    kg: base_exponent(u.base[0]),
                    m: base_exponent(u.base[1]),
                    s: base_exponent(u.base[2]),
                    a: base_exponent(u.base[3]),
                    k: base_exponent(u.base[4]),
                    mol: base_exponent(u.base[5]),
                    cd: base_exponent(u.base[6]),
                    rad: base_exponent(u.base[7]),
                },
                display_units: u
                    .display_units
                    .iter()
                    .map(|d| DisplayUnit {
                        name: d.name,
                        factor: fmt_f64(d.factor),
                        offset: (d.offset != 0.0).then(|| fmt_f64(d.offset)),
                    })
                    .collect(),
            })
            .collect(),
    })
}

fn base_exponent(e: i8) -> Option<i8> {
    (e != 0).then_some(e)
}

/// The items of an enumeration type.
pub(super) fn items(e: &EnumType) -> Vec<Item<'_>> {
    e.items.iter().map(|i| Item { name: i.name, value: i.value, description: non_empty(i.description) }).collect()
}

/// `LogCategories`: the layer's standard categories, then the model's own.
pub(super) fn log_categories(info: &ModelInfo) -> Option<LogCategories<'_>> {
    let categories: Vec<Category> = STANDARD_LOG_CATEGORIES
        .iter()
        .chain(info.log_categories)
        .map(|(name, description)| Category { name, description: non_empty(description) })
        .collect();
    (!categories.is_empty()).then_some(LogCategories { categories })
}

pub(super) fn default_experiment(info: &ModelInfo) -> DefaultExperiment {
    let de = info.default_experiment;
    DefaultExperiment {
        start_time: fmt_f64(de.start_time),
        stop_time: fmt_f64(de.stop_time),
        step_size: fmt_f64(de.step_size),
    }
}

/// The document's text: XML declaration, 2-space indentation, trailing newline.
pub(super) fn document(doc: &impl Serialize) -> String {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser).expect("the model description serializes (all names are valid XML names)");
    let mut out = String::with_capacity(body.len() + 64);
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&body);
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::fmt_f64;

    #[test]
    fn floats_round_trip() {
        for x in [
            0.0,
            -0.0,
            1.0,
            16.6667,
            256e-6,
            1e-300,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            0.1 + 0.2,
            1e15,
            123456789.123,
            -3.6e-5,
            1.0 / 3.0,
        ] {
            let s = fmt_f64(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x} -> {s}");
        }
        assert_eq!(fmt_f64(f64::INFINITY), "INF");
        assert_eq!(fmt_f64(f64::NEG_INFINITY), "-INF");
        assert_eq!(fmt_f64(f64::NAN), "NaN");
        assert_eq!(fmt_f64(1013.0), "1013");
        assert_eq!(fmt_f64(0.001), "0.001");
        assert_eq!(fmt_f64(256e-6), "0.000256");
        assert_eq!(fmt_f64(1e-5), "1e-5");
    }
}
