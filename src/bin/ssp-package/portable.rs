//! What an SSP needs so that every master runs it with all its parameters bound: OMSimulator takes only
//! identifiers as model, system and component names, and drops String parameter values (fmpy's SSP master cannot
//! set them either), so a package breaking either rule would run with a unit's default file there.

use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

/// The rules `file` (a .ssd or .ssv, named for the messages) breaks, one sentence each.
pub fn problems(file: &str, xml: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut reader = Reader::from_str(xml);
    let mut parameter: Option<String> = None;
    loop {
        let (element, empty) = match reader.read_event() {
            Ok(Event::Start(e)) => (e, false),
            Ok(Event::Empty(e)) => (e, true),
            Ok(Event::End(e)) => {
                if e.local_name().as_ref() == "Parameter" {
                    parameter = None;
                }
                continue;
            }
            Ok(Event::Eof) => break,
            Ok(_) => continue,
            Err(e) => {
                out.push(format!("{file} is no readable XML at byte {}: {e}", reader.error_position()));
                break;
            }
        };
        let name = element
            .try_get_attribute("name")
            .ok()
            .flatten()
            .and_then(|a| a.normalized_value(XmlVersion::Implicit1_0).ok().map(|v| v.into_owned()));
        match element.local_name().as_ref() {
            tag @ ("SystemStructureDescription" | "System" | "Component") => {
                let name = name.unwrap_or_default();
                if !is_identifier(&name) {
                    out.push(format!(
                        "{file}: {tag} name = \"{name}\" is no identifier ([A-Za-z_][A-Za-z0-9_]*), which OMSimulator requires"
                    ));
                }
            }
            "Parameter" if !empty => parameter = name,
            "String" if parameter.is_some() => out.push(format!(
                "{file}: parameter {} is bound to a String, which OMSimulator drops and fmpy's SSP master cannot set; \
                 bind an Integer selector instead",
                parameter.as_deref().unwrap_or_default()
            )),
            _ => {}
        }
    }
    out
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<ssd:SystemStructureDescription xmlns:ssd="s" xmlns:ssv="v" name="ride_on_road" version="1.0">
  <ssd:System name="ride_on_road"><ssd:Elements><ssd:Component name="RoadProfile" source="r.fmu">
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p">
      <ssv:Parameters><ssv:Parameter name="profile.fileIndex"><ssv:Integer value="1"/></ssv:Parameter></ssv:Parameters>
    </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:Component></ssd:Elements></ssd:System></ssd:SystemStructureDescription>"#;

    #[test]
    fn a_portable_description_passes() {
        assert_eq!(problems("SystemStructure.ssd", SSD), Vec::<String>::new());
    }

    #[test]
    fn dashed_names_and_string_bindings_are_named() {
        let bad = SSD.replace("name=\"ride_on_road\" version", "name=\"ride-on-road\" version").replace(
            r#"name="profile.fileIndex"><ssv:Integer value="1"/>"#,
            r#"name="profile.file"><ssv:String value="bump.csv"/>"#,
        );
        assert_eq!(
            problems("SystemStructure.ssd", &bad),
            [
                "SystemStructure.ssd: SystemStructureDescription name = \"ride-on-road\" is no identifier \
                 ([A-Za-z_][A-Za-z0-9_]*), which OMSimulator requires",
                "SystemStructure.ssd: parameter profile.file is bound to a String, which OMSimulator drops and \
                 fmpy's SSP master cannot set; bind an Integer selector instead",
            ]
        );
        assert!(!is_identifier("") && !is_identifier("1a") && is_identifier("_a1"));
    }
}
