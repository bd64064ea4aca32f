//! Benchmarks of the CPU analysis: the pixel scan against a memcpy of the same buffer,
//! important edges of large meshes, and trace, link and strips on reference images of the
//! shared models at 720p made by a small CPU rasteriser. Models come from
//! `../shared/models` beside the project; each one missing is skipped with a message.

mod models;
mod raster;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};

use models::{configured, framed, grid, load};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::important::important_edges;
use ukiyoe_core::lines::{
    analyse, line_strips, link_traced, max_edge_id, scale_polylines, scene_important_edges,
    trace_visible,
};
use ukiyoe_core::params::LineParams;
use ukiyoe_core::scan::{scan, IdImage};

const RESOLUTIONS: [(&str, u32, u32); 3] = [
    ("576p", 1024, 576),
    ("720p", 1280, 720),
    ("1080p", 1920, 1080),
];

fn bench_scan(c: &mut Criterion) {
    let trumpet = load("trumpet");
    let mut group = configured(c, "scan");
    for (label, width, height) in RESOLUTIONS {
        let pixels = (width * height) as usize;
        group.throughput(Throughput::Bytes(pixels as u64 * 4));
        // Written, not just allocated: a fresh zeroed allocation reads the shared zero page,
        // which is faster than any real image.
        let mut background = vec![1u32; pixels];
        black_box(&mut background).fill(0);
        let empty = IdImage::new(width, height, background).expect("sized buffer");
        group.bench_with_input(BenchmarkId::new("empty", label), &empty, |b, image| {
            b.iter(|| scan(black_box(image), u32::MAX))
        });
        let mut copy = vec![0u32; pixels];
        group.bench_with_input(BenchmarkId::new("memcpy", label), &empty, |b, image| {
            b.iter(|| {
                copy.copy_from_slice(black_box(&image.ids));
                black_box(&copy);
            })
        });
        if let Some(mesh) = &trumpet {
            let (scene, camera) = framed(mesh.clone(), grid(width, height));
            let edges = scene_important_edges(&scene, &camera).expect("valid scene");
            let image = raster::reference_image(&scene, &camera, &edges, grid(width, height));
            let max_id = max_edge_id(&scene);
            eprintln!(
                "trumpet {label}: {} visible edges, {} edge pixels",
                scan(&image, max_id).len(),
                image.ids.iter().filter(|&&v| v != 0).count()
            );
            group.bench_with_input(BenchmarkId::new("trumpet", label), &image, |b, image| {
                b.iter(|| scan(black_box(image), max_id))
            });
        }
    }
    group.finish();
}

fn bench_important_edges(c: &mut Criterion) {
    let mut group = configured(c, "important_edges");
    for name in ["teapot", "trumpet", "stanford-bunny"] {
        let Some(mesh) = load(name) else {
            continue;
        };
        let (scene, camera) = framed(mesh.clone(), grid(1280, 720));
        let viewer = camera.viewer_in_object(scene.objects[0].transform);
        let params = LineParams::default();
        group.throughput(Throughput::Elements(mesh.edges().len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| important_edges(black_box(&mesh), &params, viewer))
        });
    }
    group.finish();
}

fn bench_analysis(c: &mut Criterion) {
    let mut group = configured(c, "analysis_720p");
    let output = grid(1280, 720);
    for name in ["teapot", "trumpet", "stanford-bunny"] {
        let Some(mesh) = load(name) else {
            continue;
        };
        let (scene, camera) = framed(mesh, output);
        let edges = scene_important_edges(&scene, &camera).expect("valid scene");
        let ids = raster::reference_image(&scene, &camera, &edges, output);
        let visible = scan(&ids, max_edge_id(&scene));
        let traced = trace_visible(&scene, &camera, &edges, &ids, &visible);
        let polylines = link_traced(&scene, &camera, &edges, &traced, &visible, ids.grid(), None);
        let strips = line_strips(&scene, &polylines, ids.grid(), output);
        eprintln!(
            "{name} 720p: {} important, {} visible edges, {} segments, {} polylines, {} strip vertices",
            edges[0].important.ids.len(),
            visible.len(),
            traced.segment_count(),
            polylines.len(),
            strips.vertices.len()
        );
        group.throughput(Throughput::Elements(visible.len() as u64));
        group.bench_function(BenchmarkId::new("trace", name), |b| {
            b.iter(|| trace_visible(&scene, &camera, &edges, black_box(&ids), &visible))
        });
        group.bench_function(BenchmarkId::new("link", name), |b| {
            b.iter(|| {
                link_traced(
                    &scene,
                    &camera,
                    &edges,
                    black_box(&traced),
                    &visible,
                    ids.grid(),
                    None,
                )
            })
        });
        group.bench_function(BenchmarkId::new("strips", name), |b| {
            b.iter_batched(
                || polylines.clone(),
                |polylines| {
                    let strips = line_strips(&scene, black_box(&polylines), ids.grid(), output);
                    (strips, scale_polylines(polylines, ids.grid(), output))
                },
                BatchSize::SmallInput,
            )
        });
        group.bench_function(BenchmarkId::new("trace_link_strips", name), |b| {
            b.iter(|| {
                let traced = trace_visible(&scene, &camera, &edges, black_box(&ids), &visible);
                let polylines =
                    link_traced(&scene, &camera, &edges, &traced, &visible, ids.grid(), None);
                let strips = line_strips(&scene, &polylines, ids.grid(), output);
                (strips, scale_polylines(polylines, ids.grid(), output))
            })
        });
        group.bench_function(BenchmarkId::new("analyse", name), |b| {
            let mut timings = Timings::default();
            b.iter(|| {
                analyse(
                    &scene,
                    &camera,
                    &edges,
                    black_box(&ids),
                    output,
                    None,
                    &mut timings,
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_scan, bench_important_edges, bench_analysis);
criterion_main!(benches);
