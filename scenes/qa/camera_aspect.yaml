# QA: a non-square image (2:1) with an explicit, non-matching aspect (stretched view).
glint: 1
image: {resolution: [200, 100]}
camera: {position: [0, 0, 5], look_at: [0, 0, 0], fov: 35, aspect: 1.5}
integrator: {ambient: 1}
materials: {a: {type: povray, pigment: [0.2, 0.6, 0.9], ambient: 0.2}}
shapes: [{type: sphere, radius: 1, material: a}]
lights: [{type: point, position: [2, 3, 5], intensity: 0.9}]
