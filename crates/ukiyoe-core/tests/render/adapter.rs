//! Opening the GPU: what the adapter reports, and renderers that move between threads.

use ukiyoe_core::render::{RenderContext, Renderer};

use crate::common::renderer;

/// The Python binding keeps a renderer in a `Mutex` and renders without the GIL.
#[test]
fn renderers_and_contexts_can_move_between_threads() {
    fn send_and_sync<T: Send + Sync>() {}
    send_and_sync::<Renderer>();
    send_and_sync::<RenderContext>();
}

#[test]
fn adapter_is_reported() {
    let Some(r) = renderer() else { return };
    let a = r.adapter();
    eprintln!("adapter: {a:?}");
    assert!(!a.name.is_empty());
    assert!(a.max_texture_side >= 2048, "{a:?}");
    assert!(!ukiyoe_core::render::list_adapters().is_empty());
}
