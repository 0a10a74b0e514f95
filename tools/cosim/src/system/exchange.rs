//! The exchange as the loop runs it ([`Exchange`]), compiled once from the plan's transfers
//! and probes: per stage, one get per component and kind over every value reference read there
//! and one set per component and kind over every input written there; the values copied
//! through precomputed index tables into one store per kind. The recorded outputs are read in
//! the same get as the connections where that gives the same values (see [`compile`]); the
//! row is then gathered from the store. No allocation and no hashing per step.

use std::collections::HashMap;

use super::component::Comp;
use super::plan::{BoundInput, Kind, Probe, Transfer};
use super::{Method, SimError};

/// One get: values `vrs` of component `comp` into the store of `kind` at `at..`. The first
/// `n_transfer` are read for connections, the rest only for the record.
#[derive(Debug)]
pub(super) struct Read {
    pub comp: usize,
    pub kind: Kind,
    pub vrs: Vec<u32>,
    pub n_transfer: usize,
    pub at: usize,
    /// Carries recorded values (the record reads it).
    pub record: bool,
}

/// One set: inputs `vrs` of component `comp` from the store of `kind` at `from` (the values
/// of outputs `sources`, (component, value reference), read in the same stage).
#[derive(Debug)]
pub(super) struct Write {
    pub comp: usize,
    pub kind: Kind,
    pub vrs: Vec<u32>,
    pub from: Vec<usize>,
    /// `from` is `at, at + 1, ...`: the values are set from the store directly.
    pub run: Option<usize>,
    sources: Vec<(usize, u32)>,
}

/// Reads, then writes.
#[derive(Debug, Default)]
pub(super) struct Stage {
    pub reads: Vec<Read>,
    pub writes: Vec<Write>,
}

/// Values of one kind each.
#[derive(Debug, Default)]
pub(super) struct Store {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
}

impl Store {
    fn sized(n: [usize; 3]) -> Store {
        Store {
            real: vec![0.0; n[0]],
            integer: vec![0; n[1]],
            boolean: vec![false; n[2]],
        }
    }
}

/// The compiled exchange and its buffers.
#[derive(Debug, Default)]
pub(super) struct Exchange {
    /// Ordered and Jacobi (one stage); Gauss-Seidel's initialization.
    pub stages: Vec<Stage>,
    /// Gauss-Seidel: the reads and writes into each component.
    pub into: Vec<Stage>,
    /// Reads for the record alone (components whose record is not merged).
    pub record: Vec<Read>,
    /// Where each recorded column is in the store, by kind: (row index, store index).
    pub columns: [Vec<(usize, usize)>; 3],
    /// The Real columns as runs (row index, store index, length): copied as slices.
    pub real_runs: Vec<(usize, usize, usize)>,
    pub store: Store,
    /// The values of one set, gathered.
    pub buf: Store,
}

fn slot(k: Kind) -> usize {
    match k {
        Kind::Real => 0,
        Kind::Integer => 1,
        Kind::Boolean => 2,
    }
}

/// Reads (by component and kind, each value reference once) and writes of `transfers`.
fn stage_of(transfers: &[Transfer]) -> Stage {
    let mut s = Stage::default();
    for t in transfers {
        let r = match s
            .reads
            .iter()
            .position(|r| r.comp == t.src && r.kind == t.kind)
        {
            Some(i) => i,
            None => {
                s.reads.push(Read {
                    comp: t.src,
                    kind: t.kind,
                    vrs: Vec::new(),
                    n_transfer: 0,
                    at: 0,
                    record: false,
                });
                s.reads.len() - 1
            }
        };
        for vr in &t.src_vrs {
            if !s.reads[r].vrs.contains(vr) {
                s.reads[r].vrs.push(*vr);
            }
        }
        s.reads[r].n_transfer = s.reads[r].vrs.len();
        let w = match s
            .writes
            .iter()
            .position(|w| w.comp == t.dst && w.kind == t.kind)
        {
            Some(i) => i,
            None => {
                s.writes.push(Write {
                    comp: t.dst,
                    kind: t.kind,
                    vrs: Vec::new(),
                    from: Vec::new(),
                    run: None,
                    sources: Vec::new(),
                });
                s.writes.len() - 1
            }
        };
        s.writes[w].vrs.extend(&t.dst_vrs);
        s.writes[w]
            .sources
            .extend(t.src_vrs.iter().map(|vr| (t.src, *vr)));
    }
    s
}

/// The recorded value references of `p` by kind.
fn recorded(p: &Probe) -> [(Kind, &[u32]); 3] {
    [
        (Kind::Real, &p.real),
        (Kind::Integer, &p.integer),
        (Kind::Boolean, &p.boolean),
    ]
}

/// Append the record of `p` to stage `s`'s reads of its component.
fn merge(s: &mut Stage, p: &Probe) {
    for (kind, vrs) in recorded(p) {
        if vrs.is_empty() {
            continue;
        }
        let r = match s
            .reads
            .iter()
            .position(|r| r.comp == p.comp && r.kind == kind)
        {
            Some(i) => i,
            None => {
                s.reads.push(Read {
                    comp: p.comp,
                    kind,
                    vrs: Vec::new(),
                    n_transfer: 0,
                    at: 0,
                    record: true,
                });
                s.reads.len() - 1
            }
        };
        let read = &mut s.reads[r];
        read.record = true;
        for vr in vrs {
            if !read.vrs.contains(vr) {
                read.vrs.push(*vr);
            }
        }
    }
}

/// The stage whose get may also read `p`'s record (Ordered): the last stage that reads the
/// component, if no input of it written from that stage on can change a recorded value (its
/// ModelStructure declares no such dependency; what the stages already rely on).
fn ordered_merge_stage(stages: &[Stage], p: &Probe, comps: &[Comp]) -> Option<usize> {
    let s = stages
        .iter()
        .rposition(|st| st.reads.iter().any(|r| r.comp == p.comp))?;
    let md = &comps[p.comp].md;
    let later_inputs = stages[s..]
        .iter()
        .flat_map(|st| &st.writes)
        .filter(|w| w.comp == p.comp)
        .flat_map(|w| &w.vrs);
    for input in later_inputs {
        let changes = recorded(p)
            .iter()
            .flat_map(|(_, vrs)| vrs.iter())
            .any(|&out| md.depends(out, *input));
        if changes {
            return None;
        }
    }
    Some(s)
}

/// Where the record of each probe is read: in a stage (Some), or alone (None).
///
/// - Ordered: the record is read after the exchange; a get of the exchange gives the same
///   values where no input of that component is written after it (see
///   [`ordered_merge_stage`]).
/// - Jacobi: the record is read before the exchange, whose gets come after the input
///   signals are set: the same values for a component that has no input signal.
/// - Gauss-Seidel: the exchange reads at other times; never merged.
fn merge_stages(
    method: Method,
    stages: &[Stage],
    probes: &[Probe],
    inputs: &[BoundInput],
    comps: &[Comp],
) -> Vec<Option<usize>> {
    probes
        .iter()
        .map(|p| match method {
            Method::Ordered => ordered_merge_stage(stages, p, comps),
            Method::Jacobi => {
                let read = stages
                    .first()
                    .is_some_and(|st| st.reads.iter().any(|r| r.comp == p.comp));
                (read && !inputs.iter().any(|b| b.comp == p.comp)).then_some(0)
            }
            Method::GaussSeidel => None,
        })
        .collect()
}

/// Compile the exchange of `method` from the plan's transfers and probes.
pub(super) fn compile(
    method: Method,
    stages: &[Vec<Transfer>],
    into: &[Vec<Transfer>],
    probes: &[Probe],
    inputs: &[BoundInput],
    comps: &[Comp],
) -> Exchange {
    let mut x = Exchange {
        stages: stages.iter().map(|t| stage_of(t)).collect(),
        into: into.iter().map(|t| stage_of(t)).collect(),
        ..Exchange::default()
    };
    let at = merge_stages(method, &x.stages, probes, inputs, comps);
    for (p, s) in probes.iter().zip(&at) {
        match s {
            Some(s) => merge(&mut x.stages[*s], p),
            None => {
                let mut alone = Stage::default();
                merge(&mut alone, p);
                x.record.extend(alone.reads);
            }
        }
    }
    let mut sizes = [0usize; 3];
    let mut place = |reads: &mut [Read]| {
        for r in reads {
            r.at = sizes[slot(r.kind)];
            sizes[slot(r.kind)] += r.vrs.len();
        }
    };
    for st in x.stages.iter_mut().chain(x.into.iter_mut()) {
        place(&mut st.reads);
    }
    place(&mut x.record);
    for st in x.stages.iter_mut().chain(x.into.iter_mut()) {
        resolve_writes(st);
    }
    x.columns = columns(&x, probes);
    x.real_runs = runs(&x.columns[0]);
    let widest = |k: Kind| {
        x.stages
            .iter()
            .chain(&x.into)
            .flat_map(|s| &s.writes)
            .filter(|w| w.kind == k)
            .map(|w| w.vrs.len())
            .max()
            .unwrap_or(0)
    };
    x.buf = Store::sized([
        widest(Kind::Real),
        widest(Kind::Integer),
        widest(Kind::Boolean),
    ]);
    x.store = Store::sized(sizes);
    x
}

/// Each write's `from`: where its sources are in the store (read in the same stage).
fn resolve_writes(st: &mut Stage) {
    let mut at: HashMap<(usize, Kind, u32), usize> = HashMap::new();
    for r in &st.reads {
        for (i, vr) in r.vrs.iter().enumerate() {
            at.insert((r.comp, r.kind, *vr), r.at + i);
        }
    }
    for w in &mut st.writes {
        let kind = w.kind;
        w.from = w
            .sources
            .iter()
            .map(|&(c, vr)| at[&(c, kind, vr)])
            .collect();
        let consecutive = w.from.windows(2).all(|p| p[1] == p[0] + 1);
        w.run = w.from.first().copied().filter(|_| consecutive);
    }
}

/// Consecutive (row index, store index) pairs as runs (row index, store index, length).
fn runs(cols: &[(usize, usize)]) -> Vec<(usize, usize, usize)> {
    let mut out: Vec<(usize, usize, usize)> = Vec::new();
    for &(i, at) in cols {
        match out.last_mut() {
            Some((r, a, n)) if *r + *n == i && *a + *n == at => *n += 1,
            _ => out.push((i, at, 1)),
        }
    }
    out
}

/// Where each recorded column is in the store (in the read that carries the record of its
/// component), by kind: (row index, store index).
fn columns(x: &Exchange, probes: &[Probe]) -> [Vec<(usize, usize)>; 3] {
    let mut at: HashMap<(usize, Kind, u32), usize> = HashMap::new();
    let carrying = x
        .stages
        .iter()
        .flat_map(|s| &s.reads)
        .filter(|r| r.record)
        .chain(&x.record);
    for r in carrying {
        for (i, vr) in r.vrs.iter().enumerate() {
            at.insert((r.comp, r.kind, *vr), r.at + i);
        }
    }
    let mut cols: [Vec<(usize, usize)>; 3] = Default::default();
    let keys = probes.iter().flat_map(|p| {
        recorded(p)
            .into_iter()
            .flat_map(move |(kind, vrs)| vrs.iter().map(move |vr| (p.comp, kind, *vr)))
    });
    for (i, key) in keys.enumerate() {
        cols[slot(key.1)].push((1 + i, at[&key]));
    }
    cols
}

/// Which gets of a stage to make.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Gets {
    /// The connections' values only (initialization).
    Connections,
    /// Every get, the merged record included.
    All,
    /// The gets that carry no record (Jacobi: the record's were made before).
    Unmerged,
}

/// Get the first `n` values of `r` into the store.
#[inline]
fn get(comps: &mut [Comp], r: &Read, n: usize, store: &mut Store, t: f64) -> Result<(), SimError> {
    let (vrs, at) = (&r.vrs[..n], r.at);
    let inst = &mut comps[r.comp].inst;
    match r.kind {
        Kind::Real => inst.get_real(vrs, &mut store.real[at..at + n]),
        Kind::Integer => inst.get_integer(vrs, &mut store.integer[at..at + n]),
        Kind::Boolean => inst.get_boolean(vrs, &mut store.boolean[at..at + n]),
    }
    .map_err(SimError::fmi(t))
}

/// The values at `from` in `store`: the slice itself where `from` is consecutive from `run`,
/// else gathered into `buf`.
#[inline]
fn gather<'a, T: Copy>(
    store: &'a [T],
    from: &[usize],
    run: Option<usize>,
    buf: &'a mut [T],
) -> &'a [T] {
    if let Some(at) = run {
        return &store[at..at + from.len()];
    }
    let buf = &mut buf[..from.len()];
    for (b, &i) in buf.iter_mut().zip(from) {
        *b = store[i];
    }
    buf
}

/// Set `w`'s inputs from the store.
#[inline]
fn put(
    comps: &mut [Comp],
    w: &Write,
    store: &Store,
    buf: &mut Store,
    t: f64,
) -> Result<(), SimError> {
    let inst = &mut comps[w.comp].inst;
    match w.kind {
        Kind::Real => inst.set_real(&w.vrs, gather(&store.real, &w.from, w.run, &mut buf.real)),
        Kind::Integer => inst.set_integer(
            &w.vrs,
            gather(&store.integer, &w.from, w.run, &mut buf.integer),
        ),
        Kind::Boolean => inst.set_boolean(
            &w.vrs,
            gather(&store.boolean, &w.from, w.run, &mut buf.boolean),
        ),
    }
    .map_err(SimError::fmi(t))
}

/// The gets of `st` (as `gets` says), then its sets.
fn run_stage(
    comps: &mut [Comp],
    st: &Stage,
    gets: Gets,
    store: &mut Store,
    buf: &mut Store,
    t: f64,
) -> Result<(), SimError> {
    for r in &st.reads {
        let n = match gets {
            Gets::Connections => r.n_transfer,
            Gets::All => r.vrs.len(),
            Gets::Unmerged if r.record => 0,
            Gets::Unmerged => r.vrs.len(),
        };
        if n > 0 {
            get(comps, r, n, store, t)?;
        }
    }
    for w in &st.writes {
        put(comps, w, store, buf, t)?;
    }
    Ok(())
}

impl Exchange {
    /// Every stage in order (Ordered, Jacobi, initialization).
    pub(super) fn propagate(
        &mut self,
        comps: &mut [Comp],
        gets: Gets,
        t: f64,
    ) -> Result<(), SimError> {
        let Exchange {
            stages, store, buf, ..
        } = self;
        for st in stages.iter() {
            run_stage(comps, st, gets, store, buf, t)?;
        }
        Ok(())
    }

    /// The inputs of component `c` from its sources (Gauss-Seidel).
    pub(super) fn feed(&mut self, comps: &mut [Comp], c: usize, t: f64) -> Result<(), SimError> {
        let Exchange {
            into, store, buf, ..
        } = self;
        run_stage(comps, &into[c], Gets::All, store, buf, t)
    }

    /// Read what the record needs and gather the row (`time` first): the record's own gets,
    /// and with `merged` the stages' gets that carry the record (where no exchange made them).
    pub(super) fn record_row(
        &mut self,
        comps: &mut [Comp],
        merged: bool,
        t: f64,
        row: &mut [f64],
    ) -> Result<(), SimError> {
        let Exchange {
            stages,
            record,
            store,
            columns,
            real_runs,
            ..
        } = self;
        if merged {
            for r in stages.iter().flat_map(|s| &s.reads).filter(|r| r.record) {
                get(comps, r, r.vrs.len(), store, t)?;
            }
        }
        for r in record.iter() {
            get(comps, r, r.vrs.len(), store, t)?;
        }
        row[0] = t;
        for &(i, at, n) in real_runs.iter() {
            row[i..i + n].copy_from_slice(&store.real[at..at + n]);
        }
        for &(i, at) in &columns[1] {
            row[i] = f64::from(store.integer[at]);
        }
        for &(i, at) in &columns[2] {
            row[i] = if store.boolean[at] { 1.0 } else { 0.0 };
        }
        Ok(())
    }
}
