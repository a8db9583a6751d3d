# observer3d(): the camera moved sideways and further away than rgl's automatic place; the near
# and far planes and the view window move with it, so the picture shifts and shrinks.
spheres3d(c(-1, 1), c(0, 0), c(0, 0), radius = 0.5, color = c("red", "blue"))
points3d(0, 0, 1, size = 8, color = "black")
observer3d(0.6, 0.3, 9)
