//! The exact rendered text of every kind of error and warning, and the position of the first error, which
//! must be where the original interpreter reports it (LANGUAGE.md §12).
//!
//! Each case checks two things: the first error's `line:col` and the original's message, inline; and the
//! whole codespan rendering, against `tests/snapshots/diagnostics/NAME.txt`. Run with `UPDATE_SNAPSHOTS=1`
//! to rewrite the snapshots, then review the diff.

use crate::common;
use hypercast::diag::{render, LineIndex};
use hypercast::hyperfun::{compile, Options};

/// Wraps a body in a `my_model` object whose header is on line 1, so that body line N is file line N + 2.
fn body(stmts: &str) -> String {
    format!("my_model(x[3], a[1])\n{{\n{stmts}\n}}\n")
}

/// `first` is `"line:col: original message"` for the first error, or `"line:col: warning"` for a text with
/// warnings only.
fn check(name: &str, text: &str, first: &str) -> Result<(), String> {
    let compiled = compile(text, &Options::default());
    let rendered = render("model.hf", text, &compiled.diagnostics);
    let index = LineIndex::new(text);
    let got = match compiled.first_error() {
        Some(e) => format!(
            "{}: {}",
            index.line_col(text, e.span.start),
            e.original.unwrap_or("<no original message>")
        ),
        None => match compiled.diagnostics.first() {
            Some(w) => format!("{}: warning", index.line_col(text, w.span.start)),
            None => "no diagnostics".to_string(),
        },
    };
    if got != first {
        return Err(format!(
            "{name}: first diagnostic is `{got}`, expected `{first}`\n{rendered}"
        ));
    }
    if compiled.has_errors() == compiled.program.is_some() {
        return Err(format!(
            "{name}: a program must come out exactly when there is no error"
        ));
    }
    common::snapshot(&format!("diagnostics/{name}.txt"), &rendered)
}

#[test]
fn every_kind_of_error() {
    let o = |s: &str| s.to_string();
    let cases: Vec<(&str, String, &str)> = vec![
        // Files and headers.
        ("empty_file", o("-- nothing but a comment\n"), "2:1: Body name expected"),
        ("body_without_header", o("array c[3];\nc = [0, 0, 0];\nmy_model = hfSphere(x, c, 1);\n"), "1:1: Body name expected"),
        ("reserved_object_name", o("hfSphere(x[3], a[1]) { hfsphere = 1; }\n"), "1:1: Body name expected"),
        ("header_bracket_typo", o("Sphere([x[3], a[1])\n{\n  Sphere = 1;\n}\n"), "1:8: \"X\" expected"),
        ("header_missing_paren", o("m x[3], a[1]) { m = 1; }\n"), "1:3: Left parenthes expected"),
        ("header_wrong_a", o("m(x[3], b[1]) { m = 1; }\n"), "1:9: \"A\" expected"),
        ("header_wrong_s", o("m(x[3], a[1], t[2]) { m = 1; }\n"), "1:15: \"S\" expected"),
        ("header_size_not_number", o("m(x[n], a[1]) { m = 1; }\n"), "1:5: Real number expected"),
        ("header_missing_rbracket", o("m(x[3, a[1]) { m = 1; }\n"), "1:6: Right bracket expected"),
        ("header_missing_brace", o("m(x[3], a[1])\n  m = 1;\n}\n"), "2:3: Left brace expected"),
        ("duplicate_object", o("m(x[3], a[1]) { m = 1; }\nM(x[3], a[1]) { m = 2; }\n"), "2:1: Body name is not unique"),
        ("trailing_words", o("m(x[3], a[1]) { m = 1; }\ntrailing words\n"), "2:10: Left parenthes expected"),
        // Declarations.
        ("array_bad_name", body("array 3c[2];\nmy_model = 1;"), "3:7: Identifier expected"),
        ("array_size_zero", body("array c[0];\nmy_model = 1;"), "3:9: Array size must be greater zero"),
        ("array_declared_late", body("v = 1;\narray c[2];\nmy_model = v;"), "4:1: Body name expected"),
        // Statements.
        ("missing_semicolon", body("  v = x[1] + 1\n  my_model = v;"), "4:3: Semicolon expected"),
        ("missing_assign", body("v 3;\nmy_model = 1;"), "3:3: Assign mark expected"),
        ("missing_semicolon_before_a_statement", body("  v = x[1] + 1\n  w = v * 2;\n  my_model = w;"), "4:3: Semicolon expected"),
        ("undeclared_array_element", body("c[1] = 2;\nmy_model = 1;"), "3:2: Assign mark expected"),
        ("array_without_index", body("array c[2];\nc 1;\nmy_model = 1;"), "4:3: Left bracket or assign mark expected"),
        ("literal_array_expression", body("array c[3];\nc = [1, 2, 1+1];\nmy_model = 1;"), "4:13: Right bracket expected"),
        ("literal_array_too_short", body("array c[3];\nc = [1, 2];\nmy_model = 1;"), "4:10: Comma expected"),
        ("literal_array_too_long", body("array c[3];\nc = [1, 2, 3, 4];\nmy_model = 1;"), "4:13: Right bracket expected"),
        ("assign_coordinate", body("x[1] = 2;\nmy_model = x[1];"), "3:1: Body name expected"),
        ("builtin_as_variable", body("min = 3;\nmy_model = min;"), "3:1: Body name expected"),
        ("keyword_as_variable", body("loop = 1;\nmy_model = 1;"), "3:1: Body name expected"),
        ("empty_statement", body("v = 1;;\nmy_model = v;"), "3:7: Body name expected"),
        ("statement_after_result", body("my_model = 1;\nv = 2;"), "4:1: Right brace expected"),
        ("result_missing", body("v = 1;"), "4:1: Body name expected"),
        // Control flow.
        ("if_without_then", body("if x[1] > 0\n  v = 1;\nendif;\nmy_model = 1;"), "4:3: Reserved word \"then\" expected"),
        ("parenthesised_arithmetic_in_condition", body("v = 0;\nif (x[1]+1)*2 > 0 then v = 1; endif;\nmy_model = v;"), "4:12: Reserved word \"then\" expected"),
        ("xor_is_not_an_operator", body("v = 0;\nif x[1] > 0 xor x[2] > 0 then v = 1; endif;\nmy_model = v;"), "4:13: Reserved word \"then\" expected"),
        ("if_without_endif", body("v = 0;\nif x[1] > 0 then\n  v = 1;\nmy_model = v;"), "6:1: Reserved words \"else\" or \"endif\" expected"),
        ("else_without_endif", body("v = 0;\nif x[1] > 0 then v = 1;\nelse v = 2;\nmy_model = v;"), "6:1: Reserved word \"endif\" expected"),
        ("endif_without_semicolon", body("v = 0;\nif x[1] > 0 then v = 1; endif\nmy_model = v;"), "5:1: Semicolon expected"),
        ("while_without_loop", body("i = 0;\nwhile i < 3 i = i + 1; endloop;\nmy_model = i;"), "4:13: Reserved word \"loop\" expected"),
        ("while_without_endloop", body("i = 0;\nwhile i < 3 loop i = i + 1;\nmy_model = i;"), "5:1: Reserved word \"endloop\" expected"),
        // Expressions.
        ("expression_expected", body("v = ;\nmy_model = 1;"), "3:5: Expression expected"),
        ("illegal_character", body("v = x[1] # 2;\nmy_model = v;"), "3:10: Semicolon expected"),
        ("malformed_number", body("v = 1.5e;\nmy_model = v;"), "3:5: Expression expected"),
        ("unassigned_name", body("v = w + 1;\nmy_model = v;"), "3:5: Unassigned identificator used in expression"),
        ("own_name_in_body", body("v = my_model + 1;\nmy_model = v;"), "3:5: Unassigned identificator used in expression"),
        ("forward_object_call", o("m(x[3], a[1]) { m = later(x, a); }\nlater(x[3], a[1]) { later = 1; }\n"), "1:21: Unassigned identificator used in expression"),
        ("missing_rparen", body("v = (1 + 2;\nmy_model = v;"), "3:11: Right parenthes expected"),
        ("missing_index_bracket", body("v = x[1;\nmy_model = v;"), "3:8: Right bracket expected"),
        ("coordinate_without_index", body("v = x + 1;\nmy_model = v;"), "3:7: Left bracket expected"),
        ("function_without_parenthesis", body("v = sqrt 2;\nmy_model = v;"), "3:10: Left parenthes expected"),
        ("too_few_arguments", body("v = max(1);\nmy_model = v;"), "3:10: Comma expected"),
        ("too_many_arguments", body("v = sqrt(1, 2);\nmy_model = v;"), "3:11: Right parenthes expected"),
        ("scalar_as_array_argument", body("r = 1;\nv = hfSphere(x, r, 1);\nmy_model = v;"), "4:17: Only array name expected"),
        ("number_as_array_argument", body("v = hfSphere(x, 3, 1);\nmy_model = v;"), "3:17: Error in argument in function call"),
        ("unsupported_function", body("v = hfR(x, 1);\nmy_model = v;"), "3:5: <no original message>"),
        // Object calls.
        ("object_call_size_mismatch", o("m(x[3], a[1]) { m = 1; }\nn(x[3], a[1]) { array p[2]; p = [1, 2]; n = m(p, a); }\n"), "2:47: Wrong number of items in array"),
        ("object_call_needs_s", o("m(x[3], a[1], s[2]) { m = 1; }\nn(x[3], a[1]) { n = m(x, a); }\n"), "2:27: Wrong number of items in array"),
        ("object_call_scalar_argument", o("m(x[3], a[1]) { m = 1; }\nn(x[3], a[1]) { v = 2; n = m(x, v); }\n"), "2:33: Only array name expected"),
        // Warnings only.
        ("mixed_csg_and_arithmetic", body("my_model = x[1] | x[2] + 1;"), "3:24: warning"),
        // The attribute library's static overruns (ATTRIBUTES.md §5): a model of hfp's runs, with warnings.
        ("attribute_write_overrun", o("m(x[3], a[1], s[1])\n{\n  d = hfA_SetColor(1, s, 7, 8, 9);\n  m = 1;\n}\n"), "3:7: warning"),
        ("attribute_stray_store", body("array o[3], c[3], t[3];\no = [0, 0, 0];\nc = [1, 0, 0];\nt = [0, 0.5, 1];\nd = hfA_Circles(x, o, c, t);\nmy_model = 1;"), "7:5: warning"),
        ("attribute_checker_lengths", body("array b[3], o[3], c1[3], c2[2];\nb = [1, 1, 1];\no = [0, 0, 0];\nc1 = [1, 1, 1];\nc2 = [0, 0];\nd = hfA_CheckerBoard(x, b, b, o, c1, c2);\nmy_model = 1;"), "8:5: warning"),
        ("negation_binds_tighter_than_power", body("my_model = 1 + -x[1]^2;"), "3:21: warning"),
        ("misread_literal", body("my_model = x[1] - 1e-12;"), "3:19: warning"),
    ];
    let mut names: Vec<&str> = cases.iter().map(|c| c.0).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), cases.len(), "case names must be unique");
    let errors: Vec<String> = cases
        .iter()
        .filter_map(|(name, text, first)| check(name, text, first).err())
        .collect();
    assert!(errors.is_empty(), "{}", errors.join("\n\n"));
}

#[test]
fn every_error_in_a_file_is_reported() {
    let text = body("v = ;\nw = 1 +;\nc[1] = 2;\nmy_model = v + w;");
    let c = compile(&text, &Options::default());
    let lines: Vec<u32> = c
        .diagnostics
        .iter()
        .map(|d| LineIndex::new(&text).line_col(&text, d.span.start).line)
        .collect();
    assert_eq!(lines, vec![3, 4, 5]);
}
