# abclines3d and planes3d across the box of some spheres; a clip plane.
spheres3d(c(-1, 1, -1, 1), c(-1, -1, 1, 1), c(-1, 1, 1, -1), radius = 0.2, color = "red")
abclines3d(0, 0, 0, a = diag(3), color = "grey30", lwd = 2)
planes3d(0, 0, 1, 0, color = "steelblue", alpha = 0.6)
clipplanes3d(-1, 0, 0, 0.8)
