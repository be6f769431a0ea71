//! Helpers shared by the end-to-end tests.
#![allow(dead_code, missing_docs, unreachable_pub)]

pub mod browser;
pub mod marionette;
pub mod webdriver;
