//! The `resources/` folder: locating it from the `fmuResourceLocation` URI of `fmi2Instantiate`.

use std::path::PathBuf;
use thiserror::Error;

/// An `fmuResourceLocation` this FMU cannot read.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum UriError {
    /// Another scheme than `file:`.
    #[error("resource location `{0}` is not a file: URI")]
    NotFile(String),
    /// A `file://host/...` URI with a host other than localhost.
    #[error("resource location `{0}` names a remote host; only local file URIs are supported")]
    RemoteHost(String),
    /// A `%` not followed by two hex digits.
    #[error("bad percent-escape at byte {at} of `{text}`")]
    BadEscape {
        /// Byte offset of the `%`.
        at: usize,
        /// The path part of the URI.
        text: String,
    },
    /// The decoded bytes are not UTF-8.
    #[error("`{0}` does not decode to UTF-8")]
    NotUtf8(String),
}

/// Turn an `fmuResourceLocation` URI into a local path.
///
/// Accepts `file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path` and the four-slash
/// `file:////abs/path` that some masters (fmucontainer) pass; percent-escapes are decoded. Other
/// schemes or hosts are refused with a message.
pub fn uri_to_path(uri: &str) -> Result<PathBuf, UriError> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| UriError::NotFile(uri.to_string()))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority form: file://host/path; empty host or localhost only
        if after.starts_with('/') {
            after.to_string()
        } else if let Some(p) = after.strip_prefix("localhost") {
            p.to_string()
        } else {
            return Err(UriError::RemoteHost(uri.to_string()));
        }
    } else {
        rest.to_string()
    };
    // collapse the extra leading slashes of file:////path
    let trimmed = format!("/{}", path.trim_start_matches('/'));
    Ok(PathBuf::from(percent_decode(&trimmed)?))
}

fn percent_decode(s: &str) -> Result<String, UriError> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| UriError::BadEscape {
                    at: i,
                    text: s.to_string(),
                })?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| UriError::NotUtf8(s.to_string()))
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
        assert!(matches!(
            uri_to_path("http://example.org/r"),
            Err(UriError::NotFile(_))
        ));
        assert!(matches!(
            uri_to_path("file://server/share"),
            Err(UriError::RemoteHost(_))
        ));
        assert!(matches!(
            uri_to_path("file:///bad%zz"),
            Err(UriError::BadEscape { .. })
        ));
    }
}
