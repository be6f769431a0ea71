// Draws the scene renderer's resolved texture into a foreign render pass (egui's), filling the
// viewport the caller has set. Two fragment entry points so colours match on every target:
// an sRGB target encodes in hardware; a linear (gamma-space) target needs the encode here.

@group(0) @binding(0) var scene_texture: texture_2d<f32>;
@group(0) @binding(1) var scene_sampler: sampler;

struct Output {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_fullscreen(@builtin(vertex_index) index: u32) -> Output {
    // One triangle that covers the viewport: (-1,-1), (3,-1), (-1,3).
    let x = f32((index << 1u) & 2u);
    let y = f32(index & 2u);
    var output: Output;
    output.clip = vec4<f32>(x * 2.0 - 1.0, y * 2.0 - 1.0, 0.0, 1.0);
    output.uv = vec2<f32>(x, 1.0 - y);
    return output;
}

@fragment
fn fs_to_srgb_target(input: Output) -> @location(0) vec4<f32> {
    return textureSample(scene_texture, scene_sampler, input.uv);
}

fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_to_linear_target(input: Output) -> @location(0) vec4<f32> {
    let colour = textureSample(scene_texture, scene_sampler, input.uv);
    return vec4<f32>(encode_srgb(colour.rgb), colour.a);
}
