# Filtered textures (issue 14, docs/speed-accuracy.md "Filtered textures"): an image texture
# floor (a 64×64 PNG of 8×8 cells, the checker of grazing_checker.yaml) seen at a grazing angle
# up to the horizon, lit by the ambient term only, so that every difference between renders is
# the texture's. At 1 spp the finest MIP level aliases into moiré towards the horizon; the
# anisotropic MIP lookup (the default) filters each pixel's footprint. Compare:
# --set materials.floor.color.mipmap=none (or trilinear), and a 256 spp unfiltered reference.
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
    color: {type: image, file: assets/checker_64.png, scale: 0.25}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
