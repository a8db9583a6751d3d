# rgl's "oh" shape, transformed, with a translucent copy and a transformed wireframe.
shade3d(oh3d(col = "green"))
wire3d(translate3d(rotate3d(oh3d(), pi / 2, 0, 0, 1), 0, 0, 2), color = "black")
shapelist3d(octahedron3d(), x = c(-2, 2), y = -2.5, z = 0, size = 0.5, color = c("red", "blue"))
