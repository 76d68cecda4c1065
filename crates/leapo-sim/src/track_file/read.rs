//! Reading `frame ped_id x y` files.

use std::path::Path;

use super::TrackFileError;

/// One observation: a line of the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// 1-based line number in the file.
    pub line: usize,
    /// Frame number.
    pub frame: f64,
    /// Pedestrian (agent) id.
    pub id: f64,
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
}

/// Reads the file at `path`; see [`parse_rows`] for the format.
///
/// # Errors
/// [`TrackFileError::Io`] if it cannot be read, else as [`parse_rows`].
pub fn read_rows(path: &Path) -> Result<Vec<Row>, TrackFileError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| TrackFileError::Io {
        path: name.clone(),
        reason: e.to_string(),
    })?;
    parse_rows(&name, &text)
}

/// Parses `text` (the contents of file `path`): one observation a line, four numbers
/// `frame ped_id x y` separated by TABs or any whitespace, in plain or scientific notation
/// (`8.4568443e+00`). Blank lines (whitespace only) are skipped; every other line must hold
/// exactly four finite numbers.
///
/// # Errors
/// [`TrackFileError::Malformed`] naming `path` and the line: too few or too many columns, a field
/// that is not a number, or a number that is not finite.
pub fn parse_rows(path: &str, text: &str) -> Result<Vec<Row>, TrackFileError> {
    let mut rows = Vec::new();
    for (index, content) in text.lines().enumerate() {
        let line = index + 1;
        let fields: Vec<&str> = content.split_whitespace().collect();
        if fields.is_empty() {
            continue;
        }
        let malformed = |reason: String| TrackFileError::Malformed {
            path: path.to_string(),
            line,
            reason,
        };
        if fields.len() != 4 {
            return Err(malformed(format!(
                "expected 4 columns `frame ped_id x y`, found {}",
                fields.len()
            )));
        }
        let mut values = [0.0; 4];
        for (k, (field, name)) in fields.iter().zip(["frame", "ped_id", "x", "y"]).enumerate() {
            let v: f64 = field.parse().map_err(|_| {
                malformed(format!(
                    "column {} ({name}) is not a number: `{field}`",
                    k + 1
                ))
            })?;
            if !v.is_finite() {
                return Err(malformed(format!(
                    "column {} ({name}) is not finite: `{field}`",
                    k + 1
                )));
            }
            values[k] = v;
        }
        let [frame, id, x, y] = values;
        rows.push(Row {
            line,
            frame,
            // -0 and 0 are one id.
            id: id + 0.0,
            x,
            y,
        });
    }
    Ok(rows)
}
