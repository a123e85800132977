//! WGSL generation: an [`ir::Program`] in, the model's WGSL functions and a source map out.
//!
//! The output is spliced into a host shader (the ray caster in `shaders/raycast.wgsl`), which provides three
//! functions the model calls: `hf_param(i: u32) -> f32` (the `a` array), `hf_loop_cap() -> u32` and
//! `hf_zero() -> u32` (0, from the parameter block: the bound of the chain barriers, see [`CHAIN_LIMIT`]). The
//! model's entry point is `fn hf_model(p: vec3<f32>) -> f32`; after it returns, `hf_status` bit 0 says
//! whether a `while` loop hit its cap.
//!
//! Layout and semantics mirror the CPU evaluator ([`crate::eval`]): every array lives in the private array
//! `hf_mem` at an offset fixed here, each object is one function over its static frame, a scalar assigned
//! once at the top of its body is a WGSL `let` and any other a `var` that starts as NaN, and every
//! expression node becomes one `let` in the evaluator's order (right to left), so that space mappings with
//! side effects act in the same order on both.
//!
//! No HyperFun name reaches the WGSL text except inside an identifier with our own prefix (`v3_name`), and
//! HyperFun names are `[a-z0-9_]`, so a model can't inject WGSL. Only the library functions (and their
//! helpers) that the model calls are emitted, the paper's "include only the used library functions": each
//! printed from the one library ([`super::trace`]), or a twin's hand-written section of
//! `shaders/library/`.

use super::trace;
use crate::builtins::{Func, Group, FUNCS};
use crate::ir::{self, Arg, ArrayRef, Expr, ExprId, ObjectId, Program, StmtKind};
use crate::ir::{BinOp, CmpOp};
use crate::span::Span;
use std::collections::{BTreeSet, HashMap};
use std::fmt::Write;
use std::sync::OnceLock;

pub const PRELUDE: &str = include_str!("../../shaders/prelude.wgsl");
/// The interval form's inclusion functions (`hfi_` names), after the prelude.
pub const INTERVAL_PRELUDE: &str = include_str!("../../shaders/interval.wgsl");
/// The slope form's dual intervals (`hfd_` names), after the interval prelude.
pub const DUAL_PRELUDE: &str = include_str!("../../shaders/dual.wgsl");
/// The hand-written WGSL library, in `// @fn`/`// @helper` sections: the twins and the helpers that
/// printed functions call.
pub const LIBRARY: &str = concat!(
    include_str!("../../shaders/library/helpers.wgsl"),
    include_str!("../../shaders/library/other.wgsl")
);

/// Generated WGSL for one model.
#[derive(Clone, Debug)]
pub struct ModelWgsl {
    /// The prelude, the used library sections and the model's functions.
    pub source: String,
    /// The HyperFun span each line of `source` came from (0-based line index), if any.
    pub line_spans: Vec<Option<Span>>,
    /// The library functions this model calls.
    pub used: Vec<Func>,
    /// With [`generate_lifted`], the model's numbers, read through `hf_k(i)` from the storage block at
    /// `@group(0) @binding(4)`; empty when the numbers are in the text.
    pub constants: Vec<f32>,
    /// The folded runs' tables (`ir::fold`), read from the storage buffer `hf_tables` at
    /// `@group(0) @binding(5)`, after the attribute library's Perlin tables where the model calls
    /// hfA_NoiseP or hfA_Turbulence (256 rows of gradient and permutation); empty (and the binding
    /// absent) when the model has neither.
    pub tables: Vec<f32>,
    /// The program, when the root has folds a ray culls: the renderer bounds their rows
    /// (`eval::cull::row_boxes`) for the scene's box and fills `hf_boxes` at `@group(0) @binding(6)`.
    pub cull: Option<std::sync::Arc<Program>>,
    /// Whether the rendered object assigns its `s` array: then a frame runs the attribute pass
    /// (`shaders/attributes.wgsl`), whose `s[1..3]` at each hit (`fn hf_attributes`) is the colour
    /// that the shading pass lights, as hfp's `-ct` colours a mesh.
    pub attributes: bool,
}

impl ModelWgsl {
    /// The HyperFun span behind the WGSL line holding byte `offset` of `self.source`.
    pub fn span_at(&self, offset: usize) -> Option<Span> {
        let line = self.source.get(..offset)?.matches('\n').count();
        self.line_spans.get(line).copied().flatten()
    }
}

/// One section of `shaders/library/`.
#[derive(Debug)]
struct Section {
    name: String,
    needs: Vec<String>,
    text: String,
}

/// The library file split into its `// @fn` and `// @helper` sections, in file order.
fn sections() -> &'static [Section] {
    static SECTIONS: OnceLock<Vec<Section>> = OnceLock::new();
    SECTIONS.get_or_init(|| parse_sections(LIBRARY))
}

fn parse_sections(text: &str) -> Vec<Section> {
    let mut out: Vec<Section> = Vec::new();
    let mut current: Option<Section> = None;
    for line in text.lines() {
        let t = line.trim();
        if let Some(name) = t
            .strip_prefix("// @fn ")
            .or_else(|| t.strip_prefix("// @helper "))
        {
            current = Some(Section {
                name: name.trim().to_string(),
                needs: Vec::new(),
                text: String::new(),
            });
        } else if t == "// @end" {
            out.extend(current.take());
        } else if let Some(cur) = current.as_mut() {
            if let Some(needs) = t.strip_prefix("// @needs ") {
                cur.needs
                    .extend(needs.split(',').map(|n| n.trim().to_string()));
            } else {
                cur.text.push_str(line);
                cur.text.push('\n');
            }
        }
    }
    out
}

/// The library functions that have WGSL: the hand-written sections of the twins, and every function
/// printed from the one library.
pub fn library_function_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = sections()
        .iter()
        .filter(|s| !s.name.starts_with("hf_lib"))
        .map(|s| s.name.as_str())
        .collect();
    names.extend(
        FUNCS
            .iter()
            .filter(|f| printed()[f.func as usize].is_some())
            .map(|f| f.name),
    );
    names
}

/// The names of the hand-written `// @fn` sections (the twins), for the test that keeps them apart
/// from the generic functions.
pub fn hand_written_functions() -> Vec<&'static str> {
    sections()
        .iter()
        .filter(|s| !s.name.starts_with("hf_lib"))
        .map(|s| s.name.as_str())
        .collect()
}

/// The WGSL function implementing a library function.
pub fn wgsl_name(f: Func) -> String {
    format!("hf_{}", f.info().snake)
}

struct Layout {
    /// Per object: base of x, a, s and each local array.
    frames: Vec<Option<Frame>>,
    size: u32,
    /// Every folded run's table, row-major, one after another in `hf_tables` ([`ModelWgsl::tables`]).
    tables: Vec<f32>,
}

#[derive(Clone)]
struct Frame {
    x: u32,
    a: u32,
    s: u32,
    arrays: Vec<u32>,
    /// Where each of the object's tables starts in `hf_tables`.
    tables: Vec<u32>,
}

impl Frame {
    fn base(&self, a: ArrayRef) -> u32 {
        match a {
            ArrayRef::X => self.x,
            ArrayRef::A => self.a,
            ArrayRef::S => self.s,
            ArrayRef::Local(i) => self.arrays[i as usize],
        }
    }
}

/// Memory slots and tables for `p`, which calls the library functions `used`.
fn layout(p: &Program, used: &[Func]) -> Layout {
    let mut frames = vec![None; p.objects.len()];
    let mut next = 0u32;
    let mut data = Vec::new();
    // The attribute library's Perlin tables lead `hf_tables` where a model calls for them (read by
    // `hf_lib_perlin_row`): a table read at a computed index wants a buffer, since an indexed WGSL
    // constant is copied into a local array at every read, which took lavapipe minutes to compile.
    if used
        .iter()
        .any(|f| matches!(f, Func::ANoiseP | Func::ATurbulence))
    {
        let t = crate::library::attributes::perlin();
        for (g, p) in t.g.iter().zip(t.p) {
            data.extend(g.iter().map(|&c| c as f32));
            data.push(f32::from(p));
        }
    }
    for id in p.reachable() {
        let o = &p.objects[id.0 as usize];
        let mut alloc = |n: u32| {
            let b = next;
            next += n;
            b
        };
        let x = alloc(o.x_dim);
        let a = alloc(o.a_dim);
        let s = alloc(o.s_dim);
        let arrays = o.arrays.iter().map(|arr| alloc(arr.len)).collect();
        let tables = o
            .tables
            .iter()
            .map(|t| {
                let base = data.len() as u32;
                // Rounded as a literal of the text would be, so a fold computes what its run did.
                data.extend(t.data.iter().map(|&v| v as f32));
                base
            })
            .collect();
        frames[id.0 as usize] = Some(Frame {
            x,
            a,
            s,
            arrays,
            tables,
        });
    }
    Layout {
        frames,
        size: next.max(1),
        tables: data,
    }
}

/// An f32 literal for WGSL. Values f32 can't hold finitely (overflow, NaN) are made at run time.
fn literal(v: f64) -> String {
    let f = v as f32;
    if f.is_nan() {
        "hf_nan()".to_string()
    } else if f.is_infinite() {
        if f > 0.0 {
            "hf_inf()".to_string()
        } else {
            "(-hf_inf())".to_string()
        }
    } else {
        let s = format!("{f:?}");
        if f < 0.0 {
            format!("({s})")
        } else {
            s
        }
    }
}

struct Emitter<'p> {
    program: &'p Program,
    layout: &'p Layout,
    /// The numbers lifted out of the text so far, when lifting.
    lifted: Option<Vec<f32>>,
    /// Emitting the interval form (`hfi_obj*`, over `vec2<f32>` intervals), which reads the numbers the
    /// point form lifted, in the same order: this is the next one.
    interval: Option<usize>,
    out: String,
    line_spans: Vec<Option<Span>>,
    /// The span attributed to lines written now.
    span: Option<Span>,
    indent: usize,
    /// Per object: how long a chain of operations its result ends (see [`CHAIN_LIMIT`]).
    result_depth: Vec<u32>,
    /// The root's tables whose folds a ray culls ([`ir::fold::cullable`]), in `hf_cull`'s order.
    culled: Vec<u32>,
    /// The root's calls whose terms a ray culls ([`ir::fold::term_culls`]): list `k` is the `k`-th,
    /// with its terms' numbers in `hf_tables`.
    terms: Vec<(ir::fold::TermCull, trace::TermData)>,
}

/// The fewest terms a culled call has. A driver unrolls a short term loop, and its numbers are then
/// constants: on lavapipe (256², general / robust mode, ms) a rabbit of 8 soft objects took 39 / 201
/// plain and 87 / 110 culled; of 16, 267 / 329 plain and 152 / 138 culled; of 30, 579 / 934 plain
/// and 138 / 196 culled.
const MIN_TERMS: u32 = 12;
/// The most terms a culled call may have: the listed form runs one loop per 32.
const MAX_TERMS: u32 = 256;

/// The most rows a ray's list of a culled fold holds; a ray that meets more runs every row.
const CULL_LIST: u32 = 128;

/// Rows a fold over every row runs per turn of its loop. Mesa's software drivers end all the loops of
/// one invocation after 65,535 turns in all (gallivm's `LP_MAX_TGSI_LOOP_ITERATIONS`, silently: the
/// model's value comes out wrong), and a fold of 3,300 rows, evaluated 30 times along a ray, took
/// 99,000 turns one row at a time.
const UNROLL: u32 = 4;

/// The longest chain of dependent operations a value may end before it passes through a loop that
/// Mesa can't see through (one to `hf_zero()`, which is 0 at run time): lavapipe's compiler recurses
/// along such chains, and a sum of 20,000 terms overflowed a 2 MiB stack inside the driver.
const CHAIN_LIMIT: u32 = 512;

impl Emitter<'_> {
    /// A number of the model: a literal, or a read of the constants block when lifting.
    fn number(&mut self, v: f64) -> String {
        match (&mut self.lifted, &mut self.interval) {
            (Some(k), None) => {
                k.push(v as f32);
                format!("hf_k({}u)", k.len() - 1)
            }
            // A lifted number may be any f32 the next edit brings: one ulp each way, always.
            (Some(_), Some(next)) => {
                *next += 1;
                format!("hfi_k(hf_k({}u))", *next - 1)
            }
            (None, Some(_)) => {
                let (lo, hi) = trace::interval_ends(v);
                trace::interval_text(lo, hi)
            }
            (None, None) => literal(v),
        }
    }

    /// The WGSL type of a value, its NaN, the memory and the object functions' prefix.
    fn ty(&self) -> &'static str {
        if self.interval.is_some() {
            "vec2<f32>"
        } else {
            "f32"
        }
    }

    fn nan(&self) -> &'static str {
        if self.interval.is_some() {
            "hfi_nan()"
        } else {
            "hf_nan()"
        }
    }

    fn mem(&self) -> &'static str {
        if self.interval.is_some() {
            "hfi_mem"
        } else {
            "hf_mem"
        }
    }

    fn prefix(&self) -> &'static str {
        if self.interval.is_some() {
            "hfi"
        } else {
            "hf"
        }
    }

    fn line(&mut self, text: &str) {
        for _ in 0..self.indent {
            self.out.push_str("    ");
        }
        self.out.push_str(text);
        self.out.push('\n');
        self.line_spans.push(self.span);
    }

    fn object(&mut self, id: ObjectId) {
        let o = &self.program.objects[id.0 as usize];
        let frame = self.layout.frames[id.0 as usize]
            .clone()
            .expect("reachable objects have frames");
        self.span = Some(o.span);
        let (ty, nan, mem, prefix) = (self.ty(), self.nan(), self.mem(), self.prefix());
        self.line(&format!("// object {}", o.name));
        self.line(&format!("fn {prefix}_obj{}() -> {ty} {{", id.0));
        self.indent += 1;
        // Locals start unassigned: NaN, as on the CPU; but not those that the statements at the top
        // set whole to numbers before anything can read them (a loop that writes memory at a varying
        // index keeps a SIMD driver from holding the memory in registers).
        let mut set = vec![false; o.arrays.len()];
        for s in &o.body {
            match &s.kind {
                StmtKind::SetArray(ArrayRef::Local(a), vals) => {
                    set[*a as usize] |= vals.len() >= o.arrays[*a as usize].len as usize
                }
                StmtKind::SetArray(..) => {}
                _ => break,
            }
        }
        let mut k = 0;
        while k < o.arrays.len() {
            if set[k] {
                k += 1;
                continue;
            }
            let first = k;
            while k < o.arrays.len() && !set[k] {
                k += 1;
            }
            let start = frame.arrays[first];
            let end = frame.arrays[k - 1] + o.arrays[k - 1].len;
            if end > start {
                self.line(&format!(
                    "for (var i = {start}u; i < {end}u; i++) {{ {mem}[i] = {nan}; }}"
                ));
            }
        }
        let lets = single_assigned(o);
        for (i, s) in o.scalars.iter().enumerate() {
            if !lets[i] {
                self.line(&format!("var v{i}_{}: {ty} = {nan};", s.name));
            }
        }
        let (culled, terms) = if id == self.program.root {
            let terms = self.terms.iter().map(|(t, _)| t.call).collect();
            (self.culled.clone(), terms)
        } else {
            (Vec::new(), Vec::new())
        };
        let mut f = FnEmitter {
            e: self,
            o,
            culled,
            terms,
            frame: &frame,
            lets,
            next_temp: 0,
            next_loop: 0,
            next_if: 0,
            scalar_depth: vec![0; o.scalars.len()],
            in_block: 0,
        };
        f.stmts(&o.body);
        let (r, depth) = f.expr_depth(o.result);
        self.result_depth[id.0 as usize] = depth;
        self.span = Some(o.span);
        self.line(&format!("return {r};"));
        self.indent -= 1;
        self.line("}");
        self.line("");
    }
}

/// Which scalars of an object can be WGSL `let`s: those assigned exactly once, by a statement of the body
/// itself (not inside an `if` or `while`), and never read before it. Every other scalar is a `var` that
/// starts as NaN. Machine-written models are long chains of such scalars, and lavapipe's compile of a
/// pipeline spends most of its time turning hundreds of `var`s back into values (the fdb_c1_gear: 60 ms
/// with `var`s, 16 ms with `let`s).
fn single_assigned(o: &ir::Object) -> Vec<bool> {
    fn reads(o: &ir::Object, id: ExprId, out: &mut Vec<u32>) {
        for e in o.eval_order(id, |_| false) {
            if let Expr::Scalar(v) = o.expr(e) {
                out.push(*v);
            }
        }
    }
    // The scalars a statement reads, and those it assigns, nested statements included.
    fn walk(o: &ir::Object, s: &ir::Stmt, read: &mut Vec<u32>, assigned: &mut Vec<u32>) {
        match &s.kind {
            StmtKind::Assign(v, e) => {
                reads(o, *e, read);
                assigned.push(*v);
            }
            StmtKind::SetElem(_, i, e) => {
                reads(o, *i, read);
                reads(o, *e, read);
            }
            StmtKind::SetArray(..) => {}
            StmtKind::If(c, t, e) => {
                reads(o, *c, read);
                for s in t.iter().chain(e) {
                    walk(o, s, read, assigned);
                }
            }
            StmtKind::While(c, body) => {
                reads(o, *c, read);
                for s in body {
                    walk(o, s, read, assigned);
                }
            }
            StmtKind::Fold(_, body) => {
                for s in body {
                    walk(o, s, read, assigned);
                }
            }
        }
    }
    let n = o.scalars.len();
    let mut assigns = vec![0u32; n];
    let mut at_top = vec![false; n];
    let mut early = vec![false; n];
    let (mut read, mut assigned) = (Vec::new(), Vec::new());
    for s in &o.body {
        read.clear();
        assigned.clear();
        walk(o, s, &mut read, &mut assigned);
        for &v in &read {
            if !at_top[v as usize] {
                early[v as usize] = true;
            }
        }
        for &v in &assigned {
            assigns[v as usize] += 1;
        }
        if let StmtKind::Assign(v, _) = s.kind {
            at_top[v as usize] = true;
        }
    }
    (0..n)
        .map(|v| assigns[v] == 1 && at_top[v] && !early[v])
        .collect()
}

struct FnEmitter<'e, 'p> {
    e: &'e mut Emitter<'p>,
    o: &'p ir::Object,
    /// The tables of this object's culled folds (the root's only), in `hf_cull`'s order.
    culled: Vec<u32>,
    /// The calls whose terms a ray culls (the root's only): call `k` runs over list `k`.
    terms: Vec<ExprId>,
    frame: &'e Frame,
    /// The scalars emitted as `let`s ([`single_assigned`]).
    lets: Vec<bool>,
    next_temp: u32,
    next_loop: u32,
    next_if: u32,
    /// The chain length each scalar's value ends ([`CHAIN_LIMIT`]).
    scalar_depth: Vec<u32>,
    /// How deep in `if` and `while` blocks the emitter is.
    in_block: u32,
}

impl FnEmitter<'_, '_> {
    fn var(&self, v: u32) -> String {
        format!("v{v}_{}", self.o.scalars[v as usize].name)
    }

    fn arr(&self, a: ArrayRef) -> (u32, u32) {
        (self.frame.base(a), self.o.array_len(a))
    }

    fn iv(&self) -> bool {
        self.e.interval.is_some()
    }

    fn stmts(&mut self, stmts: &[ir::Stmt]) {
        for s in stmts {
            self.e.span = Some(s.span);
            match &s.kind {
                StmtKind::Assign(v, e) => {
                    let (t, d) = self.expr_depth(*e);
                    // In a block the scalar may keep its earlier value: the longer chain counts.
                    let sd = &mut self.scalar_depth[*v as usize];
                    *sd = if self.in_block == 0 { d } else { (*sd).max(d) };
                    self.e.span = Some(s.span);
                    let line = if self.lets[*v as usize] {
                        format!("let {}: {} = {t};", self.var(*v), self.e.ty())
                    } else {
                        format!("{} = {t};", self.var(*v))
                    };
                    self.e.line(&line);
                }
                StmtKind::SetElem(arr, i, e) => {
                    let slot = self.const_slot(*arr, *i);
                    // A number index is resolved here: not a number of the model's text, which
                    // both forms must visit in the same order to share the lifted ones.
                    let i = if slot.is_none() {
                        self.index(*i)
                    } else {
                        String::new()
                    };
                    let v = self.expr(*e);
                    let (b, l) = self.arr(*arr);
                    let mem = self.e.mem();
                    self.e.span = Some(s.span);
                    match slot {
                        Some(Some(k)) => self.e.line(&format!("{mem}[{k}u] = {v};")),
                        // A write past the end is dropped.
                        Some(None) => {}
                        None if self.iv() => {
                            self.e.line(&format!("hfi_set_elem({b}u, {l}u, {i}, {v});"))
                        }
                        None => self
                            .e
                            .line(&format!("hf_set({b}u, {l}u, hf_index({i}, {l}u), {v});")),
                    }
                }
                StmtKind::SetArray(arr, vals) => {
                    let (b, _) = self.arr(*arr);
                    let mem = self.e.mem();
                    for (k, v) in vals.iter().enumerate() {
                        let v = self.e.number(*v);
                        self.e.line(&format!("{mem}[{}u] = {v};", b + k as u32));
                    }
                }
                StmtKind::If(c, t, e) if self.iv() => self.interval_if(s.span, *c, t, e),
                StmtKind::If(c, t, e) => {
                    let c = self.expr(*c);
                    self.e.span = Some(s.span);
                    self.e.line(&format!("if hf_truth({c}) {{"));
                    self.block(t);
                    if !e.is_empty() {
                        self.e.span = Some(s.span);
                        self.e.line("} else {");
                        self.block(e);
                    }
                    self.e.span = Some(s.span);
                    self.e.line("}");
                }
                StmtKind::While(c, body) => {
                    let n = self.next_loop;
                    self.next_loop += 1;
                    self.e.line(&format!("var hf_iter{n} = 0u;"));
                    self.e.line("loop {");
                    self.e.indent += 1;
                    self.in_block += 1;
                    let c = self.expr(*c);
                    self.e.span = Some(s.span);
                    if self.iv() {
                        // An exit the box doesn't decide, or the cap: nothing is known of the state.
                        self.e.line(&format!("let hf_exit{n} = hfi_truth({c});"));
                        self.e.line(&format!("if hf_exit{n} == 0u {{ break; }}"));
                        self.e
                            .line(&format!("if hf_exit{n} == 2u {{ return hfi_give_up(); }}"));
                    } else {
                        self.e.line(&format!("if !hf_truth({c}) {{ break; }}"));
                    }
                    self.e.line(&format!("hf_iter{n} = hf_iter{n} + 1u;"));
                    // The cap keeps every model's loops finite: a GPU must never hang on a model.
                    self.e.line(&format!(
                        "if hf_iter{n} > hf_loop_cap() {{ {} }}",
                        if self.iv() {
                            "return hfi_give_up();"
                        } else {
                            "hf_status = hf_status | 1u; return hf_nan();"
                        }
                    ));
                    self.stmts(body);
                    self.in_block -= 1;
                    self.e.indent -= 1;
                    self.e.span = Some(s.span);
                    self.e.line("}");
                }
                StmtKind::Fold(t, body) => {
                    let culled = self.culled.iter().position(|c| c == t);
                    self.fold(s.span, *t, body, culled);
                }
            }
        }
    }

    /// A fold: every row in order, [`UNROLL`] rows a turn; or, for a culled fold whose ray made a list
    /// that didn't overflow, the listed rows, one a turn.
    fn fold(&mut self, span: Span, t: u32, body: &[ir::Stmt], culled: Option<usize>) {
        let rows = self.o.tables[t as usize].rows();
        if let Some(k) = culled {
            self.e.line(&format!("if hf_nlist{k} <= {CULL_LIST}u {{"));
            self.e.indent += 1;
            self.e.line(&format!(
                "for (var hf_i{k} = 0u; hf_i{k} < hf_nlist{k}; hf_i{k}++) {{"
            ));
            // Clamped, though the loop reads only below the list's length: a driver may take an
            // unguarded index as a bound on the loop.
            let row = format!("hf_list{k}[min(hf_i{k}, {}u)]", CULL_LIST - 1);
            self.fold_row(span, t, &row, body);
            self.e.line("}");
            self.e.indent -= 1;
            self.e.line("} else {");
            self.e.indent += 1;
        }
        let whole = rows - rows % UNROLL;
        if whole > 0 {
            self.e.line(&format!(
                "for (var hf_b{t} = 0u; hf_b{t} < {whole}u; hf_b{t} += {UNROLL}u) {{"
            ));
            for j in 0..UNROLL {
                self.fold_row(span, t, &format!("hf_b{t} + {j}u"), body);
            }
            self.e.line("}");
        }
        for r in whole..rows {
            self.fold_row(span, t, &format!("{r}u"), body);
        }
        if culled.is_some() {
            self.e.indent -= 1;
            self.e.line("}");
        }
    }

    /// One turn of a fold's body, in a block of its own, with `hf_row{t}` the row `row`.
    fn fold_row(&mut self, span: Span, t: u32, row: &str, body: &[ir::Stmt]) {
        self.e.indent += 1;
        self.e.line("{");
        self.e.line(&format!("    let hf_row{t} = {row};"));
        self.block(body);
        self.e.span = Some(span);
        self.e.line("}");
        self.e.indent -= 1;
    }

    fn block(&mut self, stmts: &[ir::Stmt]) {
        self.e.indent += 1;
        self.in_block += 1;
        self.stmts(stmts);
        self.in_block -= 1;
        self.e.indent -= 1;
    }

    /// An `if` over intervals. A decided condition runs its branch; an undecided one runs both, from
    /// the same state, and keeps the hull of each scalar they assign. Branches that write memory are
    /// not undone: an undecided condition over them gives the whole line.
    fn interval_if(&mut self, span: Span, c: ExprId, t: &[ir::Stmt], e: &[ir::Stmt]) {
        let c = self.expr(c);
        let n = self.next_if;
        self.next_if += 1;
        self.e.span = Some(span);
        self.e.line(&format!("let hf_c{n} = hfi_truth({c});"));
        let mut vars = Vec::new();
        let mut writes = false;
        for s in t.iter().chain(e) {
            branch_effects(self.o, s, &mut vars, &mut writes);
        }
        vars.sort_unstable();
        vars.dedup();
        if writes {
            self.e
                .line(&format!("if hf_c{n} == 2u {{ hfi_whole = true; }}"));
            self.e.line(&format!("if hf_c{n} != 0u {{"));
            self.block(t);
            self.e.span = Some(span);
            self.e.line("} else {");
            self.block(e);
            self.e.span = Some(span);
            self.e.line("}");
            return;
        }
        for &v in &vars {
            self.e.line(&format!("let hf_s{n}_{v} = {};", self.var(v)));
        }
        self.e.line(&format!("if hf_c{n} != 0u {{"));
        self.block(t);
        self.e.span = Some(span);
        self.e.line("}");
        if e.is_empty() {
            for &v in &vars {
                let x = self.var(v);
                self.e.line(&format!(
                    "if hf_c{n} == 2u {{ {x} = hfi_hull({x}, hf_s{n}_{v}); }}"
                ));
            }
            return;
        }
        for &v in &vars {
            let x = self.var(v);
            self.e.line(&format!("let hf_t{n}_{v} = {x};"));
            self.e
                .line(&format!("if hf_c{n} == 2u {{ {x} = hf_s{n}_{v}; }}"));
        }
        self.e.line(&format!("if hf_c{n} != 1u {{"));
        self.block(e);
        self.e.span = Some(span);
        self.e.line("}");
        for &v in &vars {
            let x = self.var(v);
            self.e.line(&format!(
                "if hf_c{n} == 2u {{ {x} = hfi_hull({x}, hf_t{n}_{v}); }}"
            ));
        }
    }

    fn temp(&mut self, id: ExprId, value: String) -> String {
        let t = format!("t{}", self.next_temp);
        self.next_temp += 1;
        self.e.span = Some(self.o.span(id));
        self.e.line(&format!("let {t}: {} = {value};", self.e.ty()));
        t
    }

    /// For an element at a number index, its memory slot (`Some(None)` when out of range), resolved here
    /// as `hf_index` would at run time (on the f32 literal), so that the driver has no call to inline.
    fn const_slot(&self, a: ArrayRef, i: ExprId) -> Option<Option<u32>> {
        let Expr::Const(v) = self.o.expr(i) else {
            return None;
        };
        let r = crate::ir::hf_round(f64::from(*v as f32));
        let (b, l) = self.arr(a);
        Some((r >= 1.0 && r <= f64::from(l)).then(|| b + r as u32 - 1))
    }

    /// An element index: a literal when it is a number, even when lifting, so that `x[1]` stays an access
    /// the driver resolves when it compiles (an index changed in the text is a new shape). The interval
    /// form's index is an interval like any value.
    fn index(&mut self, id: ExprId) -> String {
        match self.o.expr(id) {
            Expr::Const(v) if !self.iv() => literal(*v),
            _ => self.expr(id),
        }
    }

    /// Emits the `let`s for an expression and returns the WGSL expression (a temporary, a variable or a
    /// literal) holding its value.
    fn expr(&mut self, root: ExprId) -> String {
        self.expr_depth(root).0
    }

    /// [`Self::expr`], and the length of the chain of operations its value ends.
    fn expr_depth(&mut self, root: ExprId) -> (String, u32) {
        let iv = self.iv();
        // An element at a number index reads its slot: the index is not visited as a number.
        let at_slot = |e: &Self, id: ExprId| matches!(e.o.expr(id), Expr::Elem(a, i) if e.const_slot(*a, *i).is_some());
        let order = self.o.eval_order(root, |id| at_slot(self, id));
        let mut done: Vec<(String, u32)> = Vec::new();
        for id in order {
            let mut n = 0;
            if !at_slot(self, id) {
                self.o.operands(id, |_| n += 1);
            }
            let operands = done.split_off(done.len() - n);
            let below = operands.iter().map(|d| d.1).max().unwrap_or(0);
            let mut values: Vec<String> = operands.into_iter().map(|d| d.0).collect();
            let v = self.node(id, iv, &mut values);
            let d = match self.o.expr(id) {
                Expr::Const(_) => 0,
                Expr::Scalar(v) => self.scalar_depth[*v as usize],
                // Memory ends a chain as far as this count goes.
                Expr::Elem(..) => 0,
                Expr::Object(callee, _) => self.e.result_depth[callee.0 as usize] + 1,
                _ => below + 1,
            };
            done.push(if d > CHAIN_LIMIT {
                (self.barrier(v), 0)
            } else {
                (v, d)
            });
        }
        done.pop().expect("the root comes last")
    }

    /// The value, through a loop that runs no times but that Mesa can't prove runs none, so that its
    /// passes' recursion along a chain of operations stops there ([`CHAIN_LIMIT`]).
    fn barrier(&mut self, v: String) -> String {
        let t = format!("t{}", self.next_temp);
        self.next_temp += 1;
        let ty = self.e.ty();
        self.e.line(&format!("var {t}: {ty} = {v};"));
        self.e.line(&format!(
            "for (var i = 0u; i < hf_zero(); i++) {{ {t} = {t} + {t}; }}"
        ));
        t
    }

    /// One node of [`Self::expr`]'s walk; its operands' values are in `done`, the leftmost last (see
    /// [`ir::Object::eval_order`]).
    fn node(&mut self, id: ExprId, iv: bool, done: &mut Vec<String>) -> String {
        let mut pop = || done.pop().expect("operands come first");
        match self.o.expr(id) {
            Expr::Const(v) => self.e.number(*v),
            Expr::Table(t, c) => {
                let table = &self.o.tables[*t as usize];
                let at = format!(
                    "hf_tables[{}u + hf_row{t} * {}u + {c}u]",
                    self.frame.tables[*t as usize], table.cols
                );
                // The f32 of a table is rounded as a lifted number is: one ulp each way.
                if iv {
                    self.temp(id, format!("hfi_k({at})"))
                } else {
                    self.temp(id, at)
                }
            }
            Expr::Scalar(v) => self.var(*v),
            Expr::Elem(a, i) => match self.const_slot(*a, *i) {
                Some(Some(k)) => self.temp(id, format!("{}[{k}u]", self.e.mem())),
                Some(None) => self.temp(id, self.e.nan().to_string()),
                None => {
                    let i = pop();
                    let (b, l) = self.arr(*a);
                    if iv {
                        self.temp(id, format!("hfi_elem({b}u, {l}u, {i})"))
                    } else {
                        self.temp(id, format!("hf_at({b}u, {l}u, hf_index({i}, {l}u))"))
                    }
                }
            },
            Expr::Neg(_) => {
                let a = pop();
                self.temp(
                    id,
                    if iv {
                        format!("hfi_neg({a})")
                    } else {
                        format!("-{a}")
                    },
                )
            }
            Expr::Binary(op, ..) => {
                let (a, b) = (pop(), pop());
                let v = if iv {
                    interval_binary(*op, &a, &b)
                } else {
                    match op {
                        BinOp::Add => format!("{a} + {b}"),
                        BinOp::Sub => format!("{a} - {b}"),
                        BinOp::Mul => format!("{a} * {b}"),
                        BinOp::Div => format!("{a} / {b}"),
                        BinOp::Pow => format!("hf_pow({a}, {b})"),
                        BinOp::Union => format!("hf_union({a}, {b})"),
                        BinOp::Inter | BinOp::Cart => format!("hf_inter({a}, {b})"),
                        BinOp::Diff => format!("hf_diff({a}, {b})"),
                    }
                };
                self.temp(id, v)
            }
            Expr::Compare(op, ..) => {
                let (a, b) = (pop(), pop());
                let v = if iv {
                    let c = match op {
                        CmpOp::Lt => format!("hfi_lt({a}, {b})"),
                        CmpOp::Gt => format!("hfi_lt({b}, {a})"),
                        CmpOp::Le => format!("hfi_le({a}, {b})"),
                        CmpOp::Ge => format!("hfi_le({b}, {a})"),
                        CmpOp::Eq => format!("hfi_near({a}, {b})"),
                        CmpOp::Ne => format!("hfi_not(hfi_near({a}, {b}))"),
                    };
                    format!("hfi_value(hfi_cmp({c}, {a}, {b}))")
                } else {
                    match op {
                        CmpOp::Lt => format!("hf_bool({a} < {b})"),
                        CmpOp::Gt => format!("hf_bool({a} > {b})"),
                        CmpOp::Le => format!("hf_bool({a} <= {b})"),
                        CmpOp::Ge => format!("hf_bool({a} >= {b})"),
                        CmpOp::Eq => format!("hf_bool(abs({a} - {b}) < HF_EPS)"),
                        CmpOp::Ne => format!("hf_bool(abs({a} - {b}) >= HF_EPS)"),
                    }
                };
                self.temp(id, v)
            }
            Expr::And(..) | Expr::Or(..) => {
                let and = matches!(self.o.expr(id), Expr::And(..));
                let (a, b) = (pop(), pop());
                let v = match (iv, and) {
                    (true, true) => format!("hfi_value(hfi_and(hfi_truth({a}), hfi_truth({b})))"),
                    (true, false) => format!("hfi_value(hfi_or(hfi_truth({a}), hfi_truth({b})))"),
                    (false, true) => format!("hf_bool(hf_truth({a}) && hf_truth({b}))"),
                    (false, false) => format!("hf_bool(hf_truth({a}) || hf_truth({b}))"),
                };
                self.temp(id, v)
            }
            Expr::Not(_) => {
                let a = pop();
                let v = if iv {
                    format!("hfi_value(hfi_not(hfi_truth({a})))")
                } else {
                    format!("hf_bool(!hf_truth({a}))")
                };
                self.temp(id, v)
            }
            Expr::Call(f, args) => {
                // Popped in argument order: the first argument was evaluated last.
                let vals: Vec<String> = args
                    .iter()
                    .map(|a| match a {
                        Arg::Real(_) => pop(),
                        Arg::Array(arr) => {
                            let (b, l) = self.arr(*arr);
                            format!("{b}u, {l}u")
                        }
                        Arg::Str(_) => self.e.nan().to_string(),
                    })
                    .collect();
                // A call whose terms the ray culls runs its list's variant.
                let listed = match self.terms.iter().position(|&c| c == id) {
                    Some(k) => format!("_l{k}"),
                    None => String::new(),
                };
                let v = match (f.info().group == Group::Math, iv) {
                    (true, false) => math_call(*f, &vals),
                    (true, true) => interval_math_call(*f, &vals),
                    (false, false) => format!("{}{listed}({})", wgsl_name(*f), vals.join(", ")),
                    // A twin has no interval form: the model is the whole line.
                    (false, true) if printed_interval()[*f as usize].is_none() => {
                        "hfi_give_up()".to_string()
                    }
                    (false, true) => {
                        format!("hfi_{}{listed}({})", f.info().snake, vals.join(", "))
                    }
                };
                self.temp(id, v)
            }
            Expr::Object(callee, arrays) => {
                let cf = self.e.layout.frames[callee.0 as usize]
                    .clone()
                    .expect("callees are reachable");
                let c = &self.e.program.objects[callee.0 as usize];
                let dims = [c.x_dim, c.a_dim, c.s_dim];
                let dst = [cf.x, cf.a, cf.s];
                let (mem, prefix) = (self.e.mem(), self.e.prefix());
                self.e.span = Some(self.o.span(id));
                for k in 0..3 {
                    let src = self.frame.base(arrays[k]);
                    self.e.line(&format!(
                        "for (var i = 0u; i < {}u; i++) {{ {mem}[{}u + i] = {mem}[{src}u + i]; }}",
                        dims[k], dst[k]
                    ));
                }
                let t = self.temp(id, format!("{prefix}_obj{}()", callee.0));
                // Only `s` is copied back (LANGUAGE.md §3).
                let s_dst = self.frame.base(arrays[2]);
                self.e.line(&format!(
                    "for (var i = 0u; i < {}u; i++) {{ {mem}[{s_dst}u + i] = {mem}[{}u + i]; }}",
                    dims[2], cf.s
                ));
                t
            }
        }
    }
}

/// The scalars a statement assigns, and whether it may write memory (an element, an array, an object
/// call, which copies `s` back, or a library function that writes an array).
fn branch_effects(o: &ir::Object, s: &ir::Stmt, vars: &mut Vec<u32>, writes: &mut bool) {
    fn expr_writes(o: &ir::Object, id: ExprId) -> bool {
        o.eval_order(id, |_| false)
            .into_iter()
            .any(|e| match o.expr(e) {
                Expr::Object(..) => true,
                Expr::Call(f, _) => !f.info().mutates.is_empty(),
                _ => false,
            })
    }
    match &s.kind {
        StmtKind::Assign(v, e) => {
            vars.push(*v);
            *writes |= expr_writes(o, *e);
        }
        StmtKind::SetElem(..) | StmtKind::SetArray(..) => *writes = true,
        StmtKind::If(c, t, e) => {
            *writes |= expr_writes(o, *c);
            for s in t.iter().chain(e) {
                branch_effects(o, s, vars, writes);
            }
        }
        StmtKind::While(c, body) => {
            *writes |= expr_writes(o, *c);
            for s in body {
                branch_effects(o, s, vars, writes);
            }
        }
        StmtKind::Fold(_, body) => {
            for s in body {
                branch_effects(o, s, vars, writes);
            }
        }
    }
}

/// A language operator over intervals (`hfi_` in `shaders/interval.wgsl`).
fn interval_binary(op: BinOp, a: &str, b: &str) -> String {
    let name = match op {
        // One value times itself (a scalar by name) is a square, never below 0.
        BinOp::Mul if a == b => return format!("hfi_sqr({a})"),
        BinOp::Add => "add",
        BinOp::Sub => "sub",
        BinOp::Mul => "mul",
        BinOp::Div => "div",
        BinOp::Pow => "pow",
        BinOp::Union => "union",
        BinOp::Inter | BinOp::Cart => "inter",
        BinOp::Diff => "diff",
    };
    format!("hfi_{name}({a}, {b})")
}

/// A built-in over intervals: its `hfi_` function in `shaders/interval.wgsl`.
fn interval_math_call(f: Func, a: &[String]) -> String {
    let name = match f {
        Func::Sqrt => "sqrt",
        Func::Exp => "exp",
        Func::Log => "log",
        Func::Logd => "logd",
        Func::Sin => "sin",
        Func::Cos => "cos",
        Func::Tan => "tan",
        Func::Asin => "asin",
        Func::Acos => "acos",
        Func::Atan => "atan",
        Func::Abs => "abs",
        Func::Sinh => "sinh",
        Func::Cosh => "cosh",
        Func::Tanh => "tanh",
        Func::Sign => "sign",
        Func::Ceil => "ceil",
        Func::Floor => "floor",
        Func::Int => "trunc",
        Func::Frac => "frac",
        Func::Mod => "mod",
        Func::Max => "max",
        Func::Min => "min",
        Func::Atan2 => "atan2",
        _ => return "hfi_give_up()".to_string(),
    };
    format!("hfi_{name}({})", a.join(", "))
}

fn math_call(f: Func, a: &[String]) -> String {
    let one = |name: &str| format!("{name}({})", a[0]);
    match f {
        Func::Sqrt => one("hf_sqrt"),
        Func::Exp => one("exp"),
        Func::Log => one("hf_log"),
        Func::Logd => one("hf_logd"),
        Func::Sin => one("sin"),
        Func::Cos => one("cos"),
        Func::Tan => one("tan"),
        Func::Asin => one("hf_asin"),
        Func::Acos => one("hf_acos"),
        Func::Atan => one("hf_atan"),
        Func::Abs => one("abs"),
        Func::Sinh => one("sinh"),
        Func::Cosh => one("cosh"),
        Func::Tanh => one("tanh"),
        Func::Sign => one("hf_sign"),
        Func::Ceil => one("ceil"),
        Func::Floor => one("floor"),
        Func::Int => one("trunc"),
        Func::Frac => format!("({} - trunc({}))", a[0], a[0]),
        Func::Mod => format!("hf_mod({}, {})", a[0], a[1]),
        Func::Max => format!("hf_max({}, {})", a[0], a[1]),
        Func::Min => format!("hf_min({}, {})", a[0], a[1]),
        Func::Atan2 => format!("hf_atan2({}, {})", a[0], a[1]),
        // Library functions are called by name, never through here.
        _ => format!("{}()", wgsl_name(f)),
    }
}

/// Every generic library function printed from the one library ([`trace::print`]), by [`Func`] index;
/// tracing is deterministic, so each is printed once per process.
fn printed() -> &'static [Option<trace::Printed>] {
    static PRINTED: OnceLock<Vec<Option<trace::Printed>>> = OnceLock::new();
    PRINTED.get_or_init(|| FUNCS.iter().map(|f| trace::print(f.func)).collect())
}

/// The interval forms of the generic library functions ([`trace::print_interval`]), by [`Func`] index.
fn printed_interval() -> &'static [Option<trace::Printed>] {
    static PRINTED: OnceLock<Vec<Option<trace::Printed>>> = OnceLock::new();
    PRINTED.get_or_init(|| {
        FUNCS
            .iter()
            .map(|f| trace::print_interval(f.func))
            .collect()
    })
}

/// The WGSL of a set of library functions: each generic one printed from the one library, each twin's
/// hand-written section, and the helper sections they need, in file order.
fn library_text(used: &[Func]) -> String {
    let secs = sections();
    let by_name: HashMap<&str, usize> = secs
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name.as_str(), i))
        .collect();
    let mut want = BTreeSet::new();
    let mut out = String::new();
    let mut stack = Vec::new();
    for f in used.iter().filter(|f| f.info().group != Group::Math) {
        match &printed()[*f as usize] {
            Some(p) => {
                out.push_str(&p.text);
                stack.extend(p.needs.iter().filter_map(|n| by_name.get(n).copied()));
            }
            None => stack.extend(by_name.get(f.name()).copied()),
        }
    }
    while let Some(i) = stack.pop() {
        if want.insert(i) {
            stack.extend(
                secs[i]
                    .needs
                    .iter()
                    .filter_map(|n| by_name.get(n.as_str()).copied()),
            );
        }
    }
    let sections: String = want.into_iter().map(|i| secs[i].text.as_str()).collect();
    sections + &out
}

/// The most numbers [`generate_lifted`] lifts (a 16 KiB storage block).
pub const MAX_CONSTANTS: usize = 4096;

/// Generates the model's WGSL. The program must come from sema (`hyperfun::compile`), which is what makes
/// every name and call in it valid.
pub fn generate(program: &Program) -> ModelWgsl {
    emit(program, false)
}

/// Generates the model's WGSL with its numbers lifted into a storage block ([`ModelWgsl::constants`]), so
/// that every program of the same shape shares one shader: an edit that changes only numbers then needs
/// no driver compile, only new constants. The driver can't fold the numbers, so its frames are slower
/// than [`generate`]'s (1.5 to 4 times on lavapipe). `None` when the model has no numbers or more than
/// [`MAX_CONSTANTS`].
pub fn generate_lifted(program: &Program) -> Option<ModelWgsl> {
    let model = emit(program, true);
    (!model.constants.is_empty() && model.constants.len() <= MAX_CONSTANTS).then_some(model)
}

fn emit(program: &Program, lift: bool) -> ModelWgsl {
    let used = program.used_funcs();
    let mut layout = layout(program, &used);
    let terms = term_data(program, &mut layout.tables);
    let mut e = Emitter {
        program,
        layout: &layout,
        lifted: lift.then(Vec::new),
        interval: None,
        out: String::new(),
        line_spans: Vec::new(),
        span: None,
        indent: 0,
        result_depth: vec![0; program.objects.len()],
        culled: ir::fold::cullable(program.root())
            .iter()
            .map(|c| c.table)
            .collect(),
        terms,
    };
    e.line(&format!("const HF_MEM_SIZE: u32 = {}u;", layout.size));
    for l in PRELUDE.lines() {
        e.line(l);
    }
    if lift {
        for l in [
            "struct HfConstants {",
            &format!("    k: array<vec4<f32>, {}>,", MAX_CONSTANTS / 4),
            "}",
            // `render::modes::CONSTANTS` names this binding; a test reads it back with naga.
            "@group(0) @binding(4) var<storage, read> hf_constants: HfConstants;",
            "fn hf_k(i: u32) -> f32 {",
            "    return hf_constants.k[i / 4u][i % 4u];",
            "}",
        ] {
            e.line(l);
        }
    }
    if !layout.tables.is_empty() {
        // `render::modes::TABLES` names this binding; a test reads it back with naga.
        e.line("@group(0) @binding(5) var<storage, read> hf_tables: array<f32>;");
    }
    for l in library_text(&used).lines() {
        e.line(l);
    }
    listed_variants(&mut e, false);
    for id in program.reachable() {
        e.object(id);
    }
    let root = program.root();
    let frame = layout.frames[program.root.0 as usize]
        .clone()
        .expect("the root is reachable");
    e.span = Some(root.span);
    e.line("fn hf_model(p: vec3<f32>) -> f32 {");
    e.indent += 1;
    e.line("hf_status = 0u;");
    for i in 0..root.x_dim {
        // Coordinates past the third are 0, as on the CPU.
        let v = if i < 3 {
            format!("p[{i}]")
        } else {
            "0.0".to_string()
        };
        e.line(&format!("hf_mem[{}u] = {v};", frame.x + i));
    }
    for i in 0..root.a_dim {
        e.line(&format!("hf_mem[{}u] = hf_param({i}u);", frame.a + i));
    }
    for i in 0..root.s_dim {
        e.line(&format!("hf_mem[{}u] = 0.0;", frame.s + i));
    }
    e.line(&format!("return hf_obj{}();", program.root.0));
    e.indent -= 1;
    e.line("}");
    // The attribute pass's read of the root's s[1..3] after `hf_model` (NaN past the array's end), and
    // their weight against the material's colour: 1, or a morph's element for it.
    let weight = match program.attribute_alpha {
        Some(k) => format!("hf_at({}u, {}u, {k}u)", frame.s, root.s_dim),
        None => "1.0".into(),
    };
    e.line("fn hf_attributes() -> vec4<f32> {");
    e.line(&format!(
        "    return vec4<f32>(hf_at({s}u, {n}u, 0u), hf_at({s}u, {n}u, 1u), hf_at({s}u, {n}u, 2u), {weight});",
        s = frame.s,
        n = root.s_dim
    ));
    e.line("}");
    // What the modes' shaders call before they evaluate the model along a stretch of a ray.
    cull_function(&mut e);
    interval_form(&mut e, &used);
    let mut source = e.out;
    let _ = writeln!(source);
    ModelWgsl {
        source,
        line_spans: e.line_spans,
        used,
        constants: e.lifted.unwrap_or_default(),
        tables: layout.tables.clone(),
        cull: (!e.culled.is_empty()).then(|| std::sync::Arc::new(program.clone())),
        attributes: program.root_assigns_s(),
    }
}

/// `fn hf_cull(o, d, t0, t1, margin) -> bool`, which a host calls before it evaluates the model along
/// `o + t d`, t in [t0, t1]: for each culled fold it lists the rows whose box (`hf_boxes`, two vec4
/// per row: min with w = 1 for a row that matters nowhere, max; [`ModelWgsl::cull`]), grown by
/// `margin`, the ray meets. Points off the ray by less than `margin` (Newton's and the normal's
/// samples) see the same rows. For each term list it marks the terms whose balls the ray meets
/// ([`term_list`]). It returns whether every fold's list held its rows (a fold whose list overflowed
/// runs every row; a term list always holds its terms), so that a host can cull a shorter stretch of
/// the ray instead. Returns true and lists nothing when nothing is culled; a host that doesn't call
/// it evaluates every row and every term.
fn cull_function(e: &mut Emitter) {
    let root = e.program.root();
    let culled = e.culled.clone();
    if !culled.is_empty() {
        // `render::modes::BOXES` names this binding; a test reads it back with naga.
        e.line("@group(0) @binding(6) var<storage, read> hf_boxes: array<vec4<f32>>;");
    }
    for k in 0..culled.len() {
        e.line(&format!(
            "var<private> hf_list{k}: array<u32, {CULL_LIST}>;"
        ));
        e.line(&format!("var<private> hf_nlist{k}: u32 = 4294967295u;"));
    }
    let terms = e.terms.clone();
    for (_, data) in &terms {
        let k = data.k;
        for w in 0..data.n.div_ceil(32) {
            e.line(&format!("var<private> hf_tmask{k}_{w}: u32;"));
        }
        e.line(&format!("var<private> hf_tall{k}: bool = true;"));
    }
    e.line("fn hf_cull(o: vec3<f32>, d: vec3<f32>, t0: f32, t1: f32, margin: f32) -> bool {");
    e.indent += 1;
    if !culled.is_empty() {
        e.line("let inv = 1.0 / d;");
        e.line("let m = vec3<f32>(margin);");
    }
    for (t, data) in &terms {
        term_list(e, t, data);
    }
    let mut base = 0u32;
    for (k, t) in culled.iter().enumerate() {
        let rows = root.tables[*t as usize].rows();
        for l in [
            format!("hf_nlist{k} = 0u;"),
            // UNROLL boxes a turn (see UNROLL), then the rest: the rows stay in order.
            format!(
                "for (var q = 0u; q < {}u; q += {UNROLL}u) {{",
                rows - rows % UNROLL
            ),
        ] {
            e.line(&l);
        }
        e.indent += 1;
        for j in 0..UNROLL {
            cull_box(e, k, base, &format!("q + {j}u"));
        }
        e.indent -= 1;
        e.line("}");
        for r in rows - rows % UNROLL..rows {
            cull_box(e, k, base, &format!("{r}u"));
        }
        base += 2 * rows;
    }
    // Whether every list holds its rows.
    let fits: Vec<String> = (0..culled.len())
        .map(|k| format!("hf_nlist{k} <= {CULL_LIST}u"))
        .collect();
    if fits.is_empty() {
        e.line("return true;");
    } else {
        e.line(&format!("return {};", fits.join(" && ")));
    }
    e.indent -= 1;
    e.line("}");
}

/// The root's term lists ([`ir::fold::term_culls`], at most [`MAX_TERMS`] terms each), with their
/// terms' numbers appended to `tables`: for each, every array of [`Func::term_columns`] in turn, as
/// the root sets it (an element it leaves unset is NaN).
fn term_data(
    program: &Program,
    tables: &mut Vec<f32>,
) -> Vec<(ir::fold::TermCull, trace::TermData)> {
    let root = program.root();
    let set = |a: u32| {
        root.body.iter().find_map(|s| match &s.kind {
            StmtKind::SetArray(ArrayRef::Local(b), vals) if *b == a => Some(vals.as_slice()),
            _ => None,
        })
    };
    let mut out = Vec::new();
    for t in ir::fold::term_culls(root) {
        let n = root.arrays[t.balls().0[0] as usize].len;
        if !(MIN_TERMS..=MAX_TERMS).contains(&n) {
            continue;
        }
        let data = trace::TermData {
            k: out.len(),
            base: tables.len() as u32,
            n,
        };
        for &a in &t.arrays {
            let vals = set(a).unwrap_or_default();
            let len = root.arrays[a as usize].len;
            tables.extend((0..n).map(|i| match vals.get(i as usize) {
                Some(&v) if i < len => v as f32,
                _ => f32::NAN,
            }));
        }
        out.push((t, data));
    }
    out
}

/// The term lists' variants of their library functions ([`trace::print_listed`]), in the point or
/// the interval form.
fn listed_variants(e: &mut Emitter, interval: bool) {
    for k in 0..e.terms.len() {
        let (t, data) = &e.terms[k];
        let p = trace::print_listed(t.func, interval, *data).expect("a sum of terms");
        for l in p.text.lines() {
            e.line(l);
        }
    }
}

/// `hf_cull`'s mask of the terms of a call ([`ir::fold::TermCull`]) whose balls, grown by the
/// margin, the stretch of the ray meets: bit `i % 32` of `hf_tmask{k}_{i / 32}`. A term left out is
/// one that every point the host samples sees outside its ball, where it adds nothing: F is the same
/// bit for bit. A NaN centre or radius (an element the model leaves unset) is always in.
fn term_list(e: &mut Emitter, t: &ir::fold::TermCull, data: &trace::TermData) {
    let k = data.k;
    let ([cx, cy, cz], r) = t.balls();
    let at = |a: u32| {
        let col = t.arrays.iter().position(|&b| b == a).expect("a column") as u32;
        format!("hf_tables[{}u + i]", data.base + col * data.n)
    };
    e.line(&format!("hf_tall{k} = false;"));
    for w in 0..data.n.div_ceil(32) {
        let end = (32 * w + 32).min(data.n);
        for l in [
            format!("hf_tmask{k}_{w} = 0u;"),
            format!("for (var i = {}u; i < {end}u; i++) {{", 32 * w),
            format!(
                "    let oc = vec3<f32>({}, {}, {}) - o;",
                at(cx),
                at(cy),
                at(cz)
            ),
            // The ray's nearest point to the centre within the stretch, which the samples leave by
            // at most the margin (d is a unit vector); f32 rounding gets a little more.
            "    let q = oc - d * clamp(dot(oc, d), t0 - margin, t1 + margin);".into(),
            format!(
                "    let reach = (max({}, 0.0) + margin) * 1.0001 + 1e-6 * length(oc);",
                at(r)
            ),
            "    if !(dot(q, q) > reach * reach) {".into(),
            format!(
                "        hf_tmask{k}_{w} = hf_tmask{k}_{w} | (1u << (i - {}u));",
                32 * w
            ),
            "    }".into(),
            "}".into(),
        ] {
            e.line(&l);
        }
    }
}

/// One row's box test of `hf_cull`: the row `r` joins the list of fold `k` when the ray meets its box.
fn cull_box(e: &mut Emitter, k: usize, base: u32, r: &str) {
    for l in [
        "{".to_string(),
        format!("    let r = {r};"),
        format!("    let lo_w = hf_boxes[{base}u + 2u * r];"),
        "    let a = (lo_w.xyz - m - o) * inv;".into(),
        format!("    let b = (hf_boxes[{base}u + 2u * r + 1u].xyz + m - o) * inv;"),
        "    let lo = min(a, b);".into(),
        "    let hi = max(a, b);".into(),
        "    let s = max(max(max(lo.x, lo.y), lo.z), t0 - margin);".into(),
        "    let e = min(min(min(hi.x, hi.y), hi.z), t1 + margin);".into(),
        // w = 1: the row matters nowhere in the box.
        "    if s <= e && lo_w.w == 0.0 {".into(),
        format!("        if hf_nlist{k} < {CULL_LIST}u {{ hf_list{k}[hf_nlist{k}] = r; }}"),
        format!("        hf_nlist{k} = hf_nlist{k} + 1u;"),
        "    }".into(),
        "}".into(),
    ] {
        e.line(&l);
    }
}

/// The interval form of the model, after its point form: the interval prelude, the interval forms of the
/// library functions it calls, one `hfi_obj` per object, and `fn hfi_model(lo: vec3<f32>, hi:
/// vec3<f32>) -> vec2<f32>`, an interval that holds F over the box (the whole line where a loop or a
/// twin can't be bounded).
fn interval_form(e: &mut Emitter, used: &[Func]) {
    let program = e.program;
    e.interval = Some(0);
    e.span = None;
    for l in INTERVAL_PRELUDE.lines() {
        e.line(l);
    }
    // The helper sections only the interval forms call (the point forms' are in the library text
    // already, with what they need).
    let lib: Vec<Func> = used
        .iter()
        .copied()
        .filter(|f| f.info().group != Group::Math)
        .collect();
    let point_needs: BTreeSet<&str> = lib
        .iter()
        .filter_map(|f| printed()[*f as usize].as_ref())
        .flat_map(|p| p.needs.iter().copied())
        .collect();
    let interval_needs: BTreeSet<&str> = lib
        .iter()
        .filter_map(|f| printed_interval()[*f as usize].as_ref())
        .flat_map(|p| p.needs.iter().copied())
        .filter(|n| !point_needs.contains(n))
        .collect();
    // From here to `hfi_model`, the interval form is printed again as the slope form.
    let (from, from_line) = (e.out.len(), e.line_spans.len());
    for s in sections()
        .iter()
        .filter(|s| interval_needs.contains(s.name.as_str()))
    {
        for l in s.text.lines() {
            e.line(l);
        }
    }
    for f in &lib {
        if let Some(p) = &printed_interval()[*f as usize] {
            for l in p.text.lines() {
                e.line(l);
            }
        }
    }
    listed_variants(e, true);
    for id in program.reachable() {
        e.object(id);
    }
    let body = e.out[from..].to_string();
    let spans = e.line_spans[from_line..].to_vec();
    form_entry(
        e,
        "hfi",
        "(lo: vec3<f32>, hi: vec3<f32>) -> vec2<f32>",
        |i| format!("vec2<f32>(min(lo[{i}], hi[{i}]), max(lo[{i}], hi[{i}]))"),
        "r",
    );
    e.interval = None;
    dual_form(e, &body, &spans, !interval_needs.is_empty());
}

/// The entry point `fn {prefix}_model{signature}` of an interval form: it sets the root's frame (the
/// first three coordinates from `coordinate`, the rest 0, `a` from the parameters, `s` to 0) and returns
/// `result`, made of the root's value `r`, or the whole line where something could not be bounded.
fn form_entry(
    e: &mut Emitter,
    prefix: &str,
    signature: &str,
    coordinate: impl Fn(u32) -> String,
    result: &str,
) {
    let program = e.program;
    let root = program.root();
    let frame = e.layout.frames[program.root.0 as usize]
        .clone()
        .expect("the root is reachable");
    e.span = Some(root.span);
    e.line(&format!("fn {prefix}_model{signature} {{"));
    e.indent += 1;
    e.line(&format!("{prefix}_whole = false;"));
    for i in 0..root.x_dim {
        let v = if i < 3 {
            coordinate(i)
        } else {
            format!("{prefix}_c(0.0)")
        };
        e.line(&format!("{prefix}_mem[{}u] = {v};", frame.x + i));
    }
    for i in 0..root.a_dim {
        e.line(&format!(
            "{prefix}_mem[{}u] = {prefix}_c(hf_param({i}u));",
            frame.a + i
        ));
    }
    for i in 0..root.s_dim {
        e.line(&format!(
            "{prefix}_mem[{}u] = {prefix}_c(0.0);",
            frame.s + i
        ));
    }
    e.line(&format!("let r = {prefix}_obj{}();", program.root.0));
    e.line(&format!(
        "return select({result}, {prefix}_entire(), {prefix}_whole);"
    ));
    e.indent -= 1;
    e.line("}");
}

/// The slope form of the model, after its interval form: the dual prelude, the interval form's library
/// functions and objects printed again over dual intervals ([`dual_text`]), and `fn hfd_model(lo:
/// vec3<f32>, hi: vec3<f32>, d: vec3<f32>) -> vec4<f32>`, which holds F over the box and its slope
/// along d. Where the model calls a library helper of the interval form's own (the Perlin tables
/// read at an interval), the slope is the whole line: those helpers don't track one.
fn dual_form(e: &mut Emitter, body: &str, spans: &[Option<Span>], rough: bool) {
    e.span = None;
    for l in DUAL_PRELUDE.lines() {
        e.line(l);
    }
    for (l, span) in body.lines().zip(spans) {
        e.out.push_str(&dual_text(l));
        e.out.push('\n');
        e.line_spans.push(*span);
    }
    form_entry(
        e,
        "hfd",
        "(lo: vec3<f32>, hi: vec3<f32>, d: vec3<f32>) -> vec4<f32>",
        |i| format!("vec4<f32>(min(lo[{i}], hi[{i}]), max(lo[{i}], hi[{i}]), d[{i}], 0.0)"),
        if rough { "hfd_rough(r.xy)" } else { "r" },
    );
}

/// One line of the interval form as the slope form: every `hfi_` name (ours only: a HyperFun name
/// reaches the text only after a `v{n}_` prefix) becomes its `hfd_` twin in `shaders/dual.wgsl`, the
/// interval type `vec2<f32>` becomes the dual `vec4<f32>`, and an interval literal `vec2<f32>(lo, hi)`
/// a number's dual, `hfd_lit(lo, hi)`.
fn dual_text(line: &str) -> String {
    let line = line
        .replace("vec2<f32>(", "hfd_lit(")
        .replace("vec2<f32>", "vec4<f32>");
    let mut out = String::with_capacity(line.len());
    let mut rest = line.as_str();
    while let Some(k) = rest.find("hfi_") {
        let starts = rest[..k]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_'));
        out.push_str(&rest[..k]);
        out.push_str(if starts { "hfd_" } else { "hfi_" });
        rest = &rest[k + 4..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_parse_with_needs() {
        let s = parse_sections(
            "// x\n// @fn hfA\n// @needs h1, h2\nfn a() {}\n// @end\n// @helper h1\nfn h1() {}\n// @end\n",
        );
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].name, "hfA");
        assert_eq!(s[0].needs, vec!["h1", "h2"]);
        assert_eq!(s[0].text, "fn a() {}\n");
    }

    #[test]
    fn the_slope_form_renames_only_our_interval_names() {
        assert_eq!(
            dual_text(
                "let t3 = hfi_add(v2_hfi_x, vec2<f32>(1.0, 2.0)); var v: vec2<f32> = hfi_nan();"
            ),
            "let t3 = hfd_add(v2_hfi_x, hfd_lit(1.0, 2.0)); var v: vec4<f32> = hfd_nan();"
        );
        assert_eq!(
            dual_text("hfi_mem[3u] = hfi_mem[4u];"),
            "hfd_mem[3u] = hfd_mem[4u];"
        );
    }

    #[test]
    fn literals_are_valid_wgsl() {
        assert_eq!(literal(0.5), "0.5");
        assert_eq!(literal(3.0), "3.0");
        assert_eq!(literal(-2.0), "(-2.0)");
        assert_eq!(literal(1e300), "hf_inf()");
        assert_eq!(literal(f64::NAN), "hf_nan()");
    }
}
