# Seeded noise terrain (the world seed picks the hills).
bounds: {min: [0, 0], max: [60, 40]}
terrain: {type: noise, cell: 2.0, amplitude: 0.3, wavelength: 20, octaves: 2}
