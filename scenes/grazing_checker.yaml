# Filtered textures (issue 14, docs/speed-accuracy.md "Filtered textures"): a procedural checker
# floor seen at a grazing angle up to the horizon, lit by the ambient term only, so that every
# difference between renders is the texture's. At 1 spp the point-sampled checker aliases into
# moiré towards the horizon; the box-filtered one (the default) averages each pixel's footprint.
# Compare: --set materials.floor.color.filter=point, and a 256 spp point-sampled reference.
glint: 1

image:
  resolution: [320, 180]
  spp: 1

camera: {position: [0, 0.6, 0], look_at: [0, 0.35, -10], fov: 40}
background: [0.5, 0.6, 0.8]

integrator: {type: whitted, ambient: [1, 1, 1]}

materials:
  floor:
    type: hall
    color: {type: checker, size: 0.5, color1: [0.9, 0.9, 0.9], color2: [0.05, 0.05, 0.05]}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
