//! fmuResourceLocation: a URI (RFC 3986) of the file scheme, as FMI 2.0 section 2.1.6
//! prescribes; the forms tools produce are file:///p, file:/p and file://localhost/p.

use std::path::PathBuf;

/// The local path a `file:` URI names, percent-decoded.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| {
        format!("fmuResourceLocation {uri:?} is not a file: URI (FMI 2.0 section 2.1.6)")
    })?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority: only an empty one or localhost names this machine.
        let slash = after.find('/').unwrap_or(after.len());
        let (host, p) = after.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "fmuResourceLocation {uri:?} names the remote host {host:?}"
            ));
        }
        p
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("fmuResourceLocation {uri:?} has no absolute path"));
    }
    let bytes = percent_decode(path)
        .ok_or_else(|| format!("fmuResourceLocation {uri:?} has a bad %-escape"))?;
    let s = String::from_utf8(bytes)
        .map_err(|_| format!("fmuResourceLocation {uri:?} is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(s))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while let Some(&c) = b.get(i) {
        if c == b'%' {
            let hex = b.get(i + 1..i + 3)?;
            let h = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(h, 16).ok()?);
            i += 3;
        } else {
            out.push(c);
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_usual_forms_are_understood() {
        let want = PathBuf::from("/tmp/a b/résumé/resources");
        for u in [
            "file:///tmp/a%20b/r%C3%A9sum%C3%A9/resources",
            "file:/tmp/a%20b/r%C3%A9sum%C3%A9/resources",
            "file://localhost/tmp/a%20b/r%C3%A9sum%C3%A9/resources",
            "file:///tmp/a b/résumé/resources",
        ] {
            assert_eq!(file_uri_to_path(u).unwrap(), want, "{u}");
        }
    }

    #[test]
    fn malformed_uris_are_refused_with_a_reason() {
        assert!(
            file_uri_to_path("/tmp/x")
                .unwrap_err()
                .contains("not a file: URI")
        );
        assert!(file_uri_to_path("http://x/y").is_err());
        assert!(
            file_uri_to_path("file://server/share")
                .unwrap_err()
                .contains("remote host")
        );
        assert!(
            file_uri_to_path("file:///tmp/%zz")
                .unwrap_err()
                .contains("%-escape")
        );
        assert!(file_uri_to_path("file:relative").is_err());
    }
}
