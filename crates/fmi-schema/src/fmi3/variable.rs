//! The variables of `<ModelVariables>`: one type per element (`<Float64>`, `<Int32>`, ...,
//! `<Clock>`), [`Variable`] for any of them in document order, their `<Dimension>`s, start
//! values and `<Alias>`es.
//!
//! Every type has the attributes of the standard (fmi3Variable.xsd) in the order the project's
//! writer puts them (name, valueReference, declaredType, description, causality, variability,
//! initial, then the type's own: quantity, unit, displayUnit, min, max, start, ...). `UInt64`
//! alone writes `start` before `min`/`max`: the order the structural parameter `n` has always
//! had in the project's files. A malformed `<Dimension>` is an error naming its variable.

#[cfg(feature = "read")]
use serde::{Deserialize, Deserializer};
use serde::{Serialize, Serializer};

use super::xs;

/// One `<Dimension>` of an array variable: exactly one of its attributes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// `start="n"`: the size is `n`.
    Start(u64),
    /// `valueReference="vr"`: the size is the value of that structural parameter (or
    /// constant).
    ValueReference(u32),
}

impl Serialize for Dimension {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("Dimension", 1)?;
        match self {
            Dimension::Start(n) => st.serialize_field("@start", n)?,
            Dimension::ValueReference(vr) => st.serialize_field("@valueReference", vr)?,
        }
        st.end()
    }
}

/// A `<Dimension>` as written, checked by [`RawDimension::check`] with its variable's name.
#[cfg(feature = "read")]
#[derive(Debug, Deserialize)]
struct RawDimension {
    #[serde(rename = "@start", default)]
    start: Option<String>,
    #[serde(rename = "@valueReference", default)]
    value_reference: Option<String>,
}

#[cfg(feature = "read")]
impl RawDimension {
    fn check(self, variable: &str) -> Result<Dimension, String> {
        match (self.start, self.value_reference) {
            (Some(s), None) => s
                .trim()
                .parse()
                .map(Dimension::Start)
                .map_err(|_| format!("variable '{variable}': bad <Dimension start=\"{s}\">")),
            (None, Some(r)) => r
                .trim()
                .parse()
                .map(Dimension::ValueReference)
                .map_err(|_| {
                    format!("variable '{variable}': bad <Dimension valueReference=\"{r}\">")
                }),
            _ => Err(format!(
                "variable '{variable}': a <Dimension> needs exactly one of start and valueReference"
            )),
        }
    }
}

/// An `<Alias>`: another name (and description, display unit) for the same variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct Alias {
    /// `name`: the alias's unique name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the alias means, if it differs from the variable's.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `displayUnit` (Float32/Float64 only): the display unit of the alias.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
}

/// A `<Start value="..."/>` of a String or Binary variable (one per array element).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct StartValue {
    /// `value`: the text (String) or hexadecimal bytes (Binary).
    #[serde(rename = "@value", default)]
    pub value: String,
}

/// Defines the arrayable variable types: the common head attributes, the type's own ones,
/// `<Dimension>`s, the type's own children, `<Alias>`es. The public type deserializes through
/// a private twin (`$rawname`, the same fields) whose `<Dimension>`s are still text, so that a
/// bad one is an error naming its variable.
macro_rules! arrayable {
    ($(
        $(#[$doc:meta])*
        $name:ident / $rawname:ident = $raw:literal, $variability:literal,
        { $( $(#[$m:meta])* $f:ident : $t:ty, )* }
        { $( $(#[$cm:meta])* $cf:ident : $ct:ty, )* }
    )*) => {
        $(
            $(#[$doc])*
            #[derive(Debug, Clone, PartialEq, Default, Serialize)]
            #[cfg_attr(feature = "read", derive(Deserialize))]
            #[serde(try_from = $raw)]
            pub struct $name {
                /// `name`: the variable's unique name.
                #[serde(rename = "@name")]
                pub name: String,
                /// `valueReference`: the handle passed to `fmi3Get*`/`fmi3Set*`.
                #[serde(rename = "@valueReference")]
                pub value_reference: u32,
                /// `declaredType`: the name of a type definition this variable uses.
                #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
                pub declared_type: Option<String>,
                /// `description`: what the variable means.
                #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
                pub description: Option<String>,
                /// `causality` as written; [`Variable::causality`] has the default (`local`).
                #[serde(rename = "@causality", default, skip_serializing_if = "Option::is_none")]
                pub causality: Option<String>,
                /// `variability` as written; [`Variable::variability`] has the default.
                #[serde(rename = "@variability", default, skip_serializing_if = "Option::is_none")]
                pub variability: Option<String>,
                /// `initial`: `exact`, `approx` or `calculated`; absent means the default of
                /// its causality and variability.
                #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
                pub initial: Option<String>,
                $( $(#[$m])* pub $f: $t, )*
                /// `canHandleMultipleSetPerTimeInstant` (Model Exchange inputs).
                #[serde(rename = "@canHandleMultipleSetPerTimeInstant", default, skip_serializing_if = "Option::is_none")]
                pub can_handle_multiple_set_per_time_instant: Option<bool>,
                /// `intermediateUpdate`: the value may be read or set in intermediate update mode.
                #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
                pub intermediate_update: Option<bool>,
                /// `previous`: the value reference of the variable holding the previous value
                /// (clocked states).
                #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
                pub previous: Option<u32>,
                /// `clocks`: the value references of the clocks the variable belongs to.
                #[serde(rename = "@clocks", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
                pub clocks: Vec<u32>,
                /// The `<Dimension>`s (none: a scalar).
                #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
                pub dimensions: Vec<Dimension>,
                $( $(#[$cm])* pub $cf: $ct, )*
                /// The `<Alias>`es.
                #[serde(rename = "Alias", default, skip_serializing_if = "Vec::is_empty")]
                pub aliases: Vec<Alias>,
            }

            impl $name {
                /// `variability` with the standard's default for this type.
                pub fn variability(&self) -> &str {
                    self.variability.as_deref().unwrap_or($variability)
                }
            }

            #[cfg(feature = "read")]
            impl TryFrom<$rawname> for $name {
                type Error = String;
                fn try_from(r: $rawname) -> Result<Self, String> {
                    let dimensions = r
                        .dimensions
                        .into_iter()
                        .map(|d| d.check(&r.name))
                        .collect::<Result<Vec<_>, _>>()?;
                    Ok($name {
                        name: r.name,
                        value_reference: r.value_reference,
                        declared_type: r.declared_type,
                        description: r.description,
                        causality: r.causality,
                        variability: r.variability,
                        initial: r.initial,
                        $( $f: r.$f, )*
                        can_handle_multiple_set_per_time_instant: r.can_handle_multiple_set_per_time_instant,
                        intermediate_update: r.intermediate_update,
                        previous: r.previous,
                        clocks: r.clocks,
                        dimensions,
                        $( $cf: r.$cf, )*
                        aliases: r.aliases,
                    })
                }
            }
        )*

        $(
            /// The type as read, `<Dimension>`s still text.
            #[cfg(feature = "read")]
            #[derive(Deserialize)]
            struct $rawname {
                #[serde(rename = "@name")]
                name: String,
                #[serde(rename = "@valueReference")]
                value_reference: u32,
                #[serde(rename = "@declaredType", default)]
                declared_type: Option<String>,
                #[serde(rename = "@description", default)]
                description: Option<String>,
                #[serde(rename = "@causality", default)]
                causality: Option<String>,
                #[serde(rename = "@variability", default)]
                variability: Option<String>,
                #[serde(rename = "@initial", default)]
                initial: Option<String>,
                $( $(#[$m])* $f: $t, )*
                #[serde(rename = "@canHandleMultipleSetPerTimeInstant", default)]
                can_handle_multiple_set_per_time_instant: Option<bool>,
                #[serde(rename = "@intermediateUpdate", default)]
                intermediate_update: Option<bool>,
                #[serde(rename = "@previous", default)]
                previous: Option<u32>,
                #[serde(rename = "@clocks", with = "xs::list", default)]
                clocks: Vec<u32>,
                #[serde(rename = "Dimension", default)]
                dimensions: Vec<RawDimension>,
                $( $(#[$cm])* $cf: $ct, )*
                #[serde(rename = "Alias", default)]
                aliases: Vec<Alias>,
            }
        )*
    };
}

/// The attributes of Float32/Float64 (fmi3RealBaseAttributes, the min/max/nominal of the type,
/// start, derivative, reinit), for `T` = `f32` or `f64`.
macro_rules! float_variable {
    ($(#[$doc:meta])* $name:ident / $rawname:ident = $raw:literal, $t:ty) => {
        arrayable! {
            $(#[$doc])*
            $name / $rawname = $raw, "continuous",
            {
                /// `quantity`: the physical quantity (e.g. `Angle`).
                #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
                quantity: Option<String>,
                /// `unit`: the name of a `<Unit>`; values passed through `fmi3Get/Set` are in it.
                #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
                unit: Option<String>,
                /// `displayUnit`: one of the unit's `<DisplayUnit>`s, for showing values.
                #[serde(rename = "@displayUnit", default, skip_serializing_if = "Option::is_none")]
                display_unit: Option<String>,
                /// `relativeQuantity`: the value is a difference (unit offsets do not apply).
                #[serde(rename = "@relativeQuantity", default, skip_serializing_if = "Option::is_none")]
                relative_quantity: Option<bool>,
                /// `unbounded`: the value may grow without bound (e.g. an angle of rotation).
                #[serde(rename = "@unbounded", default, skip_serializing_if = "Option::is_none")]
                unbounded: Option<bool>,
                /// `min`: the smallest allowed value, in `unit`.
                #[serde(rename = "@min", with = "xs::opt", default, skip_serializing_if = "Option::is_none")]
                min: Option<$t>,
                /// `max`: the largest allowed value, in `unit`.
                #[serde(rename = "@max", with = "xs::opt", default, skip_serializing_if = "Option::is_none")]
                max: Option<$t>,
                /// `nominal`: the order of magnitude of the value, for scaling.
                #[serde(rename = "@nominal", with = "xs::opt", default, skip_serializing_if = "Option::is_none")]
                nominal: Option<$t>,
                /// `start`: the initial value, one per element of an array (row-major); empty
                /// when absent.
                #[serde(rename = "@start", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
                start: Vec<$t>,
                /// `derivative`: the value reference of the state this variable is the
                /// derivative of.
                #[serde(rename = "@derivative", default, skip_serializing_if = "Option::is_none")]
                derivative: Option<u32>,
                /// `reinit`: the state can be reinitialized at an event.
                #[serde(rename = "@reinit", default, skip_serializing_if = "Option::is_none")]
                reinit: Option<bool>,
            }
            {}
        }
    };
}

/// An integer type: quantity, min, max, start (`UInt64`: start, min, max).
macro_rules! integer_variable {
    ($(#[$doc:meta])* $name:ident / $rawname:ident = $raw:literal, $t:ty) => {
        arrayable! {
            $(#[$doc])*
            $name / $rawname = $raw, "discrete",
            {
                /// `quantity`: the quantity of the value.
                #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
                quantity: Option<String>,
                /// `min`: the smallest allowed value.
                #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
                min: Option<$t>,
                /// `max`: the largest allowed value.
                #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
                max: Option<$t>,
                /// `start`: the initial value, one per element of an array (row-major); empty
                /// when absent.
                #[serde(rename = "@start", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
                start: Vec<$t>,
            }
            {}
        }
    };
}

float_variable!(
    /// A `<Float32>` variable.
    Float32Variable / RawFloat32 = "RawFloat32", f32
);
float_variable!(
    /// A `<Float64>` variable.
    Float64Variable / RawFloat64 = "RawFloat64", f64
);
integer_variable!(
    /// An `<Int8>` variable.
    Int8Variable / RawInt8 = "RawInt8", i8
);
integer_variable!(
    /// A `<UInt8>` variable.
    UInt8Variable / RawUInt8 = "RawUInt8", u8
);
integer_variable!(
    /// An `<Int16>` variable.
    Int16Variable / RawInt16 = "RawInt16", i16
);
integer_variable!(
    /// A `<UInt16>` variable.
    UInt16Variable / RawUInt16 = "RawUInt16", u16
);
integer_variable!(
    /// An `<Int32>` variable.
    Int32Variable / RawInt32 = "RawInt32", i32
);
integer_variable!(
    /// A `<UInt32>` variable.
    UInt32Variable / RawUInt32 = "RawUInt32", u32
);
integer_variable!(
    /// An `<Int64>` variable.
    Int64Variable / RawInt64 = "RawInt64", i64
);

arrayable! {
    /// A `<UInt64>` variable (`start` is written before `min`/`max`, see the module).
    UInt64Variable / RawUInt64 = "RawUInt64", "discrete",
    {
        /// `quantity`: the quantity of the value.
        #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
        quantity: Option<String>,
        /// `start`: the initial value, one per element of an array (row-major); empty when
        /// absent.
        #[serde(rename = "@start", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
        start: Vec<u64>,
        /// `min`: the smallest allowed value.
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        min: Option<u64>,
        /// `max`: the largest allowed value.
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        max: Option<u64>,
    }
    {}

    /// A `<Boolean>` variable.
    BooleanVariable / RawBoolean = "RawBoolean", "discrete",
    {
        /// `start`: the initial value, one per element of an array (row-major); empty when
        /// absent.
        #[serde(rename = "@start", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
        start: Vec<bool>,
    }
    {}

    /// A `<String>` variable; its start values are `<Start value="..."/>` children.
    StringVariable / RawString = "RawString", "discrete",
    {}
    {
        /// The `<Start>` children: one value per element of an array.
        #[serde(rename = "Start", default, skip_serializing_if = "Vec::is_empty")]
        start: Vec<StartValue>,
    }

    /// A `<Binary>` variable; its start values are `<Start value="hex"/>` children.
    BinaryVariable / RawBinary = "RawBinary", "discrete",
    {
        /// `mimeType`: the MIME type of the bytes (default `application/octet-stream`).
        #[serde(rename = "@mimeType", default, skip_serializing_if = "Option::is_none")]
        mime_type: Option<String>,
        /// `maxSize`: the largest number of bytes.
        #[serde(rename = "@maxSize", default, skip_serializing_if = "Option::is_none")]
        max_size: Option<u64>,
    }
    {
        /// The `<Start>` children: one value (hexadecimal) per element of an array.
        #[serde(rename = "Start", default, skip_serializing_if = "Vec::is_empty")]
        start: Vec<StartValue>,
    }

    /// An `<Enumeration>` variable (an Int64 on the wire); `declaredType` names its
    /// `<EnumerationType>` (required by the standard).
    EnumerationVariable / RawEnumeration = "RawEnumeration", "discrete",
    {
        /// `quantity`: the quantity of the value.
        #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
        quantity: Option<String>,
        /// `min`: the smallest allowed item value.
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        min: Option<i64>,
        /// `max`: the largest allowed item value.
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        max: Option<i64>,
        /// `start`: the initial item value, one per element of an array (row-major); empty
        /// when absent.
        #[serde(rename = "@start", with = "xs::list", default, skip_serializing_if = "Vec::is_empty")]
        start: Vec<i64>,
    }
    {}
}

/// A `<Clock>` variable (not arrayable, no `initial`).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ClockVariable {
    /// `name`: the variable's unique name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `valueReference`: the handle passed to `fmi3GetClock`/`fmi3SetClock`.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `declaredType`: the name of a `<ClockType>` this clock uses.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `description`: what the clock means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `causality` as written; [`Variable::causality`] has the default (`local`).
    #[serde(
        rename = "@causality",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub causality: Option<String>,
    /// `variability` as written (clocks are `discrete`).
    #[serde(
        rename = "@variability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variability: Option<String>,
    /// `canBeDeactivated`: the clock can be switched off.
    #[serde(
        rename = "@canBeDeactivated",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_deactivated: Option<bool>,
    /// `priority`: the order of clocks ticking at the same time (lower first).
    #[serde(rename = "@priority", default, skip_serializing_if = "Option::is_none")]
    pub priority: Option<u32>,
    /// `intervalVariability`: `constant`, `fixed`, `tunable`, `changing`, `countdown` or
    /// `triggered` (required by the standard).
    #[serde(
        rename = "@intervalVariability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_variability: Option<String>,
    /// `intervalDecimal`: the interval in s.
    #[serde(
        rename = "@intervalDecimal",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_decimal: Option<f64>,
    /// `shiftDecimal`: the shift of the first tick in s (default 0).
    #[serde(
        rename = "@shiftDecimal",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_decimal: Option<f64>,
    /// `supportsFraction`: interval and shift may be given as counter/resolution.
    #[serde(
        rename = "@supportsFraction",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub supports_fraction: Option<bool>,
    /// `resolution`: ticks per second of `intervalCounter` and `shiftCounter`.
    #[serde(
        rename = "@resolution",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub resolution: Option<u64>,
    /// `intervalCounter`: the interval in ticks of `resolution`.
    #[serde(
        rename = "@intervalCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_counter: Option<u64>,
    /// `shiftCounter`: the shift in ticks of `resolution` (default 0).
    #[serde(
        rename = "@shiftCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_counter: Option<u64>,
    /// `canHandleMultipleSetPerTimeInstant`.
    #[serde(
        rename = "@canHandleMultipleSetPerTimeInstant",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    /// `intermediateUpdate`.
    #[serde(
        rename = "@intermediateUpdate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub intermediate_update: Option<bool>,
    /// `previous`.
    #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
    pub previous: Option<u32>,
    /// `clocks`: the value references of the clocks this clock depends on.
    #[serde(
        rename = "@clocks",
        with = "xs::list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub clocks: Vec<u32>,
    /// The `<Alias>`es.
    #[serde(rename = "Alias", default, skip_serializing_if = "Vec::is_empty")]
    pub aliases: Vec<Alias>,
}

impl ClockVariable {
    /// `variability` with the standard's default (`discrete`).
    pub fn variability(&self) -> &str {
        self.variability.as_deref().unwrap_or("discrete")
    }
}

/// The enum of every variable element and the reading twin that skips unknown elements.
macro_rules! variables {
    ($($v:ident => $t:ident),* $(,)?) => {
        /// One variable of `<ModelVariables>`: the element name is the variant.
        #[derive(Debug, Clone, PartialEq, Serialize)]
        #[cfg_attr(feature = "read", derive(Deserialize))]
        pub enum Variable {
            $(
                #[doc = concat!("`<", stringify!($v), ">`.")]
                $v($t),
            )*
        }

        /// A variable as read: an element that is no variable of the standard is skipped.
        #[cfg(feature = "read")]
        #[derive(Deserialize)]
        enum ReadVariable {
            $( $v($t), )*
            #[serde(other)]
            Unknown,
        }

        #[cfg(feature = "read")]
        impl ReadVariable {
            fn known(self) -> Option<Variable> {
                match self {
                    $( ReadVariable::$v(v) => Some(Variable::$v(v)), )*
                    ReadVariable::Unknown => None,
                }
            }
        }

        impl Variable {
            /// The element name, e.g. `"Float64"`.
            pub fn type_name(&self) -> &'static str {
                match self {
                    $( Variable::$v(_) => stringify!($v), )*
                }
            }
            /// `name`.
            pub fn name(&self) -> &str {
                match self {
                    $( Variable::$v(v) => &v.name, )*
                }
            }
            /// `valueReference`.
            pub fn value_reference(&self) -> u32 {
                match self {
                    $( Variable::$v(v) => v.value_reference, )*
                }
            }
            /// `description`, if given.
            pub fn description(&self) -> Option<&str> {
                match self {
                    $( Variable::$v(v) => v.description.as_deref(), )*
                }
            }
            /// `declaredType`, if given.
            pub fn declared_type(&self) -> Option<&str> {
                match self {
                    $( Variable::$v(v) => v.declared_type.as_deref(), )*
                }
            }
            /// `causality` with the standard's default (`local`).
            pub fn causality(&self) -> &str {
                match self {
                    $( Variable::$v(v) => v.causality.as_deref().unwrap_or("local"), )*
                }
            }
            /// `variability` with the standard's default (`continuous` for Float32/Float64,
            /// else `discrete`).
            pub fn variability(&self) -> &str {
                match self {
                    $( Variable::$v(v) => v.variability(), )*
                }
            }
            /// The `<Alias>`es.
            pub fn aliases(&self) -> &[Alias] {
                match self {
                    $( Variable::$v(v) => &v.aliases, )*
                }
            }
        }
    };
}

variables!(
    Float32 => Float32Variable,
    Float64 => Float64Variable,
    Int8 => Int8Variable,
    UInt8 => UInt8Variable,
    Int16 => Int16Variable,
    UInt16 => UInt16Variable,
    Int32 => Int32Variable,
    UInt32 => UInt32Variable,
    Int64 => Int64Variable,
    UInt64 => UInt64Variable,
    Boolean => BooleanVariable,
    String => StringVariable,
    Binary => BinaryVariable,
    Enumeration => EnumerationVariable,
    Clock => ClockVariable,
);

impl Variable {
    /// `initial`, if given (a Clock has none).
    pub fn initial(&self) -> Option<&str> {
        macro_rules! arms {
            ($($v:ident),*) => {
                match self {
                    $( Variable::$v(v) => v.initial.as_deref(), )*
                    Variable::Clock(_) => None,
                }
            };
        }
        arms!(
            Float32,
            Float64,
            Int8,
            UInt8,
            Int16,
            UInt16,
            Int32,
            UInt32,
            Int64,
            UInt64,
            Boolean,
            String,
            Binary,
            Enumeration
        )
    }

    /// The `<Dimension>`s (empty: a scalar; a Clock is always one).
    pub fn dimensions(&self) -> &[Dimension] {
        macro_rules! arms {
            ($($v:ident),*) => {
                match self {
                    $( Variable::$v(v) => &v.dimensions, )*
                    Variable::Clock(_) => &[],
                }
            };
        }
        arms!(
            Float32,
            Float64,
            Int8,
            UInt8,
            Int16,
            UInt16,
            Int32,
            UInt32,
            Int64,
            UInt64,
            Boolean,
            String,
            Binary,
            Enumeration
        )
    }

    /// The start values in their lexical form, one per element (String and Binary: the
    /// `<Start value>`s); empty when none is given.
    pub fn start_values(&self) -> Vec<String> {
        use xs::Value;
        fn text<T: Value>(v: &[T]) -> Vec<String> {
            v.iter().map(T::format).collect()
        }
        match self {
            Variable::Float32(v) => text(&v.start),
            Variable::Float64(v) => text(&v.start),
            Variable::Int8(v) => text(&v.start),
            Variable::UInt8(v) => text(&v.start),
            Variable::Int16(v) => text(&v.start),
            Variable::UInt16(v) => text(&v.start),
            Variable::Int32(v) => text(&v.start),
            Variable::UInt32(v) => text(&v.start),
            Variable::Int64(v) => text(&v.start),
            Variable::UInt64(v) => text(&v.start),
            Variable::Boolean(v) => text(&v.start),
            Variable::Enumeration(v) => text(&v.start),
            Variable::String(v) => v.start.iter().map(|s| s.value.clone()).collect(),
            Variable::Binary(v) => v.start.iter().map(|s| s.value.clone()).collect(),
            Variable::Clock(_) => Vec::new(),
        }
    }
}

/// The `<ModelVariables>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelVariables {
    /// The variables in document order.
    #[serde(
        rename = "$value",
        default,
        deserialize_with = "known_variables",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub variables: Vec<Variable>,
}

#[cfg(feature = "read")]
fn known_variables<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Variable>, D::Error> {
    Ok(Vec::<ReadVariable>::deserialize(d)?
        .into_iter()
        .filter_map(ReadVariable::known)
        .collect())
}
