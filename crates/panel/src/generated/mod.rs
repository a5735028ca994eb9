//! Code written by `hopf codegen` and checked in, so that it is compiled natively (kept fresh by
//! the test `the_checked_in_generated_file_is_fresh`).

#[rustfmt::skip]
pub mod panel_2mode;
