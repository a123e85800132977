//! Generated WGSL, checked without a GPU: every model of the corpus, the tour and the examples yields a
//! shader that naga validates, and a shader holds no library function its model does not call.

use crate::common;

use hypercast::builtins::{Group, FUNCS};
use hypercast::codegen::{self, wgsl};
use hypercast::hyperfun::{compile, Options};
use hypercast::render::raycast;
use std::path::PathBuf;

fn models() -> Vec<PathBuf> {
    let mut v = common::hf_files(&common::examples_dir());
    if let Some(shared) = common::shared_dir() {
        v.extend(common::hf_files(&shared.join("hyperfun/models")));
        v.extend(common::hf_files(&shared.join("hyperfun/tour")));
    }
    v
}

/// Every object of a file, each as the rendered one.
fn programs(path: &PathBuf) -> Vec<(String, hypercast::ir::Program)> {
    let text = std::fs::read_to_string(path).unwrap();
    let Some(p) = compile(&text, &Options::default()).program else {
        return Vec::new();
    };
    p.objects
        .iter()
        .filter_map(|o| {
            let c = compile(
                &text,
                &Options {
                    object: Some(o.name.clone()),
                },
            );
            c.program.map(|p| (o.name.clone(), p))
        })
        .collect()
}

#[test]
fn every_model_yields_wgsl_that_naga_validates() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for path in models() {
        for (object, program) in programs(&path) {
            // With the numbers in the text, and lifted into the constants block.
            let lifted = wgsl::generate_lifted(&program);
            for model in std::iter::once(wgsl::generate(&program)).chain(lifted) {
                let source = format!("{}{}", model.source, raycast());
                checked += 1;
                if let Err(e) = codegen::validate(&source) {
                    failures.push(format!("{} ({object}):\n{}", path.display(), e.message));
                }
            }
        }
    }
    assert!(checked >= 14, "only {checked} programs");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn shaders_hold_only_the_library_functions_their_model_calls() {
    let library: Vec<_> = FUNCS.iter().filter(|f| f.group != Group::Math).collect();
    let mut checked = 0;
    for path in models() {
        for (object, program) in programs(&path) {
            let model = wgsl::generate(&program);
            for f in &library {
                let def = format!("fn {}(", wgsl::wgsl_name(f.func));
                let defined = model.source.contains(&def);
                let used = model.used.contains(&f.func);
                assert_eq!(
                    defined,
                    used,
                    "{} ({object}): {} defined={defined} used={used}",
                    path.display(),
                    f.name
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 14);
}

#[test]
fn the_library_implements_every_table_entry() {
    let mut names = wgsl::library_function_names();
    names.sort();
    let mut want: Vec<&str> = FUNCS
        .iter()
        .filter(|f| f.group != Group::Math)
        .map(|f| f.name)
        .collect();
    want.sort();
    assert_eq!(names, want);
}

#[test]
fn hyperfun_names_never_reach_wgsl_unprefixed() {
    // Every name WGSL reserves or predeclares that HyperFun allows as a variable or an object.
    let text = "fn(x[3], a[1]) { let = 1; var = 2; return = 3; f32 = 4; vec3 = let + var; loop2 = return; fn = f32 * vec3 - loop2; }\n\
                my_model(x[3], a[1]) { struct = fn(x, a); my_model = struct; }\n";
    let program = compile(text, &Options::default())
        .program
        .expect("compiles");
    let model = wgsl::generate(&program);
    codegen::validate(&format!("{}{}", model.source, raycast())).unwrap();
    // The names appear only behind our prefixes.
    for name in ["let", "var", "return", "f32", "vec3", "struct"] {
        assert!(
            model.source.contains(&format!("_{name}: f32 = ")),
            "no prefixed `{name}`"
        );
        for bad in [
            format!("var {name}:"),
            format!("let {name}:"),
            format!("\n    {name} = "),
        ] {
            assert!(!model.source.contains(&bad), "{bad:?} in the WGSL");
        }
    }
}

#[test]
fn a_rejected_shader_is_reported_at_the_hyperfun_line() {
    let text = "m(x[3], a[1])\n{\n  r = sqrt(x[1]*x[1] + x[2]*x[2]);\n  m = 1 - r;\n}\n";
    let program = compile(text, &Options::default()).program.unwrap();
    let model = wgsl::generate(&program);
    // Force a rejection: break the WGSL that line 3's `sqrt` became, as a codegen bug would.
    let mut broken = model.clone();
    broken.source = broken.source.replacen("hf_sqrt(t", "hf_sqrt_missing(t", 1);
    assert_ne!(broken.source, model.source);
    let err = codegen::validate(&format!("{}{}", broken.source, raycast())).unwrap_err();
    let d = codegen::diagnostic(&broken, &err);
    let lc = hypercast::diag::LineIndex::new(text).line_col(text, d.span.start);
    assert_eq!(lc.line, 3, "{d:?}");
    assert!(d.hint.unwrap().contains("hf_sqrt_missing"));
}

#[test]
fn lifted_numbers_leave_one_shader_per_shape() {
    let text = "m(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 1];\n  m = hfSphere(x, c, 1.5) | x[3] + 0.25;\n}\n";
    let lifted =
        |t: &str| wgsl::generate_lifted(&compile(t, &Options::default()).program.unwrap()).unwrap();
    let base = lifted(text);
    assert_eq!(base.constants, vec![0.0, 0.0, 1.0, 0.25, 1.5]);
    let numbers = lifted(&text.replace("1.5", "2").replace("0.25", "3.5"));
    assert_eq!(numbers.source, base.source, "only numbers changed");
    assert_eq!(numbers.constants, vec![0.0, 0.0, 1.0, 3.5, 2.0]);
    assert_ne!(
        lifted(&text.replace("| x[3]", "& x[3]")).source,
        base.source,
        "a changed operation is another shape"
    );
    // The interval form reads the very numbers the point form lifted, in the same order, even where
    // an element is written at a number index (`s[2] = ...`: that number is an index, not lifted).
    let reads = |src: &str, pat: &str| -> Vec<u32> {
        src.match_indices(pat)
            .filter_map(|(i, _)| {
                let rest = &src[i + pat.len()..];
                rest[..rest.find('u')?].parse().ok()
            })
            .collect()
    };
    for path in models() {
        for (object, program) in programs(&path) {
            let Some(m) = wgsl::generate_lifted(&program) else {
                continue;
            };
            let (point, interval) = m.source.split_at(m.source.find("fn hfi_obj").unwrap());
            let point_reads = reads(point, "hf_k(");
            let mut each = point_reads.clone();
            each.sort_unstable();
            let want: Vec<u32> = (0..m.constants.len() as u32).collect();
            assert_eq!(each, want, "{} {object}", path.display());
            // The same numbers at the same places of the text: the interval form's reads, in text
            // order, are the point form's, but for a comparison's interval naming each operand twice
            // (`hfi_cmp(hfi_lt(a, b), a, b)`) and a twin's call, which gives up without its arguments.
            let mut interval_reads = reads(interval, "hfi_k(hf_k(");
            interval_reads.dedup();
            let mut rest = point_reads.iter();
            assert!(
                interval_reads.iter().all(|k| rest.any(|p| p == k)),
                "{} {object}: {interval_reads:?} is not in {point_reads:?}",
                path.display()
            );
        }
    }
    // No number in the text: nothing to lift.
    let none = compile("m(x[3], a[1]) { m = x[1]; }", &Options::default())
        .program
        .unwrap();
    assert!(wgsl::generate_lifted(&none).is_none());
}

#[test]
fn the_shading_pass_validates_without_a_model() {
    // The shading pass is built once per device, before any model: it must need nothing from a model's
    // shader (the prelude, the library, the ray caster's functions).
    codegen::validate(hypercast::render::SHADE).unwrap();
}

/// The WGSL of every example, point, interval and slope forms, the preludes left out (they are files of their own), so that a change of
/// codegen or of the library shows as a diff in `tests/snapshots/wgsl/`.
#[test]
fn wgsl_of_the_examples_is_as_reviewed() {
    let mut errors = Vec::new();
    for path in common::hf_files(&common::examples_dir()) {
        let text = std::fs::read_to_string(&path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let source = wgsl::generate(&program).source;
        assert!(
            source.contains(wgsl::PRELUDE),
            "the prelude is emitted whole"
        );
        assert!(source.contains(wgsl::INTERVAL_PRELUDE));
        assert!(source.contains(wgsl::DUAL_PRELUDE));
        let shown = source
            .replacen(wgsl::PRELUDE, "// (shaders/prelude.wgsl)\n", 1)
            .replacen(wgsl::INTERVAL_PRELUDE, "// (shaders/interval.wgsl)\n", 1)
            .replacen(wgsl::DUAL_PRELUDE, "// (shaders/dual.wgsl)\n", 1);
        let name = path.file_stem().unwrap().to_string_lossy();
        errors.extend(common::snapshot(&format!("wgsl/example_{name}.wgsl"), &shown).err());
    }
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

/// A few library functions as the tracer prints them from the one library: straight-line code, a
/// guard, a loop over an array, a space mapping's writes, a loop with an exit.
#[test]
fn printed_library_functions_are_as_reviewed() {
    use hypercast::builtins::Func;
    use hypercast::codegen::trace;
    let mut errors = Vec::new();
    for f in [
        Func::Sphere,
        Func::Block,
        Func::ConvPoint,
        Func::SpaceMapCubic,
        Func::DEllipsoid,
    ] {
        let printed = trace::print(f).expect("generic");
        errors.extend(
            common::snapshot(
                &format!("wgsl/printed_{}.wgsl", f.info().snake),
                &printed.text,
            )
            .err(),
        );
    }
    assert!(
        trace::print(Func::Sawtooth).is_none(),
        "a twin is not printed"
    );
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

/// The bindings the shaders declare are the ones the render module names (`render::modes`,
/// `render::SHADE_INPUTS`), and each mode's entry point is there: naga reads them back.
#[test]
fn shader_bindings_and_entry_points_are_the_named_ones() {
    use hypercast::render::modes::{
        ATTRIBUTES_ENTRY, ATTR_STATS, CONSTANTS, PARAMS, SPECS, TILES, TILES_ENTRY,
    };
    fn bindings(source: &str) -> (naga::Module, Vec<(String, u32)>) {
        let module = naga::front::wgsl::parse_str(source).unwrap();
        let mut b: Vec<(String, u32)> = module
            .global_variables
            .iter()
            .filter_map(|(_, g)| Some((g.name.clone()?, g.binding.as_ref()?.binding)))
            .collect();
        b.sort();
        (module, b)
    }
    let sorted = |mut v: Vec<(String, u32)>| {
        v.sort();
        v
    };
    let program = compile(
        "m(x[3], a[1]) { m = hfSphere(x, a, 1.5); }",
        &Options::default(),
    )
    .program
    .unwrap();
    let lifted = wgsl::generate_lifted(&program).expect("a sphere has numbers to lift");
    let (module, got) = bindings(&format!("{}{}", lifted.source, raycast()));
    let want = sorted(
        [PARAMS, CONSTANTS, TILES, ATTR_STATS]
            .into_iter()
            .chain(SPECS.iter().filter_map(|s| s.input.map(|i| i.binding())))
            .map(|b| (b.name.to_string(), b.index))
            .collect(),
    );
    assert_eq!(got, want);
    for entry in [TILES_ENTRY, ATTRIBUTES_ENTRY] {
        assert!(
            module.entry_points.iter().any(|e| e.name == entry),
            "{entry}"
        );
    }
    for spec in &SPECS {
        assert!(
            module.entry_points.iter().any(|e| e.name == spec.entry),
            "{} has no entry point {}",
            spec.mode.name(),
            spec.entry
        );
    }
    let (_, shade) = bindings(hypercast::render::SHADE);
    let want = sorted(
        std::iter::once(PARAMS)
            .chain(hypercast::render::SHADE_INPUTS.iter().map(|(_, b)| *b))
            .map(|b| (b.name.to_string(), b.index))
            .collect(),
    );
    assert_eq!(shade, want);
}
