//! `hopf-derive`: the panel model, characteristic polynomial and Hurwitz minors.
