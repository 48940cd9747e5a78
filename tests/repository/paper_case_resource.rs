//! `resources/paper_case.json` (packaged into the FMU's resources/ and selectable with
//! `model.config = "paper_case.json"`) is exactly the library's paper case, so the two can
//! never drift. Regenerate it with `HGR_WRITE_PAPER_CASE=1 cargo test --test repository paper_case_resource`.

use helical_gear_rotor::RotorSpec;

const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/resources/paper_case.json");

#[test]
fn paper_case_json_is_rotor_spec_paper() {
    let paper = RotorSpec::paper();
    if std::env::var_os("HGR_WRITE_PAPER_CASE").is_some() {
        let text = serde_json::to_string_pretty(&paper).unwrap() + "\n";
        std::fs::write(PATH, text).unwrap();
    }
    let text = std::fs::read_to_string(PATH).expect("resources/paper_case.json");
    let parsed = RotorSpec::from_json(&text).expect("valid JSON rotor specification");
    assert_eq!(
        parsed, paper,
        "resources/paper_case.json drifted from RotorSpec::paper()"
    );
    assert_eq!(
        text,
        serde_json::to_string_pretty(&paper).unwrap() + "\n",
        "resources/paper_case.json is not the canonical to_string_pretty form"
    );
}
