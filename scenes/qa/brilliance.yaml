# QA: finish brilliance 4 (an exponent on N·L), ambient off.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 0, 4], look_at: [0, 0, 0], fov: 40}
materials: {a: {type: povray, pigment: [0.9, 0.8, 0.3], ambient: 0, diffuse: 1, brilliance: 4}}
shapes: [{type: sphere, radius: 1, material: a}]
lights: [{type: point, position: [3, 3, 4], intensity: 1}]
