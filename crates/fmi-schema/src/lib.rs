//! The modelDescription.xml of FMI 2.0 ([`fmi2`]) and FMI 3.0 ([`fmi3`]) as serde types, read
//! and written with quick-xml: one model of the file for the project's exporters (the `fmi2`
//! and `fmi3` crates write their FMUs' descriptions with it) and for the master `cosim` (which
//! reads foreign FMUs with it).
//!
//! - Reading (`from_xml`, serde's `Deserialize` for every type) is the feature `read`: the
//!   master and the tests read, the FMUs only write their own description, and their builds
//!   (six targets) skip the deserializers, about two thirds of this crate's compile time.
//! - Reading is tolerant: unknown attributes and elements (vendor annotations, Model Exchange
//!   details, later additions to the standard) are skipped, never an error.
//! - Writing is the serializer's: the struct fields' order is the attribute and element order,
//!   optional attributes left out when `None`, two-space indentation, empty elements
//!   self-closed (`<BaseUnit m="1"/>`), `&`, `<`, `>` and `"` escaped in attribute values.
//! - Numbers: `xs:double` is written as FMI 2.0 files of the project always had it (the
//!   shortest round-trip form with `{:?}`: `1000.0`, see [`xs_double`]) and as FMI 3.0 files
//!   always had it (with `{}`: `1000`, see [`fmi3::xs`]); both read `INF`, `-INF` and `NaN`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod fmi2;
pub mod fmi3;
pub mod xs_double;

use serde::Serialize;

/// Errors of reading or writing a modelDescription.
#[derive(Debug, thiserror::Error)]
pub enum SchemaError {
    /// The XML is malformed or does not match the schema (a required attribute is missing, a
    /// value has the wrong type).
    #[error("modelDescription.xml could not be parsed: {0}")]
    Parse(String),
    /// The description could not be serialized to XML.
    #[error("modelDescription.xml could not be written: {0}")]
    Write(String),
}

/// `value` as an XML document: the serializer's output (the root element `root`, indented by
/// two spaces, `&<>"` escaped in attribute values) between the XML declaration line and a
/// final newline, which are the only bytes not the serializer's.
fn to_document<T: Serialize>(value: &T, root: &str) -> Result<String, SchemaError> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some(root))
        .map_err(|e| SchemaError::Write(e.to_string()))?;
    ser.indent(' ', 2);
    // quick-xml's default, stated: `'` stays as it is (descriptions use it).
    ser.set_quote_level(quick_xml::se::QuoteLevel::Partial);
    value
        .serialize(ser)
        .map_err(|e| SchemaError::Write(e.to_string()))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Parses a document into `T` (quick-xml's deserializer: unknown attributes and elements are
/// skipped).
#[cfg(feature = "read")]
fn from_document<T: serde::de::DeserializeOwned>(xml: &str) -> Result<T, SchemaError> {
    quick_xml::de::from_str(xml).map_err(|e| SchemaError::Parse(e.to_string()))
}
