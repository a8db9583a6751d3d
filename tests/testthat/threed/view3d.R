# view3d(theta, phi): the axes and a triangle from azimuth 40, elevation 30.
segments3d(c(0, 1, 0, 0, 0, 0), c(0, 0, 0, 1, 0, 0), c(0, 0, 0, 0, 0, 1),
           color = rep(c("red", "green", "blue"), each = 2), lwd = 3)
triangles3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 1), color = c("orange", "yellow", "purple"), lit = FALSE)
spheres3d(1, 0, 0, radius = 0.08, color = "red")
view3d(theta = 40, phi = 30)
