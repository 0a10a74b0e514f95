//! FMI 3.0 value references onto the engine's flat ones. VR 0 is the structural parameter
//! `n` (where the FMU has one); then one VR per table row in row order: a family over the
//! axes is ONE array variable of `n` elements, a scalar one variable, a block of k the k
//! scalars the model declares. Element `i` of the variable of row `r` is the flat (FMI 2.0)
//! value reference `table::family(rows, n, r.name).first + i`, so the engine keeps working on
//! flat stores. The layout is built when the instance is made and when configuration mode
//! ends (the only times `n` changes); the calls then look up and slice, never allocate.

use fmu_core::table::{Row, Size, family};
use fmu_core::variables::{VarType, Variable};

/// The FMI 3.0 type of a variable (its Get/Set family).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `Float64` (the table's Real).
    Float64,
    /// `Int32` (the table's Integer).
    Int32,
    /// `Enumeration`, accessed as `Int64`.
    Enumeration,
    /// `Boolean`.
    Boolean,
}

impl Kind {
    /// The kind of a table type.
    pub fn of(ty: VarType) -> Kind {
        match ty {
            VarType::Real => Kind::Float64,
            VarType::Integer => Kind::Int32,
            VarType::Enumeration(_) => Kind::Enumeration,
            VarType::Boolean => Kind::Boolean,
        }
    }
    /// The type name of the Get/Set family (`Float64`, `Int32`, `Int64`, `Boolean`).
    pub fn access_name(self) -> &'static str {
        match self {
            Kind::Float64 => "Float64",
            Kind::Int32 => "Int32",
            Kind::Enumeration => "Int64",
            Kind::Boolean => "Boolean",
        }
    }
}

/// One FMI 3.0 variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Var {
    /// Its value reference.
    pub vr: u32,
    /// Its name (the row's name; a block member's own name).
    pub name: String,
    /// The table row it comes from.
    pub row: usize,
    /// The first flat value reference of its elements.
    pub flat: u32,
    /// The number of elements (1 for a scalar).
    pub len: u32,
    /// An array (a family over the axes).
    pub array: bool,
    /// The FMI 3.0 type.
    pub kind: Kind,
}

/// The FMI 3.0 variables of a table for `n` axes.
#[derive(Clone, Debug)]
pub struct AxisLayout {
    /// The variables in VR order, from VR 1 (index `vr - 1`).
    pub vars: Vec<Var>,
    /// The number of axes.
    pub n: usize,
    /// Flat value references `0, 1, ..`: a variable's elements are a slice of it.
    ident: Vec<u32>,
    /// The FMI 3.0 VR of each flat value reference.
    of_flat: Vec<u32>,
}

impl AxisLayout {
    /// The layout of `rows` for `n` axes; `flat` is the model's flat table for `n` (it names
    /// and types the blocks' members).
    pub fn new(rows: &[Row], n: usize, flat: &[Variable]) -> AxisLayout {
        let mut vars = Vec::new();
        for (r, row) in rows.iter().enumerate() {
            let f = family(rows, n, row.name);
            let mut push = |name: String, flat_vr: u32, len: u32, array: bool, ty: VarType| {
                let vr = vars.len() as u32 + 1;
                vars.push(Var {
                    vr,
                    name,
                    row: r,
                    flat: flat_vr,
                    len,
                    array,
                    kind: Kind::of(ty),
                });
            };
            match row.size {
                Size::One => push(row.name.into(), f.first, 1, false, row.ty),
                Size::Axes => push(row.name.into(), f.first, f.len, true, row.ty),
                Size::Block(_) => {
                    for vr in f.vrs() {
                        let v = flat.iter().find(|v| v.vr == vr);
                        let (name, ty) = v.map_or((format!("{}[{vr}]", row.name), row.ty), |v| {
                            (v.name.clone(), v.ty)
                        });
                        push(name, vr, 1, false, ty);
                    }
                }
            }
        }
        let count = fmu_core::table::count(rows, n);
        let mut of_flat = vec![0; count as usize];
        for v in &vars {
            for k in v.flat..v.flat + v.len {
                of_flat[k as usize] = v.vr;
            }
        }
        AxisLayout {
            vars,
            n,
            ident: (0..count).collect(),
            of_flat,
        }
    }

    /// The variable at FMI 3.0 value reference `vr` (VR 0, the structural parameter, is not
    /// in the layout).
    #[inline]
    pub fn var(&self, vr: u32) -> Option<&Var> {
        self.vars.get((vr as usize).wrapping_sub(1))
    }

    /// The flat value references of a variable's elements.
    #[inline]
    pub fn flat(&self, v: &Var) -> &[u32] {
        &self.ident[v.flat as usize..(v.flat + v.len) as usize]
    }

    /// The value reference of the independent variable `time` (after the last row's).
    pub fn time_vr(&self) -> u32 {
        self.vars.len() as u32 + 1
    }

    /// The elements of `vrs` (Float64 variables, checked) as runs of consecutive flat value
    /// references, each as long as possible: `q_ref, v_ref, a_ref, q, v` of the controller is
    /// one run of 5 n values, so a call costs the engine one check and one copy.
    pub fn runs<'a>(&'a self, vrs: &'a [u32]) -> Runs<'a> {
        Runs {
            layout: self,
            vrs,
            k: 0,
        }
    }

    /// The flat value references `first .. first + len`.
    #[inline]
    pub fn flat_range(&self, first: u32, len: usize) -> &[u32] {
        &self.ident[first as usize..first as usize + len]
    }

    /// The FMI 3.0 value reference of a flat one.
    pub fn of_flat(&self, flat: u32) -> Option<u32> {
        self.of_flat.get(flat as usize).copied()
    }
}

/// A run of a get or set call (see [`AxisLayout::runs`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Run {
    /// `len` elements at flat value references `first ..`.
    Flat {
        /// The first flat value reference.
        first: u32,
        /// The number of elements.
        len: usize,
    },
    /// The independent variable `time`.
    Time,
}

/// The iterator of [`AxisLayout::runs`].
#[derive(Clone)]
pub struct Runs<'a> {
    layout: &'a AxisLayout,
    vrs: &'a [u32],
    k: usize,
}

impl Iterator for Runs<'_> {
    type Item = Run;
    fn next(&mut self) -> Option<Run> {
        let vr = *self.vrs.get(self.k)?;
        self.k += 1;
        let Some(v) = self.layout.var(vr) else {
            return Some(Run::Time);
        };
        let (first, mut end) = (v.flat, v.flat + v.len);
        while let Some(w) = self.vrs.get(self.k).and_then(|vr| self.layout.var(*vr)) {
            if w.flat != end {
                break;
            }
            end += w.len;
            self.k += 1;
        }
        Some(Run::Flat {
            first,
            len: (end - first) as usize,
        })
    }
}

/// The most value references a [`Plan`] keeps (longer lists are looked up at every call).
pub const PLAN_VRS: usize = 16;

/// The runs of the last checked Get/SetFloat64 value-reference list of one direction. A
/// master sends the same list every period; for it the call then neither looks up, counts
/// nor merges again. It depends on the layout only: the instance starts a new one with each
/// new layout.
#[derive(Clone, Debug)]
pub struct Plan {
    vrs: [u32; PLAN_VRS],
    runs: [Run; PLAN_VRS],
    nvr: usize,
    nruns: usize,
    n_values: usize,
    valid: bool,
}

impl Default for Plan {
    fn default() -> Plan {
        Plan {
            vrs: [0; PLAN_VRS],
            runs: [Run::Time; PLAN_VRS],
            nvr: 0,
            nruns: 0,
            n_values: 0,
            valid: false,
        }
    }
}

impl Plan {
    /// True if `vrs` with `n_values` values is the recorded list.
    #[inline]
    pub fn matches(&self, vrs: &[u32], n_values: usize) -> bool {
        self.valid && self.n_values == n_values && self.vrs[..self.nvr] == *vrs
    }

    /// Record `vrs` with `n_values` values, already checked against `layout` (variables of
    /// the call's type, `n_values` elements); false (nothing kept) if it is too long.
    pub fn record(&mut self, layout: &AxisLayout, vrs: &[u32], n_values: usize) -> bool {
        self.valid = false;
        if vrs.len() > PLAN_VRS {
            return false;
        }
        self.nruns = 0;
        for run in layout.runs(vrs) {
            self.runs[self.nruns] = run;
            self.nruns += 1;
        }
        self.vrs[..vrs.len()].copy_from_slice(vrs);
        self.nvr = vrs.len();
        self.n_values = n_values;
        self.valid = true;
        true
    }

    /// The recorded runs.
    #[inline]
    pub fn runs(&self) -> &[Run] {
        &self.runs[..self.nruns]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROWS: &[Row] = &[
        Row::real("u").axes().input(0.0),
        Row::real("k").tunable(1.0),
        Row::real("y").axes().output(),
        Row::real("p").block(2),
    ];

    #[test]
    fn variables_are_rows_and_runs_merge_consecutive_flat_ranges() {
        let flat = fmu_core::table::variables(ROWS, 4);
        let l = AxisLayout::new(ROWS, 4, &flat);
        let vrs: Vec<_> = l
            .vars
            .iter()
            .map(|v| (v.vr, v.flat, v.len, v.array))
            .collect();
        assert_eq!(
            vrs,
            [
                (1, 0, 4, true),
                (2, 4, 1, false),
                (3, 5, 4, true),
                (4, 9, 1, false),
                (5, 10, 1, false)
            ]
        );
        assert_eq!(l.time_vr(), 6);
        assert_eq!(l.of_flat(7), Some(3));
        let runs: Vec<_> = l.runs(&[1, 2, 3, 6, 1, 3]).collect();
        assert_eq!(
            runs,
            [
                Run::Flat { first: 0, len: 9 },
                Run::Time,
                Run::Flat { first: 0, len: 4 },
                Run::Flat { first: 5, len: 4 }
            ]
        );
    }

    #[test]
    fn a_plan_keeps_the_runs_of_one_list_and_nothing_else() {
        let flat = fmu_core::table::variables(ROWS, 4);
        let l = AxisLayout::new(ROWS, 4, &flat);
        let mut p = Plan::default();
        assert!(!p.matches(&[], 0), "an empty plan matches nothing");
        assert!(p.record(&l, &[1, 2, 6], 6));
        assert!(p.matches(&[1, 2, 6], 6));
        assert!(!p.matches(&[1, 2, 6], 7), "another nValues");
        assert!(!p.matches(&[1, 2], 6), "a prefix");
        assert!(!p.matches(&[1, 3, 6], 6), "another list");
        assert_eq!(p.runs(), [Run::Flat { first: 0, len: 5 }, Run::Time]);
        assert!(!p.record(&l, &[1; PLAN_VRS + 1], 4 * (PLAN_VRS + 1)));
        assert!(
            !p.matches(&[1, 2, 6], 6),
            "a failed record forgets the old list"
        );
    }
}
