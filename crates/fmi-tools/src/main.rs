//! `fmi-tools`: the host tools of an FMU package (a directory with
//! `modelDescription/modelDescription.xml`), run from the repository root, e.g.
//! `cargo run -p fmi-tools -- package --root . --lib target/release/libhelical_gear_rotor.so`.
//!
//! - `package [--root DIR] [--fmi3] [--lib PATH] [--out PATH] [--resource FILE]...
//!   [--binary PLATFORM=PATH]...`: writes the `.fmu` (`fmi_tools::package`);
//! - `guid [--root DIR]`: rewrites the modelDescription's guid to its content hash;
//! - `docs [--root DIR] --out FILE`: writes the Markdown variable reference;
//! - `fmi3 [--root DIR]`: prints the translated FMI 3.0 modelDescription.

use std::path::PathBuf;

const USAGE: &str =
    "usage: fmi-tools package|guid|docs|fmi3 [--root DIR] [ARG...] (see the crate docs)";

/// `--root DIR` (default `.`) and `--out FILE` of `args`, refusing anything else.
fn root_and_out(args: &[String]) -> Result<(PathBuf, Option<PathBuf>), String> {
    let (mut root, mut out) = (PathBuf::from("."), None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--root" => root = PathBuf::from(value()?),
            "--out" => out = Some(PathBuf::from(value()?)),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok((root, out))
}

fn run(args: &[String]) -> Result<String, String> {
    let (command, rest) = args.split_first().ok_or(USAGE)?;
    match command.as_str() {
        "package" => fmi_tools::package::run(rest),
        "guid" => fmi_tools::rewrite_guid(&root_and_out(rest)?.0),
        "docs" => {
            let (root, out) = root_and_out(rest)?;
            let out = out.ok_or("docs needs --out FILE")?;
            let text = fmi_tools::variables_markdown(&root)?;
            std::fs::write(&out, text)
                .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
            Ok(format!("wrote {}", out.display()))
        }
        "fmi3" => {
            let root = root_and_out(rest)?.0;
            let path = fmi_tools::model_description_path(&root);
            let xml = std::fs::read_to_string(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            let md = fmi_build::ModelDescription::parse(&xml)?;
            fmi_tools::fmi3_model_description::from_fmi2(&xml, &md.guid)
        }
        _ => Err(USAGE.into()),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(line) => println!("{line}"),
        Err(e) => {
            eprintln!("fmi-tools: {e}");
            std::process::exit(1)
        }
    }
}
