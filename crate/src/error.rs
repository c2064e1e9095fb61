//! Errors meant for people: bad input names its field by its JSON path
//! (`bias[1]`, `misalignment.xz`) or the place in the text, and what is
//! allowed; a cancelled computation and a chart that cannot be drawn say so
//! as what they are.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The text is not JSON (or ends early): where, and what was found.
    Syntax {
        line: usize,
        column: usize,
        message: String,
    },
    /// A field has the wrong type, is unknown, missing or out of range.
    Field { path: String, message: String },
    /// The caller asked a long computation to stop, and it did.
    Cancelled,
    /// A chart could not be drawn on its backend (a canvas or SVG failure,
    /// not bad input): what the backend said.
    Draw(String),
}

impl Error {
    pub(crate) fn field(path: &str, message: String) -> Error {
        Error::Field {
            path: path.to_string(),
            message,
        }
    }

    pub(crate) fn from_json(err: serde_path_to_error::Error<serde_json::Error>) -> Error {
        use serde_json::error::Category;
        let inner = err.inner();
        match inner.classify() {
            Category::Syntax | Category::Eof | Category::Io => {
                let (line, column) = (inner.line(), inner.column());
                Error::Syntax {
                    line,
                    column,
                    message: format!("malformed JSON: {}", without_place(&inner.to_string())),
                }
            }
            Category::Data => {
                let path = err.path().to_string();
                Error::Field {
                    path: if path == "." { "(root)".into() } else { path },
                    message: plain(without_place(&inner.to_string())),
                }
            }
        }
    }
}

/// Parses JSON text into T, with the text's line and column for syntax
/// errors and the field's path for the rest.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, Error> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(Error::from_json)
}

/// Deserialises a JSON value into T; paths in errors start with `prefix`.
pub(crate) fn from_value<T: serde::de::DeserializeOwned>(
    value: serde_json::Value,
    prefix: &str,
) -> Result<T, Error> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let inner = e.path().to_string();
        let path = match (prefix.is_empty(), inner == ".") {
            (true, true) => "(root)".to_string(),
            (true, false) => inner,
            (false, true) => prefix.to_string(),
            (false, false) if inner.starts_with('[') => format!("{prefix}{inner}"),
            (false, false) => format!("{prefix}.{inner}"),
        };
        Error::Field {
            path,
            message: plain(&e.into_inner().to_string()),
        }
    })
}

/// serde_json's message without the " at line L column C" it appends: a
/// syntax error says its place once, up front; a field error by its path.
fn without_place(text: &str) -> &str {
    match text.rfind(" at line ") {
        Some(i) => &text[..i],
        None => text,
    }
}

/// What a value the parser met is, in words ("text \"abc\"", "empty").
fn found(what: &str) -> String {
    let quoted = |prefix: &str| what.strip_prefix(prefix).map(str::to_string);
    if let Some(text) = quoted("string ") {
        return format!("the text {text}");
    }
    for (name, words) in [
        ("floating point ", "the number "),
        ("integer ", "the number "),
        ("boolean ", ""),
    ] {
        if let Some(v) = what.strip_prefix(name) {
            return format!("{words}{}", v.trim_matches('`'));
        }
    }
    match what {
        "null" | "unit value" => "empty".into(),
        "map" => "an object".into(),
        "sequence" => "a list".into(),
        other => other.into(),
    }
}

/// What the parser expected, in words.
fn wanted(what: &str) -> String {
    let what = what.trim();
    if let Some(n) = what.strip_prefix("an array of length ") {
        return format!("a list of {n} numbers");
    }
    match what {
        "f64" | "f32" => "a number".into(),
        "usize" | "u64" | "u32" | "u16" | "u8" => "a whole number ≥ 0".into(),
        "i64" | "i32" => "a whole number".into(),
        "a boolean" => "true or false".into(),
        "a string" | "a borrowed string" => "text".into(),
        "a sequence" => "a list".into(),
        w if w.starts_with("struct ") || w == "a map" => "an object".into(),
        w if w.starts_with("enum ") => "one of the names listed".into(),
        w => w.into(),
    }
}

/// serde's messages in plain words: "invalid type: string \"abc\",
/// expected f64" → "not a number (the text \"abc\")". What it does not
/// recognise passes as it is.
pub(crate) fn plain(message: &str) -> String {
    let names = |list: &str| list.replace('`', "");
    if let Some(rest) = message.strip_prefix("invalid type: ") {
        if let Some((what, expected)) = rest.rsplit_once(", expected ") {
            let (what, expected) = (found(what), wanted(expected));
            return match expected.as_str() {
                "a number" => format!("not a number ({what})"),
                _ => format!("must be {expected}, not {what}"),
            };
        }
    }
    if let Some(rest) = message.strip_prefix("invalid value: ") {
        if let Some((what, expected)) = rest.rsplit_once(", expected ") {
            return format!("must be {}, not {}", wanted(expected), found(what));
        }
    }
    if let Some(rest) = message.strip_prefix("invalid length ") {
        if let Some((n, expected)) = rest.split_once(", expected ") {
            return format!("has {n} values; must be {}", wanted(expected));
        }
    }
    if let Some(rest) = message.strip_prefix("missing field ") {
        return format!("{} is missing; it is required", names(rest));
    }
    if let Some(rest) = message.strip_prefix("unknown field ") {
        // The path already ends with the field's name: it is not repeated.
        return match rest.split_once(", expected one of ") {
            Some((_, list)) => format!("not a known field here; known: {}", names(list)),
            None if rest.contains(", there are no fields") => {
                "not a known field here; this object takes none".to_string()
            }
            None => "not a known field here".to_string(),
        };
    }
    if let Some(rest) = message.strip_prefix("unknown variant ") {
        return match rest.split_once(", expected one of ") {
            Some((v, list)) => format!("{} is not one of: {}", names(v), names(list)),
            None => match rest.split_once(", expected ") {
                Some((v, few)) => format!(
                    "{} is not one of: {}",
                    names(v),
                    names(few).replace(" or ", ", ")
                ),
                None => format!("{} is not allowed", names(rest)),
            },
        };
    }
    message.to_string()
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Syntax {
                line,
                column,
                message,
            } => {
                write!(f, "line {line}, column {column}: {message}")
            }
            Error::Field { path, message } => write!(f, "{path}: {message}"),
            Error::Cancelled => write!(f, "cancelled"),
            Error::Draw(message) => write!(f, "cannot draw the chart: {message}"),
        }
    }
}

impl std::error::Error for Error {}

#[cfg(test)]
mod tests {
    use super::plain;

    #[test]
    fn serde_messages_read_as_plain_words() {
        for (raw, want) in [
            (
                "invalid type: string \"abc\", expected f64",
                "not a number (the text \"abc\")",
            ),
            ("invalid type: null, expected f64", "not a number (empty)"),
            (
                "invalid type: boolean `true`, expected f64",
                "not a number (true)",
            ),
            (
                "invalid type: floating point `1.5`, expected usize",
                "must be a whole number ≥ 0, not the number 1.5",
            ),
            (
                "invalid value: integer `-1`, expected usize",
                "must be a whole number ≥ 0, not the number -1",
            ),
            (
                "invalid type: floating point `1`, expected an array of length 3",
                "must be a list of 3 numbers, not the number 1",
            ),
            (
                "invalid length 2, expected an array of length 3",
                "has 2 values; must be a list of 3 numbers",
            ),
            (
                "invalid type: string \"x\", expected struct RawScenario",
                "must be an object, not the text \"x\"",
            ),
            (
                "missing field `duration`",
                "duration is missing; it is required",
            ),
            (
                "unknown field `speed`, expected one of `position`, `velocity`",
                "not a known field here; known: position, velocity",
            ),
            (
                "unknown variant `spin`, expected one of `fixed`, `continuous`",
                "spin is not one of: fixed, continuous",
            ),
            (
                "unknown variant `exact`, expected `complete` or `paper17`",
                "exact is not one of: complete, paper17",
            ),
            (
                "3 is out of range; allowed: ≤ 2",
                "3 is out of range; allowed: ≤ 2",
            ),
        ] {
            assert_eq!(plain(raw), want, "{raw}");
        }
    }
}
