//! Every WGSL file in `shaders/` parses and validates with naga (no GPU needed), with
//! `common.wgsl` prepended exactly as the loader does, and the files are exactly the passes.

#![cfg(feature = "render")]

use std::collections::BTreeSet;
use std::path::PathBuf;

use ukiyoe_core::render::shaders;

fn shader_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shaders")
}

fn read(name: &str) -> String {
    let path = shader_dir().join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Parses and validates one joined source; the error text has naga's rendered diagnostics.
fn validate(label: &str, source: &str) -> Result<naga::Module, String> {
    let module = naga::front::wgsl::parse_str(source)
        .map_err(|e| format!("{label}: parse error\n{}", e.emit_to_string(source)))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| format!("{label}: validation error\n{}", e.emit_to_string(source)))?;
    Ok(module)
}

#[test]
fn shader_files_are_exactly_the_passes() {
    let on_disk: BTreeSet<String> = std::fs::read_dir(shader_dir())
        .expect("the shaders/ folder is part of the repository")
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".wgsl"))
        .collect();
    let mut expected: BTreeSet<String> = shaders::PASSES
        .iter()
        .map(|(name, _)| format!("{name}.wgsl"))
        .collect();
    expected.insert(shaders::COMMON_FILE.to_string());
    assert_eq!(on_disk, expected);
}

#[test]
fn every_shader_validates_with_common_prepended() {
    let common = read(shaders::COMMON_FILE);
    assert_eq!(
        common,
        shaders::COMMON,
        "the compiled-in common.wgsl is stale"
    );
    let mut failures = Vec::new();
    for (name, compiled) in shaders::PASSES {
        let file = format!("{name}.wgsl");
        let on_disk = read(&file);
        assert_eq!(on_disk, compiled, "the compiled-in {file} is stale");
        let joined = shaders::join(&common, &on_disk);
        assert_eq!(Some(&joined), shaders::source(name).as_ref());
        if let Err(e) = validate(&file, &joined) {
            failures.push(e);
        }
    }
    assert!(shaders::PASSES.len() >= 5, "found too few passes");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn host_structs_match_the_wgsl_layout() {
    let module = validate(shaders::COMMON_FILE, shaders::COMMON).unwrap();
    for (wgsl_name, host_size) in shaders::host_struct_sizes() {
        let span = module
            .types
            .iter()
            .find_map(|(_, ty)| match (&ty.name, &ty.inner) {
                (Some(name), naga::TypeInner::Struct { span, .. }) if name == wgsl_name => {
                    Some(*span as usize)
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("struct {wgsl_name} not found in common.wgsl"));
        assert_eq!(span, host_size, "{wgsl_name}: WGSL size vs Rust size");
    }
}
