//! The library's module graph has no cycle, its folders' graph has none either, and the
//! physics never reaches the FMU adapter or the FMI runtime. Every `crate::…`, `super::…`
//! and `child::…` path of a module (comments and test modules left out) is an edge to the
//! module that path names. A module and its own submodules may use each other (a parent
//! holds what its children share); any other cycle, between siblings or across folders,
//! fails. At the folder level (`spec`, `structure`, `gear`, …: every module collapsed into
//! its top-level folder, a file at the root being a folder of its own) no cycle is allowed
//! at all: each folder is a layer that uses only the layers below it.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src");

/// Module path (`simulation::fast`) → source text, for every module file of the library.
fn modules() -> BTreeMap<String, String> {
    fn walk(dir: &Path, prefix: &[String], out: &mut BTreeMap<String, String>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let name = e.file_name().to_string_lossy().into_owned();
            if p.is_dir() {
                if name != "bin" {
                    let mut next = prefix.to_vec();
                    next.push(name);
                    walk(&p, &next, out);
                }
            } else if let Some(stem) = name.strip_suffix(".rs") {
                let mut path = prefix.to_vec();
                if !matches!(stem, "mod" | "lib") {
                    path.push(stem.to_owned());
                }
                if path.last().is_some_and(|s| s == "tests") {
                    continue;
                }
                out.insert(path.join("::"), std::fs::read_to_string(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(Path::new(SRC), &[], &mut out);
    out
}

/// The text without comments and without a trailing `#[cfg(test)] mod tests { … }`.
fn code(text: &str) -> String {
    let body = match text.find("#[cfg(test)]\nmod tests {") {
        Some(i) => &text[..i],
        None => text,
    };
    body.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The longest module that prefixes `path` (`a::b::Item` → `a::b`).
fn resolve<'a>(path: &[&str], modules: &'a BTreeMap<String, String>) -> Option<&'a str> {
    (1..=path.len())
        .rev()
        .map(|k| path[..k].join("::"))
        .find_map(|m| modules.get_key_value(&m).map(|(k, _)| k.as_str()))
}

/// Paths following `prefix` in `text`, split at `::`.
fn paths<'t>(text: &'t str, prefix: &str) -> Vec<Vec<&'t str>> {
    text.match_indices(prefix)
        .filter(|(i, _)| {
            !text[..*i]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || c == '_')
        })
        .map(|(i, _)| {
            let rest = &text[i + prefix.len()..];
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(rest.len());
            rest[..end].split("::").filter(|s| !s.is_empty()).collect()
        })
        .collect()
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let modules = modules();
    let mut graph = BTreeMap::new();
    for (m, text) in &modules {
        if m.is_empty() {
            continue; // the crate root only declares and re-exports
        }
        let code = code(text);
        let own: Vec<&str> = m.split("::").collect();
        let parent = &own[..own.len() - 1];
        let mut edges: BTreeSet<String> = BTreeSet::new();
        for p in paths(&code, "crate::") {
            edges.extend(resolve(&p, &modules).map(str::to_owned));
        }
        for p in paths(&code, "super::") {
            let full: Vec<&str> = parent.iter().copied().chain(p).collect();
            edges.extend(resolve(&full, &modules).map(str::to_owned));
        }
        let children = modules
            .keys()
            .filter_map(|k| k.strip_prefix(&format!("{m}::")))
            .filter(|c| !c.contains("::"));
        for c in children {
            if !paths(&code, &format!("{c}::")).is_empty() {
                edges.insert(format!("{m}::{c}"));
            }
        }
        edges.retain(|e| e != m && !e.is_empty());
        graph.insert(m.clone(), edges);
    }
    graph
}

/// Whether module `a` is `b` or one of its ancestors.
fn contains(a: &str, b: &str) -> bool {
    b == a || b.starts_with(&format!("{a}::"))
}

/// Strongly connected components of more than one module (Tarjan's algorithm).
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct Tarjan<'g> {
        graph: &'g BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        out: Vec<Vec<String>>,
    }
    impl<'g> Tarjan<'g> {
        fn visit(&mut self, v: &'g str) {
            let i = self.index.len();
            self.index.insert(v, i);
            self.low.insert(v, i);
            self.stack.push(v);
            for w in &self.graph[v] {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    self.low.entry(v).and_modify(|l| *l = (*l).min(lw));
                } else if self.stack.contains(&w) {
                    let iw = self.index[w];
                    self.low.entry(v).and_modify(|l| *l = (*l).min(iw));
                }
            }
            if self.low[v] == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    comp.push(w.to_owned());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    comp.sort();
                    self.out.push(comp);
                }
            }
        }
    }
    let mut t = Tarjan {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v.as_str()) {
            t.visit(v);
        }
    }
    t.out
}

/// The cycles that are not a module with its own submodules.
fn foreign_cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    cycles(graph)
        .into_iter()
        .filter(|c| !c.iter().any(|root| c.iter().all(|m| contains(root, m))))
        .collect()
}

/// The graph of the top-level folders: an edge a → b for every module edge from a module
/// of folder a to one of folder b ≠ a.
fn folder_graph(graph: &BTreeMap<String, BTreeSet<String>>) -> BTreeMap<String, BTreeSet<String>> {
    let folder = |m: &str| m.split("::").next().unwrap_or("").to_owned();
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (m, edges) in graph {
        let a = folder(m);
        out.entry(a.clone()).or_default();
        for e in edges {
            let b = folder(e);
            if b != a {
                out.entry(a.clone()).or_default().insert(b.clone());
                out.entry(b).or_default();
            }
        }
    }
    out
}

#[test]
fn the_module_graph_has_no_cycle() {
    let bad = foreign_cycles(&graph());
    assert!(bad.is_empty(), "module cycles: {bad:?}");
}

#[test]
fn the_folder_graph_has_no_cycle() {
    let folders = folder_graph(&graph());
    let bad = cycles(&folders);
    assert!(
        bad.is_empty(),
        "folder cycles: {bad:?} (folder graph: {folders:?})"
    );
}

#[test]
fn the_physics_never_reaches_the_fmu() {
    let graph = graph();
    for (m, edges) in &graph {
        if m.starts_with("rotor_fmu") || m.is_empty() {
            continue;
        }
        for e in edges {
            assert!(
                !e.starts_with("rotor_fmu"),
                "{m} uses {e}: the physics must not know the FMU adapter"
            );
        }
    }
    for (m, text) in modules() {
        if m.starts_with("rotor_fmu") {
            continue;
        }
        assert!(
            paths(&code(&text), "fmi_export::").is_empty(),
            "{m} names fmi_export: only the adapter rotor_fmu may use the FMI runtime"
        );
    }
}

#[test]
fn a_cycle_across_folders_is_found_and_a_family_is_not() {
    let edges = |pairs: &[(&str, &str)]| {
        let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in pairs {
            g.entry(a.to_string()).or_default().insert(b.to_string());
            g.entry(b.to_string()).or_default();
        }
        g
    };
    let family = edges(&[("sim", "sim::fast"), ("sim::fast", "sim")]);
    assert!(foreign_cycles(&family).is_empty());
    let across = edges(&[
        ("structure::disk", "sim"),
        ("sim", "sim::setup"),
        ("sim::setup", "structure"),
        ("structure", "structure::disk"),
    ]);
    assert_eq!(foreign_cycles(&across).len(), 1);
    let siblings = edges(&[("a::x", "a::y"), ("a::y", "a::x")]);
    assert_eq!(foreign_cycles(&siblings).len(), 1);
    // Two folders using each other through different files: no module cycle, but a folder
    // cycle.
    let layers = edges(&[("spec", "gear::geometry"), ("gear::mesh", "spec")]);
    assert!(foreign_cycles(&layers).is_empty());
    assert_eq!(cycles(&folder_graph(&layers)).len(), 1);
    assert!(cycles(&folder_graph(&family)).is_empty());
    let text = code("use crate::a::Y; // crate::c");
    assert_eq!(paths(&text, "crate::"), [vec!["a", "Y"]]);
}
