//! `modelDescription.xml` and `documentation/index.html`, written from a model's variable table.
//!
//! Everything here is derived from [`Model::info`], [`Model::variables`] and `M::default()` (start values),
//! so the description, the documentation and the GUID change exactly when the table does. Output is
//! deterministic: table order, fixed float formatting (shortest text that parses back to the same `f64`),
//! 2-space indentation, trailing newline.
//!
//! The bodies of the `model-description` and `fmu-package` binaries are in [`cli`], generic over the model.

pub mod cli;
mod html;
pub mod markdown;
#[cfg(feature = "package")]
pub mod pages;
mod platforms;
mod table;
mod xml;
mod xml3;
mod xml_shared;

use crate::fmi2::Model;

pub use table::check;

/// The FMI layer's standard log categories (name, description), written before the model's own
/// [`crate::fmi2::ModelInfo::log_categories`] in `LogCategories`. One list, owned by the FMI layer, so the
/// description declares exactly the categories the layer accepts.
pub use crate::fmi2::STANDARD_LOG_CATEGORIES;

/// This crate and its version, for a model's [`crate::fmi2::ModelInfo::generation_tool`] when it wants to
/// name the layer rather than its own crate.
pub const GENERATION_TOOL: &str = concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION"));

/// The complete FMI 2.0 `modelDescription.xml` of `M`, with `guid` as its GUID (`M::guid()` is not called).
///
/// # Panics
/// If the table breaks an FMI 2.0 rule or its own cross references (see [`check`]); the message lists
/// every problem. Tables are static, so a test that writes the description catches this.
pub fn model_description_xml<M: Model>(guid: &str) -> String {
    let problems = check::<M>();
    assert!(
        problems.is_empty(),
        "the variable table of {} is inconsistent:\n  {}",
        M::info().model_name,
        problems.join("\n  ")
    );
    xml::write(M::info(), M::variables(), &M::default(), guid)
}

/// Name-based (v5) UUID of the description written with an empty GUID, as `{xxxxxxxx-xxxx-...}`:
/// it changes exactly when the description's content changes.
pub fn guid<M: Model>() -> String {
    braced_guid::<M>().as_str().to_owned()
}

/// [`guid`] held inline, for the `static` cache behind `Model::guid`: a cached `String` would stay on the heap,
/// unreachable, each time the library is unloaded.
pub fn braced_guid<M: Model>() -> BracedGuid {
    // Namespace: the v5 UUID of a fixed URN in the URL namespace (fixed forever: it names the crate this
    // layer grew up in, and changing it would change every model's GUID).
    let namespace = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, b"urn:vehicle-ride:modelDescription");
    let xml = model_description_xml::<M>("");
    let mut text = [0; uuid::fmt::Braced::LENGTH];
    uuid::Uuid::new_v5(&namespace, xml.as_bytes()).braced().encode_lower(&mut text);
    BracedGuid(text)
}

/// A GUID's text in braces, 38 ASCII bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BracedGuid([u8; uuid::fmt::Braced::LENGTH]);

impl BracedGuid {
    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.0).expect("a UUID's text is ASCII")
    }
}

/// The variable table as Markdown (name, causality and variability, type, unit, start, description).
pub fn variables_markdown<M: Model>() -> String {
    markdown::write(M::info(), M::variables(), &M::default())
}

/// Self-contained `documentation/index.html` (inline CSS, no scripts, no external links) from the same table.
pub fn documentation_html<M: Model>() -> String {
    html::write(M::info(), M::variables(), &M::default(), &guid::<M>())
}

/// The complete FMI 3.0 `modelDescription.xml` of `M`, with `instantiation_token` as its `instantiationToken`
/// (the same token as the 2.0 description's GUID, so the one library checks one token for both standards).
///
/// # Panics
/// As [`model_description_xml`], and when two variables share an FMI 3.0 value reference.
pub fn model_description_xml3<M: Model>(instantiation_token: &str) -> String {
    let mut problems = check::<M>();
    problems.extend(xml3::value_reference_clashes(M::variables()));
    assert!(
        problems.is_empty(),
        "the variable table of {} is inconsistent:\n  {}",
        M::info().model_name,
        problems.join("\n  ")
    );
    xml3::write(M::info(), M::variables(), &M::default(), instantiation_token)
}
