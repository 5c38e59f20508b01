# QA: a point light with POV-Ray's distance fade (fade_distance 2, fade_power 2).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 6], look_at: [0, 0, 0], fov: 50}
materials: {floor: {type: povray, pigment: 0.8, ambient: 0, diffuse: 1}}
shapes: [{type: plane, material: floor}]
lights: [{type: point, position: [0, 1, 0], intensity: 1, falloff: pov, fade_distance: 2, fade_power: 2}]
