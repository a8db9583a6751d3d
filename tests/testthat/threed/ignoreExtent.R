# par3d(ignoreExtent = TRUE): the shapes added under it are drawn but the camera frames
# only the square (its bounding box leaves them out).
quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = "steelblue")
par3d(ignoreExtent = TRUE)
points3d(1.4, 0, 0.4, size = 10, color = "red")
spheres3d(-3, 0, 0, radius = 1, color = "orange")
par3d(ignoreExtent = FALSE)
points3d(0, 0, 0.2, size = 6, color = "black")
