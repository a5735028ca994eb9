//! Integration tests of `hopf-panel`, one binary: the atmosphere, configurations and the flutter solvers.

mod atmosphere;
mod buckled;
mod codim2;
mod compiled_formulas;
mod config;
mod flutter;
mod lco;
mod model;
mod point;
mod regions;
mod window_end;
