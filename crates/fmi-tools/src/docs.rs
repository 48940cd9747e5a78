//! Documentation generated from an FMU's variable table (its modelDescription.xml): the
//! packaged `documentation/index.html` and the Markdown variable reference of the
//! repository (each FMU's own file, written by `fmi-tools docs` and checked by a test).

use fmi_build::{ModelDescription, Variable};

/// The start value as written in the table (empty when there is none).
fn start(v: &Variable) -> String {
    v.start.as_ref().map_or(String::new(), |s| s.display())
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html` of the FMU: `description_html`, then the variable table.
pub fn html(info: &ModelDescription, description_html: &str) -> String {
    let mut rows = String::new();
    for v in &info.variables {
        let start = start(v);
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            v.vr,
            v.ty,
            v.causality,
            html_escape(&v.unit),
            html_escape(&start),
            html_escape(&v.description)
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:2px 6px;text-align:left}}</style>
</head><body>
<h1>{name} — FMI 2.0 Co-Simulation</h1>
{description}
<p>modelIdentifier <code>{id}</code>, GUID <code>{guid}</code>. The FMU can get, set and
serialize its state and interpolates inputs (first derivatives).</p>
<table><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        name = html_escape(&info.model_name),
        id = info.model_identifier,
        guid = info.guid,
        description = description_html,
    )
}

/// The Markdown reference of `info`'s variables, grouped by causality (inputs, outputs,
/// calculated parameters, parameters), in modelDescription order within a group, after a
/// title and `intro` (how the file is made, units).
pub fn markdown(info: &ModelDescription, intro: &str) -> String {
    let mut out = format!(
        "# {} variables\n\n{intro}\n\nmodelIdentifier `{}`, GUID `{}`, {} variables.\n",
        info.model_name,
        info.model_identifier,
        info.guid,
        info.variables.len()
    );
    let groups = [
        ("Inputs", "input"),
        ("Outputs", "output"),
        ("Calculated parameters", "calculatedParameter"),
        ("Parameters", "parameter"),
    ];
    for (title, c) in groups {
        let vars: Vec<&Variable> = info.variables.iter().filter(|v| v.causality == c).collect();
        if vars.is_empty() {
            continue;
        }
        out.push_str(&format!(
            "\n## {title}\n\n| name | vr | type | unit | start | range | description |\n|---|---|---|---|---|---|---|\n"
        ));
        for v in vars {
            let bound = |b: Option<f64>| b.map_or(String::new(), |x| format!("{x}"));
            let range = match (v.min, v.max) {
                (None, None) => String::new(),
                (min, max) => format!("[{}, {}]", bound(min), bound(max)),
            };
            out.push_str(&format!(
                "| `{}` | {} | {} | {} | {} | {} | {} |\n",
                v.name,
                v.vr,
                v.ty,
                v.unit,
                start(v).replace('|', "\\|"),
                range,
                v.description.replace('|', "\\|")
            ));
        }
    }
    out
}
