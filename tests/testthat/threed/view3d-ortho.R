# view3d with a user matrix, an orthographic projection and a zoom.
quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, color = "steelblue")
quads3d(c(0, 1, 1, 0), 0, c(0, 0, 1, 1), color = "tomato")
lines3d(c(0, 1, 1, 0, 0), c(0, 0, 1, 1, 0), 1, color = "black", lwd = 2)
view3d(theta = -30, phi = 60, fov = 0, zoom = 0.8)
