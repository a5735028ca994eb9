//! Variable names that SymPy cannot read back from the SymPy syntax: Python's keywords and
//! SymPy's one-letter built-ins.

/// Python's keywords: `sympy.sympify` cannot read a string that uses one as a name.
const PYTHON_KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// SymPy's one-letter built-ins, which `sympify` reads as objects, not symbols.
const SYMPY_BUILTINS: [&str; 6] = ["E", "I", "S", "N", "O", "Q"];

/// The first of `names` that SymPy strings could not carry back, with why; `None` when every
/// name reads back as a symbol.
///
/// ```
/// let names = ["x".to_string(), "lambda".to_string()];
/// assert_eq!(
///     hopf_poly::sympy_unreadable_name(&names),
///     Some(("lambda".to_string(), "it is a Python keyword"))
/// );
/// assert_eq!(hopf_poly::sympy_unreadable_name(&names[..1]), None);
/// ```
pub fn sympy_unreadable_name(names: &[String]) -> Option<(String, &'static str)> {
    names.iter().find_map(|n| {
        let why = if PYTHON_KEYWORDS.contains(&n.as_str()) {
            "it is a Python keyword"
        } else if SYMPY_BUILTINS.contains(&n.as_str()) {
            "it is a SymPy built-in (E, I, S, N, O, Q)"
        } else {
            return None;
        };
        Some((n.clone(), why))
    })
}
