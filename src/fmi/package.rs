//! The FMU packager shared by every FMU built on this layer (`package-fmu` of this
//! package, `package-dc-motor` of `fmu_scripts/dc_motor`).
//!
//! Arguments: `[--fmi3] [--lib PATH] [--out PATH] [--resource FILE]... [--binary PLATFORM=PATH]...`
//! Contents: `modelDescription.xml`; `binaries/linux64/<modelIdentifier>.so` (the renamed
//! cdylib of `--lib`); `binaries/<PLATFORM>/<modelIdentifier>.<ext>` for each `--binary`
//! (prebuilt on another machine: [`PLATFORMS`] lists the names and extensions); `resources/`
//! = every file of the package's `resources/` directory if it exists, plus each
//! `--resource FILE`; and `documentation/index.html`, generated from the variable table.
//! Refuses to package when the XML's guid is stale (the binary would reject the XML) or
//! belongs to another build, and refuses a `--binary` of an unknown platform, a missing
//! file, the wrong extension or a platform given twice.
//!
//! `--fmi3` writes the FMI 3.0 FMU instead (the same cdylib exports `fmi2*` and `fmi3*`),
//! by default `<stem>-fmi3.fmu` beside the 2.0 default: `modelDescription.xml` translated
//! from the 2.0 one ([`crate::fmi3::model_description::from_fmi2`], instantiationToken =
//! the guid); the binaries under the FMI 3.0 platform tuples of [`PLATFORMS`]
//! (`--binary` keeps the 2.0 names; darwin64, a universal dylib, goes to both
//! `x86_64-darwin` and `aarch64-darwin`); `terminalsAndIcons/terminalsAndIcons.xml` when
//! the package has `modelDescription/terminalsAndIcons.xml`; resources and documentation as
//! for 2.0.

use super::docs;
use super::guid;
use super::variables::ModelInfo;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What to package.
pub struct PackageSpec<'a> {
    /// The FMU's `MODEL_INFO`.
    pub info: &'static ModelInfo,
    /// Package root: holds `modelDescription/modelDescription.xml` and optionally `resources/`.
    pub root: &'a Path,
    /// The cdylib when `--lib` is not given.
    pub default_lib: &'a Path,
    /// The `.fmu` file when `--out` is not given.
    pub default_out: &'a Path,
    /// HTML paragraph(s) describing the model, for `documentation/index.html`.
    pub description_html: &'a str,
}

/// The platforms a binary may be built for: its FMI 2.0 folder, the extension its file must
/// have, and its FMI 3.0 folders (the platform tuples of FMI 3.0.2, section 2.5 "FMU
/// Distribution"; darwin64 is the universal x86_64 + arm64 dylib of
/// `.github/workflows/platforms.yml`, so it serves both Apple tuples).
pub const PLATFORMS: [(&str, &str, &[&str]); 5] = [
    ("linux64", "so", &["x86_64-linux"]),
    ("linux32", "so", &["x86-linux"]),
    ("win64", "dll", &["x86_64-windows"]),
    ("win32", "dll", &["x86-windows"]),
    ("darwin64", "dylib", &["x86_64-darwin", "aarch64-darwin"]),
];

/// The FMI 3.0 binary folders of the FMI 2.0 platform `platform` ([`PLATFORMS`]).
pub fn platform_tuples(platform: &str) -> &'static [&'static str] {
    PLATFORMS
        .iter()
        .find(|(p, _, _)| *p == platform)
        .map_or(&[], |(_, _, t)| t)
}

/// `<stem>-fmi3.fmu` beside the 2.0 default `default_out` (`target/fmu/X.fmu` →
/// `target/fmu/X-fmi3.fmu`).
pub fn fmi3_default_out(default_out: &Path) -> PathBuf {
    let stem = default_out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    default_out.with_file_name(format!("{stem}-fmi3.fmu"))
}

/// Checks that `path` exists and has the extension of `platform`; returns the platform's
/// `(folder, extension)`.
pub fn check_binary(platform: &str, path: &Path) -> Result<(&'static str, &'static str), String> {
    let Some(&(folder, ext, _)) = PLATFORMS.iter().find(|(p, _, _)| *p == platform) else {
        let names: Vec<_> = PLATFORMS.iter().map(|(p, _, _)| *p).collect();
        return Err(format!(
            "unknown platform {platform:?} (known: {})",
            names.join(", ")
        ));
    };
    let has_ext = path
        .extension()
        .is_some_and(|e| e.to_string_lossy().eq_ignore_ascii_case(ext));
    if !has_ext {
        return Err(format!(
            "{platform} needs a .{ext} file, got {}",
            path.display()
        ));
    }
    if !path.is_file() {
        return Err(format!("{}: no such file", path.display()));
    }
    Ok((folder, ext))
}

/// Parses one `--binary` value, `PLATFORM=PATH`, and checks it ([`check_binary`]).
pub fn parse_binary(value: &str) -> Result<(&'static str, &'static str, PathBuf), String> {
    let (platform, path) = value
        .split_once('=')
        .filter(|(p, f)| !p.is_empty() && !f.is_empty())
        .ok_or_else(|| format!("--binary {value:?}: expected PLATFORM=PATH"))?;
    let path = PathBuf::from(path);
    let (folder, ext) =
        check_binary(platform, &path).map_err(|e| format!("--binary {value}: {e}"))?;
    Ok((folder, ext, path))
}

fn fail(msg: &str) -> ! {
    eprintln!("package: {msg}");
    std::process::exit(1)
}

fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect_files(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// Runs the packager with the process's arguments (see the module docs) for `spec`.
pub fn run(spec: &PackageSpec<'_>) {
    let info = spec.info;
    let model_identifier = info.model_identifier;
    let root = spec.root;
    let mut lib: Option<PathBuf> = None;
    let mut extra: Vec<(&'static str, &'static str, PathBuf)> = Vec::new();
    let mut out: Option<PathBuf> = None;
    let mut fmi3 = false;
    let mut resources: Vec<(String, PathBuf)> = Vec::new();
    let res_dir = root.join("resources");
    let mut files = Vec::new();
    collect_files(&res_dir, &mut files);
    for f in files {
        let rel = f
            .strip_prefix(&res_dir)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        resources.push((rel, f));
    }
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--lib" => lib = Some(PathBuf::from(value())),
            "--binary" => {
                let b = parse_binary(&value()).unwrap_or_else(|e| fail(&e));
                if extra.iter().any(|(p, _, _)| *p == b.0) {
                    fail(&format!("--binary {}: the platform is given twice", b.0));
                }
                extra.push(b);
            }
            "--out" => out = Some(PathBuf::from(value())),
            "--fmi3" => fmi3 = true,
            "--resource" => {
                let p = PathBuf::from(value());
                let name = p
                    .file_name()
                    .unwrap_or_else(|| fail("--resource needs a file"))
                    .to_string_lossy()
                    .into_owned();
                resources.push((name, p));
            }
            other => fail(&format!("unknown argument {other}")),
        }
    }

    let mut binaries = match (lib, extra.iter().position(|(p, _, _)| *p == "linux64")) {
        (Some(_), Some(_)) => fail("linux64 is given twice: by --lib and by --binary linux64=…"),
        (None, Some(i)) => vec![extra.remove(i)],
        (lib, None) => {
            let lib = lib.unwrap_or_else(|| spec.default_lib.to_path_buf());
            check_binary("linux64", &lib).unwrap_or_else(|e| fail(&format!("--lib: {e}")));
            vec![("linux64", "so", lib)]
        }
    };
    extra.sort_by_key(|(p, _, _)| PLATFORMS.iter().position(|(q, _, _)| q == p));
    binaries.extend(extra);
    let out = out.unwrap_or_else(|| {
        if fmi3 {
            fmi3_default_out(spec.default_out)
        } else {
            spec.default_out.to_path_buf()
        }
    });

    let xml_path = root.join("modelDescription/modelDescription.xml");
    let xml = std::fs::read_to_string(&xml_path)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", xml_path.display())));
    let computed = guid::computed_guid(&xml);
    if guid::written_guid(&xml) != Some(computed.as_str()) {
        fail(&format!(
            "modelDescription.xml guid is stale: {}",
            guid::REGENERATE_HINT
        ));
    }
    if computed != info.guid || info.xml_guid != info.guid {
        fail("the package-fmu binary was built from another modelDescription.xml: rebuild");
    }
    let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
    let mut folders: Vec<&str> = Vec::new();
    if fmi3 {
        let xml3 = crate::fmi3::model_description::from_fmi2(&xml, info.guid).unwrap_or_else(|e| {
            fail(&format!(
                "{}: no FMI 3.0 translation: {e}",
                xml_path.display()
            ))
        });
        entries.push(("modelDescription.xml".into(), xml3.into_bytes()));
    } else {
        entries.push(("modelDescription.xml".into(), xml.into_bytes()));
    }
    for (platform, ext, path) in &binaries {
        let bytes =
            std::fs::read(path).unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
        let targets: &[&str] = if fmi3 {
            platform_tuples(platform)
        } else {
            std::slice::from_ref(platform)
        };
        for folder in targets {
            entries.push((
                format!("binaries/{folder}/{model_identifier}.{ext}"),
                bytes.clone(),
            ));
            folders.push(folder);
        }
    }
    let terminals = root.join("modelDescription/terminalsAndIcons.xml");
    if fmi3 && terminals.is_file() {
        let bytes = std::fs::read(&terminals)
            .unwrap_or_else(|e| fail(&format!("{}: {e}", terminals.display())));
        entries.push(("terminalsAndIcons/terminalsAndIcons.xml".into(), bytes));
    }

    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(&format!("{}: {e}", dir.display())));
    }
    let file =
        std::fs::File::create(&out).unwrap_or_else(|e| fail(&format!("{}: {e}", out.display())));
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, bytes: &[u8]| {
        zip.start_file(name, opts)
            .and_then(|_| zip.write_all(bytes).map_err(Into::into))
            .unwrap_or_else(|e| fail(&format!("writing {name}: {e}")));
    };
    for (name, bytes) in &entries {
        add(name, bytes);
    }
    for (name, path) in &resources {
        let bytes =
            std::fs::read(path).unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
        add(&format!("resources/{name}"), &bytes);
    }
    add(
        "documentation/index.html",
        docs::html(info, spec.description_html).as_bytes(),
    );
    zip.finish()
        .unwrap_or_else(|e| fail(&format!("finishing {}: {e}", out.display())));
    println!(
        "wrote {} (FMI {}; {}; {} resource file(s))",
        out.display(),
        if fmi3 { "3.0" } else { "2.0" },
        folders.join(", "),
        resources.len()
    );
}
