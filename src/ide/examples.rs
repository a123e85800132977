//! The example models bundled into the binary, so that the IDE opens on one from any folder.

/// (file name, text), alphabetical.
pub const EXAMPLES: &[(&str, &str)] = &[
    ("blend.hf", include_str!("../../examples/blend.hf")),
    (
        "convolution.hf",
        include_str!("../../examples/convolution.hf"),
    ),
    ("cup.hf", include_str!("../../examples/cup.hf")),
    ("flange.hf", include_str!("../../examples/flange.hf")),
    ("gyroid.hf", include_str!("../../examples/gyroid.hf")),
    ("noise.hf", include_str!("../../examples/noise.hf")),
    ("nut.hf", include_str!("../../examples/nut.hf")),
    ("painted.hf", include_str!("../../examples/painted.hf")),
    ("rabbit.hf", include_str!("../../examples/rabbit.hf")),
    ("sandbox.hf", include_str!("../../examples/sandbox.hf")),
    ("stand.hf", include_str!("../../examples/stand.hf")),
    ("superell.hf", include_str!("../../examples/superell.hf")),
    ("tapered.hf", include_str!("../../examples/tapered.hf")),
    ("torus.hf", include_str!("../../examples/torus.hf")),
    ("twisted.hf", include_str!("../../examples/twisted.hf")),
];

/// The one `hypercast` opens with when there is no file to open.
pub fn default_example() -> (&'static str, &'static str) {
    EXAMPLES
        .iter()
        .copied()
        .find(|(name, _)| *name == "torus.hf")
        .unwrap_or(EXAMPLES[0])
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_example_is_bundled() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
        let mut on_disk: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".hf"))
            .collect();
        on_disk.sort();
        let bundled: Vec<&str> = super::EXAMPLES.iter().map(|(n, _)| *n).collect();
        assert_eq!(on_disk, bundled);
        assert_eq!(super::default_example().0, "torus.hf");
    }
}
