//! User stiffness tables k(mesh phase) (from LTCA or FE): validation and the CSV and JSON
//! parsers.

use std::f64::consts::TAU as TWO_PI;

use super::mesh_model::MeshError;

/// Validate a stiffness table (see [`MeshModel::Table`](super::mesh_model::MeshModel::Table)).
pub fn validate_table(points: &[(f64, f64)]) -> Result<(), MeshError> {
    if points.len() < 2 {
        return Err(MeshError::TooFewPoints {
            count: points.len(),
        });
    }
    for (index, &(angle, stiffness)) in points.iter().enumerate() {
        if !(angle.is_finite() && (0.0..TWO_PI).contains(&angle)) {
            return Err(MeshError::AngleOutOfRange { index, angle });
        }
        if index > 0 {
            let previous = points[index - 1].0;
            if angle <= previous {
                return Err(MeshError::NotIncreasing {
                    index,
                    angle,
                    previous,
                });
            }
        }
        if !(stiffness.is_finite() && stiffness > 0.0) {
            return Err(MeshError::InvalidStiffness { index, stiffness });
        }
    }
    Ok(())
}

/// Parse a two-column CSV table `angle_rad, stiffness_N_per_m`. Separators:
/// comma, semicolon or whitespace. The first non-empty line may be a header
/// (it is skipped if its first field is not a number). Empty lines and lines
/// starting with `#` are ignored. The result is validated.
pub fn table_from_csv_str(text: &str) -> Result<Vec<(f64, f64)>, MeshError> {
    let mut out = Vec::new();
    let mut first_content = true;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let is_header = first_content && fields.first().is_some_and(|f| f.parse::<f64>().is_err());
        first_content = false;
        if is_header {
            continue;
        }
        if fields.len() != 2 {
            return Err(MeshError::Csv {
                line: i + 1,
                message: format!("expected 2 columns, found {}", fields.len()),
            });
        }
        let parse = |s: &str, what: &str| {
            s.parse::<f64>().map_err(|_| MeshError::Csv {
                line: i + 1,
                message: format!("{what} {s:?} is not a number"),
            })
        };
        out.push((parse(fields[0], "angle")?, parse(fields[1], "stiffness")?));
    }
    validate_table(&out)?;
    Ok(out)
}

/// Parse a JSON table: either an array of `[angle, k]` pairs or an object
/// `{"angle": [...], "stiffness": [...]}`. The result is validated.
pub fn table_from_json_str(text: &str) -> Result<Vec<(f64, f64)>, MeshError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| MeshError::Json {
        message: e.to_string(),
    })?;
    let num = |v: &serde_json::Value, what: String| {
        v.as_f64().ok_or(MeshError::Json {
            message: format!("{what} is not a number"),
        })
    };
    let out = match &value {
        serde_json::Value::Array(items) => {
            let mut out = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                let pair = item
                    .as_array()
                    .filter(|a| a.len() == 2)
                    .ok_or(MeshError::Json {
                        message: format!("element [{i}] is not an [angle, stiffness] pair"),
                    })?;
                out.push((
                    num(&pair[0], format!("element [{i}][0] (angle)"))?,
                    num(&pair[1], format!("element [{i}][1] (stiffness)"))?,
                ));
            }
            out
        }
        serde_json::Value::Object(map) => {
            for key in map.keys() {
                if key != "angle" && key != "stiffness" {
                    return Err(MeshError::Json {
                        message: format!(
                            "unknown field {key:?} (expected \"angle\", \"stiffness\")"
                        ),
                    });
                }
            }
            let get = |key: &str| {
                map.get(key)
                    .and_then(|v| v.as_array())
                    .ok_or(MeshError::Json {
                        message: format!("field {key:?} missing or not an array"),
                    })
            };
            let angles = get("angle")?;
            let ks = get("stiffness")?;
            if angles.len() != ks.len() {
                return Err(MeshError::Json {
                    message: format!(
                        "field \"angle\" has {} entries but \"stiffness\" has {}",
                        angles.len(),
                        ks.len()
                    ),
                });
            }
            let mut out = Vec::with_capacity(angles.len());
            for (i, (a, k)) in angles.iter().zip(ks).enumerate() {
                out.push((
                    num(a, format!("angle[{i}]"))?,
                    num(k, format!("stiffness[{i}]"))?,
                ));
            }
            out
        }
        _ => {
            return Err(MeshError::Json {
                message: "expected an array of pairs or an object {\"angle\", \"stiffness\"}"
                    .to_string(),
            });
        }
    };
    validate_table(&out)?;
    Ok(out)
}
