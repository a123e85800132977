//! Lexer: model text in, tokens with byte spans out.
//!
//! It never fails. A character that starts no token, or a malformed number, becomes an
//! [`TokenKind::Illegal`] token, and the parser reports what it expected there, exactly as the original
//! interpreter does (LANGUAGE.md §12). Names are compared case-insensitively; the token keeps its span and
//! the parser lower-cases the text when it needs the name.
//!
//! Deliberate deviations from the original (LANGUAGE.md §0): `\r` is whitespace; `007`, `1e05` and
//! `2.5e-07` are accepted; literals are read correctly rounded; comments and names may be longer than 256
//! characters; a NUL byte is an illegal character rather than the end of the text.

use crate::diag::Diagnostic;
use crate::span::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TokenKind {
    Ident,
    Number,
    Str,
    // Reserved words (LANGUAGE.md §2). `x`, `a` and `s` stay identifiers: the parser knows their roles.
    KwArray,
    KwIf,
    KwThen,
    KwElse,
    KwEndif,
    KwWhile,
    KwLoop,
    KwEndloop,
    KwAnd,
    KwOr,
    KwNot,
    KwXor,
    LParen,
    RParen,
    LBracket,
    RBracket,
    LBrace,
    RBrace,
    Comma,
    Semi,
    Assign,
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    Pipe,
    Amp,
    Backslash,
    Tilde,
    At,
    Lt,
    Gt,
    Le,
    Ge,
    Ne,
    Illegal,
    Eof,
}

impl TokenKind {
    /// How the token reads in a message.
    pub fn describe(self) -> &'static str {
        use TokenKind::*;
        match self {
            Ident => "a name",
            Number => "a number",
            Str => "a string",
            KwArray => "`array`",
            KwIf => "`if`",
            KwThen => "`then`",
            KwElse => "`else`",
            KwEndif => "`endif`",
            KwWhile => "`while`",
            KwLoop => "`loop`",
            KwEndloop => "`endloop`",
            KwAnd => "`and`",
            KwOr => "`or`",
            KwNot => "`not`",
            KwXor => "`xor`",
            LParen => "`(`",
            RParen => "`)`",
            LBracket => "`[`",
            RBracket => "`]`",
            LBrace => "`{`",
            RBrace => "`}`",
            Comma => "`,`",
            Semi => "`;`",
            Assign => "`=`",
            Plus => "`+`",
            Minus => "`-`",
            Star => "`*`",
            Slash => "`/`",
            Caret => "`^`",
            Pipe => "`|`",
            Amp => "`&`",
            Backslash => "`\\`",
            Tilde => "`~`",
            At => "`@`",
            Lt => "`<`",
            Gt => "`>`",
            Le => "`<=`",
            Ge => "`>=`",
            Ne => "`/=`",
            Illegal => "an illegal character",
            Eof => "the end of the file",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
    /// The value of a [`TokenKind::Number`]; 0 for every other kind.
    pub value: f64,
}

/// The lexed text: tokens (always ending with one `Eof`) and the lexer's warnings.
#[derive(Clone, Debug)]
pub struct Lexed {
    pub tokens: Vec<Token>,
    pub diagnostics: Vec<Diagnostic>,
}

fn keyword(lower: &str) -> Option<TokenKind> {
    use TokenKind::*;
    Some(match lower {
        "array" => KwArray,
        "if" => KwIf,
        "then" => KwThen,
        "else" => KwElse,
        "endif" => KwEndif,
        "while" => KwWhile,
        "loop" => KwLoop,
        "endloop" => KwEndloop,
        "and" => KwAnd,
        "or" => KwOr,
        "not" => KwNot,
        "xor" => KwXor,
        _ => return None,
    })
}

pub fn lex(text: &str) -> Lexed {
    let bytes = text.as_bytes();
    let mut tokens = Vec::new();
    let mut diagnostics = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let start = i;
        let b = bytes[i];
        let kind = match b {
            b' ' | b'\t' | b'\n' | b'\r' => {
                i += 1;
                continue;
            }
            b'-' if bytes.get(i + 1) == Some(&b'-') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'a'..=b'z' | b'A'..=b'Z' => {
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                keyword(&text[start..i].to_ascii_lowercase()).unwrap_or(TokenKind::Ident)
            }
            b'0'..=b'9' | b'.' => {
                let (kind, end, value) = number(text, start, &mut diagnostics);
                i = end;
                tokens.push(Token {
                    kind,
                    span: Span::new(start, end),
                    value,
                });
                continue;
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
                if bytes.get(i) == Some(&b'"') {
                    i += 1;
                    TokenKind::Str
                } else {
                    TokenKind::Illegal
                }
            }
            _ => {
                i += 1;
                match b {
                    b'(' => TokenKind::LParen,
                    b')' => TokenKind::RParen,
                    b'[' => TokenKind::LBracket,
                    b']' => TokenKind::RBracket,
                    b'{' => TokenKind::LBrace,
                    b'}' => TokenKind::RBrace,
                    b',' => TokenKind::Comma,
                    b';' => TokenKind::Semi,
                    b'=' => TokenKind::Assign,
                    b'+' => TokenKind::Plus,
                    b'-' => TokenKind::Minus,
                    b'*' => TokenKind::Star,
                    b'^' => TokenKind::Caret,
                    b'|' => TokenKind::Pipe,
                    b'&' => TokenKind::Amp,
                    b'\\' => TokenKind::Backslash,
                    b'~' => TokenKind::Tilde,
                    b'@' => TokenKind::At,
                    b'/' if bytes.get(i) == Some(&b'=') => {
                        i += 1;
                        TokenKind::Ne
                    }
                    b'/' => TokenKind::Slash,
                    b'<' if bytes.get(i) == Some(&b'=') => {
                        i += 1;
                        TokenKind::Le
                    }
                    b'<' => TokenKind::Lt,
                    b'>' if bytes.get(i) == Some(&b'=') => {
                        i += 1;
                        TokenKind::Ge
                    }
                    b'>' => TokenKind::Gt,
                    _ => {
                        // One illegal token per character, never splitting a UTF-8 sequence.
                        while i < bytes.len() && !text.is_char_boundary(i) {
                            i += 1;
                        }
                        TokenKind::Illegal
                    }
                }
            }
        };
        tokens.push(Token {
            kind,
            span: Span::new(start, i),
            value: 0.0,
        });
    }
    tokens.push(Token {
        kind: TokenKind::Eof,
        span: Span::new(bytes.len(), bytes.len()),
        value: 0.0,
    });
    Lexed {
        tokens,
        diagnostics,
    }
}

/// Scans `digits [. [digits]] [(e|E) [+|-] digits]` or `. digits [...]` starting at `start`.
fn number(text: &str, start: usize, diags: &mut Vec<Diagnostic>) -> (TokenKind, usize, f64) {
    let bytes = text.as_bytes();
    let digits = |mut i: usize| {
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        i
    };
    let int_end = digits(start);
    let mut i = int_end;
    let mut frac = 0;
    if bytes.get(i) == Some(&b'.') {
        let f = digits(i + 1);
        frac = f - (i + 1);
        i = f;
    }
    if int_end == start && frac == 0 {
        // A lone `.`: it starts no token.
        return (TokenKind::Illegal, start + 1, 0.0);
    }
    let mantissa_end = i;
    if matches!(bytes.get(i), Some(b'e' | b'E')) {
        let mut j = i + 1;
        if matches!(bytes.get(j), Some(b'+' | b'-')) {
            j += 1;
        }
        let e = digits(j);
        if e == j {
            // `1.5e` or `2e+`: malformed, as in the original. The illegal token runs to where a number could not
            // continue, so the parser's message points at its first character.
            return (TokenKind::Illegal, j, 0.0);
        }
        i = e;
    }
    // Rust's parser wants a digit on each side of the point; the HyperFun forms `5.` and `.5` don't have one.
    let mut canon = String::with_capacity(i - start + 2);
    if int_end == start {
        canon.push('0');
    }
    canon.push_str(&text[start..mantissa_end]);
    if frac == 0 && mantissa_end > int_end {
        canon.push('0');
    }
    canon.push_str(&text[mantissa_end..i]);
    let value: f64 = canon.parse().unwrap_or(f64::NAN);
    let original = original_value(&text[start..i]);
    // The digit-by-digit reading of the original differs from correct rounding in the last bits all the time;
    // only a difference a model could notice is worth a warning (in practice, the exponent-sign bug).
    let rel = ((original - value) / value.abs().max(f64::MIN_POSITIVE)).abs();
    if value.is_finite() && (rel > 1e-9 || original.is_finite() != value.is_finite()) {
        diags.push(
            Diagnostic::warning(
                Span::new(start, i),
                format!(
                    "the original HyperFun interpreter reads `{}` as {}; hypercast reads {}",
                    &text[start..i],
                    short(original),
                    short(value)
                ),
            )
            .with_hint(
                "the original applies the exponent's sign to its first digit only; \
                 write the number without a negative multi-digit exponent to be read the same everywhere",
            ),
        );
    }
    (TokenKind::Number, i, value)
}

/// A number to ten significant digits, for messages: `9.999999999999982e-9` reads as `1e-8`.
fn short(v: f64) -> String {
    let s = format!("{v:.9e}");
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => s,
    }
}

/// The value the original interpreter computes for a well-formed literal (LANGUAGE.md §2, "Number value").
fn original_value(lit: &str) -> f64 {
    let b = lit.as_bytes();
    let mut i = 0;
    let mut v = 0.0f64;
    while i < b.len() && b[i].is_ascii_digit() {
        v = v * 10.0 + f64::from(b[i] - b'0');
        i += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let mut t = 10.0;
        while i < b.len() && b[i].is_ascii_digit() {
            v += f64::from(b[i] - b'0') / t;
            t *= 10.0;
            i += 1;
        }
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        let mut sign = 1.0;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            if b[i] == b'-' {
                sign = -1.0;
            }
            i += 1;
        }
        let mut e = 0.0f64;
        let mut first = true;
        while i < b.len() && b[i].is_ascii_digit() {
            let d = f64::from(b[i] - b'0');
            e = if first { sign * d } else { e * 10.0 + d };
            first = false;
            i += 1;
        }
        v *= (e * std::f64::consts::LN_10).exp();
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<TokenKind> {
        lex(text).tokens.iter().map(|t| t.kind).collect()
    }

    fn value(text: &str) -> f64 {
        let l = lex(text);
        assert_eq!(l.tokens[0].kind, TokenKind::Number, "{text}");
        l.tokens[0].value
    }

    #[test]
    fn number_forms() {
        assert_eq!(value("5."), 5.0);
        assert_eq!(value(".5"), 0.5);
        assert_eq!(value("5.e3"), 5000.0);
        assert_eq!(value(".5e1"), 5.0);
        assert_eq!(value("007"), 7.0);
        assert_eq!(value("1e05"), 1e5);
        assert_eq!(value("2.5e-07"), 2.5e-7);
        assert_eq!(value("1e-12"), 1e-12);
        assert_eq!(value("7.77e+2"), 777.0);
    }

    #[test]
    fn misread_literals_warn_and_others_do_not() {
        let l = lex("1e-12");
        assert_eq!(l.diagnostics.len(), 1);
        assert!(
            l.diagnostics[0].message.contains("1e-8"),
            "{:?}",
            l.diagnostics
        );
        for quiet in ["1e-10", "1e-5", "7.77e+2", "9.87654321", "1e-6"] {
            assert!(lex(quiet).diagnostics.is_empty(), "{quiet}");
        }
    }

    #[test]
    fn original_reading_reproduces_the_documented_bugs() {
        assert_eq!(original_value("1e-12"), original_value("1e-8"));
        assert_eq!(original_value("7.77e+2"), 777.0000000000003);
    }

    #[test]
    fn malformed_numbers_and_strays_are_illegal() {
        use TokenKind::*;
        assert_eq!(kinds("1.5e"), vec![Illegal, Eof]);
        assert_eq!(kinds("v # 2"), vec![Ident, Illegal, Number, Eof]);
        assert_eq!(kinds("_a"), vec![Illegal, Ident, Eof]);
        assert_eq!(kinds("é"), vec![Illegal, Eof]);
        assert_eq!(kinds("\"abc"), vec![Illegal, Eof]);
    }

    #[test]
    fn comments_operators_and_keywords() {
        use TokenKind::*;
        assert_eq!(kinds("a--b\nc"), vec![Ident, Ident, Eof]);
        assert_eq!(
            kinds("IF x /= 1 <= >= < > then\r\nEndIf"),
            vec![KwIf, Ident, Ne, Number, Le, Ge, Lt, Gt, KwThen, KwEndif, Eof]
        );
        assert_eq!(
            kinds("| & \\ @ ~ ^"),
            vec![Pipe, Amp, Backslash, At, Tilde, Caret, Eof]
        );
    }
}
