//! `xs:double` as the project's FMI 2.0 files write it: the shortest round-trip representation
//! with `{:?}` (`1000.0`, `0.001`), `INF`/`-INF`/`NaN`; read with the common spellings of the
//! special values. (FMI 3.0 files use [`crate::fmi3::xs`], which writes `1000`.)

use serde::Serializer;
#[cfg(feature = "read")]
use serde::{Deserialize, Deserializer};

/// Formats `v` as an `xs:double` attribute value (`INF`, `-INF`, `NaN`, else the shortest
/// round-trip form).
pub fn format(v: f64) -> String {
    if v == f64::INFINITY {
        "INF".into()
    } else if v == f64::NEG_INFINITY {
        "-INF".into()
    } else if v.is_nan() {
        "NaN".into()
    } else {
        // `{:?}` is the shortest representation that round-trips.
        format!("{v:?}")
    }
}

/// Parses an `xs:double` attribute value, accepting `INF`/`-INF`/`NaN` and common spellings of
/// them.
pub fn parse(s: &str) -> Result<f64, String> {
    match s.trim() {
        "INF" | "+INF" | "inf" | "Infinity" => Ok(f64::INFINITY),
        "-INF" | "-inf" | "-Infinity" => Ok(f64::NEG_INFINITY),
        "NaN" | "nan" => Ok(f64::NAN),
        t => t
            .parse::<f64>()
            .map_err(|e| format!("'{t}' is not an xs:double: {e}")),
    }
}

/// Serde `serialize_with` for an optional `xs:double` attribute.
pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => s.serialize_str(&format(*v)),
        None => s.serialize_none(),
    }
}

/// Serde `deserialize_with` for an optional `xs:double` attribute; an unparsable value is an
/// error.
#[cfg(feature = "read")]
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    let s: Option<String> = Option::deserialize(d)?;
    match s {
        None => Ok(None),
        Some(s) => parse(&s).map(Some).map_err(serde::de::Error::custom),
    }
}
