//! Colours of the scene, chosen to stay distinguishable in greyscale and on a projector.

/// An sRGB colour with straight alpha, 8 bits a channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Colour {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Colour {
    pub const fn srgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b, a: 255 }
    }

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

pub const BACKGROUND: Colour = Colour::srgb(0xF5, 0xF4, 0xF0);
pub const GRID: Colour = Colour::srgb(0xC9, 0xC8, 0xC2);
pub const GRID_MAJOR: Colour = Colour::srgb(0xA3, 0xA2, 0x9C);
pub const RAIL: Colour = Colour::srgb(0x3A, 0x3F, 0x47);
pub const SLIDER: Colour = Colour::srgb(0x9C, 0xA6, 0xB0);
pub const LEG: Colour = Colour::srgb(0x5F, 0x6B, 0x78);
pub const JOINT: Colour = Colour::srgb(0x2B, 0x2F, 0x35);
pub const COM: Colour = Colour::srgb(0xE0, 0x1A, 0x84);
pub const COM_OUTLINE: Colour = Colour::srgb(0x14, 0x14, 0x18);
pub const SHADOW: Colour = Colour::srgb(0x20, 0x20, 0x24).with_alpha(70);
pub const WORKSPACE: Colour = Colour::srgb(0x6E, 0x9E, 0x7A);
pub const AXIS_X: Colour = Colour::srgb(0xC8, 0x3C, 0x3C);
pub const AXIS_Y: Colour = Colour::srgb(0x3C, 0x9A, 0x48);
pub const AXIS_Z: Colour = Colour::srgb(0x3C, 0x64, 0xC8);
pub const TEXT: Colour = Colour::srgb(0x22, 0x24, 0x28);

/// One colour per case: dark blue for the first (the baseline), light orange for the second;
/// they differ in luminance as well as hue.
pub const CASES: [Colour; 4] = [
    Colour::srgb(0x1F, 0x4E, 0x9C),
    Colour::srgb(0xF2, 0x9E, 0x38),
    Colour::srgb(0x2A, 0x9D, 0x8F),
    Colour::srgb(0x8E, 0x44, 0xAD),
];

pub fn case_colour(index: usize) -> Colour {
    CASES[index % CASES.len()]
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
}
