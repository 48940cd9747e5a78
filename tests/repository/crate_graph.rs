//! The workspace's crate graph, read from `Cargo.lock` (every dependency a package can
//! pull in, dev and build dependencies included): the FMI runtime and the DC motor FMU
//! reach no numerical crate and not the rotor; the FMI crates never depend on the rotor.

use std::collections::{BTreeMap, BTreeSet};

/// Each package of the lock file with the names of its dependencies.
fn lock() -> BTreeMap<String, Vec<String>> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.lock"))
        .expect("Cargo.lock");
    let mut out = BTreeMap::new();
    for block in text.split("[[package]]").skip(1) {
        let field = |key: &str| {
            block.lines().find_map(|l| {
                l.strip_prefix(&format!("{key} = \""))
                    .and_then(|r| r.strip_suffix('"'))
                    .map(str::to_owned)
            })
        };
        let name = field("name").expect("a package has a name");
        let deps = block
            .split_once("dependencies = [")
            .map(|(_, rest)| rest.split(']').next().unwrap_or(""))
            .unwrap_or("")
            .split(',')
            .filter_map(|d| d.trim().trim_matches('"').split(' ').next())
            .filter(|d| !d.is_empty())
            .map(str::to_owned)
            .collect();
        out.insert(name, deps);
    }
    out
}

/// Every package `root` can reach (itself included).
fn reach(lock: &BTreeMap<String, Vec<String>>, root: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![root.to_owned()];
    while let Some(p) = todo.pop() {
        if seen.insert(p.clone()) {
            todo.extend(lock.get(&p).into_iter().flatten().cloned());
        }
    }
    seen
}

const NUMERICAL: [&str; 5] = ["faer", "nalgebra", "pulp", "gemm", "helical-gear-rotor"];

#[test]
fn the_runtime_and_the_motor_reach_no_numerical_crate() {
    let lock = lock();
    for package in [
        "fmi-export",
        "dc-motor-pi",
        "fmi-build",
        "fmi-tools",
        "fmi-testkit",
    ] {
        assert!(lock.contains_key(package), "{package} is not in Cargo.lock");
        let reached = reach(&lock, package);
        for n in NUMERICAL {
            assert!(!reached.contains(n), "{package} reaches {n}: {reached:?}");
        }
    }
    let rotor = reach(&lock, "helical-gear-rotor");
    assert!(
        rotor.contains("faer") && rotor.contains("fmi-export"),
        "{rotor:?}"
    );
}

#[test]
fn the_runtime_has_no_dependency_at_all() {
    // Its one dependency edge is the dev-dependency on the test kit (for its tests).
    assert_eq!(lock()["fmi-export"], ["fmi-testkit"]);
}
