//! Colours of the scene, chosen to stay distinguishable in greyscale and on a projector.

/// An sRGB colour with straight alpha, 8 bits a channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Colour {
    /// Red, sRGB-encoded.
    pub r: u8,
    /// Green, sRGB-encoded.
    pub g: u8,
    /// Blue, sRGB-encoded.
    pub b: u8,
    /// Opacity: 0 transparent, 255 opaque.
    pub a: u8,
}

impl Colour {
    /// An opaque colour from its sRGB channels.
    pub const fn srgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b, a: 255 }
    }

    /// The same colour with opacity `a` (0 transparent, 255 opaque).
    pub const fn with_alpha(self, a: u8) -> Self {
        Self { a, ..self }
    }

    /// Linear-light RGBA in [0, 1], what the shaders blend in.
    pub fn to_linear(self) -> [f32; 4] {
        let decode = |c: u8| {
            let c = c as f32 / 255.0;
            if c <= 0.04045 {
                c / 12.92
            } else {
                ((c + 0.055) / 1.055).powf(2.4)
            }
        };
        [
            decode(self.r),
            decode(self.g),
            decode(self.b),
            self.a as f32 / 255.0,
        ]
    }

    /// Relative luminance (Rec. 709), for the greyscale checks.
    pub fn luminance(self) -> f32 {
        let [r, g, b, _] = self.to_linear();
        0.2126 * r + 0.7152 * g + 0.0722 * b
    }
}

/// The warm off-white behind the scene.
pub const BACKGROUND: Colour = Colour::srgb(0xF5, 0xF4, 0xF0);
/// The ground grid's minor lines.
pub const GRID: Colour = Colour::srgb(0xC9, 0xC8, 0xC2);
/// The ground grid's major lines.
pub const GRID_MAJOR: Colour = Colour::srgb(0xA3, 0xA2, 0x9C);
// The machine in neutral greys: colour in the view belongs to the cases (and the COM and axes).
// In slate greys, the solid robot's legs read as navy beside the blue baseline's ghost, and a
// newcomer took the solid robot for the blue case.

/// The fixed rails the sliders run along.
pub const RAIL: Colour = Colour::srgb(0x40, 0x3F, 0x3D);
/// The sliders (the actuated input links).
pub const SLIDER: Colour = Colour::srgb(0xA9, 0xA7, 0xA3);
/// The parallelogram legs.
pub const LEG: Colour = Colour::srgb(0x6E, 0x6C, 0x68);
/// The payload, a block of steel under the platform: darker than the legs, lighter than the
/// rails.
pub const PAYLOAD: Colour = Colour::srgb(0x55, 0x52, 0x4C);
/// The joints at either end of the legs.
pub const JOINT: Colour = Colour::srgb(0x2E, 0x2D, 0x2B);
/// The common centre of mass: its marker and its path.
pub const COM: Colour = Colour::srgb(0xE0, 0x1A, 0x84);
/// The dark ring around the COM marker and its dashed drop line.
pub const COM_OUTLINE: Colour = Colour::srgb(0x14, 0x14, 0x18);
/// The translucent disc under the COM on the ground.
pub const SHADOW: Colour = Colour::srgb(0x20, 0x20, 0x24).with_alpha(70);
/// The outline of the workspace box.
pub const WORKSPACE: Colour = Colour::srgb(0x6E, 0x9E, 0x7A);
/// The exact reachable set's wire surface: a muted blue-grey, apart from the cube's green.
pub const REACHABLE: Colour = Colour::srgb(0x8A, 0x9B, 0xB8);
/// The x axis wherever axes are colour-coded (the triad, per-axis curves).
pub const AXIS_X: Colour = Colour::srgb(0xC8, 0x3C, 0x3C);
/// The y axis wherever axes are colour-coded.
pub const AXIS_Y: Colour = Colour::srgb(0x3C, 0x9A, 0x48);
/// The z axis wherever axes are colour-coded.
pub const AXIS_Z: Colour = Colour::srgb(0x3C, 0x64, 0xC8);
/// Labels and legend text.
pub const TEXT: Colour = Colour::srgb(0x22, 0x24, 0x28);
/// The words written in the colour of a line they name ("workspace", "reachable set", the axes'
/// "+x", "+y", "+z"), darkened where the line's colour is too light for text: "workspace" in
/// the cube's green stood at 2.8:1 against the background, "+y" at 3.2:1.
pub const WORKSPACE_TEXT: Colour = Colour::srgb(0x3E, 0x6E, 0x4B);
/// The reachable set's label.
pub const REACHABLE_TEXT: Colour = Colour::srgb(0x4E, 0x5E, 0x7A);
/// The axes' labels, x, y, z.
pub const AXIS_TEXTS: [Colour; 3] = [AXIS_X, Colour::srgb(0x2A, 0x74, 0x35), AXIS_Z];
/// A refused input: its message and the handles while the refusal stands.
pub const REFUSED: Colour = Colour::srgb(0xB0, 0x10, 0x10);
/// The handle under the pointer.
pub const HIGHLIGHT: Colour = Colour::srgb(0xFF, 0xC8, 0x00);

/// One colour per case: dark blue for the first (the baseline), light orange for the second;
/// they differ in luminance as well as hue.
pub const CASES: [Colour; 4] = [
    Colour::srgb(0x1F, 0x4E, 0x9C),
    Colour::srgb(0xF2, 0x9E, 0x38),
    Colour::srgb(0x2A, 0x9D, 0x8F),
    Colour::srgb(0x8E, 0x44, 0xAD),
];

/// The colour of case `index`, cycling through `CASES`.
pub fn case_colour(index: usize) -> Colour {
    CASES[index % CASES.len()]
}

/// Text in each case's colour, darkened where the colour itself is too light to read as text:
/// the light orange stands at about 2:1 against the background, and small chart labels need the
/// 4.5:1 of WCAG's body text.
pub const CASE_TEXTS: [Colour; 4] = [
    CASES[0],
    Colour::srgb(0xA0, 0x5A, 0x00),
    Colour::srgb(0x1B, 0x6B, 0x61),
    CASES[3],
];

/// The text colour of case `index`, cycling as `case_colour` does.
pub fn case_text_colour(index: usize) -> Colour {
    CASE_TEXTS[index % CASE_TEXTS.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_differ_in_greyscale() {
        let distinct = |a: Colour, b: Colour, what: &str| {
            assert!(
                (a.luminance() - b.luminance()).abs() > 0.04,
                "{what}: {a:?} vs {b:?}"
            );
        };
        // Parts that touch in the picture, and everything against the background.
        for (a, b, what) in [
            (RAIL, SLIDER, "rail / slider"),
            (RAIL, LEG, "rail / leg"),
            (LEG, SLIDER, "leg / slider"),
            (COM, SLIDER, "COM / slider"),
            (CASES[0], CASES[1], "the two cases"),
        ] {
            distinct(a, b, what);
        }
        for part in [RAIL, SLIDER, LEG, COM, COM_OUTLINE, CASES[0], CASES[1]] {
            distinct(part, BACKGROUND, "against the background");
        }
        assert!((CASES[0].luminance() - CASES[1].luminance()).abs() > 0.2);
    }

    /// WCAG 2's contrast ratio, from the sRGB bytes: (L1 + 0.05) / (L2 + 0.05).
    fn contrast(a: Colour, b: Colour) -> f64 {
        let luminance = |c: Colour| {
            let linear = |byte: u8| {
                let v = f64::from(byte) / 255.0;
                if v <= 0.04045 {
                    v / 12.92
                } else {
                    ((v + 0.055) / 1.055).powf(2.4)
                }
            };
            let (r, g, b) = (c.r, c.g, c.b);
            0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b)
        };
        let (la, lb) = (luminance(a), luminance(b));
        (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
    }

    #[test]
    fn words_in_a_lines_colour_read_against_the_background() {
        // The lines' own colours are too light for text...
        for line in [WORKSPACE, REACHABLE, AXIS_Y] {
            assert!(contrast(line, BACKGROUND) < 4.5, "{line:?}");
        }
        // ...their words are not.
        for text in [WORKSPACE_TEXT, REACHABLE_TEXT].iter().chain(&AXIS_TEXTS) {
            let ratio = contrast(*text, BACKGROUND);
            assert!(ratio >= 4.5, "{text:?}: {ratio:.2}");
        }
    }

    #[test]
    fn case_text_reads_against_the_background() {
        // The light orange itself does not: that is why the text has its own colours.
        assert!(contrast(CASES[1], BACKGROUND) < 3.0);
        for (index, text) in CASE_TEXTS.iter().enumerate() {
            let ratio = contrast(*text, BACKGROUND);
            assert!(ratio >= 4.5, "case {index}: {ratio:.2}");
        }
    }
}
