//! Every reference in the repository's code, docs and scripts resolves inside the
//! repository: each path it names (`src/…`, `docs/…`, `tests/…`, …) exists, each Markdown
//! link's target exists, each `file.md#anchor` names a heading of that file, and nothing
//! points to a design file outside the project (users clone the project only).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Top-level folders whose paths the texts name.
const FOLDERS: [&str; 8] = [
    "src/",
    "tests/",
    "docs/",
    "benches/",
    "fmu_scripts/",
    "resources/",
    "modelDescription/",
    ".ci/",
];

/// Files to scan: the repository's text files, without build output and caches.
fn texts() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            let name = e.file_name().to_string_lossy().into_owned();
            if p.is_dir() {
                let skip = ["target", ".git", ".venv", "out", "corpus", "__pycache__"];
                if !skip.contains(&name.as_str()) {
                    walk(&p, out);
                }
            } else {
                let text = [".rs", ".md", ".py", ".sh", ".toml", ".yaml", ".xml"];
                if text.iter().any(|x| name.ends_with(x)) || name == "run" {
                    out.push(p);
                }
            }
        }
    }
    let mut out = Vec::new();
    walk(Path::new(ROOT), &mut out);
    out.sort();
    out
}

/// The package root of a file: the nearest folder above it with a Cargo.toml (paths in
/// the DC motor package are relative to its own root).
fn package_root(file: &Path) -> PathBuf {
    let mut dir = file.parent().unwrap_or(Path::new(ROOT));
    while !dir.join("Cargo.toml").exists() && dir != Path::new(ROOT) {
        dir = dir.parent().unwrap_or(Path::new(ROOT));
    }
    dir.to_path_buf()
}

/// GitHub's anchor of a heading: lower case, punctuation other than `-` and `_` dropped,
/// spaces as `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

fn anchors(md: &Path) -> BTreeSet<String> {
    let text = std::fs::read_to_string(md).unwrap_or_default();
    let mut fenced = false;
    let mut out = BTreeSet::new();
    for line in text.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            out.insert(slug(line.trim_start_matches('#')));
        }
    }
    out
}

/// Path-like tokens of a text that start with one of [`FOLDERS`], with an optional anchor.
fn path_tokens(text: &str) -> Vec<String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || "_./-#*{}<>$".contains(c);
    let mut out = Vec::new();
    for (i, _) in text.char_indices() {
        let rest = &text[i..];
        let boundary = text[..i]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || "_./-".contains(c)));
        if !boundary || !FOLDERS.iter().any(|f| rest.starts_with(f)) {
            continue;
        }
        let token: String = rest.chars().take_while(|&c| allowed(c)).collect();
        out.push(token.trim_end_matches(['.', ',', ':']).to_owned());
    }
    out
}

/// Targets of Markdown links `](target)`.
fn link_targets(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|s| s.split(')').next())
        .map(|t| t.split_whitespace().next().unwrap_or("").to_owned())
        .filter(|t| !t.is_empty() && !t.contains("://") && !t.starts_with("mailto:"))
        .collect()
}

/// `target` (a path with an optional `#anchor`) resolved from `bases`, or why not.
fn check(target: &str, bases: &[PathBuf], own: &Path) -> Result<(), String> {
    let (path, anchor) = match target.split_once('#') {
        Some((p, a)) => (p, Some(a)),
        None => (target, None),
    };
    let file = if path.is_empty() {
        own.to_path_buf()
    } else {
        bases
            .iter()
            .map(|b| b.join(path))
            .find(|p| p.exists())
            .ok_or_else(|| format!("{path} does not exist"))?
    };
    if let Some(a) = anchor.filter(|a| !a.is_empty()) {
        if !anchors(&file).contains(a) {
            return Err(format!("{} has no heading #{a}", file.display()));
        }
    }
    Ok(())
}

#[test]
fn every_path_and_anchor_resolves_inside_the_repository() {
    let mut broken = BTreeSet::new();
    let outside = [["MODEL", ".md"].concat(), ["..", "/shared"].concat()];
    for file in texts() {
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        let rel = file.strip_prefix(ROOT).unwrap().display().to_string();
        for o in &outside {
            if text.contains(o.as_str()) {
                broken.insert(format!("{rel}: names {o}, which is not in the repository"));
            }
        }
        let bases = [
            PathBuf::from(ROOT),
            package_root(&file),
            file.parent().unwrap().to_path_buf(),
        ];
        let mut targets = path_tokens(&text);
        if rel.ends_with(".md") {
            targets.extend(link_targets(&text));
        }
        for t in targets {
            // Globs, templates and build output are not files of the repository.
            if t.contains(['*', '{', '<', '$']) || t.starts_with("target/") {
                continue;
            }
            if let Err(why) = check(&t, &bases, &file) {
                broken.insert(format!("{rel}: {t}: {why}"));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "{} broken references:\n{}",
        broken.len(),
        broken.into_iter().collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn slugs_follow_github() {
    assert_eq!(
        slug(" The paper's printing errors and what the code does instead"),
        "the-papers-printing-errors-and-what-the-code-does-instead"
    );
    assert_eq!(slug("Newmark-beta"), "newmark-beta");
    assert_eq!(slug("Set-up (two commands)"), "set-up-two-commands");
    assert_eq!(
        path_tokens("see `docs/model.md#fast-solver`, and src/dof.rs."),
        ["docs/model.md#fast-solver", "src/dof.rs"]
    );
}
