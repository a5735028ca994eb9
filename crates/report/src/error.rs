//! The error type of `hopf-report`: an output that cannot be drawn.

use hopf_poly::ErrorKind;

/// What can go wrong while rendering.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The plotting backend failed.
    #[error("plotting failed: {message}")]
    Plot {
        /// The backend's reason.
        message: String,
    },
    /// A line plot has no point to show.
    #[error("nothing to plot: no series has a point")]
    NothingToPlot,
    /// The panel's curves drawn on a chart could not be computed.
    #[error(transparent)]
    Panel(#[from] hopf_panel::Error),
}

impl Error {
    /// The kind of the error: a plot that cannot be drawn is no result for valid input; the
    /// panel's errors keep their kind.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Plot { .. } | Error::NothingToPlot => ErrorKind::NoResult,
            Error::Panel(e) => e.kind(),
        }
    }
}

/// A result whose error is [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plot_that_cannot_be_drawn_is_no_result() {
        assert_eq!(Error::NothingToPlot.kind(), ErrorKind::NoResult);
        let e = Error::Plot {
            message: "no room".into(),
        };
        assert_eq!(e.kind(), ErrorKind::NoResult);
        assert_eq!(e.to_string(), "plotting failed: no room");
    }
}
