//! Attribute values of FMI 3.0 files: `xs:double` and `xs:float` as the project's FMI 3.0
//! files write them (`{}`, the shortest round-trip form without a forced `.0`: `1000`,
//! `0.001`; `INF`, `-INF`, `NaN`), `xs:boolean` (`true`/`false`, read also `1`/`0`), the
//! integer types, and the space-separated lists (`xs:list`) that start values and
//! dependencies are.

use serde::Serializer;
#[cfg(feature = "read")]
use serde::{Deserialize, Deserializer};

/// A value of an attribute, in its XML lexical form.
pub trait Value: Sized {
    /// Parses the lexical form (surrounding white space allowed).
    fn parse(s: &str) -> Result<Self, String>;
    /// The lexical form the project writes.
    fn format(&self) -> String;
}

/// Formats an `xs:double` as the project's FMI 3.0 files write it: `INF`, `-INF`, `NaN`, else
/// `{}` (the shortest form that reads back to the same value, without exponent).
pub fn format(v: f64) -> String {
    if v == f64::INFINITY {
        "INF".into()
    } else if v == f64::NEG_INFINITY {
        "-INF".into()
    } else if v.is_nan() {
        "NaN".into()
    } else {
        format!("{v}")
    }
}

impl Value for f64 {
    fn parse(s: &str) -> Result<Self, String> {
        crate::xs_double::parse(s)
    }
    fn format(&self) -> String {
        format(*self)
    }
}

impl Value for f32 {
    fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "INF" | "+INF" | "inf" | "Infinity" => Ok(f32::INFINITY),
            "-INF" | "-inf" | "-Infinity" => Ok(f32::NEG_INFINITY),
            "NaN" | "nan" => Ok(f32::NAN),
            t => t
                .parse::<f32>()
                .map_err(|e| format!("'{t}' is not an xs:float: {e}")),
        }
    }
    fn format(&self) -> String {
        if self.is_finite() {
            format!("{self}")
        } else {
            format(f64::from(*self))
        }
    }
}

impl Value for bool {
    fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "true" | "1" => Ok(true),
            "false" | "0" => Ok(false),
            t => Err(format!("'{t}' is not an xs:boolean")),
        }
    }
    fn format(&self) -> String {
        self.to_string()
    }
}

impl Value for String {
    fn parse(s: &str) -> Result<Self, String> {
        Ok(s.to_string())
    }
    fn format(&self) -> String {
        self.clone()
    }
}

macro_rules! integer_values {
    ($($t:ty => $xsd:literal),* $(,)?) => {$(
        impl Value for $t {
            fn parse(s: &str) -> Result<Self, String> {
                let t = s.trim();
                t.parse::<$t>()
                    .map_err(|e| format!("'{t}' is not an {}: {e}", $xsd))
            }
            fn format(&self) -> String {
                self.to_string()
            }
        }
    )*};
}

integer_values!(
    i8 => "xs:byte", u8 => "xs:unsignedByte", i16 => "xs:short", u16 => "xs:unsignedShort",
    i32 => "xs:int", u32 => "xs:unsignedInt", i64 => "xs:long", u64 => "xs:unsignedLong",
);

/// Serde `with` for an optional attribute of a [`Value`] type.
pub(crate) mod opt {
    use super::*;

    pub fn serialize<T: Value, S: Serializer>(v: &Option<T>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(v) => s.serialize_str(&v.format()),
            None => s.serialize_none(),
        }
    }

    #[cfg(feature = "read")]
    pub fn deserialize<'de, T: Value, D: Deserializer<'de>>(d: D) -> Result<Option<T>, D::Error> {
        Option::<String>::deserialize(d)?
            .map(|s| T::parse(&s).map_err(serde::de::Error::custom))
            .transpose()
    }
}

/// Serde `with` for a list attribute (`start="1 2 3"`) whose absence and emptiness mean the
/// same: no values (an empty list is not written).
pub(crate) mod list {
    use super::*;

    pub fn serialize<T: Value, S: Serializer>(v: &[T], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&join(v))
    }

    #[cfg(feature = "read")]
    pub fn deserialize<'de, T: Value, D: Deserializer<'de>>(d: D) -> Result<Vec<T>, D::Error> {
        split(&String::deserialize(d)?).map_err(serde::de::Error::custom)
    }

    pub(super) fn join<T: Value>(v: &[T]) -> String {
        v.iter().map(T::format).collect::<Vec<_>>().join(" ")
    }

    #[cfg(feature = "read")]
    pub(super) fn split<T: Value>(s: &str) -> Result<Vec<T>, String> {
        s.split_whitespace().map(T::parse).collect()
    }
}

/// Serde `with` for a list attribute whose absence differs from an empty list
/// (`dependencies`: absent = on everything, `""` = on nothing).
pub(crate) mod opt_list {
    use super::*;

    pub fn serialize<T: Value, S: Serializer>(v: &Option<Vec<T>>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(v) => s.serialize_str(&list::join(v)),
            None => s.serialize_none(),
        }
    }

    #[cfg(feature = "read")]
    pub fn deserialize<'de, T: Value, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Option<Vec<T>>, D::Error> {
        Option::<String>::deserialize(d)?
            .map(|s| list::split(&s).map_err(serde::de::Error::custom))
            .transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_are_written_without_a_forced_fraction_and_read_in_every_spelling() {
        assert_eq!(format(1000.0), "1000");
        assert_eq!(format(0.001), "0.001");
        assert_eq!(format(57.29577951308232), "57.29577951308232");
        assert_eq!(format(f64::NEG_INFINITY), "-INF");
        assert_eq!(<f64 as Value>::parse(" 1e-3 "), Ok(0.001));
        assert_eq!(<f64 as Value>::parse("INF"), Ok(f64::INFINITY));
        assert!(<f64 as Value>::parse("x").is_err());
        assert_eq!(
            <f32 as Value>::parse("0.1").map(|x| x.format()),
            Ok("0.1".into())
        );
    }

    #[test]
    fn booleans_and_integers_and_lists() {
        assert_eq!(<bool as Value>::parse("1"), Ok(true));
        assert_eq!(<bool as Value>::parse("false"), Ok(false));
        assert!(<bool as Value>::parse("yes").is_err());
        assert_eq!(list::split::<u8>(" 1 2\n3 "), Ok(vec![1, 2, 3]));
        assert!(
            list::split::<u8>("256")
                .unwrap_err()
                .contains("xs:unsignedByte")
        );
        assert_eq!(list::join(&[1.5, 2.0]), "1.5 2");
    }
}
