# Animation showcase: camera position and field of view, a colour and a light intensity are keyframed (render with --frames 1-9).
glint: 1
animation: {fps: 24}
image: {resolution: [64, 36]}
camera: {position: {keys: {1: [0, 1, 5], 9: [2, 1, 5]}}, look_at: [0, 0.5, 0], fov: {keys: {1: 40, 9: 60}, interpolation: smooth}}
materials: {m: {type: hall, color: {keys: {1: [1, 0, 0], 9: [0, 0, 1]}}}}
shapes: [{type: sphere, center: [0, 0.5, 0], radius: 0.5, material: m}, {type: plane}]
lights: [{type: point, position: [3, 4, 3], intensity: {keys: {1: 0.2, 9: 1.0}}}]
