//! Variable names that SymPy cannot read back from the strings `Poly::to_sympy` writes:
//! Python's keywords (`sympify` refuses them), SymPy's one-letter built-ins (read as objects,
//! not symbols) and the names of SymPy's namespace that its parser itself calls (one list,
//! `sympy_unreadable.txt`, produced from SymPy's namespace as its header says). Front ends that
//! print SymPy strings refuse such names up front.

/// Python's keywords: `sympy.sympify` cannot read a string that uses one as a name.
const PYTHON_KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// SymPy's one-letter built-ins, which `sympify` reads as objects, not symbols.
const SYMPY_BUILTINS: [&str; 6] = ["E", "I", "S", "N", "O", "Q"];

/// The names of SymPy's namespace that a SymPy string cannot carry back (see the file's header
/// for how the list was produced): one a line, `#` comments.
const SYMPY_NAMESPACE_UNREADABLE: &str = include_str!("sympy_unreadable.txt");

/// Whether `name` is on the list [`SYMPY_NAMESPACE_UNREADABLE`].
fn in_sympy_namespace_list(name: &str) -> bool {
    SYMPY_NAMESPACE_UNREADABLE
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .any(|l| l == name)
}

/// A name SymPy cannot read back, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnreadableName<'a> {
    /// The name.
    pub name: &'a str,
    /// Why: `it is a Python keyword`, `it is a SymPy built-in (E, I, S, N, O, Q)` or `it is a
    /// name SymPy's parser calls (such as Integer)`.
    pub why: &'static str,
}

/// The first of `names` that SymPy cannot read back, if any.
///
/// ```
/// use hopf_derive::sympy_unreadable_name;
/// let names = ["x".to_string(), "lambda".to_string(), "I".to_string()];
/// let bad = sympy_unreadable_name(&names).unwrap();
/// assert_eq!((bad.name, bad.why), ("lambda", "it is a Python keyword"));
/// assert!(sympy_unreadable_name(&["x".to_string()]).is_none());
/// assert!(sympy_unreadable_name(&["Integer".to_string()]).is_some());
/// ```
pub fn sympy_unreadable_name(names: &[String]) -> Option<UnreadableName<'_>> {
    names.iter().find_map(|n| {
        let why = if PYTHON_KEYWORDS.contains(&n.as_str()) {
            "it is a Python keyword"
        } else if SYMPY_BUILTINS.contains(&n.as_str()) {
            "it is a SymPy built-in (E, I, S, N, O, Q)"
        } else if in_sympy_namespace_list(n) {
            "it is a name SymPy's parser calls (such as Integer)"
        } else {
            return None;
        };
        Some(UnreadableName { name: n, why })
    })
}
