import numpy as np
import trimesh
import ukiyoe as ue

lying_flat = trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0])

scene = ue.Scene()
scene.add_mesh(  # a trimesh.Trimesh, a file path or (positions, faces) arrays
    trimesh.creation.torus(major_radius=1.0, minor_radius=0.4, transform=lying_flat),
    colour="#4a78b0",
    fill=ue.Bokashi2(shade="#10203a", shading=ue.Shading.PHONG),
)
scene.add_mesh(
    trimesh.creation.box((0.8, 0.8, 0.8)),
    colour="#d7a85c",
    fill=ue.Pattern(ue.BuiltinPattern.ASANOHA, ink="#f4ead2"),
    transform=[[1, 0, 0, 2.2], [0, 1, 0, 0], [0, 0, 1, 0.4], [0, 0, 0, 1]],  # object → world
)
scene.add_default_light()

renderer = ue.Renderer(640, 360)
camera = ue.Camera.fit(scene, azimuth_deg=30, elevation_deg=40, aspect=renderer.aspect)
frame = renderer.render_frame(scene, camera)
frame.save("first-render.png")
frame.to_svg("first-render.svg")  # the strokes alone, one <path> each
print(f"{len(frame.strokes)} strokes in {frame.timings['total']:.0f} ms")
