//! The viewer's keyboard controls: which key does what, and how each edit changes the scene and
//! the render options. Plain functions on plain data, so they are unit-tested without a window.

use crate::frame::RenderOptions;
use crate::params::{KindWidths, LineParams, MAX_LINK_DEPTH, MAX_MISSES, MAX_SEARCH_WIDTH_PX};
use crate::scene::Scene;
use crate::style::{BuiltinPattern, Fill, KindInks, PatternSource, Rgb, Shading, StrokeWeight};

/// A key press, independent of the windowing library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A printable key, as typed (case is ignored; Shift comes separately).
    Char(char),
    Tab,
    Escape,
}

/// A kind of important edge (Algorithm 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    Boundary,
    Crease,
    Silhouette,
}

/// A numeric setting stepped up or down by a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    LinkDepth,
    MaxMisses,
    SearchWidth,
    CreaseAngle,
    ReferenceScale,
    StrokeWidth,
}

/// What the window shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ViewMode {
    /// The finished print.
    #[default]
    Print,
    /// The reference id image, each id in its own colour.
    ReferenceIds,
    /// Only the traced polylines.
    PolylinesOnly,
}

/// A change to the scene, the render options or the view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edit {
    ToggleKind(LineKind),
    /// The selected object's hidden lines on / off.
    ToggleHiddenLines,
    /// The selected object's width by depth on ([`DEPTH_WIDTHS`]) / off.
    ToggleDepthWidth,
    /// The selected object's widths by kind: a keyblock's ([`KEYBLOCK_WIDTHS`]) / uniform.
    ToggleKindWidths,
    /// The selected object's inks by kind: folds in [`FOLD_INK`] / all in the style's ink.
    ToggleKindInks,
    /// Steps the selected object's taper lengths (both ends) by +1 or −1 of [`TAPER_STEP_PX`];
    /// below 0 it is the brush's own again.
    StepTaper(i32),
    /// Steps the selected object's minimum stroke width by +1 or −1 of [`MIN_WIDTH_STEP_PX`].
    StepMinWidth(i32),
    NextObject,
    CycleColour,
    TogglePaper,
    /// Steps a setting by +1 or −1 of its step.
    Step(Setting, i32),
    /// Switches to this view, or back to the print when it is already shown.
    ToggleView(ViewMode),
}

/// What a key asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    Quit,
    ResetCamera,
    FitCamera,
    /// Perspective, orthographic, oblique, reverse perspective, then perspective again.
    CycleProjection,
    Screenshot,
    Help,
    Edit(Edit),
}

/// The key bindings, for the help text: keys and what they do.
pub const KEY_HELP: &[(&str, &str)] = &[
    ("left drag", "orbit"),
    ("right / middle drag", "pan"),
    ("wheel", "zoom"),
    ("R", "reset camera (and strokes)"),
    ("F", "fit the scene"),
    ("O", "projection: perspective, orthographic, oblique, reverse perspective"),
    ("1 / 2 / 3", "toggle boundary / crease / silhouette lines of the selected object"),
    ("V", "hidden lines of the selected object on / off (dashed)"),
    ("Z", "width by depth of the selected object on / off (nearer thicker)"),
    ("G", "widths by kind of the selected object: contour heavier than folds / uniform"),
    ("E", "inks by kind of the selected object: folds in iron red / all in one ink"),
    ("K / Shift+K", "taper length + / − 5 px (below 0: the brush's own)"),
    ("N / Shift+N", "minimum stroke width + / − 0.5 px"),
    ("Tab", "select the next object"),
    (
        "C",
        "cycle the selected object's colour: flat, pattern, Bokashi 1, Bokashi 2 Gouraud, Bokashi 2 Phong",
    ),
    ("P", "paper on / off"),
    ("L / Shift+L, ] / [", "link depth + / −"),
    ("M / Shift+M", "max misses + / −"),
    ("W / Shift+W", "search width + / −"),
    ("A / Shift+A", "crease angle + / − 5°"),
    ("I / Shift+I", "reference (id image) scale + / − 0.25"),
    ("B / Shift+B", "stroke (brush) width + / − 0.5 px"),
    ("D", "show the reference id image"),
    ("T", "show the traced polylines only"),
    ("S", "save a screenshot PNG"),
    ("H", "print this help"),
    ("Esc / Q", "quit"),
];

/// The width factors at the nearest and farthest depth that Z turns on.
pub const DEPTH_WIDTHS: [f32; 2] = [1.5, 0.5];

/// The widths by kind that G turns on: the contour heavier than the folds, as the presets
/// draw them.
pub const KEYBLOCK_WIDTHS: KindWidths = KindWidths {
    silhouette: 1.25,
    boundary: 1.0,
    crease: 0.85,
};

/// The ink that E gives the selected object's creases and boundaries: an iron-red (bengara)
/// keyblock ink, as prints used for the inner lines of faces and hands.
pub const FOLD_INK: Rgb = [0.55, 0.2, 0.12];

/// K's step of the taper lengths, and their largest (output pixels).
pub const TAPER_STEP_PX: f32 = 5.0;
const MAX_TAPER_PX: f32 = 200.0;

/// N's step of the minimum stroke width, and its largest (output pixels).
pub const MIN_WIDTH_STEP_PX: f32 = 0.5;
const MAX_MIN_WIDTH_PX: f32 = 16.0;

/// The action bound to `key`, with Shift held or not.
pub fn action_for_key(key: Key, shift: bool) -> Option<Action> {
    let step = if shift { -1 } else { 1 };
    let edit = |e| Some(Action::Edit(e));
    match key {
        Key::Escape => Some(Action::Quit),
        Key::Tab => edit(Edit::NextObject),
        Key::Char(c) => match c.to_ascii_lowercase() {
            'q' => Some(Action::Quit),
            'r' => Some(Action::ResetCamera),
            'f' => Some(Action::FitCamera),
            'o' => Some(Action::CycleProjection),
            's' => Some(Action::Screenshot),
            'h' => Some(Action::Help),
            '1' | '!' => edit(Edit::ToggleKind(LineKind::Boundary)),
            '2' | '@' => edit(Edit::ToggleKind(LineKind::Crease)),
            '3' | '#' => edit(Edit::ToggleKind(LineKind::Silhouette)),
            'c' => edit(Edit::CycleColour),
            'v' => edit(Edit::ToggleHiddenLines),
            'z' => edit(Edit::ToggleDepthWidth),
            'g' => edit(Edit::ToggleKindWidths),
            'e' => edit(Edit::ToggleKindInks),
            'k' => edit(Edit::StepTaper(step)),
            'n' => edit(Edit::StepMinWidth(step)),
            'p' => edit(Edit::TogglePaper),
            'l' => edit(Edit::Step(Setting::LinkDepth, step)),
            ']' => edit(Edit::Step(Setting::LinkDepth, 1)),
            '[' => edit(Edit::Step(Setting::LinkDepth, -1)),
            'm' => edit(Edit::Step(Setting::MaxMisses, step)),
            'w' => edit(Edit::Step(Setting::SearchWidth, step)),
            'a' => edit(Edit::Step(Setting::CreaseAngle, step)),
            'i' => edit(Edit::Step(Setting::ReferenceScale, step)),
            'b' => edit(Edit::Step(Setting::StrokeWidth, step)),
            'd' => edit(Edit::ToggleView(ViewMode::ReferenceIds)),
            't' => edit(Edit::ToggleView(ViewMode::PolylinesOnly)),
            _ => None,
        },
    }
}

/// The colour styles that C cycles through, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColourKind {
    Flat,
    Pattern,
    Bokashi1,
    Bokashi2Gouraud,
    Bokashi2Phong,
}

impl ColourKind {
    const CYCLE: [ColourKind; 5] = [
        Self::Flat,
        Self::Pattern,
        Self::Bokashi1,
        Self::Bokashi2Gouraud,
        Self::Bokashi2Phong,
    ];

    /// The kind of a fill.
    pub fn of(fill: &Fill) -> Self {
        match fill {
            Fill::Flat => Self::Flat,
            Fill::Pattern { .. } => Self::Pattern,
            Fill::Bokashi1 { .. } => Self::Bokashi1,
            Fill::Bokashi2 {
                shading: Shading::Gouraud,
                ..
            } => Self::Bokashi2Gouraud,
            Fill::Bokashi2 {
                shading: Shading::Phong,
                ..
            } => Self::Bokashi2Phong,
        }
    }

    /// The next kind in the cycle.
    pub fn next(self) -> Self {
        let i = Self::CYCLE.iter().position(|&k| k == self).unwrap_or(0);
        Self::CYCLE[(i + 1) % Self::CYCLE.len()]
    }

    /// Short name for the title bar.
    pub fn label(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Pattern => "pattern",
            Self::Bokashi1 => "bokashi1",
            Self::Bokashi2Gouraud => "bokashi2-gouraud",
            Self::Bokashi2Phong => "bokashi2-phong",
        }
    }

    /// A default fill of this kind for an object of `colour`.
    fn default_fill(self, colour: Rgb) -> Fill {
        let shade = colour.map(|c| c * 0.45);
        match self {
            Self::Flat => Fill::Flat,
            Self::Pattern => Fill::Pattern {
                source: PatternSource::Builtin(BuiltinPattern::Seigaiha),
                ink: shade,
                scale: 1.0,
            },
            Self::Bokashi1 => Fill::bokashi1(shade),
            Self::Bokashi2Gouraud => Fill::Bokashi2 {
                shading: Shading::Gouraud,
                shade,
            },
            Self::Bokashi2Phong => Fill::Bokashi2 {
                shading: Shading::Phong,
                shade,
            },
        }
    }
}

/// The viewer's own state that keys change besides the scene and options.
#[derive(Debug, Clone, PartialEq)]
pub struct Controls {
    /// Index of the selected object in `scene.objects`.
    pub selected: usize,
    pub view: ViewMode,
    /// Each object's fill as given, restored when C cycles back to its kind.
    original_fills: Vec<Fill>,
}

impl Controls {
    /// Controls for `scene`, with the first object selected.
    pub fn new(scene: &Scene) -> Self {
        Self {
            selected: 0,
            view: ViewMode::Print,
            original_fills: scene
                .objects
                .iter()
                .map(|o| o.colour.fill.clone())
                .collect(),
        }
    }

    /// Applies `edit`. Values stay within the ranges [`LineParams::validate`] and
    /// [`RenderOptions::validate`] accept. Returns whether anything changed.
    pub fn apply(&mut self, edit: Edit, scene: &mut Scene, options: &mut RenderOptions) -> bool {
        match edit {
            Edit::NextObject => {
                let before = self.selected;
                self.selected = (self.selected + 1) % scene.objects.len().max(1);
                before != self.selected
            }
            Edit::ToggleView(view) => {
                self.view = if self.view == view {
                    ViewMode::Print
                } else {
                    view
                };
                true
            }
            Edit::TogglePaper => {
                options.paper = !options.paper;
                true
            }
            Edit::Step(Setting::ReferenceScale, step) => {
                let scale = (options.reference_scale + 0.25 * step as f32).clamp(0.25, 2.0);
                let changed = scale != options.reference_scale;
                options.reference_scale = scale;
                changed
            }
            Edit::CycleColour => self.cycle_colour(scene),
            Edit::ToggleKindWidths => self.edit_lines(scene, |p| {
                p.kind_widths = if p.kind_widths == KindWidths::default() {
                    KEYBLOCK_WIDTHS
                } else {
                    KindWidths::default()
                };
            }),
            Edit::ToggleKindInks => match scene.objects.get_mut(self.selected) {
                Some(object) => {
                    let inks = &mut object.lines.kind_inks;
                    *inks = if *inks == KindInks::default() {
                        KindInks {
                            silhouette: None,
                            boundary: Some(FOLD_INK),
                            crease: Some(FOLD_INK),
                        }
                    } else {
                        KindInks::default()
                    };
                    true
                }
                None => false,
            },
            Edit::StepTaper(step) => self.edit_weight(scene, |w| {
                let next = w.taper_start_px.unwrap_or(0.0) + TAPER_STEP_PX * step as f32;
                let taper = (next >= 0.0).then_some(next.min(MAX_TAPER_PX));
                w.taper_start_px = taper;
                w.taper_end_px = taper;
            }),
            Edit::StepMinWidth(step) => self.edit_weight(scene, |w| {
                w.min_width_px =
                    (w.min_width_px + MIN_WIDTH_STEP_PX * step as f32).clamp(0.0, MAX_MIN_WIDTH_PX);
            }),
            Edit::ToggleDepthWidth => match scene.objects.get_mut(self.selected) {
                Some(object) => {
                    let weight = &mut object.lines.weight;
                    weight.depth_factors = if weight.by_depth() {
                        [1.0, 1.0]
                    } else {
                        DEPTH_WIDTHS
                    };
                    true
                }
                None => false,
            },
            Edit::ToggleHiddenLines => match scene.objects.get_mut(self.selected) {
                Some(object) => {
                    let hidden = &mut object.lines.hidden.enabled;
                    *hidden = !*hidden;
                    true
                }
                None => false,
            },
            Edit::ToggleKind(kind) => self.edit_lines(scene, |p| {
                let kinds = &mut p.kinds;
                let flag = match kind {
                    LineKind::Boundary => &mut kinds.boundaries,
                    LineKind::Crease => &mut kinds.creases,
                    LineKind::Silhouette => &mut kinds.silhouettes,
                };
                *flag = !*flag;
            }),
            Edit::Step(setting, step) => self.edit_lines(scene, |p| step_line(p, setting, step)),
        }
    }

    /// Runs `change` on the selected object's line parameters.
    fn edit_lines(&self, scene: &mut Scene, change: impl FnOnce(&mut LineParams)) -> bool {
        let Some(object) = scene.objects.get_mut(self.selected) else {
            return false;
        };
        let before = object.lines.params;
        change(&mut object.lines.params);
        before != object.lines.params
    }

    fn edit_weight(&self, scene: &mut Scene, change: impl FnOnce(&mut StrokeWeight)) -> bool {
        let Some(object) = scene.objects.get_mut(self.selected) else {
            return false;
        };
        let before = object.lines.weight;
        change(&mut object.lines.weight);
        before != object.lines.weight
    }

    fn cycle_colour(&self, scene: &mut Scene) -> bool {
        let Some(object) = scene.objects.get_mut(self.selected) else {
            return false;
        };
        let next = ColourKind::of(&object.colour.fill).next();
        object.colour.fill = match self.original_fills.get(self.selected) {
            Some(original) if ColourKind::of(original) == next => original.clone(),
            _ => next.default_fill(object.colour.colour),
        };
        let bokashi = !matches!(next, ColourKind::Flat | ColourKind::Pattern);
        if bokashi && scene.lights.is_empty() {
            scene.lights.extend(scene.default_light());
        }
        true
    }
}

/// Steps one line setting, clamped to what [`LineParams::validate`] accepts.
fn step_line(p: &mut LineParams, setting: Setting, step: i32) {
    let step_u32 = |v: u32, max: u32| v.saturating_add_signed(step).min(max);
    match setting {
        Setting::LinkDepth => p.link_depth = step_u32(p.link_depth, MAX_LINK_DEPTH),
        Setting::MaxMisses => p.max_misses = step_u32(p.max_misses, MAX_MISSES),
        Setting::SearchWidth => {
            p.search_width_px = step_u32(p.search_width_px, MAX_SEARCH_WIDTH_PX)
        }
        Setting::CreaseAngle => {
            p.crease_angle_deg = (p.crease_angle_deg + 5.0 * step as f32).clamp(0.0, 180.0)
        }
        Setting::StrokeWidth => {
            p.stroke_width_px = (p.stroke_width_px + 0.5 * step as f32).clamp(0.0, 1024.0)
        }
        // A render option, handled by `Controls::apply`.
        Setting::ReferenceScale => {}
    }
}

/// The state part of the title bar: the selected object's settings and the global ones.
pub fn status_text(controls: &Controls, scene: &Scene, options: &RenderOptions) -> String {
    let view = match controls.view {
        ViewMode::Print => "print",
        ViewMode::ReferenceIds => "reference ids",
        ViewMode::PolylinesOnly => "polylines",
    };
    let paper = if options.paper { "on" } else { "off" };
    let global = format!(
        "ref ×{:.2} | paper {paper} | view {view}",
        options.reference_scale
    );
    let Some(object) = scene.objects.get(controls.selected) else {
        return format!("no objects | {global}");
    };
    let p = &object.lines.params;
    let kind = |on: bool, c: char| if on { c } else { '-' };
    format!(
        "obj {}/{} {} lines {}{}{} | depth {} misses {} width {} crease {:.0}° stroke {:.1} | {global}",
        controls.selected + 1,
        scene.objects.len(),
        ColourKind::of(&object.colour.fill).label(),
        kind(p.kinds.boundaries, 'B'),
        kind(p.kinds.creases, 'C'),
        kind(p.kinds.silhouettes, 'S'),
        p.link_depth,
        p.max_misses,
        p.search_width_px,
        p.crease_angle_deg,
        p.stroke_width_px,
    )
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::mesh::Mesh;
    use crate::scene::Object;

    fn scene(objects: usize) -> Scene {
        let mesh = Arc::new(
            Mesh::new(
                &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                &[[0, 1, 2]],
            )
            .unwrap(),
        );
        Scene {
            objects: (0..objects).map(|_| Object::new(mesh.clone())).collect(),
            lights: Vec::new(),
        }
    }

    fn press(c: char, shift: bool) -> Edit {
        match action_for_key(Key::Char(c), shift) {
            Some(Action::Edit(e)) => e,
            other => panic!("{c}: {other:?}"),
        }
    }

    #[test]
    fn keys_map_to_actions() {
        assert_eq!(action_for_key(Key::Escape, false), Some(Action::Quit));
        assert_eq!(action_for_key(Key::Char('Q'), true), Some(Action::Quit));
        assert_eq!(
            action_for_key(Key::Char('r'), false),
            Some(Action::ResetCamera)
        );
        assert_eq!(
            action_for_key(Key::Char('f'), false),
            Some(Action::FitCamera)
        );
        assert_eq!(
            action_for_key(Key::Char('s'), false),
            Some(Action::Screenshot)
        );
        assert_eq!(
            action_for_key(Key::Tab, false),
            Some(Action::Edit(Edit::NextObject))
        );
        assert_eq!(press('L', true), Edit::Step(Setting::LinkDepth, -1));
        assert_eq!(press('l', false), Edit::Step(Setting::LinkDepth, 1));
        assert_eq!(press('[', false), Edit::Step(Setting::LinkDepth, -1));
        assert_eq!(press(']', false), Edit::Step(Setting::LinkDepth, 1));
        assert_eq!(press('2', false), Edit::ToggleKind(LineKind::Crease));
        assert_eq!(press('d', false), Edit::ToggleView(ViewMode::ReferenceIds));
        assert_eq!(press('t', false), Edit::ToggleView(ViewMode::PolylinesOnly));
        assert_eq!(press('v', false), Edit::ToggleHiddenLines);
        assert_eq!(press('z', false), Edit::ToggleDepthWidth);
        assert_eq!(action_for_key(Key::Char('x'), false), None);
    }

    #[test]
    fn steps_change_the_selected_object_within_range() {
        let mut scene = scene(2);
        let mut options = RenderOptions::default();
        let mut controls = Controls::new(&scene);
        let defaults = LineParams::default();

        for (c, shift) in [
            ('l', false),
            ('m', true),
            ('w', false),
            ('a', true),
            ('b', false),
        ] {
            assert!(controls.apply(press(c, shift), &mut scene, &mut options));
        }
        let p = scene.objects[0].lines.params;
        assert_eq!(p.link_depth, defaults.link_depth + 1);
        assert_eq!(p.max_misses, defaults.max_misses - 1);
        assert_eq!(p.search_width_px, defaults.search_width_px + 1);
        assert_eq!(p.crease_angle_deg, defaults.crease_angle_deg - 5.0);
        assert_eq!(p.stroke_width_px, defaults.stroke_width_px + 0.5);
        assert_eq!(
            scene.objects[1].lines.params, defaults,
            "only the selected one"
        );

        // Tab selects the second object, and it wraps around.
        assert!(controls.apply(Edit::NextObject, &mut scene, &mut options));
        assert_eq!(controls.selected, 1);
        controls.apply(
            Edit::ToggleKind(LineKind::Silhouette),
            &mut scene,
            &mut options,
        );
        assert!(!scene.objects[1].lines.params.kinds.silhouettes);
        controls.apply(Edit::NextObject, &mut scene, &mut options);
        assert_eq!(controls.selected, 0);

        // Clamped at the bounds, reporting no change there.
        for _ in 0..(MAX_LINK_DEPTH + 5) {
            controls.apply(Edit::Step(Setting::LinkDepth, 1), &mut scene, &mut options);
        }
        assert_eq!(scene.objects[0].lines.params.link_depth, MAX_LINK_DEPTH);
        assert!(!controls.apply(Edit::Step(Setting::LinkDepth, 1), &mut scene, &mut options));
        for _ in 0..10 {
            controls.apply(
                Edit::Step(Setting::SearchWidth, -1),
                &mut scene,
                &mut options,
            );
            controls.apply(
                Edit::Step(Setting::CreaseAngle, -1),
                &mut scene,
                &mut options,
            );
            controls.apply(
                Edit::Step(Setting::StrokeWidth, -1),
                &mut scene,
                &mut options,
            );
        }
        let p = scene.objects[0].lines.params;
        assert_eq!(
            (p.search_width_px, p.crease_angle_deg, p.stroke_width_px),
            (0, 0.0, 0.0)
        );
        p.validate().unwrap();
    }

    #[test]
    fn global_settings_and_views_toggle() {
        let mut scene = scene(1);
        let mut options = RenderOptions::default();
        let mut controls = Controls::new(&scene);
        controls.apply(press('p', false), &mut scene, &mut options);
        assert!(!options.paper);
        controls.apply(press('i', true), &mut scene, &mut options);
        assert_eq!(options.reference_scale, 0.75);
        for _ in 0..10 {
            controls.apply(press('i', false), &mut scene, &mut options);
        }
        assert_eq!(options.reference_scale, 2.0);
        options.validate().unwrap();

        assert!(!scene.objects[0].lines.hidden.enabled);
        controls.apply(press('v', false), &mut scene, &mut options);
        assert!(scene.objects[0].lines.hidden.enabled);
        controls.apply(press('z', false), &mut scene, &mut options);
        assert_eq!(scene.objects[0].lines.weight.depth_factors, DEPTH_WIDTHS);
        controls.apply(press('z', false), &mut scene, &mut options);
        assert!(!scene.objects[0].lines.weight.by_depth());
        controls.apply(press('k', false), &mut scene, &mut options);
        controls.apply(press('k', false), &mut scene, &mut options);
        assert_eq!(scene.objects[0].lines.weight.taper_end_px, Some(10.0));
        for _ in 0..3 {
            controls.apply(press('k', true), &mut scene, &mut options);
        }
        assert_eq!(scene.objects[0].lines.weight.taper_start_px, None);
        controls.apply(press('g', false), &mut scene, &mut options);
        assert_eq!(scene.objects[0].lines.params.kind_widths, KEYBLOCK_WIDTHS);
        controls.apply(press('g', false), &mut scene, &mut options);
        assert_eq!(
            scene.objects[0].lines.params.kind_widths,
            KindWidths::default()
        );
        controls.apply(press('e', false), &mut scene, &mut options);
        let inks = scene.objects[0].lines.kind_inks;
        assert_eq!((inks.silhouette, inks.crease), (None, Some(FOLD_INK)));
        controls.apply(press('e', false), &mut scene, &mut options);
        assert_eq!(scene.objects[0].lines.kind_inks, KindInks::default());
        controls.apply(press('n', false), &mut scene, &mut options);
        assert_eq!(
            scene.objects[0].lines.weight.min_width_px,
            MIN_WIDTH_STEP_PX
        );
        scene.objects[0].lines.validate().unwrap();

        controls.apply(press('d', false), &mut scene, &mut options);
        assert_eq!(controls.view, ViewMode::ReferenceIds);
        controls.apply(press('t', false), &mut scene, &mut options);
        assert_eq!(controls.view, ViewMode::PolylinesOnly);
        controls.apply(press('t', false), &mut scene, &mut options);
        assert_eq!(controls.view, ViewMode::Print);
    }

    #[test]
    fn colour_cycles_through_five_styles_and_restores_the_original() {
        let mut scene = scene(1);
        let original = Fill::Pattern {
            source: PatternSource::Builtin(BuiltinPattern::Asanoha),
            ink: [1.0, 1.0, 1.0],
            scale: 2.0,
        };
        scene.objects[0].colour.fill = original.clone();
        let mut options = RenderOptions::default();
        let mut controls = Controls::new(&scene);
        let mut seen = Vec::new();
        for _ in 0..5 {
            controls.apply(Edit::CycleColour, &mut scene, &mut options);
            scene.objects[0].colour.validate().unwrap();
            seen.push(ColourKind::of(&scene.objects[0].colour.fill));
        }
        use ColourKind::*;
        assert_eq!(
            seen,
            [Bokashi1, Bokashi2Gouraud, Bokashi2Phong, Flat, Pattern]
        );
        assert_eq!(scene.objects[0].colour.fill, original);
        // Bokashi needs a light: one was added, once.
        assert_eq!(scene.lights.len(), 1);
        scene.validate().unwrap();
    }

    #[test]
    fn edits_on_an_empty_scene_change_nothing() {
        let mut scene = Scene::default();
        let mut options = RenderOptions::default();
        let mut controls = Controls::new(&scene);
        assert!(!controls.apply(Edit::CycleColour, &mut scene, &mut options));
        assert!(!controls.apply(Edit::NextObject, &mut scene, &mut options));
        assert!(!controls.apply(press('l', false), &mut scene, &mut options));
        assert!(status_text(&controls, &scene, &options).starts_with("no objects"));
    }

    #[test]
    fn status_names_the_selection_and_settings() {
        let mut scene = scene(2);
        let mut options = RenderOptions::default();
        let mut controls = Controls::new(&scene);
        controls.apply(Edit::NextObject, &mut scene, &mut options);
        controls.apply(press('1', false), &mut scene, &mut options);
        let text = status_text(&controls, &scene, &options);
        assert!(text.starts_with("obj 2/2 flat lines -CS"), "{text}");
        assert!(
            text.contains("depth 3 misses 2 width 2 crease 40°"),
            "{text}"
        );
        assert!(text.contains("paper on | view print"), "{text}");
    }
}
