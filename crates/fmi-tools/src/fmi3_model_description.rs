//! The FMI 3.0 `modelDescription.xml`, translated from the FMU's FMI 2.0 one, which stays
//! the single source of names, value references, units, start values, descriptions, log
//! categories, unit and type definitions and the default experiment.
//!
//! Rules (FMI 3.0.2: sections 2.4 "FMI Description Schema" and 4.4 "FMI Description Schema"
//! of Co-Simulation, and the standard's fmi3*.xsd):
//! - root: `fmiVersion="3.0"`, `instantiationToken` = the caller's token (the 2.0 guid);
//!   `guid` and `numberOfEventIndicators` (Model Exchange) dropped, the rest carried over;
//! - `<CoSimulation>`: the flags of both versions carried over (`canGetAndSetFMUstate` →
//!   `canGetAndSetFMUState`, `canSerializeFMUstate` → `canSerializeFMUState`), the 3.0-only
//!   capabilities written `false`, the 2.0-only ones (`canInterpolateInputs`,
//!   `canRunAsynchronuously`, `canNotUseMemoryManagementFunctions`) dropped;
//! - `<SimpleType>` → `<Float64Type>`, `<Int32Type>`, `<BooleanType>`, `<StringType>`,
//!   `<EnumerationType>`; `<ScalarVariable>` → `<Float64>`, `<Int32>`, `<Boolean>`,
//!   `<String>` (start as a `<Start value=…/>` child), `<Enumeration>`, in document order;
//!   `derivative` (a 2.0 index) → the value reference of that variable;
//! - `<ModelStructure>`: `Outputs/Unknown` → `<Output>`, `Derivatives/Unknown` →
//!   `<ContinuousStateDerivative>`, `InitialUnknowns/Unknown` → `<InitialUnknown>`, each
//!   index (of the unknown and of its `dependencies`) → a value reference; an empty
//!   `dependencies=""` stays empty, an absent one absent.
//!
//! Anything else is refused with a message naming the element: another fmiVersion, no
//! `<CoSimulation>`, a `<ModelExchange>`, not exactly one `causality="independent"`
//! variable (3.0 requires it), aliases (a value reference shared by two variables: 3.0 wants
//! `<Alias>` children), an index out of range, and elements or attributes this translation
//! does not know (vendor annotations, source files). The output is deterministic: 2-space
//! indentation, one element per line, attributes in the order of the 3.0 schema.

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;

/// An XML element: name, attributes in document order, child elements (text is refused,
/// comments are dropped).
#[derive(Debug, Default)]
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Element>,
}

impl Element {
    fn new(name: &str) -> Self {
        Self {
            name: name.to_owned(),
            ..Self::default()
        }
    }

    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn set(&mut self, key: &str, value: &str) {
        self.attrs.push((key.to_owned(), value.to_owned()));
    }

    /// Copies the attributes `keys` of `src` that are present, in the order of `keys`.
    fn copy_from(&mut self, src: &Element, keys: &[&str]) {
        for key in keys {
            if let Some(v) = src.attr(key) {
                self.set(key, v);
            }
        }
    }

    /// Refuses an attribute outside `allowed` (`what` names the element in the message).
    fn check_attrs(&self, what: &str, allowed: &[&str]) -> Result<(), String> {
        match self
            .attrs
            .iter()
            .find(|(k, _)| !allowed.contains(&k.as_str()))
        {
            Some((k, _)) => Err(format!(
                "{what}: attribute {k} has no FMI 3.0 translation here"
            )),
            None => Ok(()),
        }
    }

    /// Refuses any child element (`what` names the element in the message).
    fn check_no_children(&self, what: &str) -> Result<(), String> {
        match self.children.first() {
            Some(c) => Err(untranslated(what, &c.name)),
            None => Ok(()),
        }
    }

    /// The children, each of which must be a `<name>` element (`what` names this one).
    fn children_named(&self, what: &str, name: &str) -> Result<&[Element], String> {
        match self.children.iter().find(|c| c.name != name) {
            Some(c) => Err(untranslated(what, &c.name)),
            None => Ok(&self.children),
        }
    }
}

/// The refusal of a child `<element>` of the element `what` names.
fn untranslated(what: &str, element: &str) -> String {
    format!("{what}: element <{element}> has no FMI 3.0 translation here")
}

fn element(e: &BytesStart) -> Result<Element, String> {
    let name = e.name().as_ref().to_owned();
    let mut out = Element::new(&name);
    for a in e.attributes() {
        let a = a.map_err(|err| format!("<{name}>: bad attribute: {err}"))?;
        let key = a.key.as_ref().to_owned();
        let value = a
            .normalized_value(quick_xml::XmlVersion::Explicit1_0)
            .map_err(|err| format!("<{name}>: bad value of {key}: {err}"))?;
        out.attrs.push((key, value.into_owned()));
    }
    Ok(out)
}

/// The document element of `xml`.
fn parse(xml: &str) -> Result<Element, String> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        let done = match ev {
            Event::Eof => break,
            Event::Start(ref e) => {
                stack.push(element(e)?);
                None
            }
            Event::Empty(ref e) => Some(element(e)?),
            Event::End(_) => stack.pop(),
            Event::Text(ref t) if t.chars().all(|c| matches!(c, ' ' | '\t' | '\n' | '\r')) => None,
            Event::Text(_) | Event::CData(_) | Event::GeneralRef(_) => {
                let at = stack.last().map_or("the document", |e| e.name.as_str());
                return Err(format!("<{at}>: text content has no FMI 3.0 translation"));
            }
            Event::Comment(_) | Event::Decl(_) | Event::PI(_) | Event::DocType(_) => None,
        };
        if let Some(e) = done {
            match stack.last_mut() {
                Some(parent) => parent.children.push(e),
                None if root.is_none() => root = Some(e),
                None => return Err("more than one document element".into()),
            }
        }
    }
    if let Some(open) = stack.last() {
        return Err(format!("<{}> is not closed", open.name));
    }
    root.ok_or_else(|| "no document element".into())
}

/// `s` as an attribute value between double quotes.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

fn write(e: &Element, depth: usize, out: &mut String) {
    let indent = "  ".repeat(depth);
    out.push_str(&indent);
    out.push('<');
    out.push_str(&e.name);
    for (k, v) in &e.attrs {
        out.push_str(&format!(" {k}=\"{}\"", escape(v)));
    }
    if e.children.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for c in &e.children {
        write(c, depth + 1, out);
    }
    out.push_str(&format!("{indent}</{}>\n", e.name));
}

/// Root attributes carried over, in the 3.0 schema's order (after fmiVersion, modelName
/// and instantiationToken).
const ROOT_CARRIED: [&str; 8] = [
    "description",
    "author",
    "version",
    "copyright",
    "license",
    "generationTool",
    "generationDateAndTime",
    "variableNamingConvention",
];

/// Translates the FMI 2.0 Co-Simulation modelDescription `xml2` into the FMI 3.0 one with
/// `instantiationToken` = `instantiation_token` (the rules: module docs).
pub fn from_fmi2(xml2: &str, instantiation_token: &str) -> Result<String, String> {
    let root = parse(xml2)?;
    if root.name != "fmiModelDescription" {
        return Err(format!(
            "<{}>: the document element must be <fmiModelDescription>",
            root.name
        ));
    }
    let mut allowed = vec!["fmiVersion", "modelName", "guid", "numberOfEventIndicators"];
    allowed.extend(ROOT_CARRIED);
    root.check_attrs("fmiModelDescription", &allowed)?;
    match root.attr("fmiVersion") {
        Some("2.0") => {}
        v => {
            return Err(format!(
                "fmiModelDescription: fmiVersion {v:?} is not \"2.0\""
            ));
        }
    }
    let model_name = root
        .attr("modelName")
        .ok_or("fmiModelDescription: no modelName")?;
    let mut out = Element::new("fmiModelDescription");
    out.set("fmiVersion", "3.0");
    out.set("modelName", model_name);
    out.set("instantiationToken", instantiation_token);
    out.copy_from(&root, &ROOT_CARRIED);

    let child = |name: &str| root.children.iter().find(|c| c.name == name);
    for c in &root.children {
        match c.name.as_str() {
            "CoSimulation" | "UnitDefinitions" | "TypeDefinitions" | "LogCategories"
            | "DefaultExperiment" | "ModelVariables" | "ModelStructure" => {}
            "ModelExchange" => {
                return Err(
                    "ModelExchange: only Co-Simulation is translated (remove the element)".into(),
                );
            }
            other => return Err(untranslated("fmiModelDescription", other)),
        }
        if root.children.iter().filter(|d| d.name == c.name).count() > 1 {
            return Err(format!("fmiModelDescription: <{}> appears twice", c.name));
        }
    }
    let cs = child("CoSimulation").ok_or("fmiModelDescription: no CoSimulation element")?;
    out.children.push(co_simulation(cs)?);
    if let Some(u) = child("UnitDefinitions") {
        out.children.push(unit_definitions(u)?);
    }
    if let Some(t) = child("TypeDefinitions") {
        out.children.push(type_definitions(t)?);
    }
    if let Some(l) = child("LogCategories") {
        out.children.push(log_categories(l)?);
    }
    if let Some(d) = child("DefaultExperiment") {
        d.check_attrs(
            "DefaultExperiment",
            &["startTime", "stopTime", "tolerance", "stepSize"],
        )?;
        d.check_no_children("DefaultExperiment")?;
        let mut e = Element::new("DefaultExperiment");
        e.copy_from(d, &["startTime", "stopTime", "tolerance", "stepSize"]);
        out.children.push(e);
    }
    let mv = child("ModelVariables").ok_or("fmiModelDescription: no ModelVariables element")?;
    let (variables, vrs) = model_variables(mv)?;
    out.children.push(variables);
    let ms = child("ModelStructure").ok_or("fmiModelDescription: no ModelStructure element")?;
    out.children.push(model_structure(ms, &vrs)?);

    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    xml.push_str(
        "<!-- FMI 3.0 translation of the FMU's FMI 2.0 modelDescription.xml \
         (fmi-tools, fmi_tools::fmi3_model_description): edit that file, not this one -->\n",
    );
    write(&out, 0, &mut xml);
    Ok(xml)
}

fn co_simulation(cs: &Element) -> Result<Element, String> {
    cs.check_attrs(
        "CoSimulation",
        &[
            "modelIdentifier",
            "needsExecutionTool",
            "canHandleVariableCommunicationStepSize",
            "canInterpolateInputs",
            "maxOutputDerivativeOrder",
            "canRunAsynchronuously",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ],
    )?;
    cs.check_no_children("CoSimulation")?;
    let id = cs
        .attr("modelIdentifier")
        .ok_or("CoSimulation: no modelIdentifier")?;
    let mut e = Element::new("CoSimulation");
    e.set("modelIdentifier", id);
    e.copy_from(
        cs,
        &["needsExecutionTool", "canBeInstantiatedOnlyOncePerProcess"],
    );
    for (v2, v3) in [
        ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
        ("canSerializeFMUstate", "canSerializeFMUState"),
    ] {
        if let Some(v) = cs.attr(v2) {
            e.set(v3, v);
        }
    }
    // The 3.0 layer provides neither directional nor adjoint derivatives.
    e.set("providesDirectionalDerivatives", "false");
    e.set("providesAdjointDerivatives", "false");
    e.copy_from(
        cs,
        &[
            "canHandleVariableCommunicationStepSize",
            "maxOutputDerivativeOrder",
        ],
    );
    // Plain Co-Simulation: no event mode, no intermediate update, no early return.
    for flag in [
        "hasEventMode",
        "providesIntermediateUpdate",
        "mightReturnEarlyFromDoStep",
        "canReturnEarlyAfterIntermediateUpdate",
    ] {
        e.set(flag, "false");
    }
    Ok(e)
}

/// Copied as they are, attributes in their order: 3.0 `<Unit>`, `<BaseUnit>` and
/// `<DisplayUnit>` take every 2.0 attribute (3.0 adds `inverse`).
fn unit_definitions(u: &Element) -> Result<Element, String> {
    u.check_attrs("UnitDefinitions", &[])?;
    let mut out = Element::new("UnitDefinitions");
    for unit in u.children_named("UnitDefinitions", "Unit")? {
        let name = unit
            .attr("name")
            .ok_or("UnitDefinitions: Unit without name")?;
        let what = format!("Unit {name:?}");
        unit.check_attrs(&what, &["name"])?;
        let mut e = Element::new("Unit");
        e.set("name", name);
        for c in &unit.children {
            let allowed: &[&str] = match c.name.as_str() {
                "BaseUnit" => &[
                    "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
                ],
                "DisplayUnit" => &["name", "factor", "offset"],
                other => return Err(untranslated(&what, other)),
            };
            let what = format!("{what}/{}", c.name);
            c.check_attrs(&what, allowed)?;
            c.check_no_children(&what)?;
            e.children.push(Element {
                name: c.name.clone(),
                attrs: c.attrs.clone(),
                children: Vec::new(),
            });
        }
        out.children.push(e);
    }
    Ok(out)
}

/// The 3.0 element of a 2.0 type element (`Real`, …), with the attributes it may carry in
/// a type definition (`typedef`) or a variable, in the 3.0 schema's order.
fn type_attrs(ty: &str, typedef: bool) -> Option<(&'static str, &'static [&'static str])> {
    Some(match (ty, typedef) {
        ("Real", true) => (
            "Float64Type",
            &[
                "quantity",
                "unit",
                "displayUnit",
                "relativeQuantity",
                "unbounded",
                "min",
                "max",
                "nominal",
            ],
        ),
        ("Real", false) => (
            "Float64",
            &[
                "declaredType",
                "quantity",
                "unit",
                "displayUnit",
                "relativeQuantity",
                "unbounded",
                "min",
                "max",
                "nominal",
                "start",
                "derivative",
                "reinit",
            ],
        ),
        ("Integer", true) => ("Int32Type", &["quantity", "min", "max"]),
        ("Integer", false) => (
            "Int32",
            &["declaredType", "quantity", "min", "max", "start"],
        ),
        ("Boolean", true) => ("BooleanType", &[]),
        ("Boolean", false) => ("Boolean", &["declaredType", "start"]),
        ("String", true) => ("StringType", &[]),
        ("String", false) => ("String", &["declaredType", "start"]),
        ("Enumeration", true) => ("EnumerationType", &["quantity", "min", "max"]),
        ("Enumeration", false) => (
            "Enumeration",
            &["declaredType", "quantity", "min", "max", "start"],
        ),
        _ => return None,
    })
}

/// The one type element of a `SimpleType` or `ScalarVariable` (`what` names it).
fn only_child<'a>(e: &'a Element, what: &str) -> Result<&'a Element, String> {
    match e.children.as_slice() {
        [c] => Ok(c),
        [] => Err(format!("{what}: no type element")),
        [_, c, ..] => Err(untranslated(what, &c.name)),
    }
}

fn type_definitions(t: &Element) -> Result<Element, String> {
    t.check_attrs("TypeDefinitions", &[])?;
    let mut out = Element::new("TypeDefinitions");
    for st in t.children_named("TypeDefinitions", "SimpleType")? {
        let name = st
            .attr("name")
            .ok_or("TypeDefinitions: SimpleType without name")?;
        let what = format!("SimpleType {name:?}");
        st.check_attrs(&what, &["name", "description"])?;
        let ty = only_child(st, &what)?;
        let (name3, allowed) =
            type_attrs(&ty.name, true).ok_or_else(|| untranslated(&what, &ty.name))?;
        let what = format!("{what}/{}", ty.name);
        ty.check_attrs(&what, allowed)?;
        let mut e = Element::new(name3);
        e.copy_from(st, &["name", "description"]);
        e.copy_from(ty, allowed);
        if ty.name == "Enumeration" {
            for item in ty.children_named(&what, "Item")? {
                item.check_attrs(&what, &["name", "value", "description"])?;
                item.check_no_children(&what)?;
                let mut i = Element::new("Item");
                i.copy_from(item, &["name", "value", "description"]);
                e.children.push(i);
            }
        } else {
            ty.check_no_children(&what)?;
        }
        out.children.push(e);
    }
    Ok(out)
}

fn log_categories(l: &Element) -> Result<Element, String> {
    l.check_attrs("LogCategories", &[])?;
    let mut out = Element::new("LogCategories");
    for c in l.children_named("LogCategories", "Category")? {
        c.check_attrs("LogCategories/Category", &["name", "description"])?;
        c.check_no_children("LogCategories/Category")?;
        let mut e = Element::new("Category");
        e.copy_from(c, &["name", "description"]);
        out.children.push(e);
    }
    Ok(out)
}

/// The value reference of the 2.0 variable `index` (1-based) as text; `what` names the
/// referring element.
fn index_to_vr(index: &str, vrs: &[u32], what: &str) -> Result<String, String> {
    index
        .trim()
        .parse::<usize>()
        .ok()
        .and_then(|i| i.checked_sub(1))
        .and_then(|i| vrs.get(i))
        .map(u32::to_string)
        .ok_or_else(|| {
            format!(
                "{what}: index {index:?} is not a variable (1..={})",
                vrs.len()
            )
        })
}

/// `<ModelVariables>` and the value reference of each 2.0 index (position + 1).
fn model_variables(mv: &Element) -> Result<(Element, Vec<u32>), String> {
    mv.check_attrs("ModelVariables", &[])?;
    let mut vrs = Vec::with_capacity(mv.children.len());
    let mut by_vr: HashMap<u32, &str> = HashMap::new();
    let mut independent: Vec<&str> = Vec::new();
    for sv in mv.children_named("ModelVariables", "ScalarVariable")? {
        let name = sv
            .attr("name")
            .ok_or("ModelVariables: ScalarVariable without name")?;
        let what = format!("ScalarVariable {name:?}");
        let vr: u32 = sv
            .attr("valueReference")
            .and_then(|v| v.trim().parse().ok())
            .ok_or_else(|| format!("{what}: no valueReference or not an unsigned integer"))?;
        // 2.0 aliases share a value reference (and 2.0 references are unique per type
        // only); 3.0 wants one reference per variable, aliases as <Alias> children.
        if let Some(other) = by_vr.insert(vr, name) {
            return Err(format!(
                "{what}: valueReference {vr} is also {other:?}'s (aliases are not translated)"
            ));
        }
        if sv.attr("causality") == Some("independent") {
            independent.push(name);
        }
        vrs.push(vr);
    }
    match independent.as_slice() {
        [_] => {}
        [] => {
            return Err(
                "ModelVariables: no variable has causality=\"independent\" (FMI 3.0 requires one)"
                    .into(),
            );
        }
        names => {
            return Err(format!(
                "ModelVariables: more than one independent variable: {names:?}"
            ));
        }
    }
    let mut out = Element::new("ModelVariables");
    for sv in &mv.children {
        out.children.push(scalar_variable(sv, &vrs)?);
    }
    Ok((out, vrs))
}

fn scalar_variable(sv: &Element, vrs: &[u32]) -> Result<Element, String> {
    const COMMON: [&str; 7] = [
        "name",
        "valueReference",
        "description",
        "causality",
        "variability",
        "initial",
        "canHandleMultipleSetPerTimeInstant",
    ];
    let what = format!("ScalarVariable {:?}", sv.attr("name").unwrap_or_default());
    sv.check_attrs(&what, &COMMON)?;
    let ty = only_child(sv, &what)?;
    let (name3, allowed) =
        type_attrs(&ty.name, false).ok_or_else(|| untranslated(&what, &ty.name))?;
    let what = format!("{what}/{}", ty.name);
    ty.check_attrs(&what, allowed)?;
    ty.check_no_children(&what)?;
    let independent = sv.attr("causality") == Some("independent");
    if independent && (ty.name != "Real" || ty.attr("start").is_some()) {
        return Err(format!(
            "{what}: the independent variable must be a Real without start (FMI 3.0)"
        ));
    }
    if ty.name == "Enumeration" && ty.attr("declaredType").is_none() {
        return Err(format!("{what}: no declaredType"));
    }
    let mut e = Element::new(name3);
    e.copy_from(sv, &COMMON);
    for key in allowed {
        let Some(v) = ty.attr(key) else { continue };
        match *key {
            // String: the start value is a child element in 3.0.
            "start" if ty.name == "String" => {}
            "derivative" => e.set(key, &index_to_vr(v, vrs, &format!("{what} derivative"))?),
            _ => e.set(key, v),
        }
    }
    if let Some(v) = ty.attr("start").filter(|_| ty.name == "String") {
        let mut start = Element::new("Start");
        start.set("value", v);
        e.children.push(start);
    }
    Ok(e)
}

fn model_structure(ms: &Element, vrs: &[u32]) -> Result<Element, String> {
    ms.check_attrs("ModelStructure", &[])?;
    let mut lists: [(&str, &str, Vec<Element>); 3] = [
        ("Outputs", "Output", Vec::new()),
        ("Derivatives", "ContinuousStateDerivative", Vec::new()),
        ("InitialUnknowns", "InitialUnknown", Vec::new()),
    ];
    for list in &ms.children {
        let Some((_, name3, out)) = lists.iter_mut().find(|(n, _, _)| *n == list.name) else {
            return Err(untranslated("ModelStructure", &list.name));
        };
        if !out.is_empty() {
            return Err(format!("ModelStructure: <{}> appears twice", list.name));
        }
        list.check_attrs(&format!("ModelStructure/{}", list.name), &[])?;
        for u in &list.children {
            let index = u.attr("index").unwrap_or_default();
            let what = format!("ModelStructure/{}/{} index={index:?}", list.name, u.name);
            if u.name != "Unknown" {
                return Err(format!("{what}: has no FMI 3.0 translation here"));
            }
            u.check_attrs(&what, &["index", "dependencies", "dependenciesKind"])?;
            u.check_no_children(&what)?;
            let mut e = Element::new(name3);
            e.set("valueReference", &index_to_vr(index, vrs, &what)?);
            if let Some(deps) = u.attr("dependencies") {
                let deps: Result<Vec<String>, String> = deps
                    .split_ascii_whitespace()
                    .map(|i| index_to_vr(i, vrs, &format!("{what} dependencies")))
                    .collect();
                e.set("dependencies", &deps?.join(" "));
            }
            e.copy_from(u, &["dependenciesKind"]);
            out.push(e);
        }
    }
    let mut out = Element::new("ModelStructure");
    for (_, _, list) in lists {
        out.children.extend(list);
    }
    Ok(out)
}
