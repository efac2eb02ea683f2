//! The `resources/` folder: locating it from `fmuResourceLocation` and reading the parameter file.

use std::path::PathBuf;

/// File name of the parameter file inside `resources/`.
pub const PARAMETER_FILE: &str = "controller.json";

/// Turn an `fmuResourceLocation` URI into a local path.
///
/// Accepts `file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path` and the four-slash
/// `file:////abs/path` that some masters (fmucontainer) pass; percent-escapes are decoded. Other
/// schemes or hosts are refused with a message.
pub fn uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location `{uri}` is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority form: file://host/path; empty host or localhost only
        if after.starts_with('/') {
            after.to_string()
        } else if let Some(p) = after.strip_prefix("localhost") {
            p.to_string()
        } else {
            return Err(format!(
                "resource location `{uri}` names a remote host; only local file URIs are supported"
            ));
        }
    } else {
        rest.to_string()
    };
    // collapse the extra leading slashes of file:////path
    let trimmed = format!("/{}", path.trim_start_matches('/'));
    Ok(PathBuf::from(percent_decode(&trimmed)?))
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent-escape at byte {i} of `{s}`"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("`{s}` does not decode to UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_usual_forms() {
        for uri in [
            "file:///models/x%20y/resources",
            "file:/models/x%20y/resources",
            "file:////models/x%20y/resources",
            "file://localhost/models/x%20y/resources",
            "file:///models/x%20y/resources/",
        ] {
            let p = uri_to_path(uri).unwrap();
            assert_eq!(
                p.components().collect::<Vec<_>>(),
                PathBuf::from("/models/x y/resources")
                    .components()
                    .collect::<Vec<_>>(),
                "{uri}"
            );
        }
    }

    #[test]
    fn refuses_others() {
        assert!(uri_to_path("http://example.org/r").is_err());
        assert!(uri_to_path("file://server/share").is_err());
        assert!(uri_to_path("file:///bad%zz").is_err());
    }
}
