//! What generated code may safely print: header text with every control and bidirectional
//! formatting character shown as `<U+XXXX>` (so no name can end a comment), and argument names
//! renamed by one rule where they would clash with the target language.
//!
//! **The rule:** an input name that is a keyword or reserved name of the target language, a
//! name the generated code itself uses (the temporaries `t0, t1, ..`; `math` and `_sqrt` in
//! Python; `sqrt` in C and Julia; the macros of `math.h`), or a name already ending in `_`
//! (`_` itself among them) gets one `_` appended. The rule is injective: a renamed name ends
//! in `_`, and every name ending in `_` is renamed, so two names never meet.

use super::codegen::Language;

/// Rust's strict, reserved and weak keywords that cannot name a function argument.
pub const RUST_RESERVED: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub",
    "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "abstract", "become", "box", "do", "final", "gen", "macro",
    "override", "priv", "try", "typeof", "unsized", "virtual", "yield", "union", "std",
];

/// C99 to C23 keywords, and the object-like macros of `math.h` (with every name starting
/// `M_`, `FP_`, `HUGE_VAL`, `MATH_ERR`, `__` or `_` and a capital).
pub const C_RESERVED: &[&str] = &[
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "bool",
    "true",
    "false",
    "nullptr",
    "alignas",
    "alignof",
    "static_assert",
    "thread_local",
    "typeof",
    "typeof_unqual",
    "constexpr",
    "INFINITY",
    "NAN",
    "math_errhandling",
    "sqrt",
    "errno",
    "asm",
    "fortran",
];

/// Prefixes of names `math.h` or the C implementation may define as macros.
const C_RESERVED_PREFIXES: &[&str] = &["M_", "FP_", "HUGE_VAL", "MATH_ERR", "__"];

/// Python 3's keywords and soft keywords, and the names the generated module uses.
pub const PYTHON_RESERVED: &[&str] = &[
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield", "match", "case", "type", "math", "_sqrt",
];

/// Julia's keywords, infix words, and the names the generated code uses.
pub const JULIA_RESERVED: &[&str] = &[
    "baremodule",
    "begin",
    "break",
    "catch",
    "const",
    "continue",
    "do",
    "else",
    "elseif",
    "end",
    "export",
    "false",
    "finally",
    "for",
    "function",
    "global",
    "if",
    "import",
    "let",
    "local",
    "macro",
    "module",
    "quote",
    "return",
    "struct",
    "true",
    "try",
    "using",
    "while",
    "where",
    "in",
    "isa",
    "outer",
    "public",
    "abstract",
    "mutable",
    "primitive",
    "type",
    "pi",
    "sqrt",
    "Inf",
    "NaN",
];

/// Whether `name` is a temporary's name `t<digits>` of the generated code.
fn is_temporary(name: &str) -> bool {
    name.strip_prefix('t')
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

/// Whether `name` would clash with `language` or with the generated code (see the module's rule).
fn clashes(name: &str, language: Language) -> bool {
    let listed = match language {
        Language::Rust => RUST_RESERVED,
        Language::C => C_RESERVED,
        Language::Python => PYTHON_RESERVED,
        Language::Julia => JULIA_RESERVED,
        Language::Latex => return false,
    };
    let c_prefix = language == Language::C
        && (C_RESERVED_PREFIXES.iter().any(|p| name.starts_with(p))
            || (name.starts_with('_') && name[1..].starts_with(|c: char| c.is_ascii_uppercase())));
    listed.contains(&name) || c_prefix || is_temporary(name) || name.ends_with('_')
}

/// The argument name generated code in `language` uses for input `name` (the module's rule).
///
/// ```
/// use hopf_eval::compile::codegen::{argument_name, Language};
/// assert_eq!(argument_name("fn", Language::Rust), "fn_");
/// assert_eq!(argument_name("t0", Language::Python), "t0_");
/// assert_eq!(argument_name("x_", Language::C), "x__");
/// assert_eq!(argument_name("b", Language::Julia), "b");
/// ```
pub fn argument_name(name: &str, language: Language) -> String {
    if clashes(name, language) {
        format!("{name}_")
    } else {
        name.to_string()
    }
}

/// Whether `c` could end, reorder or hide part of a comment line: a control character (line
/// breaks, NUL, ..), a bidirectional formatting character (U+202E and its kin) or a line or
/// paragraph separator.
fn unsafe_in_comment(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{061C}' | '\u{200B}'..='\u{200F}' | '\u{2028}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{FEFF}')
}

/// `line` safe inside a one-line comment of `language`: each character that could end, reorder
/// or hide part of the comment shown as `<U+XXXX>`; in Python, `coding:` and `coding=` spaced
/// out (on the first two lines they would declare the file's encoding).
pub fn comment_text(line: &str, language: Language) -> String {
    let mut out = String::with_capacity(line.len());
    for c in line.chars() {
        if unsafe_in_comment(c) {
            out += &format!("<U+{:04X}>", u32::from(c));
        } else {
            out.push(c);
        }
    }
    if language == Language::Python {
        out = out
            .replace("coding:", "coding :")
            .replace("coding=", "coding =");
    }
    // A backslash ending a C comment line would continue it onto the next line.
    if language == Language::C && out.ends_with('\\') {
        out += "<end>";
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_is_injective_over_clashing_names() {
        for language in [
            Language::Rust,
            Language::C,
            Language::Python,
            Language::Julia,
        ] {
            let names = [
                "fn", "fn_", "fn__", "t0", "t0_", "x", "x_", "_", "__", "M_PI", "math",
            ];
            let mut renamed: Vec<String> =
                names.iter().map(|n| argument_name(n, language)).collect();
            renamed.sort();
            renamed.dedup();
            assert_eq!(renamed.len(), names.len(), "{language:?}");
        }
    }

    #[test]
    fn no_line_break_survives_in_a_comment() {
        let text = comment_text("a\rimport os\u{202E}\0b\u{2028}", Language::Python);
        assert_eq!(text, "a<U+000D>import os<U+202E><U+0000>b<U+2028>");
        assert_eq!(
            comment_text("-*- coding: utf-7 -*-", Language::Python),
            "-*- coding : utf-7 -*-"
        );
        assert_eq!(comment_text("ends \\", Language::C), "ends \\<end>");
    }
}
