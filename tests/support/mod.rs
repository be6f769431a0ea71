//! Helpers shared by the end-to-end tests.
#![allow(missing_docs, unreachable_pub)]

pub mod webdriver;
