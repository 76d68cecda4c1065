//! Integration tests of the `gru` module, through its public API only.
mod adam;
mod gradient;
mod learning;
mod online;
