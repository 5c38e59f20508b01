# An image texture without its file: `glint check` passed it and `render` failed (issue 17).
glint: 1
image: {resolution: [16, 16]}
camera: {position: [0, 0, 5], look_at: [0, 0, 0]}
materials: {m: {type: hall, color: {type: image, wrap: clamp}}}
shapes: [{type: sphere, material: m}]
