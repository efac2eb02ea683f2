//! Campaigns (`orchestrate reproduce`): the paper's experiments x sensors x repetitions at a
//! scale, run as one resumable whole over the experiments crate, and the `REPORT.md` that puts
//! every figure next to the paper's.
//!
//! - [`spec`] — the campaign's TOML ([`spec::CampaignSpec`]), its runs and its directory;
//! - [`runner`] — the steps: training runs, held-out tests, learning curves, transfer, the
//!   figures' episodes ([`runner::CampaignRunner`]);
//! - [`report`] — `REPORT.md` and its charts, from the campaign directory alone.

#![warn(missing_docs)]

pub mod report;
pub mod runner;
pub mod spec;

pub use runner::CampaignRunner;
pub use spec::{CampaignDir, CampaignSpec, CampaignStatus};
