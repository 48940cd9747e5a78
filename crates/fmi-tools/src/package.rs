//! The FMU packager of every FMU built on `fmi-export` (`fmi-tools package`).
//!
//! Arguments: `[--root DIR] [--fmi3] [--lib PATH] [--out PATH] [--resource FILE]...
//! [--binary PLATFORM=PATH]...`. `DIR` (default `.`) is the FMU's package: it holds
//! `modelDescription/modelDescription.xml`, optionally `modelDescription/description.html`
//! (the model's paragraphs for the documentation), `modelDescription/terminalsAndIcons.xml`
//! and `resources/`. Contents: `modelDescription.xml`; `binaries/linux64/<modelIdentifier>.so`
//! (the renamed cdylib of `--lib`); `binaries/<PLATFORM>/<modelIdentifier>.<ext>` for each
//! `--binary` (prebuilt on another machine: [`PLATFORMS`] lists the names and extensions);
//! `resources/` = every file of the package's `resources/` directory if it exists, plus each
//! `--resource FILE`; and `documentation/index.html`, generated from the variable table. The
//! default `--out` is `target/fmu/<modelIdentifier>.fmu` (relative to the working
//! directory). Refuses to package when the XML's guid is stale (the binary would reject the
//! XML) or a binary does not hold the XML's GUID (it was built from another
//! modelDescription), and refuses a `--binary` of an unknown platform, a missing file, the
//! wrong extension or a platform given twice.
//!
//! `--fmi3` writes the FMI 3.0 FMU instead (the same cdylib exports `fmi2*` and `fmi3*`),
//! by default `<stem>-fmi3.fmu` beside the 2.0 default: `modelDescription.xml` translated
//! from the 2.0 one ([`fmi3_model_description::from_fmi2`], instantiationToken = the
//! guid); the binaries under the FMI 3.0 platform tuples of [`PLATFORMS`] (`--binary` keeps
//! the 2.0 names; darwin64, a universal dylib, goes to both `x86_64-darwin` and
//! `aarch64-darwin`); `terminalsAndIcons/terminalsAndIcons.xml` when the package has
//! `modelDescription/terminalsAndIcons.xml`; resources and documentation as for 2.0.

use crate::docs;
use crate::fmi3_model_description;
use fmi_build::{ModelDescription, guid};
use std::io::Write;
use std::path::{Path, PathBuf};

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

/// Whether `bytes` hold `needle` (a binary holds its GUID as a string constant).
fn contains(bytes: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty() && bytes.windows(needle.len()).any(|w| w == needle)
}

/// Every file of `root/resources/` (by its path below it, `/`-separated), then each
/// `--resource FILE` (by its file name).
fn resources(root: &Path, given: &[PathBuf]) -> Result<Vec<(String, PathBuf)>, String> {
    let res_dir = root.join("resources");
    let mut files = Vec::new();
    collect_files(&res_dir, &mut files);
    let mut out = Vec::new();
    for f in files {
        let rel = f
            .strip_prefix(&res_dir)
            .expect("collected under the directory")
            .to_string_lossy()
            .replace('\\', "/");
        out.push((rel, f));
    }
    for p in given {
        let name = p
            .file_name()
            .ok_or("--resource needs a file")?
            .to_string_lossy()
            .into_owned();
        out.push((name, p.clone()));
    }
    Ok(out)
}

/// Runs the packager with `args` (the module docs); the summary line, or why nothing was
/// written.
pub fn run(args: &[String]) -> Result<String, String> {
    let mut root = PathBuf::from(".");
    let mut lib: Option<PathBuf> = None;
    let mut extra: Vec<(&'static str, &'static str, PathBuf)> = Vec::new();
    let mut out: Option<PathBuf> = None;
    let mut fmi3 = false;
    let mut given_resources: Vec<PathBuf> = Vec::new();
    let mut args = args.iter();
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--root" => root = PathBuf::from(value()?),
            "--lib" => lib = Some(PathBuf::from(value()?)),
            "--binary" => {
                let b = parse_binary(value()?)?;
                if extra.iter().any(|(p, _, _)| *p == b.0) {
                    return Err(format!("--binary {}: the platform is given twice", b.0));
                }
                extra.push(b);
            }
            "--out" => out = Some(PathBuf::from(value()?)),
            "--fmi3" => fmi3 = true,
            "--resource" => given_resources.push(PathBuf::from(value()?)),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    let resources = resources(&root, &given_resources)?;
    let mut binaries = match (lib, extra.iter().position(|(p, _, _)| *p == "linux64")) {
        (Some(_), Some(_)) => {
            return Err("linux64 is given twice: by --lib and by --binary linux64=…".into());
        }
        (None, Some(i)) => vec![extra.remove(i)],
        (Some(lib), None) => {
            check_binary("linux64", &lib).map_err(|e| format!("--lib: {e}"))?;
            vec![("linux64", "so", lib)]
        }
        (None, None) => return Err("no linux64 binary: give --lib PATH".into()),
    };
    extra.sort_by_key(|(p, _, _)| PLATFORMS.iter().position(|(q, _, _)| q == p));
    binaries.extend(extra);

    let xml_path = root.join("modelDescription/modelDescription.xml");
    let xml =
        std::fs::read_to_string(&xml_path).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    let info = ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    if !info.guid_is_current() {
        return Err(format!(
            "modelDescription.xml guid is stale: {}",
            guid::REGENERATE_HINT
        ));
    }
    let model_identifier = &info.model_identifier;
    let out = out.unwrap_or_else(|| {
        let default = PathBuf::from(format!("target/fmu/{model_identifier}.fmu"));
        if fmi3 {
            fmi3_default_out(&default)
        } else {
            default
        }
    });
    let description = root.join("modelDescription/description.html");
    let description = if description.is_file() {
        std::fs::read_to_string(&description)
            .map_err(|e| format!("{}: {e}", description.display()))?
    } else {
        String::new()
    };

    let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
    let mut folders: Vec<&str> = Vec::new();
    if fmi3 {
        let xml3 = fmi3_model_description::from_fmi2(&xml, &info.guid)
            .map_err(|e| format!("{}: no FMI 3.0 translation: {e}", xml_path.display()))?;
        entries.push(("modelDescription.xml".into(), xml3.into_bytes()));
    } else {
        entries.push(("modelDescription.xml".into(), xml.into_bytes()));
    }
    for (platform, ext, path) in &binaries {
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        if !contains(&bytes, info.guid.as_bytes()) {
            return Err(format!(
                "{}: the {platform} binary does not hold this modelDescription's GUID {}: it \
                 was built from another modelDescription.xml (rebuild it)",
                path.display(),
                info.guid
            ));
        }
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
        let bytes =
            std::fs::read(&terminals).map_err(|e| format!("{}: {e}", terminals.display()))?;
        entries.push(("terminalsAndIcons/terminalsAndIcons.xml".into(), bytes));
    }
    for (name, path) in &resources {
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        entries.push((format!("resources/{name}"), bytes));
    }
    entries.push((
        "documentation/index.html".into(),
        docs::html(&info, description.trim_end()).into_bytes(),
    ));

    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in &entries {
        zip.start_file(name, opts)
            .and_then(|_| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("writing {name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("finishing {}: {e}", out.display()))?;
    Ok(format!(
        "wrote {} (FMI {}; {}; {} resource file(s))",
        out.display(),
        if fmi3 { "3.0" } else { "2.0" },
        folders.join(", "),
        resources.len()
    ))
}
