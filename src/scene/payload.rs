//! The payload as the audience sees it: a steel block under the platform, its size from its
//! mass, so that "carried but not planned for" has something to point at.

use glam::{Mat3, Vec3};

use super::palette::{self, Colour};
use super::robot::{self, PLATFORM_HALF_SIDE_M, RobotLook};
use super::{LegendEntry, Scene, Solid, Swatch};

/// Steel's density, in kg/m^3: the block is the cube of steel that weighs the payload.
const STEEL_DENSITY_KG_PER_M3: f64 = 7850.0;
/// The largest block drawn, half its side in metres: 4 kg of steel, twice the payload chart's
/// least span. Heavier payloads (the range reaches far past what the robot could carry) keep this
/// size rather than bury the robot; the key gives the mass.
const MOST_HALF_SIDE_M: f32 = 0.04;

/// Half the side of the steel cube that weighs `payload_kg`, in metres, within what is drawn;
/// None for no payload (or one that is not a mass).
pub(super) fn half_side_m(payload_kg: f64) -> Option<f32> {
    (payload_kg.is_finite() && payload_kg > 0.0).then(|| {
        let side_m = (payload_kg / STEEL_DENSITY_KG_PER_M3).cbrt();
        (0.5 * side_m as f32).min(MOST_HALF_SIDE_M)
    })
}

/// The block under the platform at `platform` (the legs come from +x, +y and +z, so the side
/// towards -z is free), in `look`'s way: see-through in the case's colour on a ghost.
pub(super) fn add(
    scene: &mut Scene,
    platform: Vec3,
    (accent, look): (Colour, RobotLook),
    payload_kg: f64,
) {
    let Some(half_m) = half_side_m(payload_kg) else {
        return;
    };
    let scale = robot::thickness(look);
    let half_m = half_m * scale;
    let centre = platform - Vec3::Z * (PLATFORM_HALF_SIDE_M * scale + half_m);
    scene.solids.push(Solid::cuboid(
        centre,
        Mat3::IDENTITY,
        Vec3::splat(half_m),
        robot::tint(palette::PAYLOAD, look, accent),
    ));
    // Labels ("start", "end") step aside from it as from the COM.
    scene.label_keep_clear.push((centre, half_m * 3f32.sqrt()));
    // Named on the robot the picture is about: dark on the dark rails, the block alone was
    // hard to find from the back of a room. Anchored outside the block's own keep-clear sphere,
    // which a context label standing inside it could never leave.
    if look == RobotLook::Solid {
        scene.context_label(
            centre - Vec3::Z * (half_m * 3f32.sqrt() + LABEL_BELOW_M),
            format!("payload {} kg", mass_text(payload_kg)),
            palette::TEXT,
        );
    }
}

/// How far under the block its label's anchor sits, in metres.
const LABEL_BELOW_M: f32 = 0.015;

/// A payload's mass as the key and the label write it: "0.5", "1.25", and a tiny one as it is
/// ("0.0000001", where four significant digits at most five decimals wrote "0").
fn mass_text(payload_kg: f64) -> String {
    crate::units::three_figures(payload_kg)
}

/// The key's row for a payload of `payload_kg`, where there is one.
pub(super) fn legend_row(payload_kg: f64) -> Option<LegendEntry> {
    half_side_m(payload_kg)?;
    Some(LegendEntry {
        text: format!(
            "dark block under the platform: the payload, {} kg (the model takes its mass at \
             the platform's centre)",
            mass_text(payload_kg)
        ),
        colour: palette::PAYLOAD,
        swatch: Swatch::Block,
    })
}
