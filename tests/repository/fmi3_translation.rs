//! The FMI 2.0 → 3.0 modelDescription translation (`fmi_tools::fmi3_model_description`) on
//! minimal descriptions: what it writes for each rule of the standard, and every input it
//! refuses, with the element named.

use fmi_tools::fmi3_model_description::from_fmi2;

/// A minimal valid 2.0 Co-Simulation description; `{root}`, `{cs}`, `{vars}`, `{ms}`
/// are replaced by the case's parts.
const TEMPLATE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}" {root}>
  {cs}
  <ModelVariables>
<ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
<ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
{vars}
  </ModelVariables>
  <ModelStructure>
<Outputs><Unknown index="2" dependencies="{deps}"/></Outputs>
  </ModelStructure>
</fmiModelDescription>"#;

const CS: &str = r#"<CoSimulation modelIdentifier="M" canGetAndSetFMUstate="true"/>"#;
const TIME: &str = r#"<ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>"#;

fn xml(root: &str, cs: &str, vars: &str, deps: &str) -> String {
    TEMPLATE
        .replace("{root}", root)
        .replace("{cs}", cs)
        .replace("{vars}", vars)
        .replace("{deps}", deps)
}

fn refused(xml: &str, message: &str) {
    match from_fmi2(xml, "{t}") {
        Ok(out) => panic!("accepted; wanted an error with {message:?}:\n{out}"),
        Err(e) => assert!(e.contains(message), "{e:?} lacks {message:?}"),
    }
}

#[test]
fn minimal_description_is_translated() {
    let out = from_fmi2(&xml("", CS, TIME, "1"), "{t}").unwrap();
    for part in [
        r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">"#,
        r#"canGetAndSetFMUState="true""#,
        r#"<Float64 name="u" valueReference="1" causality="input" variability="continuous" start="0"/>"#,
        r#"<Output valueReference="2" dependencies="1"/>"#,
        r#"<Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>"#,
    ] {
        assert!(out.contains(part), "{out}\nlacks {part}");
    }
    assert!(!out.contains("guid"), "{out}");
    assert_eq!(out, from_fmi2(&xml("", CS, TIME, "1"), "{t}").unwrap());
}

#[test]
fn strings_escapes_and_derivatives() {
    let vars = format!(
        r#"{TIME}<ScalarVariable name="s" valueReference="3" description="a &lt; b &amp; &quot;c&quot;" causality="parameter" variability="fixed"><String start="x&amp;y"/></ScalarVariable><ScalarVariable name="x" valueReference="7" causality="output" variability="continuous"><Real/></ScalarVariable><ScalarVariable name="dx" valueReference="4" causality="output" variability="continuous"><Real derivative="5"/></ScalarVariable>"#
    );
    let out = from_fmi2(&xml("", CS, &vars, ""), "{t}").unwrap();
    assert!(
        out.contains(r#"description="a &lt; b &amp; &quot;c&quot;""#),
        "{out}"
    );
    assert!(
        out.contains("    <String name=\"s\" valueReference=\"3\""),
        "{out}"
    );
    assert!(
        out.contains("      <Start value=\"x&amp;y\"/>\n    </String>"),
        "{out}"
    );
    assert!(out.contains(r#"name="dx" valueReference="4" causality="output" variability="continuous" derivative="7""#), "{out}");
    assert!(
        out.contains(r#"<Output valueReference="2" dependencies=""/>"#),
        "{out}"
    );
}

#[test]
fn type_definitions_become_3_0_types() {
    let types = r#"<TypeDefinitions>
<SimpleType name="Angle" description="a"><Real quantity="Angle" unit="rad" min="0"/></SimpleType>
<SimpleType name="Count"><Integer max="9"/></SimpleType>
<SimpleType name="Mode"><Enumeration><Item name="off" value="0"/><Item name="on" value="1" description="running"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>"#;
    let vars = format!(
        r#"{TIME}<ScalarVariable name="m" valueReference="5" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>"#
    );
    let out = from_fmi2(
        &xml("", CS, &vars, "").replacen("<ModelVariables>", types, 1),
        "{t}",
    )
    .unwrap();
    for part in [
        "  <TypeDefinitions>\n    <Float64Type name=\"Angle\" description=\"a\" quantity=\"Angle\" unit=\"rad\" min=\"0\"/>\n",
        "    <Int32Type name=\"Count\" max=\"9\"/>\n",
        "    <EnumerationType name=\"Mode\">\n      <Item name=\"off\" value=\"0\"/>\n      <Item name=\"on\" value=\"1\" description=\"running\"/>\n    </EnumerationType>\n  </TypeDefinitions>\n",
        r#"<Enumeration name="m" valueReference="5" causality="parameter" variability="fixed" declaredType="Mode" start="1"/>"#,
    ] {
        assert!(out.contains(part), "{out}\nlacks {part}");
    }
}

#[test]
fn another_fmi_version_is_refused() {
    refused(
        &xml("", CS, TIME, "").replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\""),
        "fmiModelDescription: fmiVersion Some(\"1.0\") is not \"2.0\"",
    );
}

#[test]
fn a_description_without_co_simulation_is_refused() {
    refused(&xml("", "", TIME, ""), "no CoSimulation element");
}

#[test]
fn model_exchange_is_refused() {
    let me = format!(r#"<ModelExchange modelIdentifier="M"/>{CS}"#);
    refused(&xml("", &me, TIME, ""), "ModelExchange: only Co-Simulation");
}

#[test]
fn not_exactly_one_independent_variable_is_refused() {
    refused(
        &xml("", CS, "", ""),
        "no variable has causality=\"independent\"",
    );
    let two = TIME.to_owned()
        + &TIME.replace(
            "\"time\" valueReference=\"0\"",
            "\"t2\" valueReference=\"9\"",
        );
    refused(&xml("", CS, &two, ""), "more than one independent variable");
    let started = TIME.replace("<Real/>", "<Real start=\"0\"/>");
    refused(&xml("", CS, &started, ""), "must be a Real without start");
}

#[test]
fn indices_out_of_range_are_refused() {
    refused(
        &xml("", CS, TIME, "4"),
        "ModelStructure/Outputs/Unknown index=\"2\" dependencies: index \"4\" is not a variable (1..=3)",
    );
    refused(&xml("", CS, TIME, "0"), "index \"0\" is not a variable");
    let bad = xml("", CS, TIME, "").replace("<Unknown index=\"2\"", "<Unknown index=\"x\"");
    refused(&bad, "Unknown index=\"x\": index \"x\" is not a variable");
    let der = format!(
        r#"{TIME}<ScalarVariable name="d" valueReference="5"><Real derivative="7"/></ScalarVariable>"#
    );
    refused(
        &xml("", CS, &der, ""),
        "ScalarVariable \"d\"/Real derivative: index \"7\"",
    );
}

#[test]
fn what_has_no_translation_is_refused() {
    refused(
        &xml(
            "",
            CS,
            &format!(
                "{TIME}<ScalarVariable name=\"a\" valueReference=\"1\"><Real/></ScalarVariable>"
            ),
            "",
        ),
        "ScalarVariable \"a\": valueReference 1 is also \"u\"'s",
    );
    refused(
        &xml("numberOfStates=\"1\"", CS, TIME, ""),
        "fmiModelDescription: attribute numberOfStates",
    );
    refused(
        &xml(
            "",
            &CS.replace("/>", "><SourceFiles/></CoSimulation>"),
            TIME,
            "",
        ),
        "CoSimulation: element <SourceFiles>",
    );
    refused(
        &xml("", &format!("{CS}<VendorAnnotations/>"), TIME, ""),
        "fmiModelDescription: element <VendorAnnotations>",
    );
    refused(
        &xml("", CS, TIME, "").replace("<Real/>", "<Real>x</Real>"),
        "<Real>: text content",
    );
}
