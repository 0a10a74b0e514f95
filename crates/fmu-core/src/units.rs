//! SI units with base-unit exponents and the display units (mm, deg) the project uses.
//! A model names units by string; the modelDescription declares exactly the ones it uses.

/// Exponents of the SI base units (and rad), as in `<BaseUnit>`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BaseUnit {
    /// Exponent of kilogram.
    pub kg: i32,
    /// Exponent of metre.
    pub m: i32,
    /// Exponent of second.
    pub s: i32,
    /// Exponent of ampere.
    pub a: i32,
    /// Exponent of kelvin.
    pub k: i32,
    /// Exponent of mole.
    pub mol: i32,
    /// Exponent of candela.
    pub cd: i32,
    /// Exponent of radian.
    pub rad: i32,
}

/// A display unit: `value_display = factor * value + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    /// The display unit's name (e.g. `mm`, `deg`).
    pub name: &'static str,
    /// Factor from the unit to the display unit.
    pub factor: f64,
    /// Offset from the unit to the display unit.
    pub offset: f64,
}

/// A unit definition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// The unit's name as variables reference it (e.g. `m/s2`).
    pub name: &'static str,
    /// The unit in SI base units.
    pub base: BaseUnit,
    /// The display units declared for it.
    pub display: &'static [DisplayUnit],
}

const fn b(kg: i32, m: i32, s: i32, rad: i32) -> BaseUnit {
    BaseUnit {
        kg,
        m,
        s,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad,
    }
}

const DEG: f64 = 57.295_779_513_082_32; // 180 / pi

/// Every unit a model of this project may use.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "s",
        base: b(0, 0, 1, 0),
        display: &[DisplayUnit {
            name: "ms",
            factor: 1e3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "m",
        base: b(0, 1, 0, 0),
        display: &[DisplayUnit {
            name: "mm",
            factor: 1e3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "m/s",
        base: b(0, 1, -1, 0),
        display: &[DisplayUnit {
            name: "mm/s",
            factor: 1e3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "m/s2",
        base: b(0, 1, -2, 0),
        display: &[DisplayUnit {
            name: "mm/s2",
            factor: 1e3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "rad",
        base: b(0, 0, 0, 1),
        display: &[DisplayUnit {
            name: "deg",
            factor: DEG,
            offset: 0.0,
        }],
    },
    Unit {
        name: "rad/s",
        base: b(0, 0, -1, 1),
        display: &[DisplayUnit {
            name: "deg/s",
            factor: DEG,
            offset: 0.0,
        }],
    },
    Unit {
        name: "rad/s2",
        base: b(0, 0, -2, 1),
        display: &[DisplayUnit {
            name: "deg/s2",
            factor: DEG,
            offset: 0.0,
        }],
    },
    Unit {
        name: "N",
        base: b(1, 1, -2, 0),
        display: &[],
    },
    Unit {
        name: "N.m",
        base: b(1, 2, -2, 0),
        display: &[],
    },
    Unit {
        name: "N.s/m",
        base: b(1, 0, -1, 0),
        display: &[],
    },
    Unit {
        name: "N/m",
        base: b(1, 0, -2, 0),
        display: &[],
    },
    Unit {
        name: "N/(m.s)",
        base: b(1, 0, -3, 0),
        display: &[],
    },
    Unit {
        name: "kg",
        base: b(1, 0, 0, 0),
        display: &[],
    },
    Unit {
        name: "kg.m2",
        base: b(1, 2, 0, 0),
        display: &[],
    },
    Unit {
        name: "1/s",
        base: b(0, 0, -1, 0),
        display: &[],
    },
    Unit {
        name: "1/m",
        base: b(0, -1, 0, 0),
        display: &[DisplayUnit {
            name: "1/mm",
            factor: 1e-3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "kg/s",
        base: b(1, 0, -1, 0),
        display: &[],
    },
    Unit {
        name: "kg.s2/m2",
        base: b(1, -2, 2, 0),
        display: &[],
    },
    Unit {
        name: "kg/m2",
        base: b(1, -2, 0, 0),
        display: &[],
    },
    Unit {
        name: "Hz",
        base: b(0, 0, -1, 0),
        display: &[],
    },
];

/// Look a unit up by name.
pub fn find(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// The display unit the project uses for a unit (mm for m, deg for rad, ...), if any.
pub fn default_display(unit: &str) -> Option<&'static str> {
    find(unit)
        .and_then(|u| u.display.first())
        .map(|d| d.name)
        .filter(|n| *n != "ms" && *n != "1/mm")
}
