//! Every pipeline's WGSL (its file in `shaders/` behind the shared prelude `frame.wgsl`, as
//! the renderer compiles it) parses and validates with naga, the compiler wgpu uses, so a
//! broken shader fails here without any GPU.

use std::path::Path;

use spinlab::render::SHADERS;

fn validate(source: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .map_err(|e| format!("{e:?}"))?;
    Ok(())
}

fn shader_files() -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("shaders/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "wgsl"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_shader_file_is_a_pipeline_or_the_prelude() {
    let names: Vec<String> = shader_files()
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    // One file per pipeline (sky, lit, strip, trail, ball, blend) plus the prelude.
    let mut expected: Vec<String> = SHADERS.iter().map(|(n, _)| n.to_string()).collect();
    expected.push("frame.wgsl".to_string());
    expected.sort();
    assert_eq!(names, expected);
}

#[test]
fn every_pipeline_shader_validates() {
    for (name, source) in SHADERS {
        if let Err(error) = validate(source) {
            panic!("{name}: {error}");
        }
    }
}

#[test]
fn every_shader_has_the_entry_points_the_pipelines_name() {
    for (name, source) in SHADERS {
        let module = naga::front::wgsl::parse_str(source).unwrap();
        let names: Vec<&str> = module
            .entry_points
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        assert_eq!(names, ["vs_main", "fs_main"], "{name}");
    }
}

#[test]
fn a_broken_shader_is_caught() {
    // A type error (vec3 returned as vec4) and a syntax error must both be rejected.
    let type_error = "@fragment fn fs_main() -> @location(0) vec4<f32> { return vec3<f32>(1.0); }";
    assert!(validate(type_error).is_err());
    assert!(validate("fn broken( {").is_err());
}
