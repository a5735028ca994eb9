//! `hopf-eval`: compiled evaluators (to come).
