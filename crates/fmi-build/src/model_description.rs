//! The FMI 2.0 modelDescription.xml read into a [`ModelDescription`]: what the runtime's
//! variable table holds (name, value reference, type, causality, variability, start value,
//! range, unit, description; the log categories, the modelIdentifier, the GUID), checked
//! against the rules the runtime relies on. Errors name the file's element and attribute.

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::{BTreeMap, HashSet};

use crate::guid;

/// One `ScalarVariable`, with its attributes as the XML writes them (the generator and the
/// docs spell them as the standard does).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    /// `parameter`, `calculatedParameter`, `input`, `output`, `local` or `independent`.
    pub causality: String,
    /// `constant`, `fixed`, `tunable`, `discrete` or `continuous`.
    pub variability: String,
    pub description: String,
    /// The type element: `Real`, `Integer`, `Boolean` or `String`.
    pub ty: String,
    pub start: Option<Start>,
    pub unit: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// A typed `start` attribute.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Start {
    /// The value as a table shows it (a String quoted).
    pub fn display(&self) -> String {
        match self {
            Start::Real(x) => format!("{x}"),
            Start::Integer(i) => i.to_string(),
            Start::Boolean(b) => b.to_string(),
            Start::String(s) => format!("\"{s}\""),
        }
    }
}

/// What an FMU's modelDescription.xml says that its variable table and its tools need.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub model_name: String,
    /// `modelIdentifier` of the CoSimulation element (the binary's file name).
    pub model_identifier: String,
    /// The guid attribute as written.
    pub written_guid: String,
    /// The content hash the guid must equal ([`guid::computed_guid`]).
    pub guid: String,
    /// `maxOutputDerivativeOrder` of the CoSimulation element.
    pub max_output_derivative_order: i32,
    /// `LogCategories` in declaration order.
    pub log_categories: Vec<String>,
    /// Every ScalarVariable in document order.
    pub variables: Vec<Variable>,
}

fn attrs(e: &BytesStart) -> Result<BTreeMap<String, String>, String> {
    let mut m = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("bad attribute: {err}"))?;
        let key = a.key.as_ref().to_owned();
        let value = a
            .normalized_value(quick_xml::XmlVersion::Explicit1_0)
            .map_err(|err| format!("bad value of {key}: {err}"))?
            .into_owned();
        m.insert(key, value);
    }
    Ok(m)
}

fn number<T: std::str::FromStr>(s: &str, what: &str) -> Result<T, String> {
    s.trim()
        .parse()
        .map_err(|_| format!("{what}: `{s}` is not a number of its type"))
}

impl ModelDescription {
    /// Reads and checks `xml`: one type element per ScalarVariable, unique value references
    /// and constant names, computed values and inputs of type Real (the runtime serves no
    /// other), start values of parameters and inputs. The error names what is wrong.
    pub fn parse(xml: &str) -> Result<Self, String> {
        let guid = guid::computed_guid(xml);
        let written_guid = guid::written_guid(xml)
            .ok_or("no guid attribute")?
            .to_owned();
        let mut reader = Reader::from_str(xml);
        let mut variables: Vec<Variable> = Vec::new();
        let mut log_categories = Vec::new();
        let mut model_name = String::new();
        let mut model_identifier = String::new();
        let mut max_output_derivative_order = 0i32;
        let mut current: Option<Variable> = None;
        loop {
            let ev = reader.read_event().map_err(|e| format!("XML error: {e}"))?;
            match ev {
                Event::Eof => break,
                Event::Start(ref e) | Event::Empty(ref e) => {
                    let empty = matches!(ev, Event::Empty(_));
                    let tag = e.name().as_ref().to_owned();
                    let a = attrs(e).map_err(|err| format!("<{tag}>: {err}"))?;
                    let get = |k: &str| a.get(k).cloned();
                    match tag.as_str() {
                        "fmiModelDescription" => model_name = get("modelName").unwrap_or_default(),
                        "CoSimulation" => {
                            model_identifier = get("modelIdentifier").unwrap_or_default();
                            if let Some(s) = get("maxOutputDerivativeOrder") {
                                max_output_derivative_order =
                                    number(&s, "maxOutputDerivativeOrder")?;
                            }
                        }
                        "Category" => {
                            log_categories.push(get("name").ok_or("Category without name")?)
                        }
                        "ScalarVariable" => {
                            let name = get("name").ok_or("ScalarVariable without name")?;
                            let vr = get("valueReference")
                                .and_then(|s| s.parse().ok())
                                .ok_or_else(|| format!("{name}: bad valueReference"))?;
                            if empty {
                                return Err(format!("ScalarVariable {name} has no type element"));
                            }
                            current = Some(Variable {
                                vr,
                                causality: get("causality").unwrap_or("local".into()),
                                variability: get("variability").unwrap_or("continuous".into()),
                                description: get("description").unwrap_or_default(),
                                name,
                                ..Variable::default()
                            });
                        }
                        "Real" | "Integer" | "Boolean" | "String" | "Enumeration" => {
                            if let Some(v) = current.as_mut() {
                                if tag == "Enumeration" {
                                    return Err(format!(
                                        "{}: Enumeration variables are not supported",
                                        v.name
                                    ));
                                }
                                let what = format!("{} start", v.name);
                                v.start = match (tag.as_str(), get("start")) {
                                    (_, None) => None,
                                    ("Real", Some(s)) => Some(Start::Real(number(&s, &what)?)),
                                    ("Integer", Some(s)) => {
                                        Some(Start::Integer(number(&s, &what)?))
                                    }
                                    ("Boolean", Some(s)) => {
                                        Some(Start::Boolean(matches!(s.trim(), "true" | "1")))
                                    }
                                    (_, Some(s)) => Some(Start::String(s)),
                                };
                                v.ty = tag.clone();
                                v.unit = get("unit").unwrap_or_default();
                                let bound = |k: &str| -> Result<Option<f64>, String> {
                                    get(k)
                                        .map(|s| number(&s, &format!("{} {k}", v.name)))
                                        .transpose()
                                };
                                v.min = bound("min")?;
                                v.max = bound("max")?;
                            }
                        }
                        _ => {}
                    }
                }
                Event::End(ref e) if e.name().as_ref() == "ScalarVariable" => {
                    let v = current.take().ok_or("unbalanced ScalarVariable")?;
                    if v.ty.is_empty() {
                        return Err(format!("ScalarVariable {} has no type element", v.name));
                    }
                    variables.push(v);
                }
                _ => {}
            }
        }
        if model_identifier.is_empty() {
            return Err("no CoSimulation modelIdentifier".into());
        }
        let md = ModelDescription {
            model_name,
            model_identifier,
            written_guid,
            guid,
            max_output_derivative_order,
            log_categories,
            variables,
        };
        md.check()?;
        Ok(md)
    }

    /// Reads and checks the file at `path` ([`ModelDescription::parse`]); errors name it.
    pub fn read(path: &std::path::Path) -> Result<Self, String> {
        let xml = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Whether the written guid is the content hash.
    pub fn guid_is_current(&self) -> bool {
        self.written_guid == self.guid
    }

    /// The consistency rules the runtime relies on.
    fn check(&self) -> Result<(), String> {
        let mut vrs = HashSet::new();
        let mut consts = HashSet::new();
        for v in &self.variables {
            if !vrs.insert(v.vr) {
                return Err(format!(
                    "valueReference {} used twice (the layer requires unique references across types)",
                    v.vr
                ));
            }
            let c = crate::codegen::const_name(&v.name);
            if !consts.insert(c.clone()) {
                return Err(format!(
                    "{} maps to an already used constant name {c}",
                    v.name
                ));
            }
            let computed = matches!(
                v.causality.as_str(),
                "output" | "calculatedParameter" | "local"
            );
            if (computed || v.causality == "input") && v.ty != "Real" {
                return Err(format!(
                    "{} is a {} {}: the FMI layer supports Real inputs and computed values only",
                    v.ty, v.causality, v.name
                ));
            }
            if matches!(v.causality.as_str(), "parameter" | "input") && v.start.is_none() {
                return Err(format!("{} ({}) needs a start value", v.name, v.causality));
            }
            if !matches!(
                v.causality.as_str(),
                "parameter" | "calculatedParameter" | "input" | "output" | "local" | "independent"
            ) {
                return Err(format!("{}: unknown causality {}", v.name, v.causality));
            }
            if !matches!(
                v.variability.as_str(),
                "constant" | "fixed" | "tunable" | "discrete" | "continuous"
            ) {
                return Err(format!("{}: unknown variability {}", v.name, v.variability));
            }
        }
        Ok(())
    }
}
