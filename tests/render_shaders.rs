//! Every WGSL file in `shaders/` parses and validates with naga, the compiler wgpu uses, so a
//! broken shader fails here without any GPU.

use std::path::Path;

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
fn every_shader_file_validates() {
    let files = shader_files();
    // One file per pipeline: sky, lit, strip, trail, ball, blend.
    assert_eq!(files.len(), 6, "{files:?}");
    for path in files {
        let source = std::fs::read_to_string(&path).unwrap();
        if let Err(error) = validate(&source) {
            panic!("{}: {error}", path.display());
        }
    }
}

#[test]
fn every_shader_has_the_entry_points_the_pipelines_name() {
    for path in shader_files() {
        let source = std::fs::read_to_string(&path).unwrap();
        let module = naga::front::wgsl::parse_str(&source).unwrap();
        let names: Vec<&str> = module
            .entry_points
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        assert_eq!(names, ["vs_main", "fs_main"], "{}", path.display());
    }
}

#[test]
fn a_broken_shader_is_caught() {
    // A type error (vec3 returned as vec4) and a syntax error must both be rejected.
    let type_error = "@fragment fn fs_main() -> @location(0) vec4<f32> { return vec3<f32>(1.0); }";
    assert!(validate(type_error).is_err());
    assert!(validate("fn broken( {").is_err());
}
