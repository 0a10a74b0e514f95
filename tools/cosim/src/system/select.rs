//! Which variables are recorded ([`Outputs`]): every output of every component (the default),
//! or those a selection names, as fmpy's `output=` and Ecos's CSV configuration do.

use wildmatch::WildMatch;

use super::SimError;
use super::plan::{Kind, Probe, kind_of};
use super::simulation::Comp;
use crate::import::{Causality, Variable};

/// The recorded variables of a run. Columns keep fmpy's order whatever the selection's order:
/// per component, Real, then Integer and Enumeration, then Boolean, each in declaration order.
/// String variables are never recorded.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Outputs {
    /// Every output (the default).
    #[default]
    All,
    /// The variables named: `component.variable`, exactly or as a pattern where `*` stands
    /// for any characters and `?` for one. A pattern selects among the outputs; an exact name
    /// may also name an input, a parameter or a local. In a system of one component the
    /// `component.` prefix may be left out. Empty: only `time` (the CLI then writes no file).
    Only(Vec<String>),
}

impl Outputs {
    /// Comma-separated names and patterns (`plant.*,controller.tau_*`); blank entries are
    /// ignored, so `""` selects nothing.
    pub fn parse(text: &str) -> Outputs {
        Outputs::Only(
            text.split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect(),
        )
    }

    /// True when nothing but `time` is recorded.
    pub fn is_empty(&self) -> bool {
        matches!(self, Outputs::Only(p) if p.is_empty())
    }
}

/// One selection entry, compiled once.
struct Entry<'a> {
    text: &'a str,
    pattern: WildMatch,
    used: bool,
}

impl Entry<'_> {
    /// Whether this entry selects `v` of component `comp` (`single`: the system has one).
    fn selects(&self, comp: &str, v: &Variable, single: bool) -> bool {
        let full = format!("{comp}.{}", v.name);
        if self.text == full || (single && self.text == v.name) {
            return true;
        }
        v.causality == Causality::Output
            && (self.pattern.matches(&full) || (single && self.pattern.matches(&v.name)))
    }
}

/// The recorded variables of each component, as [`Probe`]s; an entry of the selection that
/// selects nothing is an error naming it.
pub(super) fn probes(comps: &[Comp], outputs: &Outputs) -> Result<Vec<Probe>, SimError> {
    let mut entries: Vec<Entry> = match outputs {
        Outputs::All => Vec::new(),
        Outputs::Only(p) => p
            .iter()
            .map(|t| Entry {
                text: t,
                pattern: WildMatch::new(t),
                used: false,
            })
            .collect(),
    };
    let single = comps.len() == 1;
    let probes = comps
        .iter()
        .enumerate()
        .map(|(ci, c)| {
            probe(ci, c, |v| match outputs {
                Outputs::All => v.causality == Causality::Output,
                Outputs::Only(_) => entries.iter_mut().fold(false, |hit, e| {
                    let s = e.selects(&c.name, v, single);
                    e.used |= s;
                    hit || s
                }),
            })
        })
        .collect();
    let unused: Vec<&str> = entries.iter().filter(|e| !e.used).map(|e| e.text).collect();
    if !unused.is_empty() {
        return Err(SimError::Setup(unmatched(&unused, comps)));
    }
    Ok(probes)
}

/// The variables of component `ci` that `keep` selects, by kind in declaration order.
fn probe(ci: usize, c: &Comp, mut keep: impl FnMut(&Variable) -> bool) -> Probe {
    let mut p = Probe {
        comp: ci,
        ..Probe::default()
    };
    let mut names: [Vec<String>; 3] = Default::default();
    for v in &c.md.variables {
        let Some(kind) = kind_of(v) else { continue };
        if !keep(v) {
            continue;
        }
        let (list, k) = match kind {
            Kind::Real => (&mut p.real, 0),
            Kind::Integer => (&mut p.integer, 1),
            Kind::Boolean => (&mut p.boolean, 2),
        };
        list.push(v.value_reference);
        names[k].push(format!("{}.{}", c.name, v.name));
    }
    p.names = names.concat();
    p
}

/// The error of selection entries that select nothing, with what could be selected.
fn unmatched(unused: &[&str], comps: &[Comp]) -> String {
    let quoted: Vec<String> = unused.iter().map(|u| format!("'{u}'")).collect();
    let example = comps
        .iter()
        .find_map(|c| {
            c.md.variables
                .iter()
                .find(|v| v.causality == Causality::Output && kind_of(v).is_some())
                .map(|v| format!(" (for example '{}.{}' or '{}.*')", c.name, v.name, c.name))
        })
        .unwrap_or_default();
    format!(
        "the output selection {} selects no variable: give component.variable names, or patterns with * and ? that match outputs{example}; `cosim info` lists the variables",
        quoted.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_splits_on_commas_and_drops_blanks() {
        assert_eq!(
            Outputs::parse(" plant.*, controller.tau_1 ,"),
            Outputs::Only(vec!["plant.*".into(), "controller.tau_1".into()])
        );
        assert!(Outputs::parse("").is_empty());
        assert!(Outputs::parse(" , ").is_empty());
        assert!(!Outputs::All.is_empty());
    }
}
