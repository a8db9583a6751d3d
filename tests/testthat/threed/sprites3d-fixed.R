# Fixed-size 3D sprites: the same size on the screen near and far, in a zoomed view.
points3d(c(-3, 3), c(-3, 3), c(-3, 3), col = "black")
# Unlit: rgl lights fixed-size sprites with its projection set aside, a view without a
# counterpart here (its local viewer sits at the window's centre).
s <- shade3d(icosahedron3d(), col = "purple", lit = FALSE)
sprites3d(c(-2, 0, 2), c(0, 0, 0), c(-2, 0, 2), radius = 0.5, shapes = s, fixedSize = TRUE)
par3d(zoom = 0.8)
