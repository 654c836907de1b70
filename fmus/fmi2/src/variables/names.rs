//! The structured-name grammar (`variableNamingConvention="structured"`, FMI 2.0 spec §2.2.9).

/// Is `name` legal under `variableNamingConvention="structured"` (spec EBNF, without quoted Q-names)?
pub fn is_structured_name(name: &str) -> bool {
    fn identifier(s: &[u8]) -> bool {
        let mut i = 0;
        loop {
            // B-name
            match s.get(i) {
                Some(c) if c.is_ascii_alphabetic() || *c == b'_' => i += 1,
                _ => return false,
            }
            while matches!(s.get(i), Some(c) if c.is_ascii_alphanumeric() || *c == b'_') {
                i += 1;
            }
            // optional arrayIndices
            if s.get(i) == Some(&b'[') {
                i += 1;
                loop {
                    let d0 = i;
                    while matches!(s.get(i), Some(c) if c.is_ascii_digit()) {
                        i += 1;
                    }
                    if i == d0 {
                        return false;
                    }
                    match s.get(i) {
                        Some(b',') => i += 1,
                        Some(b']') => {
                            i += 1;
                            break;
                        }
                        _ => return false,
                    }
                }
            }
            match s.get(i) {
                None => return true,
                Some(b'.') => i += 1,
                _ => return false,
            }
        }
    }
    let b = name.as_bytes();
    if let Some(inner) = name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        if identifier(inner.as_bytes()) {
            return true;
        }
        return inner.rsplit_once(',').is_some_and(|(id, n)| {
            identifier(id.as_bytes()) && !n.is_empty() && n.bytes().all(|c| c.is_ascii_digit())
        });
    }
    identifier(b)
}
