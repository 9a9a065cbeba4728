# nanoswarm: rotation applied to every mocap frame (I_V onto gravity)
frame_correction: [0.99996, 0.0087, 0, 0]
tilt_deg: 1.0
