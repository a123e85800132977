//! The stable text dump of the IR, for our examples and some real models. Run with `UPDATE_SNAPSHOTS=1`
//! to rewrite `tests/snapshots/ir/`, then review the diff.

use crate::common;

use hypercast::hyperfun::{compile, Options};
use std::path::Path;

fn check(name: &str, path: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(path).unwrap();
    let compiled = compile(&text, &Options::default());
    let Some(program) = compiled.program else {
        return Err(format!(
            "{name}: does not compile: {:?}",
            compiled.first_error()
        ));
    };
    common::snapshot(&format!("ir/{name}.txt"), &program.dump())
}

#[test]
fn examples() {
    let errors: Vec<String> = common::hf_files(&common::examples_dir())
        .iter()
        .filter_map(|p| {
            let name = format!("example_{}", p.file_stem().unwrap().to_string_lossy());
            check(&name, p).err()
        })
        .collect();
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

#[test]
fn real_models() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let models = shared.join("hyperfun/models");
    let mut errors = Vec::new();
    for m in [
        "hfr_csg",
        "hfr_generated_dice",
        "web_sample_superell_torus_soft",
        "java_EmpiricalHyperFun_default",
        "web_hfw_fsin2d",
    ] {
        errors.extend(check(m, &models.join(format!("{m}.hf"))).err());
    }
    errors.extend(
        check(
            "tour_ops_maps",
            &shared.join("hyperfun/tour/tour_ops_maps.hf"),
        )
        .err(),
    );
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}
