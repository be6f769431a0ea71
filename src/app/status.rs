//! The status line under the top bar.

use super::refusal::Refusal;

/// The line under the top bar: nothing, a notice, or why the last change was refused.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Status {
    /// Nothing to say.
    Clear,
    /// An export done, a link copied, a URL value ignored.
    Info(String),
    /// The last change was refused.
    Refused(Refusal),
}

impl Status {
    pub(super) fn message(&self) -> Option<String> {
        match self {
            Status::Clear => None,
            Status::Info(message) => Some(message.clone()),
            Status::Refused(refusal) => Some(refusal.shown()),
        }
    }

    pub(super) fn refusal(&self) -> Option<&Refusal> {
        match self {
            Status::Refused(refusal) => Some(refusal),
            _ => None,
        }
    }
}
