//! SI decomposition of every unit the variable table uses, for `<UnitDefinitions>`.

/// Exponents of kg, m, s, A, K (the base units the table needs) and display units.
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub rad: i32,
    /// `(name, factor)`: display value = factor * value
    pub display: &'static [(&'static str, f64)],
}

const fn u(name: &'static str, kg: i32, m: i32, s: i32, a: i32, k: i32) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        a,
        k,
        rad: 0,
        display: &[],
    }
}

pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "Pa",
        kg: 1,
        m: -1,
        s: -2,
        a: 0,
        k: 0,
        rad: 0,
        display: &[("bar", 1e-5), ("mbar", 1e-2)],
    },
    u("kg", 1, 0, 0, 0, 0),
    u("s", 0, 0, 1, 0, 0),
    UnitDef {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        k: 0,
        rad: 1,
        // revolutions per minute: 60 / (2*pi)
        display: &[("rpm", 9.549_296_585_513_72)],
    },
    u("kg/s", 1, 0, -1, 0, 0),
    u("K", 0, 0, 0, 0, 1),
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        a: 0,
        k: 0,
        rad: 0,
        display: &[("mm", 1e3), ("um", 1e6)],
    },
    u("m/s", 0, 1, -1, 0, 0),
    // the state derivatives' units
    u("Pa/s", 1, -1, -3, 0, 0),
    u("m/s2", 0, 1, -2, 0, 0),
    u("A/s", 0, 0, -1, 1, 0),
    u("m2", 0, 2, 0, 0, 0),
    u("m3", 0, 3, 0, 0, 0),
    u("A", 0, 0, 0, 1, 0),
    u("V", 1, 2, -3, -1, 0),
    u("N", 1, 1, -2, 0, 0),
    u("N/m", 1, 0, -2, 0, 0),
    u("N.s/m", 1, 0, -1, 0, 0),
    u("W/(m2.K)", 1, 0, -3, 0, -1),
    u("Ohm", 1, 2, -3, -2, 0),
    u("A/(V.s)", -1, -2, 2, 2, 0),
    u("H", 1, 2, -2, -2, 0),
    u("J/(kg.K)", 0, 2, -2, 0, -1),
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        k: 0,
        rad: 1,
        display: &[],
    },
    UnitDef {
        name: "rad.s/m",
        kg: 0,
        m: -1,
        s: 1,
        a: 0,
        k: 0,
        rad: 1,
        display: &[],
    },
];

pub fn find(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}
