//! The packager (`fmi_tools::package`, the `fmi-tools package` command) on the rotor's
//! package with dummy binaries, each holding the GUID as a real one does: `--binary win64=… --binary darwin64=…` adds
//! `binaries/<platform>/<modelIdentifier>.<ext>` byte for byte and leaves every other entry
//! as the package without them has it; bad `--binary` arguments are refused with a message;
//! `--fmi3` writes the FMI 3.0 FMU: the converted modelDescription, the binaries under the
//! 3.0 platform tuples (darwin64 under both x86_64-darwin and aarch64-darwin) and
//! `terminalsAndIcons/terminalsAndIcons.xml`, the other entries as in the 2.0 FMU.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use helical_gear_rotor::rotor_fmu::variables::GUID;

const ID: &str = "HelicalGearRotor";

/// A fresh directory under the system's temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("hgr_package_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }

    /// Writes `bytes` and this build's GUID (which every binary of the FMU holds, and the
    /// packager looks for) to `name` in the directory; returns its path.
    fn file(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, [bytes, GUID.as_bytes()].concat()).unwrap();
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The packager run on this package's root with `args`: its summary line or its refusal.
fn package(args: &[String]) -> Result<String, String> {
    let root = ["--root".to_owned(), env!("CARGO_MANIFEST_DIR").to_owned()];
    fmi_tools::package::run(&[&root[..], args].concat())
}

fn arg(s: impl AsRef<std::ffi::OsStr>) -> String {
    s.as_ref().to_string_lossy().into_owned()
}

/// Every entry of the zip at `path`, by name.
fn entries(path: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut out = BTreeMap::new();
    for i in 0..zip.len() {
        let mut f = zip.by_index(i).unwrap();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        out.insert(f.name().unwrap().into_owned(), bytes);
    }
    out
}

#[test]
fn extra_binaries_are_merged_byte_for_byte() {
    let dir = TempDir::new("merge");
    let so = dir.file("libhelical_gear_rotor.so", b"\x7fELF dummy linux64");
    let dll = dir.file("helical_gear_rotor.dll", b"MZ dummy win64\0\xff");
    let dylib = dir.file(
        "libhelical_gear_rotor.dylib",
        b"\xcf\xfa\xed\xfe dummy darwin64",
    );
    let plain = dir.0.join("plain.fmu");
    let merged = dir.0.join("merged.fmu");

    let base = ["--lib".into(), arg(&so), "--out".into()];
    let out = package(&[&base[..], &[arg(&plain)]].concat());
    assert!(out.is_ok(), "{out:?}");
    let out = package(
        &[
            &base[..],
            &[
                arg(&merged),
                "--binary".into(),
                format!("darwin64={}", arg(&dylib)),
                "--binary".into(),
                format!("win64={}", arg(&dll)),
            ],
        ]
        .concat(),
    );
    assert!(out.is_ok(), "{out:?}");
    assert!(
        out.as_ref().unwrap().contains("linux64, win64, darwin64"),
        "{out:?}"
    );

    let plain = entries(&plain);
    let mut merged = entries(&merged);
    for (name, source) in [
        (format!("binaries/linux64/{ID}.so"), &so),
        (format!("binaries/win64/{ID}.dll"), &dll),
        (format!("binaries/darwin64/{ID}.dylib"), &dylib),
    ] {
        let bytes = merged
            .get(&name)
            .unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!(bytes, &std::fs::read(source).unwrap(), "{name}");
    }
    merged.remove(&format!("binaries/win64/{ID}.dll"));
    merged.remove(&format!("binaries/darwin64/{ID}.dylib"));
    assert_eq!(
        merged.keys().collect::<Vec<_>>(),
        plain.keys().collect::<Vec<_>>()
    );
    assert_eq!(merged, plain, "the other entries changed");
    let xml = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml"),
    )
    .unwrap();
    assert_eq!(merged["modelDescription.xml"], xml);
}

#[test]
fn bad_binary_arguments_are_refused() {
    let dir = TempDir::new("refuse");
    let so = dir.file("libhelical_gear_rotor.so", b"linux64");
    let dll = dir.file("helical_gear_rotor.dll", b"win64");
    let other_dll = dir.file("other.dll", b"win64 again");
    let dylib = dir.file("libhelical_gear_rotor.dylib", b"darwin64");
    let out_path = dir.0.join("refused.fmu");
    let missing = dir.0.join("missing.dll");
    let cases: [(&str, Vec<String>, &str); 8] = [
        (
            "unknown platform",
            vec![format!("win128={}", arg(&dll))],
            "unknown platform \"win128\" (known: linux64, linux32, win64, win32, darwin64)",
        ),
        (
            "missing file",
            vec![format!("win64={}", arg(&missing))],
            "missing.dll: no such file",
        ),
        (
            "wrong extension",
            vec![format!("win64={}", arg(&dylib))],
            "win64 needs a .dll file",
        ),
        (
            "wrong extension",
            vec![format!("darwin64={}", arg(&so))],
            "darwin64 needs a .dylib file",
        ),
        (
            "same platform twice",
            vec![
                format!("win64={}", arg(&dll)),
                format!("win64={}", arg(&other_dll)),
            ],
            "--binary win64: the platform is given twice",
        ),
        (
            "linux64 besides --lib",
            vec![format!("linux64={}", arg(&so))],
            "linux64 is given twice",
        ),
        (
            "no PLATFORM=PATH",
            vec![arg(&dll)],
            "expected PLATFORM=PATH",
        ),
        (
            "empty path",
            vec!["win64=".into()],
            "expected PLATFORM=PATH",
        ),
    ];
    for (what, binaries, message) in cases {
        let mut args = vec!["--lib".into(), arg(&so), "--out".into(), arg(&out_path)];
        for b in binaries {
            args.extend(["--binary".into(), b]);
        }
        let err = package(&args).expect_err(what);
        assert!(err.contains(message), "{what}: {err:?} lacks {message:?}");
        assert!(!out_path.exists(), "{what}: wrote {}", out_path.display());
    }
    let err = package(&["--binary".into()]).unwrap_err();
    assert!(err.contains("--binary needs a value"), "{err}");
}

/// A binary that does not hold the modelDescription's GUID was built from another one: the
/// importer would refuse the FMU at instantiation, so the packager refuses it here.
#[test]
fn a_binary_of_another_build_is_refused() {
    let dir = TempDir::new("foreign");
    let so = dir.file("libhelical_gear_rotor.so", b"linux64");
    let foreign = dir.0.join("helical_gear_rotor.dll");
    std::fs::write(&foreign, b"MZ a build of another modelDescription").unwrap();
    let foreign_so = dir.0.join("libother.so");
    std::fs::write(&foreign_so, b"\x7fELF a build of another modelDescription").unwrap();
    let out_path = dir.0.join("refused.fmu");
    for args in [
        vec![
            "--lib".into(),
            arg(&foreign_so),
            "--out".into(),
            arg(&out_path),
        ],
        vec![
            "--lib".into(),
            arg(&so),
            "--out".into(),
            arg(&out_path),
            "--binary".into(),
            format!("win64={}", arg(&foreign)),
        ],
    ] {
        let err = package(&args).expect_err("a foreign binary");
        assert!(
            err.contains("does not hold this modelDescription's GUID") && err.contains(GUID),
            "{err}"
        );
        assert!(!out_path.exists());
    }
}

#[test]
fn fmi3_package_has_the_converted_description_and_the_platform_tuples() {
    let dir = TempDir::new("fmi3");
    let so = dir.file("libhelical_gear_rotor.so", b"\x7fELF dummy linux64");
    let dll = dir.file("helical_gear_rotor.dll", b"MZ dummy win64\0\xff");
    let dylib = dir.file("libhelical_gear_rotor.dylib", b"\xca\xfe\xba\xbe universal");
    let fmu2 = dir.0.join("two.fmu");
    let fmu3 = dir.0.join("three.fmu");
    let binaries = [
        "--binary".into(),
        format!("darwin64={}", arg(&dylib)),
        "--binary".into(),
        format!("win64={}", arg(&dll)),
    ];
    let out = package(
        &[
            &["--lib".into(), arg(&so), "--out".into(), arg(&fmu2)],
            &binaries[..],
        ]
        .concat(),
    );
    assert!(out.is_ok(), "{out:?}");
    let out = package(
        &[
            &[
                "--fmi3".into(),
                "--lib".into(),
                arg(&so),
                "--out".into(),
                arg(&fmu3),
            ],
            &binaries[..],
        ]
        .concat(),
    );
    assert!(out.is_ok(), "{out:?}");
    assert!(
        out.as_ref()
            .unwrap()
            .contains("(FMI 3.0; x86_64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin;"),
        "{out:?}"
    );

    let two = entries(&fmu2);
    let three = entries(&fmu3);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let xml2 = std::fs::read_to_string(root.join("modelDescription/modelDescription.xml")).unwrap();
    let guid = GUID;
    let xml3 = fmi_tools::fmi3_model_description::from_fmi2(&xml2, guid).unwrap();
    assert_eq!(three["modelDescription.xml"], xml3.as_bytes());
    assert!(xml3.contains(&format!("instantiationToken=\"{guid}\"")));
    assert_eq!(
        three["terminalsAndIcons/terminalsAndIcons.xml"],
        std::fs::read(root.join("modelDescription/terminalsAndIcons.xml")).unwrap()
    );
    let mut expected: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    for (folder, ext, source) in [
        ("x86_64-linux", "so", &so),
        ("x86_64-windows", "dll", &dll),
        ("x86_64-darwin", "dylib", &dylib),
        ("aarch64-darwin", "dylib", &dylib),
    ] {
        expected.insert(
            format!("binaries/{folder}/{ID}.{ext}"),
            std::fs::read(source).unwrap(),
        );
    }
    for (name, bytes) in &two {
        if !name.starts_with("binaries/") && name != "modelDescription.xml" {
            expected.insert(name.clone(), bytes.clone());
        }
    }
    expected.insert("modelDescription.xml".into(), xml3.into_bytes());
    expected.insert(
        "terminalsAndIcons/terminalsAndIcons.xml".into(),
        three["terminalsAndIcons/terminalsAndIcons.xml"].clone(),
    );
    assert!(expected.contains_key("resources/paper_case.json"));
    assert!(expected.contains_key("documentation/index.html"));
    assert_eq!(
        three.keys().collect::<Vec<_>>(),
        expected.keys().collect::<Vec<_>>()
    );
    assert_eq!(three, expected);
    assert!(
        !two.keys().any(|k| k.starts_with("terminalsAndIcons/")),
        "the 2.0 FMU stays as it was"
    );
    assert_eq!(two["modelDescription.xml"], xml2.as_bytes());
}

#[test]
fn fmi3_names_follow_the_2_0_ones() {
    use fmi_tools::package::{PLATFORMS, fmi3_default_out, platform_tuples};
    assert_eq!(
        fmi3_default_out(Path::new("target/fmu/HelicalGearRotor.fmu")),
        Path::new("target/fmu/HelicalGearRotor-fmi3.fmu")
    );
    let tuples: Vec<_> = PLATFORMS
        .iter()
        .map(|(p, _, _)| (*p, platform_tuples(p)))
        .collect();
    assert_eq!(
        tuples,
        [
            ("linux64", &["x86_64-linux"][..]),
            ("linux32", &["x86-linux"][..]),
            ("win64", &["x86_64-windows"][..]),
            ("win32", &["x86-windows"][..]),
            ("darwin64", &["x86_64-darwin", "aarch64-darwin"][..]),
        ]
    );
    let dir = TempDir::new("fmi3_refuse");
    let so = dir.file("libhelical_gear_rotor.so", b"linux64");
    let out_path = dir.0.join("refused.fmu");
    let out = package(&[
        "--fmi3".into(),
        "--lib".into(),
        arg(&so),
        "--out".into(),
        arg(&out_path),
        "--binary".into(),
        format!("x86_64-windows={}", arg(&so)),
    ]);
    assert!(
        out.as_ref()
            .is_err_and(|e| e.contains("unknown platform \"x86_64-windows\"")),
        "--binary takes the 2.0 names: {out:?}"
    );
    assert!(!out_path.exists());
}
