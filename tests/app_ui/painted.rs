//! Where egui painted a text in a harness's last frame, for tests of what covers what.

use egui_kittest::Harness;
use orthoglide::app::OrthoglideApp;

/// Where egui painted each text that reads `word` in the harness's last frame (a halo's copies
/// each on its own).
pub(crate) fn painted(harness: &Harness<'static, OrthoglideApp>, word: &str) -> Vec<egui::Rect> {
    painted_where(harness, |text| text == word)
}

/// Where egui painted each text that holds `part` in the harness's last frame.
pub(crate) fn painted_containing(
    harness: &Harness<'static, OrthoglideApp>,
    part: &str,
) -> Vec<egui::Rect> {
    painted_where(harness, |text| text.contains(part))
}

fn painted_where(
    harness: &Harness<'static, OrthoglideApp>,
    wanted: impl Fn(&str) -> bool,
) -> Vec<egui::Rect> {
    // The view's labels come as one shape of many, put in a place reserved under the plates.
    fn texts<'a>(shape: &'a egui::Shape, found: &mut Vec<&'a egui::epaint::TextShape>) {
        match shape {
            egui::Shape::Text(text) => found.push(text),
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|shape| texts(shape, found)),
            _ => {}
        }
    }
    let mut found = Vec::new();
    for clipped in &harness.output().shapes {
        texts(&clipped.shape, &mut found);
    }
    found
        .into_iter()
        .filter(|text| wanted(text.galley.text()))
        .map(|text| egui::Rect::from_min_size(text.pos, text.galley.size()))
        .collect()
}
