//! `cargo xtask cycles`: no module cycles in the workspace's crates (issue 16).
//!
//! For every lib and bin target of every workspace member (`cargo metadata --no-deps`), the
//! module tree is walked from the crate root the way rustc finds it (`mod x;` is `x.rs` or
//! `x/mod.rs` beside a `mod.rs`/crate root, `a/x.rs` below a non-`mod.rs` file `a.rs`,
//! `#[path = ".."]` relative to the declaring file's directory, inline `mod x { .. }` blocks
//! as directories), each file parsed with `syn`. Every item that some build compiles is
//! included (all features, all targets), except test code: an item whose `#[cfg(..)]` is false
//! without `cfg(test)` (`#[cfg(test)] mod tests`, a test-only `use`), as cargo-modules does by
//! default. A unit test may drive its crate from anywhere; the layering is that of the code
//! that ships.
//!
//! **What counts as an edge.** `A -> B` when a path in module A names a module of the crate
//! or an item of it and that module or item lives in B (B != A). The paths are
//! - every `use` leaf (`use crate::a::{b::X, self}`, `use super::*`, `use self::c::Y`, and the
//!   2018 relative form `use child::Z`), also inside function bodies;
//! - every path of two or more segments in code and types (`crate::a::f()`, `super::T`,
//!   `child::C::new()`, `<T as self::Tr>::f`), and such paths in macro invocations and
//!   `macro_rules!` bodies, found in their tokens (`$crate::x` is `crate::x` there: the
//!   macro is code of the module that defines it). A single-segment path adds nothing (it
//!   names a local item, a local variable or something `use` imported, and that `use` is
//!   the edge already).
//!
//! Paths resolve like the compiler's: `crate` is the root, `self`/`super` are relative to the
//! module, any other first segment is looked up in the module (its child modules, items, `use`
//! imports, glob imports) and is otherwise an extern crate, the prelude or a local (no edge).
//! A name that a module only re-exports (`pub use b::X;` in A) is followed to where it is
//! defined: `crate::X` from C is the edge `C -> b`, and A's `pub use` is `A -> b`. So the
//! edge goes to the module that owns the item, where rustc and rust-analyzer resolve it.
//! What is not written as a path adds no edge: a method call `x.f()`, a type only inferred.
//! (cargo-modules' `dependencies --acyclic` works on a graph of items, types inferred in
//! bodies included; this check works on modules and on the paths in the source, and needs
//! nothing but `syn`, so CI installs nothing for it.)
//!
//! Ancestors and descendants are not special: a module using its parent's item is
//! `child -> parent`, the parent using the child's item is `parent -> child`, and the two
//! together are the classic cycle: a type in the parent that the child needs belongs in the
//! child (or in a small module of its own that both use). Declaring `mod x;` is no edge.
//! Doc-comment links are not references.
//!
//! Each strongly connected component (Tarjan) of more than one module is reported as
//! `crate: a -> b -> a` (a shortest cycle through its first module) followed by every edge
//! inside it with one example reference (`file:line`).

use anyhow::{Context, Result, bail};
use proc_macro2::{TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::path::{Path, PathBuf};
use syn::ext::IdentExt;
use syn::visit::Visit;

/// Check every lib and bin target of the workspace at `root`; an error names the cycles.
pub fn run(root: &Path) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(&cargo)
        .current_dir(root)
        .args(["metadata", "--no-deps", "--format-version", "1"])
        .output()
        .with_context(|| format!("could not start {cargo} metadata"))?;
    if !out.status.success() {
        bail!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    let mut crates = 0;
    let mut found = Vec::new();
    let mut seen = BTreeSet::new();
    for pkg in meta["packages"].as_array().into_iter().flatten() {
        let package = pkg["name"].as_str().unwrap_or("?");
        for target in pkg["targets"].as_array().into_iter().flatten() {
            let kinds: Vec<&str> = target["kind"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|k| k.as_str())
                .collect();
            let lib = kinds
                .iter()
                .any(|k| ["lib", "rlib", "cdylib", "dylib", "staticlib"].contains(k));
            if !lib && !kinds.contains(&"bin") {
                continue;
            }
            let Some(src) = target["src_path"].as_str() else {
                continue;
            };
            if !seen.insert(src.to_string()) {
                continue;
            }
            let name = if lib {
                package.to_string()
            } else {
                format!("{package} (bin {})", target["name"].as_str().unwrap_or("?"))
            };
            let krate = Crate::load(Path::new(src), &mut |p| std::fs::read_to_string(p).ok())?;
            for w in &krate.warnings {
                eprintln!("xtask: cycles: {name}: {w}");
            }
            crates += 1;
            for cycle in krate.cycles() {
                found.push(cycle.render(&name, &krate, root));
            }
        }
    }
    if found.is_empty() {
        eprintln!("xtask: no module cycles in the {crates} crates of the workspace");
        return Ok(());
    }
    for c in &found {
        println!("{c}");
    }
    println!("{HOW_TO_READ}");
    bail!(
        "{} module cycle(s) in the workspace (see above)",
        found.len()
    );
}

const HOW_TO_READ: &str = "\
How to read this: `a -> b` means module a names a module or an item of module b (a `use`, or a
path in code, types or macros; re-exports are followed to the module that defines the item),
with one place where it does. In a cycle the modules cannot be layered. Find the edge that goes
the wrong way (often a child using an item of its parent, or a module using a type of a module
that uses it): the item it names lives in the wrong module. Move that item down, into the module
that uses it or into a small module of its own that both use, so references point one way.";

/// One module of a crate.
#[derive(Debug, Default)]
struct Module {
    /// Its path from the crate root (`[]` for the root).
    path: Vec<String>,
    /// The file that holds it (the file with the `mod x { .. }` block, for an inline module).
    file: PathBuf,
    parent: Option<usize>,
    children: BTreeMap<String, usize>,
    /// The names of the items defined here, other than modules.
    items: BTreeSet<String>,
    /// `use` imports: the name they bring in, and the path as written.
    imports: BTreeMap<String, Vec<String>>,
    /// The paths `p` of the `use p::*` here, as written.
    globs: Vec<Vec<String>>,
    /// The paths of the module that may name a module of the crate, and their lines.
    refs: Vec<(Vec<String>, usize)>,
}

/// The module tree of one crate.
#[derive(Debug, Default)]
struct Crate {
    modules: Vec<Module>,
    /// Declared modules whose file is missing (a `cfg` for another platform, say).
    warnings: Vec<String>,
}

/// What a path names: a module, or an item defined in a module.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Res {
    Module(usize),
    Item(usize),
}

impl Res {
    fn module(self) -> usize {
        match self {
            Res::Module(m) | Res::Item(m) => m,
        }
    }
}

/// Where the `mod x;` of the items being read look for their files.
struct Dirs {
    /// The directory of `x.rs` / `x/mod.rs`.
    child: PathBuf,
    /// The directory a `#[path]` is relative to.
    path_attr: PathBuf,
}

/// One edge `from -> to` and its example reference.
struct Edge {
    to: usize,
    path: String,
    line: usize,
}

/// A strongly connected component of more than one module.
struct Cycle {
    /// A shortest cycle through the component's first module (first module repeated last).
    walk: Vec<usize>,
    /// Every edge inside the component: from, to, example.
    edges: Vec<(usize, usize, String, usize)>,
}

impl Crate {
    /// Walk the module tree from `root_file`, reading the files with `read`.
    fn load(root_file: &Path, read: &mut dyn FnMut(&Path) -> Option<String>) -> Result<Crate> {
        let mut c = Crate::default();
        c.modules.push(Module {
            file: root_file.to_path_buf(),
            ..Module::default()
        });
        let dir = root_file.parent().unwrap_or(Path::new("")).to_path_buf();
        let text =
            read(root_file).with_context(|| format!("cannot read {}", root_file.display()))?;
        c.load_file(0, root_file, &text, dir, read)?;
        Ok(c)
    }

    fn load_file(
        &mut self,
        m: usize,
        file: &Path,
        text: &str,
        child_dir: PathBuf,
        read: &mut dyn FnMut(&Path) -> Option<String>,
    ) -> Result<()> {
        let ast =
            syn::parse_file(text).with_context(|| format!("cannot parse {}", file.display()))?;
        let dirs = Dirs {
            child: child_dir,
            path_attr: file.parent().unwrap_or(Path::new("")).to_path_buf(),
        };
        self.read_items(m, &ast.items, file, &dirs, read)
    }

    fn add_module(&mut self, parent: usize, name: &str, file: &Path) -> usize {
        let mut path = self.modules[parent].path.clone();
        path.push(name.to_string());
        self.modules.push(Module {
            path,
            file: file.to_path_buf(),
            parent: Some(parent),
            ..Module::default()
        });
        let id = self.modules.len() - 1;
        self.modules[parent].children.insert(name.to_string(), id);
        id
    }

    fn read_items(
        &mut self,
        m: usize,
        items: &[syn::Item],
        file: &Path,
        dirs: &Dirs,
        read: &mut dyn FnMut(&Path) -> Option<String>,
    ) -> Result<()> {
        for item in items {
            if test_only(item_attrs(item)) {
                continue;
            }
            match item {
                syn::Item::Mod(md) => {
                    let name = md.ident.unraw().to_string();
                    let attr = path_attr(&md.attrs);
                    if let Some((_, content)) = &md.content {
                        let child = self.add_module(m, &name, file);
                        let dir = match &attr {
                            Some(p) => dirs.path_attr.join(p),
                            None => dirs.child.join(&name),
                        };
                        let sub = Dirs {
                            child: dir.clone(),
                            path_attr: dir,
                        };
                        self.read_items(child, content, file, &sub, read)?;
                        continue;
                    }
                    // A `#[path]` file finds its own children beside it, like a mod.rs.
                    let candidates = match &attr {
                        Some(p) => {
                            let f = dirs.path_attr.join(p);
                            let d = f.parent().unwrap_or(Path::new("")).to_path_buf();
                            vec![(f, d)]
                        }
                        None => vec![
                            (
                                dirs.child.join(format!("{name}.rs")),
                                dirs.child.join(&name),
                            ),
                            (
                                dirs.child.join(&name).join("mod.rs"),
                                dirs.child.join(&name),
                            ),
                        ],
                    };
                    let mut loaded = false;
                    for (f, d) in candidates {
                        if let Some(text) = read(&f) {
                            let child = self.add_module(m, &name, &f);
                            self.load_file(child, &f, &text, d, read)?;
                            loaded = true;
                            break;
                        }
                    }
                    if !loaded {
                        self.warnings.push(format!(
                            "module {} declared in {} has no file (skipped)",
                            name,
                            file.display()
                        ));
                    }
                }
                syn::Item::Use(u) => {
                    if u.leading_colon.is_some() {
                        continue;
                    }
                    let mut leaves = Vec::new();
                    flatten_use(&u.tree, &mut Vec::new(), &mut leaves);
                    let module = &mut self.modules[m];
                    for leaf in leaves {
                        match leaf {
                            Leaf::Name { path, name, line } => {
                                if name != "_" {
                                    module.imports.insert(name, path.clone());
                                }
                                module.refs.push((path, line));
                            }
                            Leaf::Glob { path, line } => {
                                module.globs.push(path.clone());
                                module.refs.push((path, line));
                            }
                        }
                    }
                }
                _ => {
                    if let Some(name) = item_name(item) {
                        // `#[macro_export]` puts a macro at the crate root.
                        let exported = matches!(item, syn::Item::Macro(mac)
                            if mac.attrs.iter().any(|a| a.path().is_ident("macro_export")));
                        let owner = if exported { 0 } else { m };
                        self.modules[owner].items.insert(name);
                    }
                    let mut refs = Refs(&mut self.modules[m].refs);
                    refs.visit_item(item);
                }
            }
        }
        Ok(())
    }

    /// Resolve `path`, written in module `from`; `None` for what is not of this crate.
    fn resolve(&self, from: usize, path: &[String], depth: u32) -> Option<Res> {
        if depth > 16 || path.is_empty() {
            return None;
        }
        let (mut cur, rest, relative) = match path[0].as_str() {
            "crate" => (0, &path[1..], false),
            "super" => (self.modules[from].parent?, &path[1..], false),
            "self" => (from, &path[1..], false),
            _ => (from, path, true),
        };
        for (k, seg) in rest.iter().enumerate() {
            let m = &self.modules[cur];
            match seg.as_str() {
                "super" => {
                    cur = m.parent?;
                    continue;
                }
                "self" => continue,
                _ => {}
            }
            if let Some(&c) = m.children.get(seg) {
                cur = c;
                continue;
            }
            if m.items.contains(seg) {
                return Some(Res::Item(cur));
            }
            if let Some(target) = m.imports.get(seg) {
                match self.resolve(cur, target, depth + 1)? {
                    Res::Module(t) => {
                        cur = t;
                        continue;
                    }
                    item => return Some(item),
                }
            }
            for g in &m.globs {
                if let Some(Res::Module(gm)) = self.resolve(cur, g, depth + 1)
                    && gm != cur
                    && let Some(r) = self.resolve(gm, &rest[k..], depth + 1)
                {
                    return Some(r);
                }
            }
            if relative && k == 0 {
                // An extern crate, the prelude, a local variable or a generic parameter.
                return None;
            }
            // A name the walk does not see defined (made by a macro, say): counted as cur's.
            return Some(Res::Item(cur));
        }
        Some(Res::Module(cur))
    }

    /// The edges between modules: for each module, the modules it refers to, first example.
    fn edges(&self) -> Vec<Vec<Edge>> {
        self.modules
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let mut out: Vec<Edge> = Vec::new();
                for (path, line) in &m.refs {
                    let Some(to) = self.resolve(i, path, 0).map(Res::module) else {
                        continue;
                    };
                    if to != i && !out.iter().any(|e| e.to == to) {
                        out.push(Edge {
                            to,
                            path: path.join("::"),
                            line: *line,
                        });
                    }
                }
                out
            })
            .collect()
    }

    /// The strongly connected components of more than one module.
    fn cycles(&self) -> Vec<Cycle> {
        let edges = self.edges();
        let adj: Vec<Vec<usize>> = edges
            .iter()
            .map(|es| es.iter().map(|e| e.to).collect())
            .collect();
        let mut out = Vec::new();
        for mut scc in tarjan(&adj).into_iter().filter(|c| c.len() > 1) {
            scc.sort();
            let inside: BTreeSet<usize> = scc.iter().copied().collect();
            let walk = shortest_cycle(&adj, scc[0], &inside);
            let mut list = Vec::new();
            for &a in &scc {
                for e in &edges[a] {
                    if inside.contains(&e.to) {
                        list.push((a, e.to, e.path.clone(), e.line));
                    }
                }
            }
            out.push(Cycle { walk, edges: list });
        }
        out
    }

    fn name(&self, m: usize) -> String {
        let p = &self.modules[m].path;
        if p.is_empty() {
            "crate".into()
        } else {
            p.join("::")
        }
    }
}

impl Cycle {
    fn render(&self, krate: &str, c: &Crate, root: &Path) -> String {
        let walk: Vec<String> = self.walk.iter().map(|&m| c.name(m)).collect();
        let mut s = format!("{krate}: {}\n", walk.join(" -> "));
        for (a, b, path, line) in &self.edges {
            let file = &c.modules[*a].file;
            let file = file.strip_prefix(root).unwrap_or(file);
            s += &format!(
                "    {} -> {}: {}:{line} `{path}`\n",
                c.name(*a),
                c.name(*b),
                file.display()
            );
        }
        s
    }
}

/// Tarjan's strongly connected components of the graph `adj`.
fn tarjan(adj: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct State<'a> {
        adj: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(s: &mut State, v: usize) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on_stack[v] = true;
        for &w in &s.adj[v] {
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on_stack[w] => s.low[v] = s.low[v].min(iw),
                Some(_) => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut scc = Vec::new();
            loop {
                let w = s.stack.pop().unwrap();
                s.on_stack[w] = false;
                scc.push(w);
                if w == v {
                    break;
                }
            }
            s.out.push(scc);
        }
    }
    let n = adj.len();
    let mut s = State {
        adj,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    s.out
}

/// A shortest walk `start -> .. -> start` inside `inside` (breadth first).
fn shortest_cycle(adj: &[Vec<usize>], start: usize, inside: &BTreeSet<usize>) -> Vec<usize> {
    let mut prev: BTreeMap<usize, usize> = BTreeMap::new();
    let mut queue = VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for &w in &adj[v] {
            if !inside.contains(&w) {
                continue;
            }
            if w == start {
                let mut walk = vec![start, v];
                let mut x = v;
                while x != start {
                    x = prev[&x];
                    walk.push(x);
                }
                // start, v, prev(v), .., start: reversed, start -> .. -> v -> start.
                walk.reverse();
                return walk;
            }
            if w != start && !prev.contains_key(&w) {
                prev.insert(w, v);
                queue.push_back(w);
            }
        }
    }
    vec![start]
}

/// One leaf of a `use` tree.
enum Leaf {
    Name {
        path: Vec<String>,
        name: String,
        line: usize,
    },
    Glob {
        path: Vec<String>,
        line: usize,
    },
}

fn flatten_use(tree: &syn::UseTree, prefix: &mut Vec<String>, out: &mut Vec<Leaf>) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(p.ident.unraw().to_string());
            flatten_use(&p.tree, prefix, out);
            prefix.pop();
        }
        syn::UseTree::Name(n) => {
            let ident = n.ident.unraw().to_string();
            let line = n.ident.span().start().line;
            if ident == "self" {
                if let Some(last) = prefix.last() {
                    out.push(Leaf::Name {
                        path: prefix.clone(),
                        name: last.clone(),
                        line,
                    });
                }
            } else {
                let mut path = prefix.clone();
                path.push(ident.clone());
                out.push(Leaf::Name {
                    path,
                    name: ident,
                    line,
                });
            }
        }
        syn::UseTree::Rename(r) => {
            let ident = r.ident.unraw().to_string();
            let mut path = prefix.clone();
            if ident != "self" {
                path.push(ident);
            }
            out.push(Leaf::Name {
                path,
                name: r.rename.unraw().to_string(),
                line: r.ident.span().start().line,
            });
        }
        syn::UseTree::Glob(g) => out.push(Leaf::Glob {
            path: prefix.clone(),
            line: g.star_token.span.start().line,
        }),
        syn::UseTree::Group(g) => {
            for t in &g.items {
                flatten_use(t, prefix, out);
            }
        }
    }
}

/// The value of a `#[path = ".."]` attribute.
fn path_attr(attrs: &[syn::Attribute]) -> Option<String> {
    attrs.iter().find_map(|a| match &a.meta {
        syn::Meta::NameValue(nv) if nv.path.is_ident("path") => match &nv.value {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) => Some(s.value()),
            _ => None,
        },
        _ => None,
    })
}

/// The attributes of an item.
fn item_attrs(item: &syn::Item) -> &[syn::Attribute] {
    match item {
        syn::Item::Const(i) => &i.attrs,
        syn::Item::Enum(i) => &i.attrs,
        syn::Item::ExternCrate(i) => &i.attrs,
        syn::Item::Fn(i) => &i.attrs,
        syn::Item::ForeignMod(i) => &i.attrs,
        syn::Item::Impl(i) => &i.attrs,
        syn::Item::Macro(i) => &i.attrs,
        syn::Item::Mod(i) => &i.attrs,
        syn::Item::Static(i) => &i.attrs,
        syn::Item::Struct(i) => &i.attrs,
        syn::Item::Trait(i) => &i.attrs,
        syn::Item::TraitAlias(i) => &i.attrs,
        syn::Item::Type(i) => &i.attrs,
        syn::Item::Union(i) => &i.attrs,
        syn::Item::Use(i) => &i.attrs,
        _ => &[],
    }
}

/// Whether a `#[cfg(..)]` of `attrs` is false in a build without `cfg(test)`, whatever the
/// other options (features, target) are: the item is test code.
fn test_only(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("cfg")
            && a.parse_args::<syn::Meta>()
                .is_ok_and(|m| cfg_without_test(&m) == Some(false))
    })
}

/// The value of a cfg predicate with `test` false and every other option unknown (`None`).
fn cfg_without_test(meta: &syn::Meta) -> Option<bool> {
    let syn::Meta::List(list) = meta else {
        return meta.path().is_ident("test").then_some(false);
    };
    let args = list
        .parse_args_with(syn::punctuated::Punctuated::<syn::Meta, syn::Token![,]>::parse_terminated)
        .ok()?;
    let values: Vec<Option<bool>> = args.iter().map(cfg_without_test).collect();
    if list.path.is_ident("not") {
        values.first().copied().flatten().map(|v| !v)
    } else if list.path.is_ident("all") {
        if values.contains(&Some(false)) {
            Some(false)
        } else {
            values.iter().all(|v| *v == Some(true)).then_some(true)
        }
    } else if list.path.is_ident("any") {
        if values.contains(&Some(true)) {
            Some(true)
        } else {
            values.iter().all(|v| *v == Some(false)).then_some(false)
        }
    } else {
        None
    }
}

/// The name an item defines in its module, for the items that paths can name.
fn item_name(item: &syn::Item) -> Option<String> {
    let ident = match item {
        syn::Item::Const(i) => &i.ident,
        syn::Item::Enum(i) => &i.ident,
        syn::Item::ExternCrate(i) => i.rename.as_ref().map_or(&i.ident, |(_, r)| r),
        syn::Item::Fn(i) => &i.sig.ident,
        syn::Item::Macro(i) => i.ident.as_ref()?,
        syn::Item::Static(i) => &i.ident,
        syn::Item::Struct(i) => &i.ident,
        syn::Item::Trait(i) => &i.ident,
        syn::Item::TraitAlias(i) => &i.ident,
        syn::Item::Type(i) => &i.ident,
        syn::Item::Union(i) => &i.ident,
        _ => return None,
    };
    Some(ident.unraw().to_string())
}

/// Collects the paths of code and types (two segments or more), the `use` leaves inside
/// bodies, and the paths in macro tokens.
struct Refs<'a>(&'a mut Vec<(Vec<String>, usize)>);

impl<'ast> Visit<'ast> for Refs<'_> {
    fn visit_item(&mut self, i: &'ast syn::Item) {
        if !test_only(item_attrs(i)) {
            syn::visit::visit_item(self, i);
        }
    }

    fn visit_impl_item(&mut self, i: &'ast syn::ImplItem) {
        let attrs = match i {
            syn::ImplItem::Const(c) => &c.attrs[..],
            syn::ImplItem::Fn(f) => &f.attrs,
            syn::ImplItem::Type(t) => &t.attrs,
            syn::ImplItem::Macro(m) => &m.attrs,
            _ => &[],
        };
        if !test_only(attrs) {
            syn::visit::visit_impl_item(self, i);
        }
    }

    fn visit_path(&mut self, p: &'ast syn::Path) {
        if p.leading_colon.is_none() && p.segments.len() > 1 {
            let path = p
                .segments
                .iter()
                .map(|s| s.ident.unraw().to_string())
                .collect();
            self.0.push((path, p.segments[0].ident.span().start().line));
        }
        syn::visit::visit_path(self, p);
    }

    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        if u.leading_colon.is_some() {
            return;
        }
        let mut leaves = Vec::new();
        flatten_use(&u.tree, &mut Vec::new(), &mut leaves);
        for leaf in leaves {
            match leaf {
                Leaf::Name { path, line, .. } | Leaf::Glob { path, line } => {
                    self.0.push((path, line))
                }
            }
        }
    }

    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        self.visit_path(&m.path);
        scan_tokens(m.tokens.clone(), self.0);
    }
}

fn is_colon(t: Option<&TokenTree>) -> bool {
    matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == ':')
}

/// The `a::b::c` chains (two segments or more, no leading `::`) in macro tokens.
fn scan_tokens(ts: TokenStream, out: &mut Vec<(Vec<String>, usize)>) {
    let toks: Vec<TokenTree> = ts.into_iter().collect();
    let mut i = 0;
    while i < toks.len() {
        match &toks[i] {
            TokenTree::Group(g) => {
                scan_tokens(g.stream(), out);
                i += 1;
            }
            TokenTree::Ident(id) => {
                let continues = i >= 2 && is_colon(toks.get(i - 1)) && is_colon(toks.get(i - 2));
                let mut path = vec![id.unraw().to_string()];
                let line = id.span().start().line;
                let mut j = i + 1;
                while is_colon(toks.get(j)) && is_colon(toks.get(j + 1)) {
                    let Some(TokenTree::Ident(next)) = toks.get(j + 2) else {
                        break;
                    };
                    path.push(next.unraw().to_string());
                    j += 3;
                }
                if !continues && path.len() > 1 {
                    out.push((path, line));
                }
                i = j;
            }
            _ => i += 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The crate whose files are `files` (path, text), rooted at src/lib.rs.
    fn krate(files: &[(&str, &str)]) -> Crate {
        let files: BTreeMap<PathBuf, String> = files
            .iter()
            .map(|(p, t)| (PathBuf::from(p), t.to_string()))
            .collect();
        Crate::load(Path::new("src/lib.rs"), &mut |p| files.get(p).cloned()).unwrap()
    }

    fn module(c: &Crate, path: &str) -> usize {
        c.modules
            .iter()
            .position(|m| c.name_of(m) == path)
            .unwrap_or_else(|| panic!("no module {path}"))
    }

    impl Crate {
        fn name_of(&self, m: &Module) -> String {
            if m.path.is_empty() {
                "crate".into()
            } else {
                m.path.join("::")
            }
        }

        /// The cycles as `a -> b -> a` lines.
        fn walks(&self) -> Vec<String> {
            self.cycles()
                .iter()
                .map(|c| {
                    c.walk
                        .iter()
                        .map(|&m| self.name(m))
                        .collect::<Vec<_>>()
                        .join(" -> ")
                })
                .collect()
        }

        fn edge_names(&self) -> BTreeSet<String> {
            self.edges()
                .iter()
                .enumerate()
                .flat_map(|(a, es)| {
                    es.iter()
                        .map(move |e| format!("{} -> {}", self.name(a), self.name(e.to)))
                })
                .collect()
        }
    }

    #[test]
    fn parent_and_child_using_each_other_is_a_cycle() {
        let c = krate(&[
            (
                "src/lib.rs",
                "mod model; mod other;\npub struct Error;\npub use model::Model;",
            ),
            (
                "src/model.rs",
                "use crate::Error;\npub struct Model(Error);",
            ),
            (
                "src/other.rs",
                "pub fn f() -> crate::model::Model { todo!() }",
            ),
        ]);
        assert_eq!(c.walks(), ["crate -> model -> crate"]);
        let cycle = &c.cycles()[0];
        let text = cycle.render("demo", &c, Path::new(""));
        assert_eq!(
            text,
            "demo: crate -> model -> crate\n    crate -> model: src/lib.rs:3 `model::Model`\n    model -> crate: src/model.rs:1 `crate::Error`\n"
        );
    }

    #[test]
    fn a_dag_passes() {
        let c = krate(&[
            ("src/lib.rs", "mod a; mod b; mod c;\npub use a::A;"),
            ("src/a.rs", "use crate::b::B; pub struct A(B, super::c::C);"),
            ("src/b.rs", "pub struct B(crate::c::C);"),
            (
                "src/c.rs",
                "pub struct C; #[cfg(test)] mod tests { use super::*; use crate::a::A; }",
            ),
        ]);
        assert!(c.walks().is_empty(), "{:?}", c.walks());
        assert_eq!(
            c.edge_names(),
            ["a -> b", "a -> c", "b -> c", "crate -> a"]
                .map(String::from)
                .into()
        );
    }

    #[test]
    fn super_and_self_resolve_relative_to_the_module() {
        let c = krate(&[
            (
                "src/lib.rs",
                "mod a { pub mod b { use super::super::c::C; use self::d::D; pub mod d { pub struct D; } fn f() { super::g(); } } pub fn g() {} }\nmod c;",
            ),
            ("src/c.rs", "pub struct C;"),
        ]);
        let b = module(&c, "a::b");
        let path = |s: &str| s.split("::").map(String::from).collect::<Vec<_>>();
        assert_eq!(
            c.resolve(b, &path("super::super::c::C"), 0),
            Some(Res::Item(module(&c, "c")))
        );
        assert_eq!(
            c.resolve(b, &path("self::d::D"), 0),
            Some(Res::Item(module(&c, "a::b::d")))
        );
        assert_eq!(
            c.resolve(b, &path("super::g"), 0),
            Some(Res::Item(module(&c, "a")))
        );
        assert_eq!(c.resolve(b, &path("std::fmt::Debug"), 0), None);
        assert_eq!(
            c.edge_names(),
            ["a::b -> a", "a::b -> a::b::d", "a::b -> c"]
                .map(String::from)
                .into()
        );
    }

    #[test]
    fn reexports_are_followed_to_the_defining_module() {
        // crate::Thing is b's Thing: a -> b, and b -> a closes a cycle that skips the root.
        let c = krate(&[
            ("src/lib.rs", "mod a; mod b;\npub use b::*;"),
            ("src/a.rs", "pub struct A; fn f(_: crate::Thing) {}"),
            ("src/b.rs", "pub struct Thing(Vec<crate::a::A>);"),
        ]);
        assert_eq!(c.walks(), ["a -> b -> a"]);
    }

    #[test]
    fn module_files_are_found_like_rustc_finds_them() {
        let c = krate(&[
            (
                "src/lib.rs",
                "mod model; mod engine; #[path = \"other/x.rs\"] mod renamed; mod missing;",
            ),
            ("src/model.rs", "mod registry;"),
            (
                "src/model/registry.rs",
                "#[cfg(any(test, feature = \"fuzz\"))] mod tests;",
            ),
            ("src/model/registry/tests.rs", ""),
            ("src/engine/mod.rs", "mod log; mod inline { mod deep; }"),
            ("src/engine/log.rs", ""),
            ("src/engine/inline/deep.rs", ""),
            ("src/other/x.rs", "mod y;"),
            ("src/other/y.rs", ""),
        ]);
        let names: BTreeSet<String> = c.modules.iter().map(|m| c.name_of(m)).collect();
        let want = [
            "crate",
            "model",
            "model::registry",
            "model::registry::tests",
            "engine",
            "engine::log",
            "engine::inline",
            "engine::inline::deep",
            "renamed",
            "renamed::y",
        ];
        assert_eq!(names, want.map(String::from).into());
        assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
    }

    #[test]
    fn paths_in_macros_and_relative_child_paths_count() {
        let c = krate(&[
            (
                "src/lib.rs",
                "mod a; mod b;\nfn f() { println!(\"{}\", a::value()); }",
            ),
            (
                "src/a.rs",
                "pub fn value() -> u8 { 1 }\nmacro_rules! m { () => { $crate::b::B } }",
            ),
            (
                "src/b.rs",
                "pub struct B; fn g() { let v = ::std::vec![1]; }",
            ),
        ]);
        assert_eq!(
            c.edge_names(),
            ["a -> b", "crate -> a"].map(String::from).into()
        );
    }

    #[test]
    fn test_code_is_left_out() {
        let c = krate(&[
            (
                "src/lib.rs",
                "mod a; #[cfg(test)] mod t; #[cfg(test)] use a::X;\npub struct Y;\nimpl Y { #[cfg(test)] fn f() -> a::X { todo!() } }\n#[cfg(not(test))] fn g() { b::h() }\nmod b;",
            ),
            ("src/a.rs", "pub struct X(crate::Y);"),
            ("src/b.rs", "pub fn h() {}"),
        ]);
        assert!(c.walks().is_empty(), "{:?}", c.walks());
        assert_eq!(
            c.edge_names(),
            ["a -> crate", "crate -> b"].map(String::from).into()
        );
        let cfg = |s: &str| cfg_without_test(&syn::parse_str(s).unwrap());
        assert_eq!(cfg("test"), Some(false));
        assert_eq!(cfg("not(test)"), Some(true));
        assert_eq!(cfg("all(test, feature = \"x\")"), Some(false));
        assert_eq!(cfg("any(test, feature = \"x\")"), None);
        assert_eq!(cfg("unix"), None);
    }
}
