//! Errors of the pictures.

/// Why a picture could not be drawn or written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PlotError {
    /// The file or its folder could not be created or written.
    #[error("cannot write the picture {path}: {reason}")]
    Io {
        /// The picture's path.
        path: String,
        /// The I/O error.
        reason: String,
    },
    /// The drawing backend failed.
    #[error("drawing {what} failed: {reason}")]
    Draw {
        /// Which picture.
        what: &'static str,
        /// The backend's error.
        reason: String,
    },
}

/// Writes `svg` to `path`, creating its folder.
pub(crate) fn write_svg(path: &std::path::Path, svg: &str) -> Result<(), PlotError> {
    let io = |e: std::io::Error| PlotError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(path, svg).map_err(io)
}

/// A drawing error of `what` as a [`PlotError`].
pub(crate) fn draw_err<E: std::fmt::Debug>(what: &'static str) -> impl Fn(E) -> PlotError {
    move |e| PlotError::Draw {
        what,
        reason: format!("{e:?}"),
    }
}
