//! The scene layer: plain data (shapes, lines, labels) built from a solved case, no GPU types.

mod arrows;
pub mod build;
pub mod camera;
pub mod palette;
mod payload;
pub mod robot;
mod stage;

use glam::{Mat3, Mat4, Quat, Vec3};

pub use arrows::{ArrowScale, force_at};
pub use build::{
    CaseView, RobotLook, SceneOptions, build_scene, comparison_legend, comparison_scene,
    comparison_scene_with,
};
pub use camera::OrbitCamera;
pub use palette::Colour;

/// The unit meshes every solid is an instance of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Shape {
    /// [-1, 1]^3, scaled by half extents.
    Cube,
    /// Radius 1 around +z, from z = 0 to z = 1.
    Cylinder,
    /// Radius 1.
    Sphere,
    /// Base radius 1 at z = 0, apex at z = 1.
    Cone,
}

impl Shape {
    /// Every shape, in the order the mesh buffers store them.
    pub const ALL: [Shape; 4] = [Shape::Cube, Shape::Cylinder, Shape::Sphere, Shape::Cone];
}

/// When a solid is drawn, and how it meets the depth buffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layer {
    /// Drawn first, depth-tested and writing depth.
    Opaque,
    /// Alpha-blended after the opaque pass, sorted back to front.
    Translucent,
    /// Drawn last, ignoring depth: markers that must read through the robot (the COM).
    Overlay,
}

/// One instance of a unit mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solid {
    /// Which unit mesh this is an instance of.
    pub shape: Shape,
    /// Takes the unit mesh to world coordinates, in metres.
    pub transform: Mat4,
    /// Its colour; an alpha below 255 makes it translucent.
    pub colour: Colour,
    /// 0: fully lit; 1: flat colour, for markers whose colour must not change with the light.
    pub emissive: f32,
    /// The pass that draws it.
    pub layer: Layer,
}

impl Solid {
    fn new(shape: Shape, transform: Mat4, colour: Colour) -> Self {
        let layer = if colour.a < 255 {
            Layer::Translucent
        } else {
            Layer::Opaque
        };
        Self {
            shape,
            transform,
            colour,
            emissive: 0.0,
            layer,
        }
    }

    /// A sphere of `radius` metres about `centre`.
    pub fn sphere(centre: Vec3, radius: f32, colour: Colour) -> Self {
        Self::new(
            Shape::Sphere,
            Mat4::from_scale_rotation_translation(Vec3::splat(radius), Quat::IDENTITY, centre),
            colour,
        )
    }

    /// A cylinder (or cone) whose axis runs from `from` to `to`.
    pub fn segment(shape: Shape, from: Vec3, to: Vec3, radius: f32, colour: Colour) -> Self {
        let axis = to - from;
        let length = axis.length();
        let rotation = if length > 0.0 {
            Quat::from_rotation_arc(Vec3::Z, axis / length)
        } else {
            Quat::IDENTITY
        };
        Self::new(
            shape,
            Mat4::from_scale_rotation_translation(
                Vec3::new(radius, radius, length),
                rotation,
                from,
            ),
            colour,
        )
    }

    /// A box with the given centre, orientation (columns: local axes) and half extents.
    pub fn cuboid(centre: Vec3, axes: Mat3, half_extents: Vec3, colour: Colour) -> Self {
        let rotation = Quat::from_mat3(&axes);
        Self::new(
            Shape::Cube,
            Mat4::from_scale_rotation_translation(half_extents, rotation, centre),
            colour,
        )
    }

    /// The same solid, drawn in another pass.
    pub fn with_layer(mut self, layer: Layer) -> Self {
        self.layer = layer;
        self
    }

    /// The same solid with another share of flat colour (0 lit, 1 flat).
    pub fn with_emissive(mut self, emissive: f32) -> Self {
        self.emissive = emissive;
        self
    }

    /// The world position of the local origin (a sphere's centre, a segment's start).
    pub fn origin(&self) -> Vec3 {
        self.transform.w_axis.truncate()
    }
}

/// A one-pixel line (grid, wireframes, drop lines).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineSegment {
    /// The start point, in world metres.
    pub from: Vec3,
    /// The end point, in world metres.
    pub to: Vec3,
    /// The colour of the whole line.
    pub colour: Colour,
}

/// Text anchored at a world point; front ends project and draw it.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// The world point the text is attached to, in metres.
    pub anchor: Vec3,
    /// What the label says.
    pub text: String,
    /// The text's colour.
    pub colour: Colour,
    /// A label about the picture's frame (an axis letter, the workspace's name) rather than
    /// the motion: it gives way, drawn only where no other label is.
    pub context: bool,
}

/// How a legend row draws its swatch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swatch {
    /// A solid bar: a platform path.
    Line,
    /// A row of dots: a COM path.
    Dots,
    /// A disc with an outline: the COM marker.
    Marker,
    /// Arrows one above the other, in the row's colour and then in this one: the force arrows,
    /// one per case in its colour (a single neutral arrow read as a third, black kind).
    Arrows(Colour),
    /// A filled square: the payload's block.
    Block,
}

/// One row of the legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    /// What the row says, usually a case name.
    pub text: String,
    /// The swatch's colour, as the thing it stands for is drawn.
    pub colour: Colour,
    /// How the swatch is drawn.
    pub swatch: Swatch,
}

/// Everything a frame shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Every mesh instance, whatever its layer.
    pub solids: Vec<Solid>,
    /// One-pixel lines: grid, wireframes, drop lines.
    pub lines: Vec<LineSegment>,
    /// Text for the front end to draw over the picture.
    pub labels: Vec<Label>,
    /// Spheres (centre, radius in metres) that labels keep off where they have another place:
    /// the COM marker, which a "+y" or a "start" covered, and the force arrows.
    pub label_keep_clear: Vec<(Vec3, f32)>,
    /// The legend's rows, top to bottom.
    pub legend: Vec<LegendEntry>,
    /// The force arrows' length per newton of shaking force and the unit of their key, where
    /// arrows are drawn.
    pub force_arrow_scale: Option<ArrowScale>,
    /// The clear colour behind everything.
    pub background: Colour,
}

impl Scene {
    /// The force arrows' scale in the key's words ("60 mm per N"), where arrows are drawn.
    pub fn force_arrow_scale_text(&self) -> Option<String> {
        self.force_arrow_scale.map(arrows::scale_text)
    }

    /// Adds a one-pixel line from `from` to `to`.
    pub fn line(&mut self, from: Vec3, to: Vec3, colour: Colour) {
        self.lines.push(LineSegment { from, to, colour });
    }

    /// Adds text about the motion (start, end, COM) anchored at a world point.
    pub fn label(&mut self, anchor: Vec3, text: impl Into<String>, colour: Colour) {
        self.labels.push(Label {
            anchor,
            text: text.into(),
            colour,
            context: false,
        });
    }

    /// Adds text about the frame (an axis letter, a region's name), which gives way to the
    /// motion's labels and to each other.
    pub fn context_label(&mut self, anchor: Vec3, text: impl Into<String>, colour: Colour) {
        self.labels.push(Label {
            anchor,
            text: text.into(),
            colour,
            context: true,
        });
    }
}
