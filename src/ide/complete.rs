//! Help with the language in the editor: completion of names and the help shown on hover. Both come from
//! the builtins table ([`crate::builtins::FUNCS`]: signatures and one line each) and from the model's own
//! names, and are plain functions of the text, so they are tested without a window.

use crate::builtins::{self, FuncInfo, Group};
use crate::hyperfun::lexer::{lex, TokenKind};
use std::ops::Range;

/// The most completions offered at once; the rest are reached by typing on.
pub const MAX_OFFERED: usize = 12;

/// One completion offered.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub name: String,
    /// The signature of a library or built-in function; `object` or `variable` for the model's names.
    pub detail: String,
    /// What a function does; empty for the model's names.
    pub doc: &'static str,
}

fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The byte range of the name that touches `offset` (the cursor may be just past its end), if any.
pub fn word_at(text: &str, offset: usize) -> Option<Range<usize>> {
    let offset = offset.min(text.len());
    if !text.is_char_boundary(offset) {
        return None;
    }
    let start = text[..offset]
        .char_indices()
        .rev()
        .take_while(|(_, c)| is_ident_char(*c))
        .last()
        .map_or(offset, |(i, _)| i);
    let end = offset
        + text[offset..]
            .char_indices()
            .find(|(_, c)| !is_ident_char(*c))
            .map_or(text.len() - offset, |(i, _)| i);
    // A name starts with a letter: `12` or `_` alone is not one.
    let first = text[start..end].chars().next()?;
    first.is_ascii_alphabetic().then_some(start..end)
}

/// The name being typed: from its start to the cursor at `offset`.
pub fn prefix_at(text: &str, offset: usize) -> Option<Range<usize>> {
    word_at(text, offset)
        .map(|r| r.start..offset.min(text.len()))
        .filter(|r| !r.is_empty())
}

/// What completes `prefix` (case is ignored, as HyperFun ignores it): the library and built-in functions,
/// then the model's objects and variables, each group in alphabetical order. The name being typed (at
/// `typing`, a byte range of `text`) is not offered to itself.
pub fn candidates(text: &str, prefix: &str, typing: Range<usize>) -> Vec<Candidate> {
    let lower = prefix.to_ascii_lowercase();
    let matches =
        |name: &str| name.len() > prefix.len() && name.to_ascii_lowercase().starts_with(&lower);
    let mut out: Vec<Candidate> = builtins::FUNCS
        .iter()
        .filter(|f| matches(f.name))
        .map(|f| Candidate {
            name: f.name.to_string(),
            detail: f.signature(),
            doc: f.doc,
        })
        .collect();
    out.sort_by(|a, b| a.name.cmp(&b.name));
    let mut own = model_names(text, typing);
    own.retain(|(name, _)| matches(name));
    out.extend(own.into_iter().map(|(name, kind)| Candidate {
        name,
        detail: kind.to_string(),
        doc: "",
    }));
    out.truncate(MAX_OFFERED);
    out
}

/// The model's own names, each once (as first spelled), with `object` for a name called or defined with
/// arguments and `variable` otherwise, sorted by name; the token at `skip` is left out.
fn model_names(text: &str, skip: Range<usize>) -> Vec<(String, &'static str)> {
    let tokens = lex(text).tokens;
    let mut names: Vec<(String, &'static str)> = Vec::new();
    for (k, t) in tokens.iter().enumerate() {
        let span = t.span.start as usize..t.span.end as usize;
        if t.kind != TokenKind::Ident || span == skip {
            continue;
        }
        let name = &text[span];
        if builtins::lookup(name).is_some() || builtins::lookup_unsupported(name).is_some() {
            continue;
        }
        let called = tokens
            .get(k + 1)
            .is_some_and(|n| n.kind == TokenKind::LParen);
        let kind = if called { "object" } else { "variable" };
        match names.iter_mut().find(|(n, _)| n.eq_ignore_ascii_case(name)) {
            Some((_, k)) if called => *k = "object",
            Some(_) => {}
            None => names.push((name.to_string(), kind)),
        }
    }
    names.sort_by_key(|(n, _)| n.to_ascii_lowercase());
    names
}

/// The help for the function named at `offset`: its signature, its arguments' kinds and one line on what
/// it does. `None` where no library or built-in function is named there.
pub fn hover(text: &str, offset: usize) -> Option<String> {
    let r = word_at(text, offset)?;
    let f = builtins::lookup(&text[r])?;
    Some(describe(f))
}

/// A function's help as hover and the library list show it.
pub fn describe(f: &FuncInfo) -> String {
    let kinds: Vec<String> = f
        .args
        .iter()
        .zip(f.params)
        .map(|(a, p)| {
            let kind = match p {
                builtins::Param::Array => "array",
                builtins::Param::Real => "number",
                builtins::Param::Str => "string",
            };
            format!("{a}: {kind}")
        })
        .collect();
    format!(
        "{}\n{}\n{} ({})",
        f.signature(),
        kinds.join(", "),
        f.doc,
        group_name(f.group)
    )
}

/// The library section a function belongs to, in LIBRARY.md's words.
pub fn group_name(g: Group) -> &'static str {
    match g {
        Group::Math => "built-in",
        Group::Primitive => "primitive",
        Group::Convolution => "convolution surface",
        Group::Blend => "operation on function values",
        Group::SpaceMap => "space mapping",
        Group::Distance => "distance function",
        Group::Attribute => "attribute (colour)",
        Group::Other => "other",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: &str = "my_model(x[3], a[1]) {\n  array centre[3];\n  centre = [0, 0, 0];\n  \
                         ball = hfSphere(x, centre, 1);\n  my_model = hfBl\n}\n";

    #[test]
    fn the_prefix_is_the_name_before_the_cursor() {
        let at = MODEL.find("hfBl").unwrap();
        assert_eq!(prefix_at(MODEL, at + 4), Some(at..at + 4));
        assert_eq!(prefix_at(MODEL, at + 2), Some(at..at + 2));
        // After a space or a number there is nothing to complete.
        assert_eq!(prefix_at("a = 1 ", 6), None);
        assert_eq!(prefix_at("a = 12", 6), None);
        // Not inside a character (the boundary check) and not past the end.
        assert_eq!(prefix_at("é", 1), None);
        assert_eq!(word_at("ab", 99), Some(0..2));
    }

    #[test]
    fn typing_hf_bl_offers_both_blends_with_their_signatures() {
        let at = MODEL.find("hfBl").unwrap();
        let c = candidates(MODEL, "hfBl", at..at + 4);
        let names: Vec<&str> = c.iter().map(|c| c.name.as_str()).collect();
        // Case is ignored, so the blobby and the block start the same way.
        assert_eq!(names, ["hfBlendInt", "hfBlendUni", "hfBlobby", "hfBlock"]);
        assert_eq!(c[1].detail, "hfBlendUni(f1, f2, a0, a1, a2)");
        assert!(!c[1].doc.is_empty());
    }

    #[test]
    fn the_models_own_names_complete_too_ignoring_case() {
        let at = MODEL.find("hfBl").unwrap();
        let c = candidates(MODEL, "B", at..at + 4);
        assert!(c.iter().any(|c| c.name == "ball" && c.detail == "variable"));
        let c = candidates(MODEL, "my", at..at + 4);
        assert_eq!(
            c,
            [Candidate {
                name: "my_model".into(),
                detail: "object".into(),
                doc: ""
            }]
        );
        // A full name is not offered again, nor the name being typed.
        assert!(candidates(MODEL, "ball", at..at + 4).is_empty());
        assert!(candidates(MODEL, "hfBl", 0..0)
            .iter()
            .all(|c| c.name != "hfBl"));
    }

    #[test]
    fn hovering_a_call_shows_its_signature_and_kinds() {
        let at = MODEL.find("hfSphere").unwrap();
        let h = hover(MODEL, at + 3).unwrap();
        assert!(
            h.starts_with("hfSphere(x, center, R)\nx: array, center: array, R: number\n"),
            "{h}"
        );
        assert_eq!(hover(MODEL, MODEL.find("ball").unwrap()), None);
    }

    #[test]
    fn every_function_has_help() {
        for f in builtins::FUNCS {
            assert_eq!(f.args.len(), f.params.len(), "{}", f.name);
            assert!(!f.doc.is_empty() && f.doc.len() <= 80, "{}", f.name);
            assert!(f.doc.is_ascii(), "{}", f.name);
        }
    }
}
