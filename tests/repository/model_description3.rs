//! The FMI 3.0 modelDescription (`fmi_tools::fmi3_model_description`) of both FMUs against their
//! FMI 2.0 source, each re-read here with quick-xml independently of the converter: every
//! variable keeps name, value reference, type, causality, variability, initial, unit,
//! min/max/nominal, start and description, in order; the Output and InitialUnknown lists
//! and their dependencies are the 2.0 ones with indices turned into value references; the
//! CoSimulation flags and the root are as FMI 3.0.2 names them (its fmi3*.xsd), the
//! instantiationToken is the guid; and the terminals (`terminalsAndIcons.xml`) name
//! variables of the XML with the causality, unit and member names their kind promises.

use fmi_build::guid;
use fmi_tools::fmi3_model_description::from_fmi2;
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};
use std::collections::BTreeMap;
use std::path::Path;

const ROTOR: &str = "modelDescription/modelDescription.xml";
const MOTOR: &str = "fmu_scripts/dc_motor/modelDescription/modelDescription.xml";

fn read(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// One element: the names of its ancestors joined by `/`, its name, its attributes.
#[derive(Clone, Debug)]
struct Node {
    parent: String,
    name: String,
    attrs: BTreeMap<String, String>,
}

impl Node {
    fn get(&self, key: &str) -> Option<&str> {
        self.attrs.get(key).map(String::as_str)
    }
}

/// Every element of `xml` in document order.
fn nodes(xml: &str) -> Vec<Node> {
    let mut reader = Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let ev = reader.read_event().expect("well-formed XML");
        let (e, open) = match &ev {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().as_ref().to_owned();
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                let v = a
                    .normalized_value(XmlVersion::Implicit1_0)
                    .unwrap()
                    .into_owned();
                (a.key.as_ref().to_owned(), v)
            })
            .collect();
        out.push(Node {
            parent: path.join("/"),
            name: name.clone(),
            attrs,
        });
        if open {
            path.push(name);
        }
    }
    out
}

fn under<'a>(all: &'a [Node], parent: &str) -> Vec<&'a Node> {
    all.iter().filter(|n| n.parent == parent).collect()
}

fn one<'a>(all: &'a [Node], parent: &str, name: &str) -> &'a Node {
    let found: Vec<_> = all
        .iter()
        .filter(|n| n.parent == parent && n.name == name)
        .collect();
    assert_eq!(found.len(), 1, "{parent}/{name}: {} elements", found.len());
    found[0]
}

/// A 2.0 ScalarVariable: its own attributes and those of its type element.
struct Var2 {
    sv: Node,
    ty: Node,
}

fn variables2(all: &[Node]) -> Vec<Var2> {
    let svs = under(all, "fmiModelDescription/ModelVariables");
    let types = under(all, "fmiModelDescription/ModelVariables/ScalarVariable");
    assert_eq!(
        svs.len(),
        types.len(),
        "one type element per ScalarVariable"
    );
    svs.into_iter()
        .zip(types)
        .map(|(sv, ty)| Var2 {
            sv: sv.clone(),
            ty: ty.clone(),
        })
        .collect()
}

/// A 3.0 variable and the value of its `<Start>` child (String).
struct Var3 {
    node: Node,
    start_child: Option<String>,
}

fn variables3(all: &[Node]) -> Vec<Var3> {
    let mut out: Vec<Var3> = Vec::new();
    for n in all {
        if n.parent == "fmiModelDescription/ModelVariables" {
            out.push(Var3 {
                node: n.clone(),
                start_child: None,
            });
        } else if let Some(ty) = n.parent.strip_prefix("fmiModelDescription/ModelVariables/") {
            let last = out.last_mut().expect("a child of a variable");
            assert_eq!((ty, n.name.as_str()), ("String", "Start"), "{n:?}");
            assert!(last.start_child.is_none(), "two <Start> of {:?}", last.node);
            last.start_child = Some(n.get("value").unwrap().to_owned());
        }
    }
    out
}

/// `(valueReference, dependencies, dependenciesKind)` of a 2.0 `Unknown` list, through
/// the 2.0 index → value reference map `vrs`.
fn unknowns2(all: &[Node], list: &str, vrs: &[u32]) -> Vec<(u32, Option<String>, Option<String>)> {
    let vr = |i: &str| vrs[i.parse::<usize>().unwrap() - 1];
    under(all, &format!("fmiModelDescription/ModelStructure/{list}"))
        .into_iter()
        .map(|u| {
            let deps = u.get("dependencies").map(|d| {
                d.split_whitespace()
                    .map(|i| vr(i).to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            });
            (
                vr(u.get("index").unwrap()),
                deps,
                u.get("dependenciesKind").map(str::to_owned),
            )
        })
        .collect()
}

fn unknowns3(all: &[Node], name: &str) -> Vec<(u32, Option<String>, Option<String>)> {
    under(all, "fmiModelDescription/ModelStructure")
        .into_iter()
        .filter(|u| u.name == name)
        .map(|u| {
            (
                u.get("valueReference").unwrap().parse().unwrap(),
                u.get("dependencies").map(str::to_owned),
                u.get("dependenciesKind").map(str::to_owned),
            )
        })
        .collect()
}

/// Converts the 2.0 XML at `rel` with its guid; returns (2.0 nodes, 3.0 nodes, guid).
fn converted(rel: &str) -> (Vec<Node>, Vec<Node>, String) {
    let xml2 = read(rel);
    let token = guid::computed_guid(&xml2);
    assert_eq!(
        guid::written_guid(&xml2),
        Some(token.as_str()),
        "{rel}: {}",
        guid::REGENERATE_HINT
    );
    let xml3 = from_fmi2(&xml2, &token).unwrap_or_else(|e| panic!("{rel}: {e}"));
    assert_eq!(
        xml3,
        from_fmi2(&xml2, &token).unwrap(),
        "{rel}: not deterministic"
    );
    (nodes(&xml2), nodes(&xml3), token)
}

/// The checks of the module docs for one FMU; returns the number of variables.
fn check_conversion(rel: &str) -> usize {
    let (n2, n3, token) = converted(rel);
    let root2 = one(&n2, "", "fmiModelDescription");
    let root3 = one(&n3, "", "fmiModelDescription");
    assert_eq!(root3.get("fmiVersion"), Some("3.0"));
    assert_eq!(root3.get("instantiationToken"), Some(token.as_str()));
    for key in ["guid", "numberOfEventIndicators"] {
        assert_eq!(root3.get(key), None, "{rel}: root keeps {key}");
    }
    for (key, value) in &root2.attrs {
        if !["fmiVersion", "guid", "numberOfEventIndicators"].contains(&key.as_str()) {
            assert_eq!(root3.get(key), Some(value.as_str()), "{rel}: root {key}");
        }
    }
    assert_eq!(
        root3.attrs.len(),
        root2.attrs.len(),
        "{rel}: root attributes"
    );

    let cs2 = one(&n2, "fmiModelDescription", "CoSimulation");
    let cs3 = one(&n3, "fmiModelDescription", "CoSimulation");
    let mut expected: BTreeMap<&str, &str> = BTreeMap::new();
    for key in [
        "modelIdentifier",
        "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess",
        "canHandleVariableCommunicationStepSize",
        "maxOutputDerivativeOrder",
    ] {
        expected.insert(key, cs2.get(key).unwrap());
    }
    expected.insert(
        "canGetAndSetFMUState",
        cs2.get("canGetAndSetFMUstate").unwrap(),
    );
    expected.insert(
        "canSerializeFMUState",
        cs2.get("canSerializeFMUstate").unwrap(),
    );
    for key in [
        "providesDirectionalDerivatives",
        "providesAdjointDerivatives",
        "hasEventMode",
        "providesIntermediateUpdate",
        "mightReturnEarlyFromDoStep",
        "canReturnEarlyAfterIntermediateUpdate",
    ] {
        expected.insert(key, "false");
    }
    let got: BTreeMap<&str, &str> = cs3
        .attrs
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    assert_eq!(got, expected, "{rel}: CoSimulation");
    assert_eq!(cs3.get("canGetAndSetFMUState"), Some("true"));
    assert_eq!(cs3.get("canSerializeFMUState"), Some("true"));

    let top3: Vec<&str> = under(&n3, "fmiModelDescription")
        .iter()
        .map(|n| n.name.as_str())
        .collect();
    let top2: Vec<&str> = under(&n2, "fmiModelDescription")
        .iter()
        .map(|n| n.name.as_str())
        .collect();
    assert_eq!(top3, top2, "{rel}: the same top-level elements, in order");
    for section in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
        let pick = |all: &[Node]| -> Vec<(String, String, BTreeMap<String, String>)> {
            all.iter()
                .filter(|n| {
                    n.parent
                        .starts_with(&format!("fmiModelDescription/{section}"))
                        || (n.parent == "fmiModelDescription" && n.name == section)
                })
                .map(|n| (n.parent.clone(), n.name.clone(), n.attrs.clone()))
                .collect()
        };
        assert_eq!(pick(&n3), pick(&n2), "{rel}: {section} carried over");
    }

    let v2 = variables2(&n2);
    let v3 = variables3(&n3);
    assert_eq!(v3.len(), v2.len(), "{rel}: variable count");
    let vrs: Vec<u32> = v2
        .iter()
        .map(|v| v.sv.get("valueReference").unwrap().parse().unwrap())
        .collect();
    for (a, b) in v2.iter().zip(&v3) {
        let name = a.sv.get("name").unwrap();
        let what = format!("{rel}: {name}");
        let ty3 = match a.ty.name.as_str() {
            "Real" => "Float64",
            "Integer" => "Int32",
            "Boolean" => "Boolean",
            "String" => "String",
            other => panic!("{what}: type {other} not expected in this project"),
        };
        assert_eq!(b.node.name, ty3, "{what}: type");
        let mut expected: BTreeMap<String, String> = a.sv.attrs.clone();
        for (k, v) in &a.ty.attrs {
            match k.as_str() {
                "start" if ty3 == "String" => {}
                "derivative" => {
                    let vr = vrs[v.parse::<usize>().unwrap() - 1];
                    expected.insert(k.clone(), vr.to_string());
                }
                _ => {
                    expected.insert(k.clone(), v.clone());
                }
            }
        }
        assert_eq!(b.node.attrs, expected, "{what}: attributes");
        let start2 = a.ty.get("start").filter(|_| ty3 == "String");
        assert_eq!(b.start_child.as_deref(), start2, "{what}: String start");
        for key in [
            "name",
            "valueReference",
            "causality",
            "variability",
            "description",
        ] {
            assert!(
                b.node.get(key).is_some() || a.sv.get(key).is_none(),
                "{what}: {key}"
            );
        }
    }
    let independent: Vec<_> = v3
        .iter()
        .filter(|v| v.node.get("causality") == Some("independent"))
        .map(|v| {
            (
                v.node.get("name").unwrap(),
                v.node.get("valueReference").unwrap(),
                v.node.name.as_str(),
            )
        })
        .collect();
    assert_eq!(
        independent,
        [("time", "0", "Float64")],
        "{rel}: the independent variable"
    );

    for (list2, name3) in [("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")] {
        let a = unknowns2(&n2, list2, &vrs);
        assert!(!a.is_empty(), "{rel}: {list2} empty");
        assert_eq!(unknowns3(&n3, name3), a, "{rel}: {list2} → {name3}");
    }
    let outputs3: Vec<u32> = unknowns3(&n3, "Output").iter().map(|u| u.0).collect();
    let declared: Vec<u32> = v3
        .iter()
        .filter(|v| v.node.get("causality") == Some("output"))
        .map(|v| v.node.get("valueReference").unwrap().parse().unwrap())
        .collect();
    assert_eq!(outputs3, declared, "{rel}: every output listed, in order");
    let structure: Vec<&str> = under(&n3, "fmiModelDescription/ModelStructure")
        .iter()
        .map(|n| n.name.as_str())
        .collect();
    assert!(
        structure
            .windows(2)
            .all(|w| w[0] == w[1] || (w[0] == "Output" && w[1] == "InitialUnknown")),
        "{rel}: Output before InitialUnknown"
    );
    v3.len()
}

#[test]
fn rotor_description_is_translated_variable_by_variable() {
    let n = check_conversion(ROTOR);
    assert_eq!(n, helical_gear_rotor::rotor_fmu::variables::VARIABLES.len());
    let (_, n3, token) = converted(ROTOR);
    assert_eq!(token, helical_gear_rotor::rotor_fmu::variables::GUID);
    let strings: Vec<_> = variables3(&n3)
        .into_iter()
        .filter(|v| v.node.name == "String")
        .collect();
    assert!(
        !strings.is_empty() && strings.iter().all(|v| v.start_child.is_some()),
        "model.config keeps its start"
    );
}

#[test]
fn motor_description_is_translated_variable_by_variable() {
    assert_eq!(check_conversion(MOTOR), 20);
}

/// `(name, matchingRule, terminalKind)` of each terminal.
type Heads = Vec<(String, String, String)>;
/// `(terminal, memberName, variableName, variableKind)` of each member.
type Members = Vec<(String, String, String, String)>;

/// The terminals and their members of a terminalsAndIcons.xml.
fn terminals(rel: &str) -> (Heads, Members) {
    let all = nodes(&read(rel));
    assert_eq!(
        one(&all, "", "fmiTerminalsAndIcons").get("fmiVersion"),
        Some("3.0")
    );
    let ts = under(&all, "fmiTerminalsAndIcons/Terminals");
    let heads = ts
        .iter()
        .map(|t| {
            let g = |k: &str| t.get(k).unwrap_or_default().to_owned();
            (g("name"), g("matchingRule"), g("terminalKind"))
        })
        .collect();
    let mut members = Vec::new();
    // Members follow their terminal in document order.
    let mut current = String::new();
    for n in &all {
        if n.parent == "fmiTerminalsAndIcons/Terminals" {
            current = n.get("name").unwrap().to_owned();
        } else if n.parent == "fmiTerminalsAndIcons/Terminals/Terminal" {
            assert_eq!(n.name, "TerminalMemberVariable", "{rel}");
            let g = |k: &str| n.get(k).unwrap_or_default().to_owned();
            members.push((
                current.clone(),
                g("memberName"),
                g("variableName"),
                g("variableKind"),
            ));
        }
    }
    (heads, members)
}

/// The terminals name variables of the converted XML with the causality the flange needs
/// (torque in and speed out on the rotor, the reverse on the motor), one unit per member
/// name (torque N.m, speed rpm), and the same kind and member names on both FMUs, so the
/// rotor's drive flange plugs into the motor's shaft.
#[test]
fn terminal_members_are_variables_with_the_matching_causality() {
    let cases = [
        (
            ROTOR,
            "modelDescription/terminalsAndIcons.xml",
            vec![
                ("drive", "torque", "input_torque", "inflow", "input"),
                ("drive", "speed", "drive.speed", "signal", "output"),
                ("load", "torque", "load_torque", "outflow", "input"),
                ("load", "speed", "load.speed", "signal", "output"),
            ],
        ),
        (
            MOTOR,
            "fmu_scripts/dc_motor/modelDescription/terminalsAndIcons.xml",
            vec![
                ("shaft", "torque", "torque", "outflow", "output"),
                ("shaft", "speed", "shaft_speed", "signal", "input"),
            ],
        ),
    ];
    let mut kinds = Vec::new();
    for (md, rel, expected) in cases {
        let (_, n3, _) = converted(md);
        let vars = variables3(&n3);
        let (heads, members) = terminals(rel);
        for (name, rule, kind) in &heads {
            assert_eq!(rule, "plug", "{rel}: {name}");
            kinds.push(kind.clone());
        }
        let got: Vec<_> = members
            .iter()
            .map(|(t, m, v, k)| {
                let var = vars
                    .iter()
                    .find(|x| x.node.get("name") == Some(v.as_str()))
                    .unwrap_or_else(|| panic!("{rel}: {v} is not a variable of {md}"));
                let unit = var.node.get("unit").unwrap_or_default();
                assert_eq!(
                    unit,
                    if m == "torque" { "N.m" } else { "rpm" },
                    "{rel}: {v}"
                );
                assert_eq!(
                    var.node.get("variability"),
                    Some("continuous"),
                    "{rel}: {v}"
                );
                (
                    t.as_str(),
                    m.as_str(),
                    v.as_str(),
                    k.as_str(),
                    var.node.get("causality").unwrap(),
                )
            })
            .collect();
        assert_eq!(got, expected, "{rel}");
    }
    assert!(
        kinds.windows(2).all(|w| w[0] == w[1]),
        "one terminal kind: {kinds:?}"
    );
    assert!(
        kinds[0].starts_with('_'),
        "a vendor kind starts with _ (FMI 3.0 terminals section)"
    );
}
