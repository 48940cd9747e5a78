//! `fmuResourceLocation` (a URI, RFC 3986 / RFC 8089) to a local path.

use std::path::PathBuf;

/// Decodes `%XX` escapes; the result must be UTF-8.
fn percent_decode(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("invalid percent escape at byte {i} of {s:?}"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("{s:?} does not decode to UTF-8"))
}

/// The local path of a `file:` URI. Accepted forms: `file:///abs`, `file:/abs`,
/// `file:////abs` (extra slashes collapse: the path stays absolute),
/// `file://localhost/abs`, percent-encoded characters, and for lenience a plain absolute
/// path. A query or fragment is ignored. Other hosts and schemes are refused. On Windows
/// also `file:///C:/dir` and, for lenience, `file://C:/dir` and a plain `C:\dir`.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Err("empty resource location".into());
    }
    #[cfg(windows)]
    if has_drive(uri) {
        return Ok(PathBuf::from(uri));
    }
    let rest = match uri.get(..5) {
        Some(s) if s.eq_ignore_ascii_case("file:") => &uri[5..],
        _ if uri.starts_with('/') => return Ok(PathBuf::from(percent_decode(uri)?)),
        _ => return Err(format!("{uri:?} is not a file: URI")),
    };
    let rest = rest.split(['?', '#']).next().unwrap_or("");
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority form: file://host/path, file:///path, file:////path
        let (host, path) = match after.find('/') {
            Some(0) => ("", after),
            Some(i) => (&after[..i], &after[i..]),
            None => (after, "/"),
        };
        #[cfg(windows)]
        if has_drive(after) {
            return Ok(PathBuf::from(percent_decode(after)?));
        }
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "{uri:?} names host {host:?}: only local files are supported"
            ));
        }
        path
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!("{uri:?} has a relative path"));
    };
    let decoded = percent_decode(path)?;
    let trimmed = decoded.trim_start_matches('/');
    #[cfg(windows)]
    if has_drive(trimmed) {
        return Ok(PathBuf::from(trimmed));
    }
    Ok(PathBuf::from(format!("/{trimmed}")))
}

/// Whether `s` starts with a drive, `C:` followed by a separator or nothing.
#[cfg(windows)]
fn has_drive(s: &str) -> bool {
    let b = s.as_bytes();
    b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && b[1] == b':'
        && matches!(b.get(2), None | Some(b'/' | b'\\'))
}
