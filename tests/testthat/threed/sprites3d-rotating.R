# 3D sprites that turn with the scene (rotating = TRUE), seen from a turned view,
# beside ones that keep facing the viewer (rotating = FALSE).
points3d(c(-3, 3), c(-2, 2), c(-2, 2), col = "black")
a <- shade3d(cube3d(), col = "red")
sprites3d(c(-2, -2), c(-1, 1), c(0, 0), radius = 0.5, shapes = a, rotating = TRUE)
b <- shade3d(cube3d(), col = "blue")
sprites3d(c(2, 2), c(-1, 1), c(0, 0), radius = 0.5, shapes = b)
view3d(theta = 35, phi = 25)
