//! The IDE's look, set once on the window's context: shared by the app, which applies it, and the
//! panels, which paint with it.
//!
//! On a software adapter every layer drawn over the window costs paint time in every frame (lavapipe:
//! about 25 ms a frame for the editor's column alone at 1280×760, measured with `.ci/keystroke`), and a
//! keystroke waits for the frame in progress and then its own. So the look is chosen to paint little:
//! in the dark theme every panel has the editor's colour, which the window's clear paints, and nothing
//! draws a background of its own.

use eframe::egui;

/// The editor's colours, dark whatever the window's theme (a palette after gruvbox's).
pub mod palette {
    use eframe::egui::Color32;
    pub const BG: Color32 = Color32::from_rgb(0x28, 0x28, 0x28);
    pub const TEXT: Color32 = Color32::from_rgb(0xeb, 0xdb, 0xb2);
    pub const GUTTER: Color32 = Color32::from_rgb(0x7c, 0x6f, 0x64);
    pub const COMMENT: Color32 = Color32::from_rgb(0x92, 0x83, 0x74);
    pub const KEYWORD: Color32 = Color32::from_rgb(0xfb, 0x49, 0x34);
    pub const NUMBER: Color32 = Color32::from_rgb(0xd3, 0x86, 0x9b);
    pub const STRING: Color32 = Color32::from_rgb(0x8e, 0xc0, 0x7c);
    pub const ARRAY: Color32 = Color32::from_rgb(0xfa, 0xbd, 0x2f);
    pub const LIBRARY: Color32 = Color32::from_rgb(0x83, 0xa5, 0x98);
    pub const PUNCT: Color32 = Color32::from_rgb(0xfe, 0x80, 0x19);
    pub const SELECTION: Color32 = Color32::from_rgb(0x50, 0x49, 0x45);
}

/// Sets the look on `ctx`: the panels' colour in the dark theme, and no blinking cursor (a blink
/// repaints the whole window twice a second; an idle IDE should paint nothing).
pub fn apply(ctx: &egui::Context) {
    ctx.style_mut_of(egui::Theme::Dark, |s| s.visuals.panel_fill = palette::BG);
    ctx.all_styles_mut(|s| s.visuals.text_cursor.blink = false);
}
