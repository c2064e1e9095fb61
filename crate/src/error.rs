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
                let text = inner.to_string();
                // serde_json appends " at line L column C"; we say it once, up front.
                let message = match text.rfind(" at line ") {
                    Some(i) => text[..i].to_string(),
                    None => text,
                };
                Error::Syntax {
                    line,
                    column,
                    message: format!("malformed JSON: {message}"),
                }
            }
            Category::Data => {
                let path = err.path().to_string();
                Error::Field {
                    path: if path == "." { "(root)".into() } else { path },
                    message: inner.to_string(),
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
            message: e.into_inner().to_string(),
        }
    })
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
