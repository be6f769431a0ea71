//! The orbit camera shared by every front end: z up, angles in degrees, distances in metres.

use glam::{Mat4, Vec3, Vec4Swizzles};

/// Looks at `target` from `distance_m`, at `azimuth_deg` about +z (from +x) and `elevation_deg`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    /// The point the camera looks at and orbits about, in world metres.
    pub target: Vec3,
    /// The eye's angle about +z, measured from +x, in degrees.
    pub azimuth_deg: f32,
    /// The eye's angle above the xy plane, in degrees.
    pub elevation_deg: f32,
    /// The distance from the target to the eye, in metres.
    pub distance_m: f32,
    /// The vertical field of view, in degrees.
    pub fov_y_deg: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            target: Vec3::new(0.04, 0.06, 0.02),
            azimuth_deg: 50.0,
            elevation_deg: 20.0,
            distance_m: 1.0,
            fov_y_deg: 35.0,
        }
    }
}

/// Elevation stays short of the poles, where the up vector would be undefined.
pub const MAX_ELEVATION_DEG: f32 = 89.0;
/// The closest the eye may come to the target, in metres.
pub const MIN_DISTANCE_M: f32 = 0.1;
/// The farthest the eye may go from the target, in metres.
pub const MAX_DISTANCE_M: f32 = 20.0;

impl OrbitCamera {
    /// The eye's position in the world, in metres.
    pub fn eye(&self) -> Vec3 {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        self.target
            + self.distance_m * Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin())
    }

    /// The world-to-camera matrix, right-handed with z up.
    pub fn view(&self) -> Mat4 {
        Mat4::look_at_rh(self.eye(), self.target, Vec3::Z)
    }

    /// Depth in [0, 1], as wgpu expects.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let near = (self.distance_m * 0.02).max(0.005);
        let far = self.distance_m * 10.0 + 5.0;
        Mat4::perspective_rh(self.fov_y_deg.to_radians(), aspect.max(1e-3), near, far)
    }

    /// World to clip coordinates, for an `aspect` of width over height.
    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection(aspect) * self.view()
    }

    /// Pixel position (origin top left, y down) of a world point, or None behind the camera.
    pub fn project(&self, world: Vec3, width_px: f32, height_px: f32) -> Option<[f32; 2]> {
        let clip = self.view_projection(width_px / height_px.max(1.0)) * world.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.xyz() / clip.w;
        Some([
            (ndc.x + 1.0) * 0.5 * width_px,
            (1.0 - ndc.y) * 0.5 * height_px,
        ])
    }

    /// The same view direction, aimed at the middle of `points` and as close as it can come
    /// while every point stays within the central `fill` share (0 to 1) of an `aspect` view.
    pub fn framing(self, points: &[Vec3], aspect: f32, fill: f32) -> Self {
        self.framing_below(points, aspect, fill, 0.0)
    }

    /// `framing` into the part of the view under its top `covered_share` (0 to 1 of its
    /// height), which something drawn over the view hides: the points fill the central `fill`
    /// of what is left.
    pub fn framing_below(
        self,
        points: &[Vec3],
        aspect: f32,
        fill: f32,
        covered_share: f32,
    ) -> Self {
        let Some(first) = points.first() else {
            return self;
        };
        let window = Window::below(covered_share, fill);
        let (lo, hi) = points
            .iter()
            .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let mut camera = Self {
            target: 0.5 * (lo + hi),
            ..self
        };
        // Perspective makes the picture of the box's middle off-centre: fit, re-centre on what
        // the picture shows, and fit again.
        for _ in 0..3 {
            camera.distance_m = camera.fitting_distance_m(points, aspect, window);
            let Some((centre_x, centre_y)) = camera.picture_centre(points, aspect) else {
                break;
            };
            let view = camera.view();
            let (right, up) = (view.row(0).xyz(), view.row(1).xyz());
            let half_height_m = camera.distance_m * (camera.fov_y_deg.to_radians() * 0.5).tan();
            camera.target += right * centre_x * half_height_m * aspect
                + up * (centre_y - window.centre_y) * half_height_m;
        }
        camera.distance_m = camera.fitting_distance_m(points, aspect, window);
        camera
    }

    /// The points in normalised device coordinates, or None if one is behind the eye.
    fn ndc(&self, points: &[Vec3], aspect: f32) -> Option<Vec<[f32; 2]>> {
        let view_projection = self.view_projection(aspect);
        points
            .iter()
            .map(|p| {
                let clip = view_projection * p.extend(1.0);
                (clip.w > 0.0).then(|| [clip.x / clip.w, clip.y / clip.w])
            })
            .collect()
    }

    /// The middle of the points' picture, in normalised device coordinates.
    fn picture_centre(&self, points: &[Vec3], aspect: f32) -> Option<(f32, f32)> {
        let ndc = self.ndc(points, aspect)?;
        let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
        for [x, y] in ndc {
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
        Some((0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])))
    }

    /// The least distance at which every point lies within `window`.
    fn fitting_distance_m(&self, points: &[Vec3], aspect: f32, window: Window) -> f32 {
        let fits = |distance_m: f32| {
            Self {
                distance_m,
                ..*self
            }
            .ndc(points, aspect)
            .is_some_and(|ndc| ndc.iter().all(|&[x, y]| window.holds(x, y)))
        };
        // Whether the points fit only grows with the distance, so bisect on it.
        let (mut near, mut far) = (MIN_DISTANCE_M, MAX_DISTANCE_M);
        if fits(near) {
            return near;
        }
        for _ in 0..40 {
            let middle = 0.5 * (near + far);
            if fits(middle) {
                far = middle;
            } else {
                near = middle;
            }
        }
        far
    }

    /// Turns about the target; elevation is clamped short of the poles.
    pub fn orbit(&mut self, d_azimuth_deg: f32, d_elevation_deg: f32) {
        self.azimuth_deg = (self.azimuth_deg + d_azimuth_deg).rem_euclid(360.0);
        self.elevation_deg =
            (self.elevation_deg + d_elevation_deg).clamp(-MAX_ELEVATION_DEG, MAX_ELEVATION_DEG);
    }

    /// Multiplies the distance, within sane bounds.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_m = (self.distance_m * factor).clamp(MIN_DISTANCE_M, MAX_DISTANCE_M);
        }
    }

    /// Moves the target in the view plane by a fraction of the visible height.
    pub fn pan(&mut self, dx_fraction: f32, dy_fraction: f32) {
        let view = self.view();
        let right = view.row(0).xyz();
        let up = view.row(1).xyz();
        let visible_height = 2.0 * self.distance_m * (self.fov_y_deg.to_radians() * 0.5).tan();
        self.target += (-dx_fraction * right + dy_fraction * up) * visible_height;
    }

    /// Accepts camera settings from a user, refusing non-finite or out-of-range values.
    pub fn validated(self) -> Result<Self, String> {
        let finite = [
            self.azimuth_deg,
            self.elevation_deg,
            self.distance_m,
            self.fov_y_deg,
        ]
        .iter()
        .all(|v| v.is_finite())
            && self.target.is_finite();
        if !finite {
            return Err("camera values must be finite numbers".into());
        }
        if self.elevation_deg.abs() > MAX_ELEVATION_DEG {
            return Err(format!(
                "elevation {} deg is outside [-{MAX_ELEVATION_DEG}, {MAX_ELEVATION_DEG}]",
                self.elevation_deg
            ));
        }
        if !(MIN_DISTANCE_M..=MAX_DISTANCE_M).contains(&self.distance_m) {
            return Err(format!(
                "distance {} m is outside [{MIN_DISTANCE_M}, {MAX_DISTANCE_M}]",
                self.distance_m
            ));
        }
        Ok(self)
    }
}

/// Where framed points must lie, in normalised device coordinates: the full width's central
/// `half_width`, and a band of the height round `centre_y`.
#[derive(Debug, Clone, Copy)]
struct Window {
    half_width: f32,
    centre_y: f32,
    half_height: f32,
}

impl Window {
    /// The central `fill` of the view under its top `covered_share` of the height.
    fn below(covered_share: f32, fill: f32) -> Self {
        let covered = covered_share.clamp(0.0, 0.9);
        // NDC y runs from -1 at the bottom to 1 at the top; the free band is [-1, 1 - 2c].
        Self {
            half_width: fill,
            centre_y: -covered,
            half_height: fill * (1.0 - covered),
        }
    }

    fn holds(&self, x: f32, y: f32) -> bool {
        x.abs() <= self.half_width && (y - self.centre_y).abs() <= self.half_height
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sliders' reach along each axis and the paper's target: what a framing must show.
    const FRAMED_POINTS: [Vec3; 4] = [
        Vec3::new(0.31, 0.0, 0.0),
        Vec3::new(0.0, 0.31, 0.0),
        Vec3::new(0.0, 0.0, 0.31),
        Vec3::new(-0.1, 0.07, -0.11),
    ];

    #[test]
    fn target_projects_to_the_centre() {
        let camera = OrbitCamera::default();
        let [x, y] = camera.project(camera.target, 1280.0, 720.0).unwrap();
        assert!((x - 640.0).abs() < 1e-3 && (y - 360.0).abs() < 1e-3);
    }

    #[test]
    fn framing_fills_the_view_with_the_points_and_no_more() {
        let points = FRAMED_POINTS;
        for aspect in [0.46, 16.0 / 9.0] {
            let camera = OrbitCamera::default().framing(&points, aspect, 0.8);
            let (width, height) = (1000.0 * aspect, 1000.0);
            let projected: Vec<[f32; 2]> = points
                .iter()
                .map(|p| camera.project(*p, width, height).unwrap())
                .collect();
            let within = |v: f32, size: f32| v >= 0.1 * size - 0.5 && v <= 0.9 * size + 0.5;
            assert!(
                projected
                    .iter()
                    .all(|[x, y]| within(*x, width) && within(*y, height))
            );
            // Some point touches the 80 % frame: nothing is wasted.
            let reach = projected
                .iter()
                .map(|[x, y]| ((x / width - 0.5).abs() * 2.0).max((y / height - 0.5).abs() * 2.0))
                .fold(0.0, f32::max);
            assert!((reach - 0.8).abs() < 0.01, "{aspect}: {reach}");
            // And centred: the picture reaches about as far up as down.
            let (top, bottom) = projected
                .iter()
                .fold((f32::INFINITY, 0.0_f32), |(t, b), [_, y]| {
                    (t.min(*y), b.max(*y))
                });
            assert!(
                (top - (height - bottom)).abs() < 0.05 * height,
                "{top} {bottom}"
            );
        }
    }

    #[test]
    fn framing_below_a_cover_keeps_the_points_in_the_part_left_free() {
        let points = FRAMED_POINTS;
        let (width, height, covered_px) = (390.0, 360.0, 90.0);
        let camera =
            OrbitCamera::default().framing_below(&points, width / height, 0.8, covered_px / height);
        let ys: Vec<f32> = points
            .iter()
            .map(|p| camera.project(*p, width, height).unwrap()[1])
            .collect();
        let (top, bottom) = ys
            .iter()
            .fold((f32::INFINITY, 0.0_f32), |(t, b), y| (t.min(*y), b.max(*y)));
        // The free band is 270 px tall from y = 90; its central 80 % runs from 117 to 333 px.
        let free = height - covered_px;
        let (band_top, band_bottom) = (covered_px + 0.1 * free, covered_px + 0.9 * free);
        assert!(
            top >= band_top - 0.5 && bottom <= band_bottom + 0.5,
            "{top} {bottom}"
        );
        assert!(
            ((top - band_top) - (band_bottom - bottom)).abs() < 0.05 * free,
            "centred in the band: {top} {bottom}"
        );
        // Nothing wasted: the picture reaches the band's frame, or the frame's sides.
        assert!(
            top - band_top < 1.0
                || band_bottom - bottom < 1.0
                || projected_width_fills(&camera, &points, width, height),
            "{top} {bottom}"
        );
    }

    /// Whether the picture is as wide as the frame allows (then it need not fill the height).
    fn projected_width_fills(
        camera: &OrbitCamera,
        points: &[Vec3],
        width: f32,
        height: f32,
    ) -> bool {
        let xs = points
            .iter()
            .map(|p| camera.project(*p, width, height).unwrap()[0]);
        let (left, right) = xs.fold((f32::INFINITY, 0.0_f32), |(l, r), x| (l.min(x), r.max(x)));
        left <= 0.1 * width + 1.0 || right >= 0.9 * width - 1.0
    }

    #[test]
    fn up_is_up_on_screen() {
        let camera = OrbitCamera::default();
        let above = camera
            .project(camera.target + Vec3::Z * 0.1, 800.0, 600.0)
            .unwrap();
        assert!(above[1] < 300.0);
    }
}
