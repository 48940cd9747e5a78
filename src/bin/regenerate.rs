//! `cargo run --release --bin regenerate` (`bash fmu_scripts/regenerate.sh`), after an
//! edit of `modelDescription/modelDescription.xml`: rewrites its guid attribute to the
//! content hash of the rest of the file and writes `docs/variables.md` from the variable
//! table. The only tool that writes either (build.rs never rewrites sources); the tests
//! fail, naming this command, while either is stale.

use helical_gear_rotor::fmi::{docs, guid};
use helical_gear_rotor::rotor_fmu::variables::{DOCS_INTRO, MODEL_INFO};

fn fail(msg: String) -> ! {
    eprintln!("regenerate: {msg}");
    std::process::exit(1)
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("modelDescription/modelDescription.xml");
    let xml = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", path.display())));
    let updated = guid::with_computed_guid(&xml)
        .unwrap_or_else(|| fail(format!("{} has no guid attribute", path.display())));
    let new = guid::computed_guid(&xml);
    if new != MODEL_INFO.guid {
        fail("this binary was built from another modelDescription.xml: run it again".into());
    }
    if updated == xml {
        println!("guid is up to date: {new}");
    } else {
        std::fs::write(&path, updated)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
        println!(
            "guid of {} set to {new} (was {:?})",
            path.display(),
            guid::written_guid(&xml).unwrap_or("")
        );
    }
    let doc = root.join("docs/variables.md");
    std::fs::write(&doc, docs::markdown(&MODEL_INFO, DOCS_INTRO))
        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", doc.display())));
    println!("wrote {}", doc.display());
}
