//! GPU tests of the renderer, on whatever adapter opens (lavapipe in CI), one file a topic:
//!
//! - `adapter`: opening the GPU and what it reports;
//! - `reference`: the reference pass's id image against the CPU's answer;
//! - `colour`: colour blocks, Bokashi, noise and patterns;
//! - `strokes`: ink along the traced polylines;
//! - `frames`: whole frames: determinism, depth reuse, the mesh cache, the plain render;
//! - `texture`: the viewer's path, drawing into a caller's texture;
//! - `bad_input`: options, scenes and cameras refused with typed errors;
//! - `device`: device limits, lost devices and validation errors;
//! - `snapshots`: frames against the reference images in `tests/reference`.
//!
//! They share one GPU context and the helpers in `common`; the meshes are `tests/support`,
//! shared with the benches and examples. With no adapter every test prints why and returns,
//! unless `UKIYOE_REQUIRE_GPU=1`, when it fails instead. Images are small (256×160) because
//! lavapipe on two cores is slow.

#![cfg(feature = "render")]

#[path = "../support/mod.rs"]
mod support;

mod common;

mod adapter;
mod bad_input;
mod colour;
mod device;
mod frames;
mod reference;
mod snapshots;
mod strokes;
mod texture;
