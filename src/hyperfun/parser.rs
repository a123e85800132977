//! Parser: tokens in, a syntax tree plus diagnostics out. It never fails.
//!
//! The structure follows the original's recursive descent (`int_parse_N.c`) so that the first error is
//! reported at the token where the original reports it, with the original's message kept beside ours
//! (LANGUAGE.md §12). After an error the parser skips to a recovery point (the end of the statement, or a
//! block keyword) and goes on, so every error in a file is reported.
//!
//! HyperFun's grammar depends on names: `v[` is an element assignment only if `v` is a declared array, and a
//! name in an expression is a variable only if it was assigned textually earlier, otherwise an object call.
//! So the parser tracks declarations as it goes, as the original does.

use super::ast::*;
use super::lexer::{Token, TokenKind as T};
use crate::builtins::{self, Param};
use crate::diag::Diagnostic;
use crate::ir::hf_round;
use crate::span::Span;
use std::collections::HashSet;

/// Tokens that end an erroneous statement's skip without being consumed: the parser can resume at them.
const RECOVERY: &[T] = &[
    T::RBrace,
    T::KwEndif,
    T::KwElse,
    T::KwEndloop,
    T::KwIf,
    T::KwWhile,
    T::Eof,
];

/// How many times the parser may look at the same token before it must have advanced. Only a bug can
/// exhaust it: then tests panic, and release builds stop parsing instead of hanging.
const FUEL: u32 = 256;

/// How deep parentheses, brackets, call arguments and signs may nest in one expression. Deeper is a
/// diagnostic: every stage after the parser walks expressions without recursion, but the parser itself
/// is a recursive descent, and this keeps it well within a 2 MiB thread stack (a test checks it).
pub const MAX_EXPR_DEPTH: u32 = 1000;

/// How deep `if` and `while` may nest. WGSL allows 127 nested braces (naga enforces it), and each level
/// costs codegen one.
pub const MAX_STMT_DEPTH: u32 = 64;

/// How long a chain of object calls may be (an object calling one that calls another...): the CPU
/// evaluators and the exact analysis recurse once per call, and a driver inlines every call, at a cost
/// that grows about as the cube of the chain (lavapipe: 32 objects 0.7 s, 64 2.2 s, 256 115 s and 4.5 GB).
pub const MAX_CALL_DEPTH: u32 = 64;

/// An error has been reported; unwind to the nearest recovery point.
struct Fail;
type PResult<T> = Result<T, Fail>;

/// What the parser knows about the objects defined so far.
struct ObjectSig {
    name: String,
    x_dim: u32,
    a_dim: u32,
    s_dim: u32,
    /// The longest chain of object calls it starts, itself included.
    depth: u32,
}

/// Declarations of the object being parsed.
#[derive(Default)]
struct Scope {
    body_name: String,
    x_dim: u32,
    a_dim: u32,
    s_dim: u32,
    arrays: Vec<(String, u32)>,
    assigned: HashSet<String>,
    /// The deepest callee's [`ObjectSig::depth`] so far.
    callee_depth: u32,
}

struct Parser<'t> {
    text: &'t str,
    tokens: &'t [Token],
    pos: usize,
    fuel: u32,
    diags: Vec<Diagnostic>,
    objects: Vec<ObjectSig>,
    scope: Scope,
    /// Whether the last [`Parser::report`] kept its diagnostic, so a hint goes to the right one.
    last_kept: bool,
    /// Nesting of the expression being parsed ([`MAX_EXPR_DEPTH`]) and of statements ([`MAX_STMT_DEPTH`]).
    expr_depth: u32,
    stmt_depth: u32,
}

pub fn parse(text: &str, tokens: &[Token]) -> (File, Vec<Diagnostic>) {
    let mut p = Parser {
        text,
        tokens,
        pos: 0,
        fuel: FUEL,
        diags: Vec::new(),
        objects: Vec::new(),
        scope: Scope::default(),
        last_kept: false,
        expr_depth: 0,
        stmt_depth: 0,
    };
    let file = p.file();
    (file, p.diags)
}

fn is_reserved_name(lower: &str) -> bool {
    matches!(lower, "x" | "a" | "s")
        || builtins::lookup(lower).is_some()
        || builtins::lookup_unsupported(lower).is_some()
}

impl<'t> Parser<'t> {
    // ---- token access ----

    fn peek(&mut self) -> Token {
        if self.fuel == 0 {
            if cfg!(debug_assertions) {
                panic!(
                    "parser made no progress at byte {}",
                    self.tokens[self.pos].span.start
                );
            }
            self.pos = self.tokens.len() - 1;
        }
        self.fuel -= 1;
        self.tokens[self.pos]
    }

    fn kind(&mut self) -> T {
        self.peek().kind
    }

    fn nth_kind(&self, n: usize) -> T {
        self.tokens[(self.pos + n).min(self.tokens.len() - 1)].kind
    }

    fn bump(&mut self) -> Token {
        let t = self.tokens[self.pos];
        if t.kind != T::Eof {
            self.pos += 1;
        }
        self.fuel = FUEL;
        t
    }

    fn eat(&mut self, kind: T) -> bool {
        if self.kind() == kind {
            self.bump();
            true
        } else {
            false
        }
    }

    fn text_of(&self, t: Token) -> &'t str {
        &self.text[t.span.range()]
    }

    fn lower(&self, t: Token) -> String {
        self.text_of(t).to_ascii_lowercase()
    }

    fn is_ident(&mut self, lower: &str) -> bool {
        let t = self.peek();
        t.kind == T::Ident && self.text_of(t).eq_ignore_ascii_case(lower)
    }

    // ---- diagnostics ----

    fn report(&mut self, d: Diagnostic) {
        // One error per token: a failed construct often makes its parent fail at the same spot.
        if d.is_error()
            && self
                .diags
                .iter()
                .any(|e| e.is_error() && e.span.start == d.span.start)
        {
            self.last_kept = false;
            return;
        }
        self.last_kept = true;
        self.diags.push(d);
    }

    /// Reports an error at the current token: our message, and the original's.
    fn error_here(&mut self, message: impl Into<String>, original: &'static str) -> Fail {
        let span = self.peek().span;
        self.report(Diagnostic::error(span, message).with_original(original));
        Fail
    }

    fn found(&mut self) -> String {
        let t = self.peek();
        match t.kind {
            T::Ident | T::Number => format!("`{}`", self.text_of(t)),
            T::Illegal => format!("`{}`, which is not HyperFun", self.text_of(t)),
            k => k.describe().to_string(),
        }
    }

    fn expect(&mut self, kind: T, original: &'static str) -> PResult<Token> {
        if self.kind() == kind {
            Ok(self.bump())
        } else {
            let found = self.found();
            Err(self.error_here(
                format!("expected {}, found {found}", kind.describe()),
                original,
            ))
        }
    }

    /// Parses one level of expression nesting (a parenthesis, a bracket, a call's argument, a sign), or
    /// reports that the expression nests too deep.
    fn nested<R>(&mut self, parse: impl FnOnce(&mut Self) -> PResult<R>) -> PResult<R> {
        if self.expr_depth >= MAX_EXPR_DEPTH {
            return Err(self.too_deep_expression());
        }
        self.expr_depth += 1;
        let r = parse(self);
        self.expr_depth -= 1;
        r
    }

    // The recursive descent's diagnostics are out of line, and so out of its frames, which the limit
    // stacks a thousand times deep.
    #[cold]
    #[inline(never)]
    fn too_deep_expression(&mut self) -> Fail {
        let span = self.peek().span;
        self.report(
            Diagnostic::error(
                span,
                format!("this expression nests more than {MAX_EXPR_DEPTH} levels deep"),
            )
            .with_hint(
                "parentheses, brackets, calls and signs nest; split the expression into assignments",
            ),
        );
        Fail
    }

    /// At an `if` or `while` nested past [`MAX_STMT_DEPTH`]: reports it and skips the whole construct,
    /// through its matching `endif` or `endloop`, leaving the `;` after it to the caller's skip.
    fn too_deep_statement(&mut self) -> Fail {
        let span = self.peek().span;
        self.report(
            Diagnostic::error(
                span,
                format!("`if` and `while` nest more than {MAX_STMT_DEPTH} levels deep here"),
            )
            .with_hint(
                "move the inner part into an object of its own, or combine conditions with `and`",
            ),
        );
        let mut open = 0u32;
        loop {
            match self.kind() {
                T::KwIf | T::KwWhile => open += 1,
                T::KwEndif | T::KwEndloop => open = open.saturating_sub(1),
                T::RBrace | T::Eof => return Fail,
                _ => {}
            }
            self.bump();
            if open == 0 {
                return Fail;
            }
        }
    }

    /// Skips the rest of a broken statement: through the next `;`, or up to a token a block can resume at.
    fn skip_statement(&mut self) {
        loop {
            let k = self.kind();
            if k == T::Semi {
                self.bump();
                return;
            }
            if RECOVERY.contains(&k) {
                return;
            }
            // The final assignment is where a body resumes; a missing `;` must not swallow it.
            let body = std::mem::take(&mut self.scope.body_name);
            let at_body = !body.is_empty() && self.is_ident(&body);
            self.scope.body_name = body;
            if at_body {
                return;
            }
            self.bump();
        }
    }

    /// After a condition without its `then` or `loop`: if the keyword comes later in the statement, reports
    /// the junk before it and resumes after it; if a statement follows, resumes there as if the keyword
    /// were present. Either way the block is still parsed, so its errors are found too.
    fn recover_keyword(
        &mut self,
        keyword: T,
        message: String,
        original: &'static str,
    ) -> PResult<()> {
        let span = self.peek().span;
        let mut d = Diagnostic::error(span, message).with_original(original);
        if keyword == T::KwThen
            && matches!(
                self.kind(),
                T::Star | T::Slash | T::Caret | T::Plus | T::Minus
            )
        {
            d = d.with_hint(
                "in a condition `(` opens a sub-condition; write `2*(x[1]+1) > 0`, not `(x[1]+1)*2 > 0`",
            );
        }
        if self.kind() == T::KwXor {
            d = d.with_hint(
                "`xor` is reserved but is no operator; write `(a or b) and not (a and b)`",
            );
        }
        self.report(d);
        let ahead = self.tokens[self.pos..]
            .iter()
            .take_while(|t| !matches!(t.kind, T::Semi | T::Eof) && !RECOVERY.contains(&t.kind))
            .position(|t| t.kind == keyword);
        if let Some(n) = ahead {
            for _ in 0..=n {
                self.bump();
            }
            return Ok(());
        }
        if self.starts_statement() {
            return Ok(());
        }
        Err(Fail)
    }

    // ---- file and objects ----

    fn file(&mut self) -> File {
        let mut objects = Vec::new();
        if self.kind() == T::Eof {
            let span = self.peek().span;
            self.report(
                Diagnostic::error(span, "the file contains no object")
                    .with_hint(
                        "a HyperFun object looks like \
                         `my_model(x[3], a[1]) { my_model = 1 - (x[1]*x[1] + x[2]*x[2] + x[3]*x[3]); }`",
                    )
                    .with_original("Body name expected"),
            );
        }
        while self.kind() != T::Eof {
            let start = self.pos;
            if let Some(o) = self.object() {
                objects.push(o);
            }
            if self.pos == start {
                self.bump();
            }
        }
        File { objects }
    }

    fn header_dim(&mut self, name: &str, original: &'static str) -> PResult<u32> {
        if !self.is_ident(name) {
            let found = self.found();
            return Err(self
                .error_here(
                    format!("expected the argument array `{name}`, found {found}"),
                    original,
                )
                .hint_last(self, header_hint()));
        }
        self.bump();
        self.expect(T::LBracket, "Left bracket expected")?;
        let n = self.size_literal()?;
        self.expect(T::RBracket, "Right bracket expected")?;
        Ok(n)
    }

    /// An array size: a numeric literal, rounded as the original rounds it, at least 1.
    fn size_literal(&mut self) -> PResult<u32> {
        let t = self.peek();
        if t.kind != T::Number {
            let found = self.found();
            return Err(self.error_here(
                format!("expected an array size (a number), found {found}"),
                "Real number expected",
            ));
        }
        self.bump();
        let n = hf_round(t.value);
        if n < 1.0 {
            self.report(
                Diagnostic::error(t.span, "an array size must be at least 1")
                    .with_original("Array size must be greater zero"),
            );
            return Err(Fail);
        }
        if n > 1_000_000.0 {
            self.report(Diagnostic::error(
                t.span,
                "this array is too large: hypercast allows at most 1000000 elements",
            ));
            return Err(Fail);
        }
        Ok(n as u32)
    }

    /// Parses `name(x[N], a[M] [, s[K]])`. The name is stored in `name` as soon as it is read, so that a
    /// body after a broken header still knows its own name.
    fn header(&mut self, name_out: &mut Option<Name>) -> PResult<(u32, u32, Option<u32>)> {
        let t = self.peek();
        let lower = self.lower(t);
        if t.kind != T::Ident || is_reserved_name(&lower) {
            let found = self.found();
            let mut d =
                Diagnostic::error(t.span, format!("expected an object name, found {found}"))
                    .with_original("Body name expected");
            if t.kind == T::KwArray || (t.kind == T::Ident && !is_reserved_name(&lower)) {
                d = d.with_hint(
                    "a model is one or more objects, each `name(x[3], a[1]) { ... name = expression; }`",
                );
            } else if t.kind == T::Ident {
                d = d.with_hint(format!("`{}` is reserved in HyperFun", self.text_of(t)));
            }
            self.report(d);
            return Err(Fail);
        }
        self.bump();
        *name_out = Some(Name {
            text: lower.clone(),
            span: t.span,
        });
        if self.objects.iter().any(|o| o.name == lower) {
            self.report(
                Diagnostic::error(
                    t.span,
                    format!("an object named `{lower}` is already defined"),
                )
                .with_original("Body name is not unique"),
            );
        }
        self.expect(T::LParen, "Left parenthes expected")?;
        let x_dim = self.header_dim("x", "\"X\" expected")?;
        self.expect(T::Comma, "Comma expected")?;
        let a_dim = self.header_dim("a", "\"A\" expected")?;
        let mut s_dim = None;
        if self.eat(T::Comma) {
            s_dim = Some(self.header_dim("s", "\"S\" expected")?);
        }
        self.expect(T::RParen, "Right parenthes expected")?;
        Ok((x_dim, a_dim, s_dim))
    }

    fn object(&mut self) -> Option<Object> {
        let start = self.peek().span;
        let mut name = None;
        let header = self.header(&mut name);
        if header.is_err() {
            let _ = Fail.hint_last(self, header_hint());
        }
        let name = name.unwrap_or(Name {
            text: String::new(),
            span: start,
        });
        let (x_dim, a_dim, s_dim) = match header {
            Ok(h) => h,
            Err(Fail) => {
                // Resume at the body if there is one, so that its errors are reported too.
                while !matches!(self.kind(), T::LBrace | T::Eof) {
                    self.bump();
                }
                if self.kind() == T::Eof {
                    return None;
                }
                (3, 1, None)
            }
        };
        if header.is_ok() && self.expect(T::LBrace, "Left brace expected").is_err() {
            while !matches!(self.kind(), T::LBrace | T::Eof) {
                self.bump();
            }
            if !self.eat(T::LBrace) {
                return None;
            }
        } else if header.is_err() {
            self.bump();
        }
        self.scope = Scope {
            body_name: name.text.clone(),
            x_dim,
            a_dim,
            s_dim: s_dim.unwrap_or(1),
            ..Scope::default()
        };
        let arrays = self.array_decls();
        let body = self.block(Block::Object, start);
        let result = self.body_definition();
        // The closing brace.
        let end = self.peek().span;
        if self.kind() == T::RBrace {
            self.bump();
        } else if self.kind() != T::Eof || result.is_some() {
            let found = self.found();
            self.report(
                Diagnostic::error(
                    end,
                    format!(
                        "expected `}}` to end the object after its final assignment, found {found}"
                    ),
                )
                .with_hint(
                    "the final `name = expression;` must be the last statement of the object",
                )
                .with_original("Right brace expected"),
            );
            // Skip to the end of this object.
            while !matches!(self.kind(), T::RBrace | T::Eof) {
                self.bump();
            }
            self.eat(T::RBrace);
        }
        if !name.text.is_empty() && header.is_ok() {
            self.objects.push(ObjectSig {
                name: name.text.clone(),
                x_dim,
                a_dim,
                s_dim: s_dim.unwrap_or(1),
                depth: self.scope.callee_depth + 1,
            });
        }
        let span = start.to(end);
        header.ok().map(|_| Object {
            name,
            x_dim,
            a_dim,
            s_dim,
            arrays,
            body,
            result,
            span,
        })
    }

    fn array_decls(&mut self) -> Vec<ArrayDecl> {
        let mut decls = Vec::new();
        while self.eat(T::KwArray) {
            if self.array_decl_list(&mut decls).is_err() {
                self.skip_statement();
            }
        }
        decls
    }

    fn array_decl_list(&mut self, decls: &mut Vec<ArrayDecl>) -> PResult<()> {
        loop {
            let t = self.peek();
            let lower = self.lower(t);
            if t.kind != T::Ident || is_reserved_name(&lower) {
                let found = self.found();
                return Err(self.error_here(
                    format!("expected an array name, found {found}"),
                    "Identifier expected",
                ));
            }
            self.bump();
            self.expect(T::LBracket, "Left bracket expected")?;
            let len = self.size_literal()?;
            self.expect(T::RBracket, "Right bracket expected")?;
            if self.scope.arrays.iter().any(|(n, _)| *n == lower) {
                self.report(Diagnostic::error(
                    t.span,
                    format!("the array `{lower}` is declared twice"),
                ));
            } else {
                self.scope.arrays.push((lower.clone(), len));
                decls.push(ArrayDecl {
                    name: Name {
                        text: lower,
                        span: t.span,
                    },
                    len,
                });
            }
            if !self.eat(T::Comma) {
                break;
            }
        }
        self.expect(T::Semi, "Semicolon expected")?;
        Ok(())
    }

    /// The final `name = expr ;` of the object.
    fn body_definition(&mut self) -> Option<Expr> {
        let body = self.scope.body_name.clone();
        if body.is_empty() || !self.is_ident(&body) {
            // `block` has reported why the statements ended.
            return None;
        }
        self.bump();
        let r = (|| {
            self.expect(T::Assign, "Assign mark expected")?;
            let e = self.expr()?;
            self.expect(T::Semi, "Semicolon expected")?;
            Ok(e)
        })();
        match r {
            Ok(e) => Some(e),
            Err(Fail) => {
                while !matches!(self.kind(), T::RBrace | T::Eof) {
                    self.bump();
                }
                None
            }
        }
    }

    // ---- statements ----

    fn starts_statement(&mut self) -> bool {
        let t = self.peek();
        match t.kind {
            T::KwIf | T::KwWhile => true,
            T::Ident => {
                let lower = self.lower(t);
                lower == "s" || (!is_reserved_name(&lower) && lower != self.scope.body_name)
            }
            _ => false,
        }
    }

    /// Parses statements until the token that ends a block of this kind. `opener` is the `if` or `while`
    /// (or the object's name) the block belongs to, for messages about a block that never closes.
    fn block(&mut self, kind: Block, opener: Span) -> Vec<Stmt> {
        let mut stmts = Vec::new();
        loop {
            if self.starts_statement() {
                let start = self.pos;
                match self.statement() {
                    Ok(s) => stmts.push(s),
                    Err(Fail) => self.skip_statement(),
                }
                if self.pos == start {
                    self.bump();
                }
                continue;
            }
            let k = self.kind();
            let at_body_name = !self.scope.body_name.is_empty() && {
                let b = self.scope.body_name.clone();
                self.is_ident(&b)
            };
            let ends = match kind {
                // After a header too broken to name the object, its end is not worth another error.
                Block::Object => {
                    at_body_name || (self.scope.body_name.is_empty() && k == T::RBrace)
                }
                Block::Then => matches!(k, T::KwElse | T::KwEndif),
                Block::Else => k == T::KwEndif,
                Block::Loop => k == T::KwEndloop,
            };
            if ends {
                return stmts;
            }
            self.bad_statement_start(kind, at_body_name, opener);
            if matches!(k, T::RBrace | T::Eof) || at_body_name {
                return stmts;
            }
            // A stray block keyword from a broken construct: drop it and go on.
            if matches!(k, T::KwElse | T::KwEndif | T::KwEndloop) {
                self.bump();
                self.eat(T::Semi);
            } else {
                self.skip_statement();
            }
        }
    }

    /// Explains why the token in front of us cannot start a statement.
    fn bad_statement_start(&mut self, kind: Block, at_body_name: bool, opener: Span) {
        let t = self.peek();
        let original = match kind {
            Block::Object => "Body name expected",
            Block::Then => "Reserved words \"else\" or \"endif\" expected",
            Block::Else => "Reserved word \"endif\" expected",
            Block::Loop => "Reserved word \"endloop\" expected",
        };
        let closer = match kind {
            Block::Object => None,
            Block::Then => Some("`else` or `endif`"),
            Block::Else => Some("`endif`"),
            Block::Loop => Some("`endloop`"),
        };
        let lower = self.lower(t);
        let body = self.scope.body_name.clone();
        let construct = if kind == Block::Loop { "while" } else { "if" };
        let d = if at_body_name {
            Diagnostic::error(
                t.span,
                format!("expected {} before the final assignment to `{body}`", closer.unwrap_or("")),
            )
            .with_label(opener, format!("this `{construct}` is still open"))
            .with_hint(format!(
                "the final `{body} = ...;` can't be inside `if` or `while`; close the `{construct}` first"
            ))
        } else if matches!(t.kind, T::KwElse | T::KwEndif | T::KwEndloop)
            && (kind == Block::Object
                || (kind == Block::Else && t.kind == T::KwElse)
                || (kind == Block::Loop && t.kind != T::KwEndloop)
                || (kind == Block::Then && t.kind == T::KwEndloop)
                || (kind == Block::Else && t.kind == T::KwEndloop))
        {
            let word = self.text_of(t);
            let opens = if t.kind == T::KwEndloop {
                "while"
            } else {
                "if"
            };
            Diagnostic::error(t.span, format!("`{word}` without a matching `{opens}`"))
        } else if t.kind == T::Ident && lower == "x" {
            Diagnostic::error(t.span, "coordinates can't be assigned: copy x into an array")
                .with_hint("`array p[3]; p[1] = x[1]; ...`, or move the point with a space mapping such as `hfShift3D(x, ...)`")
        } else if t.kind == T::Ident && lower == "a" {
            Diagnostic::error(
                t.span,
                "the parameters `a` can't be assigned: copy them into an array or variable",
            )
        } else if let Some(f) = builtins::lookup(&lower) {
            Diagnostic::error(
                t.span,
                format!(
                    "`{}` is a built-in function and can't name a variable",
                    self.text_of(t)
                ),
            )
            .with_hint(format!("`{}` is reserved; pick another name", f.name))
        } else if let Some(f) = builtins::lookup_unsupported(&lower) {
            Diagnostic::error(
                t.span,
                format!("`{f}` is a library function and can't name a variable"),
            )
        } else if matches!(
            t.kind,
            T::KwThen | T::KwLoop | T::KwArray | T::KwAnd | T::KwOr | T::KwNot | T::KwXor
        ) || (kind == Block::Object
            && matches!(t.kind, T::KwElse | T::KwEndif | T::KwEndloop))
        {
            let word = self.text_of(t);
            if t.kind == T::KwArray {
                Diagnostic::error(
                    t.span,
                    "`array` declarations must come before every statement",
                )
                .with_hint("move this declaration to the top of the object's body")
            } else if self.nth_kind(1) == T::Assign || self.nth_kind(1) == T::LBracket {
                Diagnostic::error(
                    t.span,
                    format!("`{word}` is a reserved word and can't name a variable"),
                )
            } else {
                Diagnostic::error(t.span, format!("unexpected `{word}` here"))
            }
        } else if t.kind == T::Semi {
            Diagnostic::error(t.span, "an empty statement `;` is not allowed")
                .with_hint("remove the extra `;`")
        } else if t.kind == T::RBrace || t.kind == T::Eof {
            let what = if t.kind == T::Eof {
                "the file ends"
            } else {
                "the object ends"
            };
            match closer {
                Some(c) => Diagnostic::error(t.span, format!("{what} before {c}"))
                    .with_label(opener, format!("this `{construct}` is still open")),
                None => Diagnostic::error(
                    t.span,
                    format!("{what} without its final assignment `{body} = ...;`"),
                )
                .with_hint(format!("an object's body ends with `{body} = expression;`")),
            }
        } else {
            let found = self.found();
            match closer {
                Some(c) => Diagnostic::error(
                    t.span,
                    format!("expected a statement or {c}, found {found}"),
                ),
                None => Diagnostic::error(
                    t.span,
                    format!("expected a statement or the final `{body} = ...;`, found {found}"),
                ),
            }
        };
        self.report(d.with_original(original));
    }

    fn statement(&mut self) -> PResult<Stmt> {
        let start = self.peek().span;
        let kind = match self.kind() {
            T::KwIf | T::KwWhile if self.stmt_depth >= MAX_STMT_DEPTH => {
                return Err(self.too_deep_statement())
            }
            T::KwIf | T::KwWhile => {
                self.stmt_depth += 1;
                let kind = if self.kind() == T::KwIf {
                    self.if_statement()
                } else {
                    self.while_statement()
                };
                self.stmt_depth -= 1;
                kind?
            }
            _ => self.assignment()?,
        };
        let end = self.tokens[self.pos.saturating_sub(1)].span;
        Ok(Stmt {
            kind,
            span: start.to(end),
        })
    }

    fn if_statement(&mut self) -> PResult<StmtKind> {
        let opener = self.bump().span;
        let cond = self.condition()?;
        if !self.eat(T::KwThen) {
            let found = self.found();
            self.recover_keyword(
                T::KwThen,
                format!("expected `then` after the condition, found {found}"),
                "Reserved word \"then\" expected",
            )?;
        }
        let then = self.block(Block::Then, opener);
        let mut otherwise = Vec::new();
        if self.eat(T::KwElse) {
            otherwise = self.block(Block::Else, opener);
        }
        self.expect(T::KwEndif, "Reserved word \"endif\" expected")?;
        self.expect_semi("endif")?;
        Ok(StmtKind::If {
            cond,
            then,
            otherwise,
        })
    }

    fn while_statement(&mut self) -> PResult<StmtKind> {
        let opener = self.bump().span;
        let cond = self.condition()?;
        if !self.eat(T::KwLoop) {
            let found = self.found();
            self.recover_keyword(
                T::KwLoop,
                format!("expected `loop` after the condition, found {found}"),
                "Reserved word \"loop\" expected",
            )?;
        }
        let body = self.block(Block::Loop, opener);
        self.expect(T::KwEndloop, "Reserved word \"endloop\" expected")?;
        self.expect_semi("endloop")?;
        Ok(StmtKind::While { cond, body })
    }

    fn expect_semi(&mut self, after: &str) -> PResult<()> {
        if self.eat(T::Semi) {
            return Ok(());
        }
        let found = self.found();
        let fail = self.error_here(
            format!("expected `;` after {after}, found {found}"),
            "Semicolon expected",
        );
        // A `;` forgotten at the end of a line: the next line's statement is fine, so parse it rather
        // than skip it and report errors it does not have.
        let prev = self.tokens[self.pos.saturating_sub(1)].span.end as usize;
        let here = self.peek().span.start as usize;
        let new_line = self
            .text
            .get(prev..here)
            .is_some_and(|gap| gap.contains('\n'));
        if new_line && (self.starts_statement() || self.is_body_name()) {
            return Ok(());
        }
        Err(fail)
    }

    fn is_body_name(&mut self) -> bool {
        let body = self.scope.body_name.clone();
        !body.is_empty() && self.is_ident(&body)
    }

    fn array_named(&self, lower: &str) -> Option<(ArrayName, u32)> {
        match lower {
            "x" => Some((ArrayName::X, self.scope.x_dim)),
            "a" => Some((ArrayName::A, self.scope.a_dim)),
            "s" => Some((ArrayName::S, self.scope.s_dim)),
            _ => self
                .scope
                .arrays
                .iter()
                .position(|(n, _)| n == lower)
                .map(|i| (ArrayName::Local(i as u32), self.scope.arrays[i].1)),
        }
    }

    fn assignment(&mut self) -> PResult<StmtKind> {
        let t = self.bump();
        let lower = self.lower(t);
        let target = Name {
            text: lower.clone(),
            span: t.span,
        };
        if let Some((array, len)) = self.array_named(&lower) {
            match self.kind() {
                T::LBracket => {
                    self.bump();
                    let index = self.expr()?;
                    self.expect(T::RBracket, "Right bracket expected")?;
                    self.expect(T::Assign, "Assign mark expected")?;
                    let value = self.expr()?;
                    self.expect_semi("the assignment")?;
                    Ok(StmtKind::SetElem {
                        array,
                        target,
                        index,
                        value,
                    })
                }
                T::Assign => {
                    self.bump();
                    let values = self.literal_array(&lower, len)?;
                    self.expect_semi("the array")?;
                    Ok(StmtKind::SetArray {
                        array,
                        target,
                        values,
                    })
                }
                _ => {
                    let found = self.found();
                    Err(self.error_here(
                        format!("expected `[` or `=` after the array `{lower}`, found {found}"),
                        "Left bracket or assign mark expected",
                    ))
                }
            }
        } else {
            // The original registers the name before it reads the right-hand side (LANGUAGE.md §4).
            self.scope.assigned.insert(lower.clone());
            if self.kind() != T::Assign {
                let found = self.found();
                let mut d = Diagnostic::error(
                    self.peek().span,
                    format!("expected `=` after `{}`, found {found}", self.text_of(t)),
                )
                .with_original("Assign mark expected");
                if self.kind() == T::LBracket {
                    d = d.with_hint(format!(
                        "`{lower}` is not an array; declare it first with `array {lower}[N];`"
                    ));
                }
                self.report(d);
                return Err(Fail);
            }
            self.bump();
            let value = self.expr()?;
            self.expect_semi("the assignment")?;
            Ok(StmtKind::Assign { target, value })
        }
    }

    fn literal_array(&mut self, name: &str, len: u32) -> PResult<Vec<(f64, Span)>> {
        if self.kind() != T::LBracket {
            let found = self.found();
            let span = self.peek().span;
            self.report(
                Diagnostic::error(
                    span,
                    format!("expected `[` to start a list of numbers, found {found}"),
                )
                .with_hint(format!(
                    "a whole array is assigned a list of numbers: `{name} = [1, 2, 3];`"
                ))
                .with_original("Left bracket expected"),
            );
            return Err(Fail);
        }
        self.bump();
        let mut values = Vec::new();
        loop {
            let start = self.peek().span;
            let sign = match self.kind() {
                T::Minus => {
                    self.bump();
                    -1.0
                }
                T::Plus => {
                    self.bump();
                    1.0
                }
                _ => 1.0,
            };
            let t = self.peek();
            if t.kind != T::Number {
                let found = self.found();
                return Err(self.error_here(
                    format!("expected a number in the list, found {found}"),
                    "Real number expected",
                )
                .hint_last(self, "a whole-array assignment takes numeric literals only; assign elements one by one with `name[i] = expression;`"));
            }
            self.bump();
            values.push((sign * t.value, start.to(t.span)));
            if values.len() as u32 == len {
                break;
            }
            if self.kind() == T::RBracket {
                let span = self.peek().span;
                self.report(
                    Diagnostic::error(
                        span,
                        format!(
                            "`{name}` has {len} elements, but the list has only {}",
                            values.len()
                        ),
                    )
                    .with_original("Comma expected"),
                );
                return Err(Fail);
            }
            self.expect(T::Comma, "Comma expected")?;
        }
        if self.kind() != T::RBracket {
            let span = self.peek().span;
            let msg = if self.kind() == T::Comma {
                format!("`{name}` has {len} elements, but the list has more")
            } else {
                let found = self.found();
                format!("expected `]` to end the list, found {found}")
            };
            self.report(Diagnostic::error(span, msg).with_original("Right bracket expected"));
            return Err(Fail);
        }
        self.bump();
        Ok(values)
    }

    // ---- conditions ----

    fn condition(&mut self) -> PResult<Expr> {
        let mut lhs = self.comparison()?;
        loop {
            let and = match self.kind() {
                T::KwAnd => true,
                T::KwOr => false,
                _ => return Ok(lhs),
            };
            self.bump();
            let rhs = self.comparison()?;
            let span = lhs.span.to(rhs.span);
            let kind = if and {
                ExprKind::And(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Or(Box::new(lhs), Box::new(rhs))
            };
            lhs = Expr { kind, span };
        }
    }

    fn comparison(&mut self) -> PResult<Expr> {
        let mut lhs = self.cond_primary()?;
        loop {
            let op = match self.kind() {
                T::Lt => CmpOp::Lt,
                T::Gt => CmpOp::Gt,
                T::Le => CmpOp::Le,
                T::Ge => CmpOp::Ge,
                T::Assign => CmpOp::Eq,
                T::Ne => CmpOp::Ne,
                _ => return Ok(lhs),
            };
            self.bump();
            let rhs = self.cond_primary()?;
            let span = lhs.span.to(rhs.span);
            lhs = Expr {
                kind: ExprKind::Compare(op, Box::new(lhs), Box::new(rhs)),
                span,
            };
        }
    }

    fn cond_primary(&mut self) -> PResult<Expr> {
        let start = self.peek().span;
        match self.kind() {
            T::KwNot => {
                self.bump();
                let e = self.nested(Self::cond_primary)?;
                let span = start.to(e.span);
                Ok(Expr {
                    kind: ExprKind::Not(Box::new(e)),
                    span,
                })
            }
            T::LParen => {
                // In a condition a parenthesis always opens a sub-condition, as in the original.
                self.bump();
                let mut e = self.nested(Self::condition)?;
                let end = self.expect(T::RParen, "Right parenthes expected")?.span;
                Ok(Expr {
                    kind: e.take_kind(),
                    span: start.to(end),
                })
            }
            _ => self.expr(),
        }
    }

    // ---- expressions ----

    /// An expression: HyperFun's three binary levels (`+ - | & \\ @`, then `* /`, then `^`, each left
    /// to right, as in the original) by precedence climbing, so that a parenthesis costs the stack one
    /// call of this instead of one per level.
    fn expr(&mut self) -> PResult<Expr> {
        self.binary(1)
    }

    /// Operators of precedence `min` and above, with their operands.
    fn binary(&mut self, min: u8) -> PResult<Expr> {
        let mut lhs = self.unary()?;
        // Which operator kinds this chain has seen, to warn where CSG and arithmetic mix unparenthesised.
        let mut first_csg: Option<Span> = None;
        let mut first_arith: Option<Span> = None;
        let mut warned = false;
        loop {
            let t = self.peek();
            let (op, prec) = match t.kind {
                T::Plus => (BinOp::Add, 1),
                T::Minus => (BinOp::Sub, 1),
                T::Pipe => (BinOp::Union, 1),
                T::Amp => (BinOp::Inter, 1),
                T::Backslash => (BinOp::Diff, 1),
                T::At => (BinOp::Cart, 1),
                T::Star => (BinOp::Mul, 2),
                T::Slash => (BinOp::Div, 2),
                T::Caret => (BinOp::Pow, 3),
                _ => return Ok(lhs),
            };
            if prec < min {
                return Ok(lhs);
            }
            self.bump();
            if prec == 1 {
                let is_csg = !matches!(op, BinOp::Add | BinOp::Sub);
                let (mine, other) = if is_csg {
                    (&mut first_csg, first_arith)
                } else {
                    (&mut first_arith, first_csg)
                };
                if mine.is_none() {
                    *mine = Some(t.span);
                }
                if let (Some(o), false) = (other, warned) {
                    warned = true;
                    self.warn_mixed_operators(t, o);
                }
            }
            // A `^` meets its left operand here only as a sign's operand or a chain of `^`: a lower
            // operator's right operand takes the `^` with it.
            if op == BinOp::Pow
                && matches!(lhs.kind, ExprKind::Neg(_))
                && self.text.as_bytes()[lhs.span.start as usize] != b'('
            {
                self.warn_negated_base(t.span, lhs.span);
            }
            let rhs = self.binary(prec + 1)?;
            let span = lhs.span.to(rhs.span);
            lhs = Expr {
                kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
                span,
            };
        }
    }

    #[cold]
    #[inline(never)]
    fn warn_mixed_operators(&mut self, t: Token, other: Span) {
        let other_text = self.text[other.range()].to_string();
        let this_text = self.text_of(t).to_string();
        self.report(
            Diagnostic::warning(
                t.span,
                format!(
                    "`{this_text}` and `{other_text}` share one precedence level in HyperFun: \
                     this reads left to right"
                ),
            )
            .with_label(other, "the earlier operator applies first")
            .with_hint("add parentheses to say which operation comes first"),
        );
    }

    #[cold]
    #[inline(never)]
    fn warn_negated_base(&mut self, caret: Span, base: Span) {
        self.report(
            Diagnostic::warning(caret, "a leading `-` or `~` binds tighter than `^` in HyperFun")
                .with_label(base, "this is negated first, then raised to the power")
                .with_hint("`-x[1]^2` is `(-x[1])^2`; write `0 - x[1]^2` or `-(x[1]^2)` for the negative square"),
        );
    }

    /// Signs, then a primary. The signs are a loop, not a recursion, but each is a level of nesting.
    fn unary(&mut self) -> PResult<Expr> {
        let mut signs: Vec<Token> = Vec::new();
        let mut failed = None;
        while matches!(self.kind(), T::Minus | T::Tilde | T::Plus) {
            if self.expr_depth >= MAX_EXPR_DEPTH {
                failed = Some(self.too_deep_expression());
                break;
            }
            self.expr_depth += 1;
            signs.push(self.bump());
        }
        let inner = match failed {
            Some(f) => Err(f),
            None => self.primary(),
        };
        self.expr_depth -= signs.len() as u32;
        let mut e = inner?;
        for t in signs.iter().rev() {
            let span = t.span.to(e.span);
            e = if t.kind == T::Plus {
                Expr {
                    kind: e.take_kind(),
                    span,
                }
            } else {
                Expr {
                    kind: ExprKind::Neg(Box::new(e)),
                    span,
                }
            };
        }
        Ok(e)
    }

    fn primary(&mut self) -> PResult<Expr> {
        let t = self.peek();
        match t.kind {
            T::Number => {
                self.bump();
                Ok(Expr {
                    kind: ExprKind::Number(t.value),
                    span: t.span,
                })
            }
            T::LParen => {
                self.bump();
                let mut e = self.nested(Self::expr)?;
                let end = self.expect(T::RParen, "Right parenthes expected")?.span;
                Ok(Expr {
                    kind: e.take_kind(),
                    span: t.span.to(end),
                })
            }
            T::Ident => self.name_expr(),
            _ => Err(self.expected_expression()),
        }
    }

    #[cold]
    #[inline(never)]
    fn expected_expression(&mut self) -> Fail {
        let found = self.found();
        self.error_here(
            format!("expected an expression, found {found}"),
            "Expression expected",
        )
    }

    fn name_expr(&mut self) -> PResult<Expr> {
        let t = self.bump();
        let lower = self.lower(t);
        if let Some(f) = builtins::lookup(&lower) {
            return self.call(t, f);
        }
        if let Some(f) = builtins::lookup_unsupported(&lower) {
            return Err(self.unsupported(t, f));
        }
        if let Some((array, _)) = self.array_named(&lower) {
            if self.kind() != T::LBracket {
                return Err(self.array_without_bracket(&lower));
            }
            self.bump();
            // `x[1]` is not nesting: a number index costs no level.
            let index = if self.kind() == T::Number && self.nth_kind(1) == T::RBracket {
                self.primary()?
            } else {
                self.nested(Self::expr)?
            };
            let end = self.expect(T::RBracket, "Right bracket expected")?.span;
            return Ok(Expr {
                kind: ExprKind::Index(array, Box::new(index)),
                span: t.span.to(end),
            });
        }
        if self.scope.assigned.contains(&lower) {
            return Ok(Expr {
                kind: ExprKind::Var(Name {
                    text: lower,
                    span: t.span,
                }),
                span: t.span,
            });
        }
        if let Some(i) = self.objects.iter().position(|o| o.name == lower) {
            return self.object_call(t, i);
        }
        Err(self.unassigned(t, &lower))
    }

    #[cold]
    #[inline(never)]
    fn unsupported(&mut self, t: Token, f: &str) -> Fail {
        self.report(
            Diagnostic::error(t.span, format!("`{f}` is not supported by hypercast"))
                .with_hint("hfR calls back into R; it exists only in the R package"),
        );
        Fail
    }

    #[cold]
    #[inline(never)]
    fn array_without_bracket(&mut self, lower: &str) -> Fail {
        let found = self.found();
        self.error_here(
            format!("expected `[` after the array `{lower}`, found {found}"),
            "Left bracket expected",
        )
        .hint_last(
            self,
            "an array is read one element at a time, as `name[index]`",
        )
    }

    #[cold]
    #[inline(never)]
    fn unassigned(&mut self, t: Token, lower: &str) -> Fail {
        let msg = if lower == self.scope.body_name {
            format!("the object's own name `{lower}` can't be read inside its body")
        } else {
            format!("`{}` is used before it is assigned", self.text_of(t))
        };
        let mut d = Diagnostic::error(t.span, msg)
            .with_original("Unassigned identificator used in expression");
        if self.kind() == T::LParen {
            d = d.with_hint(format!(
                "there is no function or earlier object named `{lower}`; an object can only call objects defined above it"
            ));
        }
        self.report(d);
        Fail
    }

    fn call(&mut self, name: Token, f: &'static builtins::FuncInfo) -> PResult<Expr> {
        if self.kind() != T::LParen {
            return Err(self.call_without_paren(f));
        }
        self.bump();
        let n = f.params.len();
        let mut args = Vec::with_capacity(n);
        for (i, param) in f.params.iter().enumerate() {
            args.push(self.call_arg(f, i, *param)?);
            if i + 1 < n {
                if self.kind() == T::RParen {
                    return Err(self.too_few_arguments(f, i + 1));
                }
                self.expect(T::Comma, "Comma expected")?;
            }
        }
        let end = self.peek().span;
        if self.kind() != T::RParen {
            return Err(self.call_not_closed(f, end));
        }
        self.bump();
        Ok(Expr {
            kind: ExprKind::Call(f.func, args),
            span: name.span.to(end),
        })
    }

    #[cold]
    #[inline(never)]
    fn call_without_paren(&mut self, f: &builtins::FuncInfo) -> Fail {
        let found = self.found();
        self.error_here(
            format!(
                "expected `(` after the function `{}`, found {found}",
                f.name
            ),
            "Left parenthes expected",
        )
    }

    #[cold]
    #[inline(never)]
    fn too_few_arguments(&mut self, f: &builtins::FuncInfo, given: usize) -> Fail {
        let span = self.peek().span;
        self.report(
            Diagnostic::error(
                span,
                format!(
                    "`{}` takes {}, but {} given",
                    f.name,
                    plural(f.params.len(), "argument"),
                    match given {
                        1 => "1 was".to_string(),
                        k => format!("{k} were"),
                    }
                ),
            )
            .with_hint(signature(f))
            .with_original("Comma expected"),
        );
        Fail
    }

    #[cold]
    #[inline(never)]
    fn call_not_closed(&mut self, f: &builtins::FuncInfo, end: Span) -> Fail {
        let msg = if self.kind() == T::Comma {
            format!(
                "`{}` takes {}, but more were given",
                f.name,
                plural(f.params.len(), "argument")
            )
        } else {
            let found = self.found();
            format!(
                "expected `)` to end the call of `{}`, found {found}",
                f.name
            )
        };
        let mut d = Diagnostic::error(end, msg).with_original("Right parenthes expected");
        if self.kind() == T::Comma {
            d = d.with_hint(signature(f));
        }
        self.report(d);
        Fail
    }

    fn call_arg(&mut self, f: &builtins::FuncInfo, i: usize, param: Param) -> PResult<CallArg> {
        let func = f.name;
        match param {
            Param::Real => Ok(CallArg::Real(self.nested(Self::expr)?)),
            Param::Str => {
                let t = self.peek();
                if t.kind != T::Str {
                    let found = self.found();
                    return Err(self.error_here(
                        format!(
                            "argument {} of `{func}` must be a string in quotes, as in `{}`, found \
                             {found}",
                            i + 1,
                            f.signature()
                        ),
                        "Error in argument in function call",
                    ));
                }
                self.bump();
                let text = &self.text[t.span.start as usize + 1..t.span.end as usize - 1];
                Ok(CallArg::Str(text.to_string(), t.span))
            }
            Param::Array => {
                let (array, span, _) = self.array_arg(func, i, &|| f.signature())?;
                Ok(CallArg::Array(array, span))
            }
        }
    }

    // Out of line: not on the path that nesting repeats (see `too_deep_expression`).
    #[inline(never)]
    /// An array argument; `like` gives the call written out for the messages.
    fn array_arg(
        &mut self,
        func: &str,
        i: usize,
        like: &dyn Fn() -> String,
    ) -> PResult<(ArrayName, Span, u32)> {
        let t = self.peek();
        if t.kind != T::Ident {
            let found = self.found();
            return Err(self.error_here(
                format!(
                    "argument {} of `{func}` must be the name of an array, as in `{}`, found {found}",
                    i + 1,
                    like()
                ),
                "Error in argument in function call",
            ));
        }
        let lower = self.lower(t);
        match self.array_named(&lower) {
            Some((array, len)) => {
                self.bump();
                Ok((array, t.span, len))
            }
            None => {
                let span = t.span;
                let d = Diagnostic::error(
                    span,
                    format!(
                        "argument {} of `{func}` must be the name of an array, as in `{}`, and `{}` is \
                         not one",
                        i + 1,
                        like(),
                        self.text_of(t)
                    ),
                )
                .with_hint("arrays are `x`, `a`, `s` and those declared with `array name[N];`")
                .with_original("Only array name expected");
                self.report(d);
                Err(Fail)
            }
        }
    }

    // Out of line: not on the path that nesting repeats (see `too_deep_expression`).
    #[inline(never)]
    fn object_call(&mut self, name: Token, callee: usize) -> PResult<Expr> {
        let cname = self.objects[callee].name.clone();
        let depth = self.objects[callee].depth;
        if depth >= MAX_CALL_DEPTH {
            self.report(
                Diagnostic::error(
                    name.span,
                    format!("objects call one another more than {MAX_CALL_DEPTH} deep here"),
                )
                .with_hint(format!(
                    "`{cname}` starts a chain of {depth} object calls; call an earlier object of the chain instead"
                )),
            );
            return Err(Fail);
        }
        self.scope.callee_depth = self.scope.callee_depth.max(depth);
        if self.kind() != T::LParen {
            let found = self.found();
            return Err(self
                .error_here(
                    format!("expected `(` after the object `{cname}`, found {found}"),
                    "Left parenthes expected",
                )
                .hint_last(
                    self,
                    format!("an object is called with its arrays: `{cname}(x, a)`"),
                ));
        }
        self.bump();
        let dims = [
            self.objects[callee].x_dim,
            self.objects[callee].a_dim,
            self.objects[callee].s_dim,
        ];
        let roles = ["x", "a", "s"];
        let mut args = Vec::new();
        // An `s` of one element (the default) may be left out of the call.
        let with_s = dims[2] != 1;
        let like = || format!("{cname}(x, a{})", if with_s { ", s" } else { "" });
        for i in 0..3 {
            let (array, span, len) = self.array_arg(&cname, i, &like)?;
            if len != dims[i] {
                self.report(
                    Diagnostic::error(
                        span,
                        format!(
                            "`{cname}` takes an array of {} elements as its `{}`, and this one has {len}",
                            dims[i], roles[i]
                        ),
                    )
                    .with_original("Wrong number of items in array"),
                );
                return Err(Fail);
            }
            args.push((array, span));
            if i == 1 && self.kind() == T::RParen {
                if dims[2] != 1 {
                    let span = self.peek().span;
                    self.report(
                        Diagnostic::error(
                            span,
                            format!(
                                "`{cname}` has an `s` array of {} elements, so it must be called with three arrays",
                                dims[2]
                            ),
                        )
                        .with_original("Wrong number of items in array"),
                    );
                    return Err(Fail);
                }
                break;
            }
            if i < 2 {
                self.expect(T::Comma, "Comma expected")?;
            }
        }
        let end = self.expect(T::RParen, "Right parenthes expected")?.span;
        Ok(Expr {
            kind: ExprKind::Object(callee as u32, args),
            span: name.span.to(end),
        })
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Block {
    Object,
    Then,
    Else,
    Loop,
}

fn plural(n: usize, what: &str) -> String {
    if n == 1 {
        format!("1 {what}")
    } else {
        format!("{n} {what}s")
    }
}

fn header_hint() -> &'static str {
    "an object header reads `name(x[3], a[1])`, or `name(x[3], a[1], s[N])` with attributes"
}

/// The call written out, and which of its arguments are arrays or strings (the rest are numbers).
fn signature(f: &builtins::FuncInfo) -> String {
    let of = |kind: Param| -> Vec<String> {
        f.params
            .iter()
            .zip(f.args)
            .filter(|(p, _)| **p == kind)
            .map(|(_, a)| format!("`{a}`"))
            .collect()
    };
    let mut kinds = Vec::new();
    for (kind, one, many) in [
        (Param::Array, "is an array", "are arrays"),
        (Param::Str, "is a string", "are strings"),
    ] {
        let names = of(kind);
        if let Some((last, rest)) = names.split_last() {
            let list = if rest.is_empty() {
                last.clone()
            } else {
                format!("{} and {last}", rest.join(", "))
            };
            kinds.push(format!(
                "{list} {}",
                if rest.is_empty() { one } else { many }
            ));
        }
    }
    let reals = f.params.iter().filter(|p| **p == Param::Real).count();
    if !kinds.is_empty() && reals > 0 {
        kinds.push(
            if reals == 1 {
                "the other is a number"
            } else {
                "the others are numbers"
            }
            .into(),
        );
    }
    if kinds.is_empty() {
        format!("`{}`", f.signature())
    } else {
        format!("`{}`: {}", f.signature(), kinds.join(", "))
    }
}

trait HintLast {
    /// Adds a hint to the diagnostic just reported for this failure.
    fn hint_last(self, p: &mut Parser<'_>, hint: impl Into<String>) -> Fail;
}

impl HintLast for Fail {
    fn hint_last(self, p: &mut Parser<'_>, hint: impl Into<String>) -> Fail {
        if let (true, Some(d)) = (p.last_kept, p.diags.last_mut()) {
            if d.hint.is_none() {
                d.hint = Some(hint.into());
            }
        }
        self
    }
}
