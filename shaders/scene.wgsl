// Orthoglide scene: instanced lit meshes and one-pixel lines.
// Colours arrive in linear light; the render target is sRGB, so the hardware encodes on write.

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: camera position.
    eye: vec4<f32>,
    // xyz: unit direction towards the key light.
    light_dir: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct MeshInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) colour: vec4<f32>,
    // x: emissive share in [0, 1].
    @location(7) params: vec4<f32>,
};

struct MeshOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
    @location(3) emissive: f32,
};

@vertex
fn vs_mesh(input: MeshInput) -> MeshOutput {
    let model = mat4x4<f32>(input.model_0, input.model_1, input.model_2, input.model_3);
    let world = model * vec4<f32>(input.position, 1.0);
    // The model is rotation times a positive scale, so its inverse transpose applied to n is
    // M (n / s^2), where s^2 are the squared column lengths.
    let linear = mat3x3<f32>(input.model_0.xyz, input.model_1.xyz, input.model_2.xyz);
    let scale_sq = vec3<f32>(
        dot(input.model_0.xyz, input.model_0.xyz),
        dot(input.model_1.xyz, input.model_1.xyz),
        dot(input.model_2.xyz, input.model_2.xyz),
    );
    var output: MeshOutput;
    output.clip = globals.view_proj * world;
    output.world = world.xyz;
    output.normal = linear * (input.normal / max(scale_sq, vec3<f32>(1e-12)));
    output.colour = input.colour;
    output.emissive = input.params.x;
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
