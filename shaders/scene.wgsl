// Orthoglide scene: instanced lit meshes and one-pixel lines.
// Colours arrive in linear light; the render target is sRGB, so the hardware encodes on write.
// Each instance is TEXELS_PER_INSTANCE texels of the instance texture (model columns 0-3,
// colour, params), INSTANCES_PER_ROW instances a row: on WebGL2 a draw then costs one uniform
// where instance vertex attributes would be specified again (src/render/instances.rs).

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: camera position.
    eye: vec4<f32>,
    // xyz: unit direction towards the key light.
    light_dir: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
@group(0) @binding(1) var instance_texels: texture_2d<f32>;

const INSTANCES_PER_ROW: u32 = 256u;
const TEXELS_PER_INSTANCE: u32 = 6u;

struct MeshInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @builtin(instance_index) instance: u32,
};

fn instance_texel(instance: u32, texel: u32) -> vec4<f32> {
    let column = (instance % INSTANCES_PER_ROW) * TEXELS_PER_INSTANCE + texel;
    return textureLoad(instance_texels, vec2<u32>(column, instance / INSTANCES_PER_ROW), 0);
}

struct MeshOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
    @location(3) emissive: f32,
};

@vertex
fn vs_mesh(input: MeshInput) -> MeshOutput {
    let model_0 = instance_texel(input.instance, 0u);
    let model_1 = instance_texel(input.instance, 1u);
    let model_2 = instance_texel(input.instance, 2u);
    let model_3 = instance_texel(input.instance, 3u);
    let colour = instance_texel(input.instance, 4u);
    // x: emissive share in [0, 1].
    let params = instance_texel(input.instance, 5u);
    let model = mat4x4<f32>(model_0, model_1, model_2, model_3);
    let world = model * vec4<f32>(input.position, 1.0);
    // The model is rotation times a positive scale, so its inverse transpose applied to n is
    // M (n / s^2), where s^2 are the squared column lengths.
    let linear = mat3x3<f32>(model_0.xyz, model_1.xyz, model_2.xyz);
    let scale_sq = vec3<f32>(
        dot(model_0.xyz, model_0.xyz),
        dot(model_1.xyz, model_1.xyz),
        dot(model_2.xyz, model_2.xyz),
    );
    var output: MeshOutput;
    output.clip = globals.view_proj * world;
    output.world = world.xyz;
    output.normal = linear * (input.normal / max(scale_sq, vec3<f32>(1e-12)));
    output.colour = colour;
    output.emissive = params.x;
    return output;
}

@fragment
fn fs_mesh(input: MeshOutput) -> @location(0) vec4<f32> {
    let n = normalize(input.normal);
    let v = normalize(globals.eye.xyz - input.world);
    let key = normalize(globals.light_dir.xyz);
    let fill = normalize(vec3<f32>(-key.x, -key.y, 0.35));
    // Sky above, warm ground below: the hemisphere term keeps shadowed sides readable.
    let hemisphere = mix(vec3<f32>(0.34, 0.33, 0.31), vec3<f32>(0.62, 0.64, 0.68), 0.5 + 0.5 * n.z);
    let diffuse = 0.78 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, fill), 0.0);
    let half_vector = normalize(key + v);
    let specular = 0.22 * pow(max(dot(n, half_vector), 0.0), 48.0);
    let rim = 0.10 * pow(1.0 - max(dot(n, v), 0.0), 3.0);
    let base = input.colour.rgb;
    let lit = base * (hemisphere * 0.55 + vec3<f32>(diffuse) * 0.75) + vec3<f32>(specular + rim);
    let shaded = mix(lit, base, input.emissive);
    return vec4<f32>(shaded, input.colour.a);
}

struct LineInput {
    @location(0) position: vec3<f32>,
    @location(1) colour: vec4<f32>,
};

struct LineOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
};

@vertex
fn vs_line(input: LineInput) -> LineOutput {
    var output: LineOutput;
    output.clip = globals.view_proj * vec4<f32>(input.position, 1.0);
    output.colour = input.colour;
    return output;
}

@fragment
fn fs_line(input: LineOutput) -> @location(0) vec4<f32> {
    return input.colour;
}
