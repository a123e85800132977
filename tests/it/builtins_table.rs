//! The builtins table against the stages that implement it: every entry parses with its argument kinds,
//! lowers to a call of that function, and evaluates on the CPU. (The evaluator's dispatch is an exhaustive
//! match, so an entry it lacks does not even compile; this test checks that each one is reachable from
//! HyperFun text.)

use hypercast::builtins::{Func, Group, Param, FUNCS};
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};

#[test]
fn every_table_entry_parses_lowers_and_evaluates() {
    for f in FUNCS {
        let args: Vec<String> = f
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| match (i, p) {
                (0, Param::Array) => "x".to_string(),
                (_, Param::Array) => format!("p{i}"),
                (_, Param::Real) => format!("{}", 0.5 + i as f64 * 0.25),
                (_, Param::Str) => "\"s\"".to_string(),
            })
            .collect();
        // Convolution surfaces take their primitive count from their last array (the kernel widths):
        // one primitive, with plenty of geometry in the other arrays.
        let last_array = f.params.iter().rposition(|p| *p == Param::Array);
        let conv = f.group == Group::Convolution;
        let len = |i: usize| if conv && Some(i) == last_array { 1 } else { 27 };
        let decls: Vec<String> = (1..f.params.len())
            .filter(|&i| f.params[i] == Param::Array)
            .map(|i| format!("p{i}[{}]", len(i)))
            .collect();
        let fills: Vec<String> = decls
            .iter()
            .map(|d| {
                let name = &d[..d.find('[').unwrap()];
                let n: usize = d[d.find('[').unwrap() + 1..d.len() - 1].parse().unwrap();
                let shift = name[1..].parse::<usize>().unwrap();
                // Point j's coordinate c, in {1, 1.5, ..., 3}: no three points are collinear, and each
                // array differs from the others.
                let vals: Vec<String> = (0..n)
                    .map(|k| {
                        if f.func == Func::ConvMesh && name == "p2" {
                            // Triangles (1, 2, 3), (1, 2, 3), ...: distinct vertex numbers.
                            return format!("{}", k % 3 + 1);
                        }
                        let (j, c) = (k / 3, k % 3);
                        format!(
                            "{}",
                            1.0 + ((j * 7 + c * 3 + j * c + shift) % 5) as f64 * 0.5
                        )
                    })
                    .collect();
                format!("{name} = [{}];", vals.join(", "))
            })
            .collect();
        let array_line = if decls.is_empty() {
            String::new()
        } else {
            format!("array {};", decls.join(", "))
        };
        let text = format!(
            "m(x[3], a[1])\n{{\n{array_line}\n{}\nv = {}({});\nm = v;\n}}\n",
            fills.join("\n"),
            f.name,
            args.join(", ")
        );
        let compiled = compile(&text, &Options::default());
        let program = compiled
            .program
            .unwrap_or_else(|| panic!("{}: {:?}\n{text}", f.name, compiled.diagnostics));
        assert_eq!(program.used_funcs(), vec![f.func], "{}", f.name);
        let tape = Tape::new(&program, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        let v = ev.eval(&[0.3, 0.2, 0.1]);
        // The batch path (lanes, for straight-line code like this) calls the library the same way.
        let cloud: Vec<[f64; 3]> = (0..20)
            .map(|i| [0.3, 0.2, 0.1 + 0.05 * (i % 7) as f64])
            .collect();
        let mut batch = vec![0.0; cloud.len()];
        ev.eval_batch(&cloud, &mut batch);
        for (p, b) in cloud.iter().zip(&batch) {
            assert_eq!(
                b.to_bits(),
                ev.eval(p).to_bits(),
                "{} batch differs at {p:?}",
                f.name
            );
        }
        // Every function yields a number at this ordinary point.
        assert!(!v.is_nan(), "{} gave NaN\n{text}", f.name);
    }
}

/// Every entry is either written once over the number trait (`library::generic`) or one of the twins
/// that ARCHITECTURE.md lists under "Twins"; each listed library twin has its hand-written WGSL, and
/// no generic function has any.
#[test]
fn every_entry_is_generic_or_a_listed_twin() {
    let arch =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/ARCHITECTURE.md")).unwrap();
    let start = arch
        .find("### Twins")
        .expect("ARCHITECTURE.md has a Twins section");
    let section = &arch[start..];
    let section = &section[..section[3..].find("\n#").map_or(section.len(), |i| i + 3)];
    // The names in backticks.
    let listed: Vec<&str> = section.split('`').skip(1).step_by(2).collect();
    let hand_written = hypercast::codegen::wgsl::hand_written_functions();
    let mut wrong = Vec::new();
    for f in FUNCS {
        let twin = listed.contains(&f.name);
        let generic = hypercast::library::generic(f.func);
        if twin == generic {
            wrong.push(format!(
                "{}: generic {generic}, listed as a twin {twin}",
                f.name
            ));
        }
        let wgsl_section = hand_written.contains(&f.name);
        if f.group != Group::Math && wgsl_section != twin {
            wrong.push(format!(
                "{}: hand-written WGSL {wgsl_section}, twin {twin}",
                f.name
            ));
        }
    }
    assert!(listed.len() >= 5, "{listed:?}");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
