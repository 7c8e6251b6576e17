//! `fmi2Instantiate`'s `fmuResourceLocation` (FMI 2.0 ch. 2.1.6): the
//! `resources/` folder of the unpacked FMU as a `file:` URI (RFC 8089),
//! made by the importer from a path and read back by a unit into one.
//!
//! Hosts write it in several forms, all taken: `file:///tmp/x`,
//! `file:/tmp/x`, `file://localhost/tmp/x`, with Windows drive letters
//! (`file:///C:/x`, `file:/C:/x`, the old `file:///C|/x`) and percent-encoded
//! bytes (`%20` a space, UTF-8 beyond ASCII). Other hosts than `localhost`
//! and other schemes are refused: a unit reads only local files. The
//! Windows reading is a function of its own ([`path_text`]) so that it is
//! tested on every platform.
use std::path::{Path, PathBuf};

/// The `file:` URI of the directory `path`, with a trailing `/` (FMI 2.0
/// asks for the folder; hosts append file names to it).
pub fn from_path(path: &Path) -> String {
    uri_text(&path.to_string_lossy(), cfg!(windows))
}

/// The local path a `file:` URI names, on this platform.
pub fn to_path(uri: &str) -> Result<PathBuf, String> {
    path_text(uri, cfg!(windows)).map(PathBuf::from)
}

/// [`from_path`] of the text of a path, read as a Windows path if
/// `windows` (`C:\x y` gives `file:///C:/x%20y/`).
pub fn uri_text(path: &str, windows: bool) -> String {
    let path = if windows {
        // A verbatim path (`\\?\C:\x`, as canonicalize gives) is a plain one here.
        let path = path.strip_prefix(r"\\?\").unwrap_or(path).replace('\\', "/");
        if has_drive(&path) {
            format!("/{path}")
        } else {
            path
        }
    } else {
        path.to_owned()
    };
    let mut uri = String::from("file://");
    for byte in path.bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b':' | b'-' | b'_' | b'.' | b'~' => {
                uri.push(byte as char)
            }
            _ => uri.push_str(&format!("%{byte:02X}")),
        }
    }
    if !uri.ends_with('/') {
        uri.push('/');
    }
    uri
}

/// [`to_path`] as text, read for Windows if `windows` (`\`-separated,
/// from the drive letter on).
pub fn path_text(uri: &str, windows: bool) -> Result<String, String> {
    let refused = |why: &str| format!("resource location {uri:?}: {why}");
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(refused("not a file: URI")),
    };
    let path = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let (host, path) = authority_and_path
                .split_at(authority_and_path.find('/').unwrap_or(authority_and_path.len()));
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(refused(&format!(
                    "names the host {host:?}; only local files are read"
                )));
            }
            path
        }
        None => rest,
    };
    let path = decode(path).map_err(refused)?;
    if path.is_empty() {
        return Err(refused("names no path"));
    }
    let path = if windows {
        let path = path.strip_prefix('/').filter(|p| has_drive(p)).unwrap_or(&path);
        // The old `C|` form of a drive letter.
        let path = match path.as_bytes() {
            [d, b'|', ..] if d.is_ascii_alphabetic() => format!("{}:{}", *d as char, &path[2..]),
            _ => path.to_owned(),
        };
        path.replace('/', "\\")
    } else {
        path
    };
    // The folder itself, not a name inside it (the root stays the root).
    let trimmed = path.trim_end_matches(['/', '\\']);
    let keep = if windows { trimmed.len() > 2 || !has_drive(trimmed) } else { true };
    Ok(if !trimmed.is_empty() && keep { trimmed.to_owned() } else { path })
}

/// Whether `path` starts with a drive letter (`C:` or `C|`, then the end or
/// a separator).
fn has_drive(path: &str) -> bool {
    matches!(path.as_bytes(), [d, b':' | b'|', rest @ ..]
        if d.is_ascii_alphabetic() && matches!(rest.first(), None | Some(b'/' | b'\\')))
}

/// Percent-decodes `text` into UTF-8.
fn decode(text: &str) -> Result<String, &'static str> {
    let mut bytes = Vec::with_capacity(text.len());
    let mut rest = text.as_bytes();
    while let Some((&byte, tail)) = rest.split_first() {
        if byte == b'%' {
            let hex = tail.get(..2).and_then(|h| std::str::from_utf8(h).ok());
            let value = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or("'%' is not followed by two hexadecimal digits")?;
            bytes.push(value);
            rest = &tail[2..];
        } else {
            bytes.push(byte);
            rest = tail;
        }
    }
    String::from_utf8(bytes).map_err(|_| "the decoded path is not UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unix_forms_give_the_same_path() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file:///tmp/fmu/resources/",
            "file:/tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources/",
            "FILE://LocalHost/tmp/fmu/resources",
            "file:///tmp/%66mu/resources",
        ] {
            assert_eq!(path_text(uri, false).as_deref(), Ok("/tmp/fmu/resources"), "{uri}");
        }
        assert_eq!(path_text("file:///", false).as_deref(), Ok("/"));
    }

    #[test]
    fn windows_drive_letters_in_every_form() {
        for uri in [
            "file:///C:/Users/a b/fmu/resources",
            "file:///C:/Users/a%20b/fmu/resources/",
            "file:/C:/Users/a%20b/fmu/resources",
            "file://localhost/C:/Users/a%20b/fmu/resources",
            "file:///C|/Users/a%20b/fmu/resources",
            "file:C:/Users/a%20b/fmu/resources",
        ] {
            assert_eq!(path_text(uri, true).as_deref(), Ok(r"C:\Users\a b\fmu\resources"), "{uri}");
        }
        assert_eq!(path_text("file:///D:/", true).as_deref(), Ok(r"D:\"));
        // On a Unix host the same URI is the absolute path it spells.
        assert_eq!(path_text("file:///C:/x", false).as_deref(), Ok("/C:/x"));
    }

    #[test]
    fn percent_encoding_is_decoded_as_utf8() {
        assert_eq!(
            path_text("file:///tmp/Gr%C3%BC%C3%9Fe%20%25%2F/x", false).as_deref(),
            Ok("/tmp/Grüße %//x")
        );
    }

    #[test]
    fn what_is_not_a_local_file_is_refused_with_the_reason() {
        let cases = [
            ("http://example.com/x", "not a file: URI"),
            ("file://server/share/x", "names the host \"server\""),
            ("file:///tmp/%2", "'%' is not followed by two hexadecimal digits"),
            ("file:///tmp/%zz", "'%' is not followed by two hexadecimal digits"),
            ("file:///tmp/%FF", "not UTF-8"),
            ("file://", "names no path"),
            ("", "not a file: URI"),
        ];
        for (uri, why) in cases {
            let e = path_text(uri, false).unwrap_err();
            assert!(e.contains(why) && e.contains(&format!("{uri:?}")), "{uri}: {e}");
        }
    }

    #[test]
    fn paths_make_uris_that_read_back() {
        assert_eq!(uri_text("/tmp/a b/res", false), "file:///tmp/a%20b/res/");
        assert_eq!(uri_text(r"C:\Users\a b\res", true), "file:///C:/Users/a%20b/res/");
        assert_eq!(uri_text(r"\\?\C:\Users\res\", true), "file:///C:/Users/res/");
        for (path, windows) in [
            ("/tmp/Grüße 100%/res", false),
            (r"C:\Program Files\agvsim\res", true),
            (r"D:\x#y?z\res", true),
        ] {
            assert_eq!(path_text(&uri_text(path, windows), windows).as_deref(), Ok(path));
        }
    }
}
