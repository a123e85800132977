//! Every real model compiles, except the two published with errors, which fail exactly where the original
//! interpreter says (SOURCES.md).

use crate::common;

use hypercast::diag::LineIndex;
use hypercast::hyperfun::{compile, Options};

#[test]
fn good_models_compile_and_bad_ones_fail_where_the_original_does() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let bad = [
        (
            "web_gallery_infinity_yoshida.hf",
            "1:1",
            "Body name expected",
        ),
        ("web_bourke_HF_obj_sphere.hf", "1:8", "\"X\" expected"),
    ];
    let files = common::hf_files(&shared.join("hyperfun/models"));
    assert_eq!(files.len(), 23);
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let c = compile(&text, &Options::default());
        match bad.iter().find(|b| b.0 == name) {
            Some((_, at, original)) => {
                let e = c.first_error().unwrap_or_else(|| panic!("{name} compiled"));
                let lc = LineIndex::new(&text).line_col(&text, e.span.start);
                assert_eq!(
                    (lc.to_string().as_str(), e.original),
                    (*at, Some(*original)),
                    "{name}"
                );
            }
            None => assert!(c.program.is_some(), "{name}: {:?}", c.first_error()),
        }
    }
}

#[test]
fn every_tour_object_compiles() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let mut objects = 0;
    for path in common::hf_files(&shared.join("hyperfun/tour")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let c = compile(&text, &Options::default());
        let first = c.first_error().cloned();
        let p = c
            .program
            .unwrap_or_else(|| panic!("{}: {first:?}", path.display()));
        objects += p.objects.len();
    }
    // 61 library objects plus one `my_model` per file.
    assert_eq!(objects, 61 + 6);
}
