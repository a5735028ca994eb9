//! The documented JSON schemas of the commands' outputs: one `#[derive(Serialize)]` struct per
//! document, field by field.

pub mod model;
