//! The render modes as data. A mode is its row in [`SPECS`] and its WGSL entry point: everything that
//! builds its pipeline, binds its inputs, names it in the UI and checks its shader reads the row.
//!
//! Every mode's pass leaves the same outputs (the surface and statistics targets of
//! [`super::frame`]), so modes compare pixel for pixel and all share the one shading pass; a mode with a
//! [`ModeSpec::shaded`] entry runs the shading pass's functions in its own pass where the frame has no
//! texture, view or attributes, and leaves the same colour.

use crate::scene::Mode;

/// A binding of group 0, named as the WGSL declares it (a test reads the shaders back with naga).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Binding {
    pub name: &'static str,
    pub index: u32,
}

/// The uniform block of `common.wgsl`, in every pass.
pub const PARAMS: Binding = Binding {
    name: "P",
    index: 0,
};
/// The model's numbers, for a model generated with them lifted (`codegen::wgsl::generate_lifted`).
pub const CONSTANTS: Binding = Binding {
    name: "hf_constants",
    index: 4,
};
/// The boxes of a culled fold's rows (`codegen::wgsl::ModelWgsl::cull`), when the model has one.
pub const BOXES: Binding = Binding {
    name: "hf_boxes",
    index: 6,
};
/// The model's folded runs' tables (`codegen::wgsl::ModelWgsl::tables`), when it has any.
pub const TABLES: Binding = Binding {
    name: "hf_tables",
    index: 5,
};

/// Per tile, where general mode's rays start (`shaders/tiles.wgsl`).
pub const TILES: Binding = Binding {
    name: "rc_tiles",
    index: 7,
};

/// The tile pass's entry point.
pub const TILES_ENTRY: &str = "fs_tiles";

/// The attribute pass's input: the model pass's statistics, for the hits' depths
/// (`shaders/attributes.wgsl`).
pub const ATTR_STATS: Binding = Binding {
    name: "attr_stats_t",
    index: 8,
};

/// The attribute pass's entry point.
pub const ATTRIBUTES_ENTRY: &str = "fs_attributes";

/// What a mode reads besides the uniform block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// One f32 per pixel, as a texture.
    PixelDepths(Binding),
    /// At most this many vec4 words, as a read-only storage block.
    Words(Binding, usize),
}

impl Input {
    pub fn binding(self) -> Binding {
        match self {
            Input::PixelDepths(b) | Input::Words(b, _) => b,
        }
    }
}

/// One render mode.
#[derive(Debug)]
pub struct ModeSpec {
    pub mode: Mode,
    /// The fragment entry point of its pass.
    pub entry: &'static str,
    /// Its WGSL, after `common.wgsl` and `raycast.wgsl` (general mode's is `raycast.wgsl` itself).
    pub shader: &'static str,
    pub input: Option<Input>,
    /// Built with the module, so that its errors are the model's compile errors; the others on first
    /// use, because each costs a full driver compile on a software adapter.
    pub eager: bool,
    /// Its name in the IDE.
    pub title: &'static str,
    /// Its pass reads the tile pass's starts ([`TILES`]).
    pub tiled: bool,
    /// The entry point of its pass with the shading in it, which writes the colour target too
    /// (`FsShaded`): a frame with no texture, view or attributes takes one pass instead of two.
    pub shaded: Option<&'static str>,
}

/// The modes, in the order of [`Mode`]'s variants.
pub static SPECS: [ModeSpec; 4] = [
    ModeSpec {
        mode: Mode::General,
        entry: "fs_main",
        shader: "",
        input: None,
        eager: true,
        title: "general",
        tiled: true,
        // Its shader is compiled again at every edit, and the lights would be a fifth of that.
        shaded: None,
    },
    ModeSpec {
        mode: Mode::Exact,
        entry: "fs_exact",
        shader: include_str!("../../shaders/modes/exact.wgsl"),
        input: Some(Input::PixelDepths(Binding {
            name: "exact_t",
            index: 1,
        })),
        eager: false,
        title: "exact roots",
        tiled: false,
        shaded: Some("fs_exact_shaded"),
    },
    ModeSpec {
        mode: Mode::Procedural,
        entry: "fs_procedural",
        shader: include_str!("../../shaders/modes/procedural.wgsl"),
        input: Some(Input::Words(
            Binding {
                name: "PR",
                index: 2,
            },
            crate::roots::solve::PROCEDURAL_WORDS,
        )),
        eager: false,
        title: "procedural roots",
        tiled: false,
        shaded: None,
    },
    ModeSpec {
        mode: Mode::Robust,
        entry: "fs_robust",
        shader: include_str!("../../shaders/modes/robust.wgsl"),
        input: None,
        eager: false,
        title: "robust",
        // Its dyadic walk skips empty space already: the tile pass took 10% of its evaluations away
        // and made its frames 5–10% slower (8×8 tiles; the paper's five models at 256² and 512²), and
        // with 4×4 tiles 13–19% and 7–27% slower (256²).
        tiled: false,
        shaded: None,
    },
];

impl ModeSpec {
    pub fn of(mode: Mode) -> &'static ModeSpec {
        &SPECS[mode as usize]
    }
}

/// A frame's data for its mode's [`Input`].
#[derive(Clone, Copy, Debug)]
pub enum ModeData<'a> {
    None,
    /// Row by row from the top (see [`crate::roots::encode`]).
    PixelDepths(&'a [f32]),
    /// The model packed by [`crate::roots::Solver::pack`].
    Words(&'a [[f32; 4]]),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_are_indexed_by_mode_and_name_distinct_entries_and_bindings() {
        for (i, s) in SPECS.iter().enumerate() {
            assert_eq!(s.mode as usize, i, "{:?}", s.mode);
            assert_eq!(ModeSpec::of(s.mode).entry, s.entry);
            assert!(s.eager == (s.mode == Mode::General));
        }
        assert_eq!(SPECS.len(), Mode::ALL.len());
        let mut bindings: Vec<u32> = SPECS
            .iter()
            .filter_map(|s| s.input.map(|i| i.binding().index))
            .chain([PARAMS.index, CONSTANTS.index, TILES.index])
            .collect();
        bindings.sort();
        bindings.dedup();
        assert_eq!(bindings.len(), 5, "each binding of the model pass once");
    }
}
