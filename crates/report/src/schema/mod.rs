//! The JSON outputs of `hopf`, one typed struct per document: these structs are the
//! documented schema (keys, their order, and which are `null` or absent).

pub mod hurwitz;
pub mod model;
pub mod panel;
pub mod paper;

/// `doc` as pretty-printed JSON ended by a line break.
pub fn to_json_text(doc: &impl serde::Serialize) -> String {
    let mut text = serde_json::to_string_pretty(doc).expect("the schema structs serialise");
    text.push('\n');
    text
}
