//! Lenient parsing of `fmuResourceLocation` into a directory path.
//!
//! Accepted: `file:///abs`, `file://localhost/abs`, `file:/abs`, a bare absolute path `/abs` (some masters pass
//! one), any case of `file`, percent-escapes (`%20`, also in UTF-8 sequences), a trailing slash, and a query or
//! fragment (dropped). Anything else (other schemes, remote hosts, relative paths, empty) gives `None`.

use std::path::PathBuf;

fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let hex = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push(h << 4 | l);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

#[cfg(unix)]
fn bytes_to_path(b: Vec<u8>) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(b)))
}

#[cfg(not(unix))]
fn bytes_to_path(b: Vec<u8>) -> Option<PathBuf> {
    let s = String::from_utf8(b).ok()?;
    // `/C:/dir` -> `C:/dir`
    let t = s.strip_prefix('/').filter(|r| r.as_bytes().get(1) == Some(&b':')).unwrap_or(&s);
    Some(PathBuf::from(t))
}

/// Decode a resource URI (see the module doc); `None` if it is not a usable local directory URI.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let uri = uri.trim();
    // `get`, not `[..5]`: the fifth byte may be inside a multi-byte character (found by the FMI fuzzer).
    let path = if let Some(rest) = uri.get(..5).filter(|s| s.eq_ignore_ascii_case("file:")).map(|_| &uri[5..]) {
        let rest = rest.split(['?', '#']).next().unwrap_or("");
        if let Some(auth) = rest.strip_prefix("//") {
            // authority form: file://host/path, host empty or localhost
            let (host, p) = match auth.find('/') {
                Some(i) => (&auth[..i], &auth[i..]),
                None => (auth, ""),
            };
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) || p.is_empty() {
                return None;
            }
            p
        } else if rest.starts_with('/') {
            rest
        } else {
            return None;
        }
    } else if uri.starts_with('/') {
        return bytes_to_path(strip_trailing(uri.as_bytes().to_vec()));
    } else {
        return None;
    };
    let decoded = percent_decode(path);
    if decoded.is_empty() {
        return None;
    }
    bytes_to_path(strip_trailing(decoded))
}

fn strip_trailing(mut b: Vec<u8>) -> Vec<u8> {
    while b.len() > 1 && b.last() == Some(&b'/') {
        b.pop();
    }
    b
}
