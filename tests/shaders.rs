//! Every WGSL file under shaders/ parses, validates, and translates to WebGL2's GLSL ES 3.00.

use std::path::Path;

fn shader_files() -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("shaders/ exists")
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "wgsl"))
        .collect();
    files.sort();
    files
}

fn validate(path: &Path) -> (naga::Module, naga::valid::ModuleInfo) {
    let source = std::fs::read_to_string(path).unwrap();
    let module = naga::front::wgsl::parse_str(&source)
        .unwrap_or_else(|err| panic!("{}: {}", path.display(), err.emit_to_string(&source)));
    // WebGL2 has no compute, storage buffers or the like: validate with downlevel capabilities.
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|err| panic!("{}: {}", path.display(), err.emit_to_string(&source)));
    (module, info)
}

#[test]
fn every_shader_validates() {
    let files = shader_files();
    assert!(
        files.len() >= 2,
        "expected the scene and composite shaders, found {files:?}"
    );
    for path in files {
        validate(&path);
    }
}

#[test]
fn every_entry_point_translates_to_glsl_es_300() {
    for path in shader_files() {
        let (module, info) = validate(&path);
        for entry in &module.entry_points {
            let options = naga::back::glsl::Options {
                version: naga::back::glsl::Version::Embedded {
                    version: 300,
                    is_webgl: true,
                },
                ..Default::default()
            };
            let pipeline_options = naga::back::glsl::PipelineOptions {
                shader_stage: entry.stage,
                entry_point: entry.name.clone(),
                multiview: None,
            };
            let mut output = String::new();
            let mut writer = naga::back::glsl::Writer::new(
                &mut output,
                &module,
                &info,
                &options,
                &pipeline_options,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .unwrap_or_else(|err| panic!("{} {}: {err}", path.display(), entry.name));
            writer
                .write()
                .unwrap_or_else(|err| panic!("{} {}: {err}", path.display(), entry.name));
            assert!(output.contains("#version 300 es"));
        }
    }
}
