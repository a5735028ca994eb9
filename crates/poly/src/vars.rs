//! `VarMap`: the shared, ordered list of variable names a polynomial is written over.

use std::sync::Arc;

/// An ordered list of variable names, shared by every polynomial made from one another.
///
/// Variable `0` is the most significant in the term order (lexicographic). **Invariant:** the
/// names are distinct. Cloning shares the list; equality compares the names in order.
#[derive(Clone, Debug)]
pub struct VarMap(Arc<[String]>);

impl VarMap {
    /// A map over the given names, in that order. Names must be distinct (checked in debug
    /// builds).
    pub fn new<S: AsRef<str>>(names: &[S]) -> VarMap {
        let names: Vec<String> = names.iter().map(|n| n.as_ref().to_string()).collect();
        debug_assert!(
            {
                let mut seen = std::collections::HashSet::new();
                names.iter().all(|n| seen.insert(n))
            },
            "variable names must be distinct"
        );
        VarMap(names.into())
    }

    /// The map with no variables (for constants).
    pub fn empty() -> VarMap {
        VarMap(Arc::from(Vec::<String>::new()))
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The names in order.
    pub fn names(&self) -> &[String] {
        &self.0
    }

    /// Position of `name`, if present.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.0.iter().position(|n| n == name)
    }

    /// True when both maps list the same names in the same order.
    pub fn same_as(&self, other: &VarMap) -> bool {
        Arc::ptr_eq(&self.0, &other.0) || self.0 == other.0
    }

    /// The union: `self`'s names first, then `other`'s new names in their order.
    pub fn union(&self, other: &VarMap) -> VarMap {
        if self.same_as(other) {
            return self.clone();
        }
        let mut names: Vec<String> = self.0.to_vec();
        for n in other.0.iter() {
            if !names.contains(n) {
                names.push(n.clone());
            }
        }
        if names.len() == self.len() {
            return self.clone();
        }
        VarMap(names.into())
    }

    /// This map with `name` appended if it is not already present.
    pub fn with_var(&self, name: &str) -> VarMap {
        self.union(&VarMap::new(&[name]))
    }

    /// For each of `self`'s variables, its position in `target` (None if absent).
    pub fn positions_in(&self, target: &VarMap) -> Vec<Option<usize>> {
        self.0.iter().map(|n| target.index_of(n)).collect()
    }
}

impl PartialEq for VarMap {
    fn eq(&self, other: &VarMap) -> bool {
        self.same_as(other)
    }
}

impl Eq for VarMap {}
